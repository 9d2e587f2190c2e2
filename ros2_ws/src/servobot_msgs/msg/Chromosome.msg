# A CGA chromosome: the controller of one robot, as two cycles of genes (the paper's Figure 4).
# The paper's chromosome has GENES_PER_CYCLE genes per cycle: 2 x 9 x 10 bits = 180 bits.
# Receivers reject cycles of any other length.
# A robot runs the approach cycle's genes in order, repeating the cycle, until it first touches
# the box; at the end of that gait cycle it switches to the push cycle for the rest of the trial.
# The regain layouts add a third cycle: after N push gait cycles without a bumper contact (N
# fixed by the layout, genes.Layout.regain_after) the regain cycle runs, and the next contact
# switches back to the push cycle; each switch starts the cycle at its first gene.

uint8 ROBOT_A=0          # starts at (10, 5) facing +x; alone it scores by moving the box in +y
uint8 ROBOT_B=1          # starts at (5, 10) facing +y; alone it scores by moving the box in +x
uint8 GENES_PER_CYCLE=9
uint8 CYCLES=2
string LAYOUT_PAPER="paper"   # the paper's gene: turn and repetitions (speed is 0)
string LAYOUT_SPEED="speed"   # each gene also runs its gait at its speed level
string LAYOUT_REGAIN="regain"               # the paper's genes, and the regain cycle
string LAYOUT_SPEED_REGAIN="speed_regain"   # the speed layout's genes, and the regain cycle

uint8 robot              # ROBOT_A or ROBOT_B
uint32 id                # Index of this individual in its population, 0..population_size-1
Gene[] approach_cycle    # Genes run before the first box contact; GENES_PER_CYCLE genes
Gene[] push_cycle        # Genes run after the first box contact; GENES_PER_CYCLE genes
float64 fitness          # Fitness of this individual as last evaluated; stage 1: box coordinate
                         # 0..250 units, stage 2: team fitness 0..15625; NaN if not evaluated
string layout            # One of LAYOUT_*; "" = LAYOUT_PAPER. A receiver refuses a layout it
                         # cannot run, and a gene speed other than 0 in the paper's layout
Gene[] regain_cycle      # Genes run after N push gait cycles without a contact, until the next
                         # contact: GENES_PER_CYCLE genes in a regain layout, empty otherwise

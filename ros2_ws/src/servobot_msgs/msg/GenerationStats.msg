# Statistics of one generation of the evolver, published every generation.
# Fitness units: stage 1, a box coordinate 0..250 units; stage 2, team fitness 0..15625.
# For the single-chromosome scheme, both populations' fields describe the one population.

std_msgs/Header header          # Stamp: wall time when the generation finished
uint8 stage                     # 1 (approach cycles) or 2 (team), as Team.STAGE_*
uint32 generation               # Generation within the stage, from 0
bool punctuated                 # True if this was a punctuated generation (new alphas chosen)
string partner_scheme           # As Team.SCHEME_*; empty in stage 1
float64 elite_team_fitness      # Stage 2: fitness of this generation's elite team; stage 1: 0
float64 best_so_far_team_fitness  # Stage 2: best team fitness seen in the stage so far; stage 1: 0
float64 elite_fitness_a         # Highest fitness in population A this generation
float64 elite_fitness_b         # Highest fitness in population B this generation
float64 best_so_far_fitness_a   # Highest fitness in population A in the stage so far
float64 best_so_far_fitness_b   # Highest fitness in population B in the stage so far
float64 mean_fitness_a          # Mean fitness of population A this generation
float64 mean_fitness_b          # Mean fitness of population B this generation
int32 alpha_a                   # Index of population A's alpha individual; -1 if the scheme has none
int32 alpha_b                   # Index of population B's alpha individual; -1 if the scheme has none
uint64 trials                   # Simulated trials evaluated since the run began, both stages
float64 wall_time               # Seconds of computation since the run began, 0 or more

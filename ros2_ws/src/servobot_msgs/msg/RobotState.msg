# The state of one simulated robot after a simulation step (one gait cycle).
# Position in the arena frame: origin at the corner where the robots start, units of about 1 cm.

uint8 CYCLE_APPROACH=0   # Running the approach cycle (before the first box contact)
uint8 CYCLE_PUSH=1       # Running the push cycle (after the first box contact)
uint8 CYCLE_REGAIN=2     # Running the regain cycle (regain layouts: no contact for N cycles)

std_msgs/Header header   # Frame "arena"; stamp of the step
uint32 step              # Gait cycles this robot has taken in the trial, 0..200
uint8 robot              # Chromosome.ROBOT_A or Chromosome.ROBOT_B
bool present             # False if the robot is absent from the trial (stage 1 partner)
float64 x                # Centre x, units, 0..250 while in the arena
float64 y                # Centre y, units, 0..250 while in the arena
float64 heading          # Heading, radians counter-clockwise from +x, in (-pi, pi]
uint8 endurance          # Endurance factor E: unaided pushes since the last joint push, 0..200;
                         # a lone push has force F/2^E
uint8 cycle              # CYCLE_APPROACH, CYCLE_PUSH or CYCLE_REGAIN
uint8 gene               # Index of the gene now running within the cycle, 0..8
uint8 repetition         # Gait cycles of the current gene already run, 0..30
uint8 turn               # Gait index of the last gait cycle run, 0..31 (as Gene.turn)
uint8 speed              # Its speed level, 0..3 (as Gene.speed)
bool box_contact         # True if the robot touched the box in this step

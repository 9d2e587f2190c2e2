# The whole arena after a simulation step: both robots, the box, and whether the trial is over.
# The arena is 250 x 250 units (about 1 cm each); the box is 18 x 18 and starts at (125, 125).

std_msgs/Header header   # Frame "arena"; stamp of the step
uint32 step              # Simulation steps (gait cycles) taken in the trial, 0..200
uint8 stage              # 1: robot alone, stage-1 fitness; 2: team fitness (as Team.STAGE_*)
RobotState robot_a       # Robot A
RobotState robot_b       # Robot B
float64 box_x            # Box centre x, units, 0..250 while in the arena
float64 box_y            # Box centre y, units, 0..250 while in the arena
bool finished            # True once the trial has ended (200 steps, or something left the arena)
float64 fitness          # Fitness of the trial as it stands (final once finished), as Team.fitness
                         # in stage 2; the lone robot's box coordinate 0..250 in stage 1

# The start of one gait cycle of a run on a stamp_bridge (servobot_msgs/StartRun): deploy pairs
# two robots' messages by `step` to measure how far apart their gait cycles start. Published on
# the bridge's gait_cycle topic once the Stamp acknowledged the cycle's first frame (for a
# skipped cycle: the frame the robot stood with).

std_msgs/Header header             # Stamp: when the cycle's first frame was sent to the Stamp
uint8 robot                        # Chromosome.ROBOT_A or Chromosome.ROBOT_B
uint32 run                         # The run (StartRun response `run`), from 1
uint32 step                        # Gait cycle index in the run, 0 = the first
uint8 gait                         # Gait index of this cycle, 0..31 (as Gene.turn)
uint8 speed                        # Its speed level, 0..3 (as Gene.speed)
uint8 cycle                        # CGA cycle it came from: 0 = approach, 1 = push, 2 = regain
builtin_interfaces/Time scheduled  # When it was due: start_time + step * 29 * pulse_period
int32 offset_pulses                # How many pulses late it started; at most the bridge's
                                   # align tolerance unless skipped (then: the lag that was)
uint8 dropped_pulses               # Repeated frames dropped in the previous cycle to catch up
bool skipped                       # The robot was too late: it stood through this cycle
bool last                          # The trial's last gait cycle (max_steps reached)

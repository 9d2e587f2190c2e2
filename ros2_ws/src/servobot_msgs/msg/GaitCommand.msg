# Run one gait for a number of gait cycles: the action half of a CGA gene, as a command.
# A gait cycle is Gene.PULSES_PER_CYCLE pulses of about 25 ms, about 0.725 s.

std_msgs/Header header   # Stamp: when the command was issued
uint8 turn               # Gait index 0..31, as in Gene (0 = stand still, 16 = straight)
uint8 repetitions        # Gait cycles to run, 0..31; 0 cancels the current command (stand still)
uint8 speed              # Speed level 0..3 (Gene.speed); 0 = the gait as the paper runs it

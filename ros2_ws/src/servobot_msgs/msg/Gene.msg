# One gene of a cyclic genetic algorithm (CGA) chromosome: run gait `turn` for `repetitions`
# gait cycles. In the paper each is a 5-bit number, so a gene is 10 bits.
#
# Gait index mapping (signed turn level = turn - TURN_STRAIGHT, in -15..15):
#   0          stand still
#   1 .. 15    left turns, sharpest (1) to gentlest (15): the left legs (1, 3, 5) get fewer pulses
#   16         straight: both sides get all 29 pulses of the gait cycle
#   17 .. 31   right turns, gentlest (17) to sharpest (31): the right legs (0, 2, 4) get fewer pulses
# The inner side of a turn gets PULSES_PER_CYCLE - |turn - TURN_STRAIGHT| pulses (28 .. 14).
# Speed level s (Chromosome layout "speed"): every leg gets SPEED_PULSES * s fewer pulses more.

uint8 TURN_STAND_STILL=0
uint8 TURN_SHARPEST_LEFT=1
uint8 TURN_GENTLEST_LEFT=15
uint8 TURN_STRAIGHT=16
uint8 TURN_GENTLEST_RIGHT=17
uint8 TURN_SHARPEST_RIGHT=31
uint8 TURN_MAX=31
uint8 REPETITIONS_MAX=31
uint8 PULSES_PER_CYCLE=29
uint8 SPEED_MAX=3
uint8 SPEED_PULSES=2

uint8 turn         # Gait index, 0..31 (see mapping above)
uint8 repetitions  # Gait cycles to run this gene, 0..31; a gene with 0 repetitions is skipped
uint8 speed        # Speed level 0..SPEED_MAX of the gait; 0 in the paper's layout

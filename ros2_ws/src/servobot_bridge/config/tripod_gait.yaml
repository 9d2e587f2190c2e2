# The ServoBot's base tripod gait cycle: 29 pulses of about 25 ms (the paper's "29 pulses").
#
# Each activation is the 12-bit word sent to the BASIC Stamp, written in the paper's order:
# character 2*leg is that leg's vertical servo, character 2*leg+1 its horizontal servo; legs 0, 2,
# 4 are the right side front to back, 1, 3, 5 the left side; the first character is bit 11.
# Bit meaning: 1 = the servo's full-forward end, 0 = its full-back end. Vertical: 1 = foot lifted.
# Horizontal: 1 = the end of the power stroke, the stroke that drives the body forward, which
# sweeps the foot back; 0 = foot reaching forward. That is why the paper's 000001000000
# "pulls the second right leg backward" (see doc/hardware.md, "Activation frames").
#
# Tripods: A = legs 0, 3, 4 and B = legs 1, 2, 5. The paper gives the cycle's length, not its
# activations (its CGA learned them for its robot's leg rates); these four are ours, timed to the
# servos' slew (0.21 s per 60 deg, 90 deg between the two ends; config/servobot_robot.yaml):
# - a horizontal swing or stroke takes 90 / 60 * 0.21 s = 0.315 s = 12.6 pulses, so each tripod
#   swings for a half cycle (14 or 15 pulses) and strokes for the other half;
# - a lifted foot comes down as slowly as it went up, so a tripod is lifted for 6 pulses (43 deg,
#   1.4 cm of clearance) and then commanded down while it is still swinging: it lands after
#   ~12 pulses, as its swing ends and before the other tripod lifts (three feet always stand).
#   A lift held for the whole swing would still be coming down a half cycle later.
# 29 is odd: the extra pulse goes to tripod A's down phase, where every servo has arrived.
# Each activation is held for `hold` pulses; the holds must sum to 29. The cycle ends in the rest
# pose it starts from. A step starts where a tripod lifts (pulses 0 and 14); see frames.py for
# how turns take pulses from the inner side at the start of each step.
#
# Keys: stand_still (12-character bit string, every vertical bit 0 = all feet down),
# activations (list of {bits, hold 1..29, name}). Quote the bit strings.

stand_still: '000101000001'   # the rest pose: all feet down, tripod A reaching, tripod B back

activations:
  - {bits: '011010010110', hold: 6, name: 'lift tripod B, swing it forward; tripod A strokes'}
  - {bits: '010000010100', hold: 8, name: 'lower tripod B as its swing ends; tripod A strokes'}
  - {bits: '100101101001', hold: 6, name: 'lift tripod A, swing it forward; tripod B strokes'}
  - {bits: '000101000001', hold: 9, name: 'lower tripod A as its swing ends; B strokes (rest)'}

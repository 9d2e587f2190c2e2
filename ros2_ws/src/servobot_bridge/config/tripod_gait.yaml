# The ServoBot's base tripod gait cycle: 29 pulses of about 25 ms (the paper's "29 pulses").
#
# Each activation is the 12-bit word sent to the BASIC Stamp, written in the paper's order:
# character 2*leg is that leg's vertical servo, character 2*leg+1 its horizontal servo; legs 0, 2,
# 4 are the right side front to back, 1, 3, 5 the left side; the first character is bit 11.
# Bit meaning: 1 = the servo's full-forward end, 0 = its full-back end. Vertical: 1 = foot lifted.
# Horizontal: 1 = the end of the power stroke, the stroke that drives the body forward, which
# sweeps the foot back; 0 = foot reaching forward. That is why the paper's 000001000000
# "pulls the second right leg backward" (see README.md, "Bit meaning").
#
# Tripods: A = legs 0, 3, 4 and B = legs 1, 2, 5. The paper gives the cycle's length, not its
# activations; this is our six-activation tripod that fits 29 pulses. Each activation is held
# for `hold` pulses; the holds must sum to 29. The cycle ends in the rest pose it starts from.
#
# Keys: stand_still (12-character bit string, every vertical bit 0 = all feet down),
# activations (list of {bits, hold 1..29, name}). Quote the bit strings.

stand_still: '000101000001'   # the rest pose: all feet down, tripod A reaching, tripod B back

activations:
  - {bits: '001111000011', hold: 2, name: 'lift tripod B (legs 1, 2, 5)'}
  - {bits: '011010010110', hold: 10, name: 'swing tripod B forward; tripod A power stroke'}
  - {bits: '010000010100', hold: 2, name: 'lower tripod B'}
  - {bits: '110000111100', hold: 2, name: 'lift tripod A (legs 0, 3, 4)'}
  - {bits: '100101101001', hold: 10, name: 'swing tripod A forward; tripod B power stroke'}
  - {bits: '000101000001', hold: 3, name: 'lower tripod A (rest pose)'}

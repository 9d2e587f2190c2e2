# The virtual ServoBot's physics (servobot_lab/leg_model.py): geometry, servos, feet, and
# each lab robot's own small deviations. Every value was fixed from the physical reasoning
# written beside it BEFORE any gait was measured or any evolution ran on it; none was adjusted
# to make a test or an evolution come out one way or another. Lengths are arena units (1 unit =
# 0.01 m, the paper's ~1 cm; servobot_sim/units.py), angles degrees, times seconds.
#
# Size source: no published figure of the ServoBot's dimensions was found (searched Gary
# Parker's Connecticut College papers; they describe "inexpensive hexapod robots with two servos
# per leg" and a BASIC Stamp II, without a drawing or measures). The paper's 6-unit circle is its
# contact abstraction (robots are points for the box), not the robot's size: twelve standard
# hobby servos (40 x 20 x 38 mm each, two per leg, three legs a side) cannot fit a 6 cm circle.
# So the size below is reasoned from that hardware; see doc/lab.md, "Leg model".
#
# Keys are validated on load (unknown keys, missing keys, non-numbers and values outside the
# ranges in leg_model.py are errors that name the key).

geometry:
  # Hips along the body, front-middle and middle-rear. A leg's two servos (two 40 x 20 mm
  # cases) need ~4.5 cm of side rail, plus clearance: 8 cm pitch, 16 cm front to rear hip.
  hip_spacing: 8.0
  # Hip from the centreline: a 10 cm wide body holds the Stamp carrier and the servo cases.
  hip_offset: 5.0
  # Hip axis to foot, in the ground plane. Adjacent legs on a side are in opposite tripods and
  # meet when one is swept back and the other forward: 2 * reach * sin(travel / 2) must stay
  # below hip_spacing less ~1.5 cm of foot pads: 2 * 4.5 * sin(45 deg) = 6.4 cm < 6.5 cm.
  leg_reach: 4.5

servos:
  # Servo turn between the firmware's full-back (1.0 ms) and full-forward (2.0 ms) pulses: a
  # standard analog hobby servo turns about 90 degrees over that 1 ms span. The firmware sends
  # the same two widths to all twelve servos, so vertical and horizontal servos share it.
  travel: 90.0
  # No-load slew of an analog standard servo of the ServoBot's era: 0.19 s/60 deg at 6 V to
  # 0.23 s/60 deg at 4.8 V (Futaba S3003 class); the issue's range is 0.15..0.25. A leg is a
  # light load (below), so the midpoint of the 4.8..6 V figures: 0.21 s per 60 degrees.
  seconds_per_60deg: 0.21

legs:
  # Foot height at the vertical servo's full lift, through a horn-and-pushrod linkage that keeps
  # foot height proportional to servo angle: 3 cm clears a lab floor's seams and cable covers.
  lift: 3.0
  # Vertical compliance of a leg (plastic horn, servo gear backlash, leg flex): ~2 mm under a
  # tripod's share of the weight (2.5 N) -> 1.2 N/mm = 12 N per unit. It shares the weight
  # among the feet that touch and so decides which feet are in stance.
  stiffness: 12.0

body:
  # Twelve 37 g servos (444 g), a Stamp carrier (~40 g), six AA NiMH cells (~160 g), a ~100 g
  # frame: about 0.75 kg. One servo's torque (3.2 kg cm = 0.31 N m at 4.8 V) at the 4.5 cm
  # reach is ~7 N, well above the friction a foot can carry (friction * 2.5 N = 1.8 N), so the
  # servos keep their no-load slew in stance: the feet slide rather than the servos stall.
  mass: 0.75

feet:
  # Rubber foot pads on a hard lab floor (vinyl, sealed concrete): dry rubber 0.6..0.8. The
  # body's motion is the least-squares fit of the stance feet weighted by friction x load, so
  # only the ratio between feet matters; the per-foot spread below makes it count.
  friction: 0.7
  # Each footfall lands on a slightly different patch of floor and its pad slides back by a
  # fraction of its stroke: mean 4 %, spread 3 % (a small hexapod on a hard floor loses a few
  # percent of its stroke; drawn per footfall, clipped to 0..0.5).
  slip_mean: 0.04
  slip_sd: 0.03

deviations:
  # No two built robots are alike. Drawn once per robot from its seed, in this order:
  # servo neutral trims: splines and pots leave a servo's ends a few degrees off (sd 2 deg)
  trim_sd: 2.0
  # slew-rate spread between servos of one batch (sd 5 %)
  slew_sd: 0.05
  # one leg (chosen by the seed) cut a little longer: 3 mm more reach, its foot 3 mm lower
  long_leg: 0.3
  # foot-pad friction spread (sd 10 %): pads wear and pick up dust differently
  friction_sd: 0.1

robots:
  # The lab's two robots; their deviations follow from these seeds (doc/lab.md, "Leg model").
  a: {seed: 1}
  b: {seed: 2}

model:
  # Integration step within a pulse: a servo moves 1.4 deg in 5 ms, a foot < 0.1 unit.
  substep: 0.005

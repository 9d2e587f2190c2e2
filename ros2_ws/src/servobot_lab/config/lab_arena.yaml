# The virtual lab's world: the colony space its two ServoBots are measured in. This is the lab's
# own copy, pinned here: servobot_sim's default arena is a model of the world and may change,
# the world does not. Every result on the lab robots rests on these values; change them only as
# a decision to change the world (tests: servobot_lab/test/test_lab_golden.py).
# Units: arena units (~1 cm); start headings in degrees, counter-clockwise from +x.
arena:
  arena_size: 250.0
  box_size: 18.0
  box_start: [125.0, 125.0]
  robot_diameter: 6.0
  start_a: [10.0, 5.0, 0.0]
  start_b: [5.0, 10.0, 90.0]
  max_steps: 200
  # The contact rules of the lab's robots against the box: servobot_sim's 'paper' values when
  # the lab got its own copy. The lab walks robots pulse by pulse, so it applies no contact
  # turn, and a gait table's execution noise has no meaning here (its robots slip for real).
  oblique_threshold: 60.0
  face_friction: 0.0
  pusher_pace: held
  box_load: 0.5
# The bumper closes this far from a face of the box (a lever switch closes a few mm early).
bumper_reach: 0.5

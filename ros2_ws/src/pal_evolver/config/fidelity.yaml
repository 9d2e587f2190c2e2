# The default grid of `make fidelity` (doc/experiments.md, "Which arena reproduces the
# paper?", gives the reasons). Each cell runs the replicate protocol: `runs` PAL runs with the
# default GA settings, seeds 1..runs, 5000 stage-2 generations.
#
# The option values were fixed from physics before any run, never from results:
#   oblique_threshold 60  a glancing push moves the box only while the normal part of the
#                         thrust, T cos(phi), exceeds the box's sliding friction; with the box
#                         load below (friction = 0.5 T) that is phi < acos(0.5) = 60 degrees
#   contact_turn 10       the box's reaction at the front of a robot pushing at an angle turns
#                         it toward the face; 10 degrees per gait cycle is a medium gait's own
#                         turn in the measured table (gaits 9, 10, 19, 20: 10 to 12 degrees)
#   face_friction 0.4     a robot's front against cardboard: dry friction of plastic or
#                         aluminium on paperboard is about 0.3..0.5
#   pusher_pace held      a walking robot's stance feet grip the floor, so its body moves only
#                         along its stride: held back by the box, its sideways walk shrinks too
#   box_load 0.5          an empty cardboard box of about 1 kg on the lab floor (mu about 0.4:
#                         4 N) against a ~1 kg hexapod whose thrust is limited by its feet's
#                         traction (mu about 0.8: 8 N); a lone robot could push it (the paper's
#                         endurance factor then tires it), two move it faster
#   execution_noise 1     the spread the lab's calibration measured (distance_sd, turn_sd)
# The ideal table has no spread, so execution noise draws nothing on it.
description: one option at a time, all of them, and all but one, on the measured table
runs: 5
bench_cell: paper             # the current default arena and table; move with the default
cells:
  - name: classic-ideal
    note: the model before the options (arena classic, ideal table)
    arena: classic
    gait_table: ideal
  - name: classic-servobot
    note: the lab's measured table alone
    arena: classic
    gait_table: servobot
  # one option at a time, on the measured table
  - name: oblique
    arena: {preset: classic, oblique_threshold: 60}
    gait_table: servobot
  - name: contact-turn
    arena: {preset: classic, contact_turn: 10}
    gait_table: servobot
  - name: friction
    arena: {preset: classic, face_friction: 0.4}
    gait_table: servobot
  - name: held-pace
    arena: {preset: classic, pusher_pace: held}
    gait_table: servobot
  - name: box-load
    arena: {preset: classic, box_load: 0.5}
    gait_table: servobot
  - name: noise
    arena: {preset: classic, execution_noise: 1}
    gait_table: servobot
  # all of them, on both tables
  - name: physical
    note: every option at its physical value, measured table
    arena: &physical {preset: classic, oblique_threshold: 60, contact_turn: 10,
                      face_friction: 0.4, pusher_pace: held, box_load: 0.5, execution_noise: 1}
    gait_table: servobot
  - name: physical-ideal
    note: every option, ideal table (no spread, so no noise)
    arena: *physical
    gait_table: ideal
  # all but one, on the measured table: which choice the result depends on
  - name: physical-no-oblique
    arena: {<<: *physical, oblique_threshold: 90}
    gait_table: servobot
  - name: physical-no-contact-turn
    arena: {<<: *physical, contact_turn: 0}
    gait_table: servobot
  - name: physical-no-friction
    arena: {<<: *physical, face_friction: 0}
    gait_table: servobot
  - name: physical-free-pace
    arena: {<<: *physical, pusher_pace: free}
    gait_table: servobot
  - name: physical-no-load
    arena: {<<: *physical, box_load: 0}
    gait_table: servobot
  - name: physical-no-noise
    arena: {<<: *physical, execution_noise: 0}
    gait_table: servobot
  # the default arena (servobot_sim's preset paper, on the measured table) and its neighbours
  - name: paper
    note: "the default arena: point robots, a loaded box, glancing walks slide, held strides,
      no face friction, the paper's deterministic table"
    arena: {preset: paper}
    gait_table: servobot
  - name: paper-friction
    note: what dry friction of a robot's front on cardboard would add
    arena: {preset: paper, face_friction: 0.4}
    gait_table: servobot
  - name: paper-ideal
    arena: {preset: paper}
    gait_table: ideal
  - name: paper-noise
    note: the lab's measured spread, which the paper's deterministic table does not have
    arena: {preset: paper, execution_noise: 1}
    gait_table: servobot

# ServoBot gait table: what one gait cycle (29 pulses) of each gait does, as measured.
# gait: index as Gene.turn (1..15 left sharpest->gentlest, 16 straight, 17..31 right
#       gentlest->sharpest; 0 = stand still is implicit and not listed)
# distance: units (~1 cm) the robot's centre moves per gait cycle, along the cycle's mean heading
# turn: degrees the heading changes per gait cycle, + = left (counter-clockwise)
# distance_sd (units), turn_sd (degrees): spread of one steady gait cycle; cycles: how many
#
# Measured by `servobot_bridge calibrate`: robot a, virtual lab, in-process; 3 repetitions of 5
# gait cycles from rest per gait, the first cycle of each dropped; distance and turn are the means
# of the steady cycles, distance_sd and turn_sd their spread.
#
# This robot is the virtual lab's leg model (servobot_lab/leg_model.py,
# config/servobot_robot.yaml, deviation seed 1), not hardware: see doc/lab.md, "Leg model".
#
# In-process the lab is deterministic (its noise is seeded): the command below reproduces this
# file, and servobot_lab/test/test_gait_table_servobot.py holds the shipped table to it within
# 0.002 units and degrees (the values are rounded to 0.001).
#
# Command: calibrate --in-process --robot a --form paper -o ros2_ws/src/servobot_sim/config/gait_table_servobot.yaml
description: 'measured: robot a, virtual lab, in-process, 3 repetitions of 5 cycles from rest, first
  dropped'
calibration:
  robot: a
  source: virtual lab, in-process
  tool: servobot_bridge calibrate
  repetitions: 3
  cycles_per_repetition: 5
  dropped_cycles: 1
  date: '2026-12-16'
  deviation_seed: 1
  model: servobot_robot.yaml
  pulse_s: 0.025
gaits:
  - {gait: 1, distance: 4.591, turn: 19.009, distance_sd: 0.107, turn_sd: 0.443, cycles: 12}
  - {gait: 2, distance: 4.656, turn: 18.924, distance_sd: 0.056, turn_sd: 0.23, cycles: 12}
  - {gait: 3, distance: 4.682, turn: 18.917, distance_sd: 0.097, turn_sd: 0.411, cycles: 12}
  - {gait: 4, distance: 4.795, turn: 19.047, distance_sd: 0.081, turn_sd: 0.323, cycles: 12}
  - {gait: 5, distance: 5.251, turn: 17.708, distance_sd: 0.117, turn_sd: 0.441, cycles: 12}
  - {gait: 6, distance: 5.437, turn: 16.963, distance_sd: 0.06, turn_sd: 0.279, cycles: 12}
  - {gait: 7, distance: 6.014, turn: 14.986, distance_sd: 0.171, turn_sd: 0.681, cycles: 12}
  - {gait: 8, distance: 6.49, turn: 13.436, distance_sd: 0.1, turn_sd: 0.382, cycles: 12}
  - {gait: 9, distance: 7.083, turn: 11.343, distance_sd: 0.115, turn_sd: 0.455, cycles: 12}
  - {gait: 10, distance: 7.648, turn: 9.677, distance_sd: 0.1, turn_sd: 0.41, cycles: 12}
  - {gait: 11, distance: 8.148, turn: 7.399, distance_sd: 0.141, turn_sd: 0.514, cycles: 12}
  - {gait: 12, distance: 8.718, turn: 5.666, distance_sd: 0.127, turn_sd: 0.584, cycles: 12}
  - {gait: 13, distance: 9.224, turn: 3.142, distance_sd: 0.173, turn_sd: 0.492, cycles: 12}
  - {gait: 14, distance: 9.699, turn: 1.424, distance_sd: 0.113, turn_sd: 0.546, cycles: 12}
  - {gait: 15, distance: 10.165, turn: -1.187, distance_sd: 0.129, turn_sd: 0.575, cycles: 12}
  - {gait: 16, distance: 10.581, turn: -3.444, distance_sd: 0.131, turn_sd: 0.447, cycles: 12}
  - {gait: 17, distance: 9.553, turn: -7.293, distance_sd: 0.075, turn_sd: 0.53, cycles: 12}
  - {gait: 18, distance: 9.447, turn: -7.863, distance_sd: 0.139, turn_sd: 0.593, cycles: 12}
  - {gait: 19, distance: 8.35, turn: -11.777, distance_sd: 0.121, turn_sd: 0.683, cycles: 12}
  - {gait: 20, distance: 8.224, turn: -12.101, distance_sd: 0.147, turn_sd: 0.522, cycles: 12}
  - {gait: 21, distance: 7.082, turn: -16.106, distance_sd: 0.103, turn_sd: 0.564, cycles: 12}
  - {gait: 22, distance: 7.052, turn: -16.356, distance_sd: 0.103, turn_sd: 0.55, cycles: 12}
  - {gait: 23, distance: 5.86, turn: -19.877, distance_sd: 0.067, turn_sd: 0.368, cycles: 12}
  - {gait: 24, distance: 5.761, turn: -20.364, distance_sd: 0.086, turn_sd: 0.426, cycles: 12}
  - {gait: 25, distance: 5.161, turn: -22.079, distance_sd: 0.11, turn_sd: 0.567, cycles: 12}
  - {gait: 26, distance: 5.097, turn: -22.553, distance_sd: 0.118, turn_sd: 0.613, cycles: 12}
  - {gait: 27, distance: 4.919, turn: -22.628, distance_sd: 0.125, turn_sd: 0.592, cycles: 12}
  - {gait: 28, distance: 4.883, turn: -23.093, distance_sd: 0.119, turn_sd: 0.609, cycles: 12}
  - {gait: 29, distance: 4.902, turn: -22.946, distance_sd: 0.076, turn_sd: 0.373, cycles: 12}
  - {gait: 30, distance: 4.94, turn: -23.228, distance_sd: 0.093, turn_sd: 0.472, cycles: 12}
  - {gait: 31, distance: 4.922, turn: -22.989, distance_sd: 0.09, turn_sd: 0.438, cycles: 12}

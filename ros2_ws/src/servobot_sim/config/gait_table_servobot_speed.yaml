# ServoBot gait table: what one gait cycle (29 pulses) of each gait does, as measured.
# gait: index as Gene.turn (1..15 left sharpest->gentlest, 16 straight, 17..31 right
#       gentlest->sharpest; 0 = stand still is implicit and not listed)
# distance: units (~1 cm) the robot's centre moves per gait cycle, along the cycle's mean heading
# turn: degrees the heading changes per gait cycle, + = left (counter-clockwise)
# distance_sd (units), turn_sd (degrees): spread of one steady gait cycle; cycles: how many
#
# speeds: the same rows for each speed level 1..3, where every leg gets 2 pulses fewer per
# level (doc/hardware.md, "Speed levels"); the rows above are speed 0
#
# Measured by `servobot_lab calibrate`: robot a, virtual lab, in-process; 3 repetitions of 5 gait
# cycles from rest per gait, the first cycle of each dropped; distance and turn are the means of
# the steady cycles, distance_sd and turn_sd their spread.
#
# This robot is the virtual lab's leg model (servobot_lab/leg_model.py,
# config/servobot_robot.yaml, deviation seed 1), not hardware: see doc/lab.md, "Leg model".
#
# In-process the lab is deterministic (its noise is seeded): the command below reproduces this
# file, and servobot_lab/test/test_gait_table_servobot.py holds the shipped table to it within
# 0.002 units and degrees (the values are rounded to 0.001).
#
# Command: calibrate --in-process --robot a --form paper --speeds 0..3 -o ros2_ws/src/servobot_sim/config/gait_table_servobot_speed.yaml
description: 'measured: robot a, virtual lab, in-process, 3 repetitions of 5 cycles from rest, first
  dropped, at speed levels 0..3'
calibration:
  robot: a
  source: virtual lab, in-process
  tool: servobot_lab calibrate
  repetitions: 3
  cycles_per_repetition: 5
  dropped_cycles: 1
  date: '2026-12-22'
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
speeds:
  - speed: 1
    gaits:
      - {gait: 1, distance: 3.505, turn: 14.877, distance_sd: 0.098, turn_sd: 0.378, cycles: 12}
      - {gait: 2, distance: 3.636, turn: 15.005, distance_sd: 0.116, turn_sd: 0.464, cycles: 12}
      - {gait: 3, distance: 3.685, turn: 15.099, distance_sd: 0.06, turn_sd: 0.239, cycles: 12}
      - {gait: 4, distance: 3.756, turn: 15.034, distance_sd: 0.1, turn_sd: 0.394, cycles: 12}
      - {gait: 5, distance: 3.848, turn: 15.395, distance_sd: 0.096, turn_sd: 0.368, cycles: 12}
      - {gait: 6, distance: 3.927, turn: 15.457, distance_sd: 0.074, turn_sd: 0.279, cycles: 12}
      - {gait: 7, distance: 4.362, turn: 14.028, distance_sd: 0.103, turn_sd: 0.397, cycles: 12}
      - {gait: 8, distance: 4.587, turn: 13.594, distance_sd: 0.069, turn_sd: 0.267, cycles: 12}
      - {gait: 9, distance: 5.169, turn: 11.495, distance_sd: 0.156, turn_sd: 0.562, cycles: 12}
      - {gait: 10, distance: 5.6, turn: 9.926, distance_sd: 0.118, turn_sd: 0.308, cycles: 12}
      - {gait: 11, distance: 6.15, turn: 7.581, distance_sd: 0.148, turn_sd: 0.302, cycles: 12}
      - {gait: 12, distance: 6.734, turn: 6.144, distance_sd: 0.116, turn_sd: 0.375, cycles: 12}
      - {gait: 13, distance: 7.181, turn: 3.595, distance_sd: 0.105, turn_sd: 0.429, cycles: 12}
      - {gait: 14, distance: 7.735, turn: 1.387, distance_sd: 0.135, turn_sd: 0.565, cycles: 12}
      - {gait: 15, distance: 8.237, turn: -1.041, distance_sd: 0.138, turn_sd: 0.444, cycles: 12}
      - {gait: 16, distance: 8.724, turn: -3.343, distance_sd: 0.107, turn_sd: 0.57, cycles: 12}
      - {gait: 17, distance: 7.573, turn: -7.373, distance_sd: 0.221, turn_sd: 0.428, cycles: 12}
      - {gait: 18, distance: 7.537, turn: -7.895, distance_sd: 0.148, turn_sd: 0.443, cycles: 12}
      - {gait: 19, distance: 6.348, turn: -11.939, distance_sd: 0.13, turn_sd: 0.497, cycles: 12}
      - {gait: 20, distance: 6.271, turn: -12.165, distance_sd: 0.156, turn_sd: 0.542, cycles: 12}
      - {gait: 21, distance: 5.111, turn: -15.964, distance_sd: 0.088, turn_sd: 0.422, cycles: 12}
      - {gait: 22, distance: 5.033, turn: -16.46, distance_sd: 0.093, turn_sd: 0.431, cycles: 12}
      - {gait: 23, distance: 4.445, turn: -18.236, distance_sd: 0.062, turn_sd: 0.246, cycles: 12}
      - {gait: 24, distance: 4.347, turn: -18.589, distance_sd: 0.053, turn_sd: 0.225, cycles: 12}
      - {gait: 25, distance: 4.148, turn: -18.52, distance_sd: 0.091, turn_sd: 0.44, cycles: 12}
      - {gait: 26, distance: 4.147, turn: -19.206, distance_sd: 0.08, turn_sd: 0.395, cycles: 12}
      - {gait: 27, distance: 4.132, turn: -18.867, distance_sd: 0.06, turn_sd: 0.306, cycles: 12}
      - {gait: 28, distance: 4.159, turn: -19.094, distance_sd: 0.07, turn_sd: 0.344, cycles: 12}
      - {gait: 29, distance: 4.098, turn: -18.678, distance_sd: 0.07, turn_sd: 0.345, cycles: 12}
      - {gait: 30, distance: 4.171, turn: -19.155, distance_sd: 0.087, turn_sd: 0.428, cycles: 12}
      - {gait: 31, distance: 4.178, turn: -19.144, distance_sd: 0.095, turn_sd: 0.471, cycles: 12}
  - speed: 2
    gaits:
      - {gait: 1, distance: 2.506, turn: 11.051, distance_sd: 0.069, turn_sd: 0.276, cycles: 12}
      - {gait: 2, distance: 2.465, turn: 10.533, distance_sd: 0.132, turn_sd: 0.515, cycles: 12}
      - {gait: 3, distance: 2.565, turn: 10.797, distance_sd: 0.169, turn_sd: 0.666, cycles: 12}
      - {gait: 4, distance: 2.613, turn: 10.644, distance_sd: 0.102, turn_sd: 0.375, cycles: 12}
      - {gait: 5, distance: 2.716, turn: 11.022, distance_sd: 0.088, turn_sd: 0.322, cycles: 12}
      - {gait: 6, distance: 2.804, turn: 11.119, distance_sd: 0.093, turn_sd: 0.352, cycles: 12}
      - {gait: 7, distance: 2.921, turn: 11.639, distance_sd: 0.046, turn_sd: 0.176, cycles: 12}
      - {gait: 8, distance: 2.976, turn: 11.653, distance_sd: 0.073, turn_sd: 0.262, cycles: 12}
      - {gait: 9, distance: 3.4, turn: 10.133, distance_sd: 0.091, turn_sd: 0.321, cycles: 12}
      - {gait: 10, distance: 3.607, turn: 9.696, distance_sd: 0.128, turn_sd: 0.431, cycles: 12}
      - {gait: 11, distance: 4.091, turn: 7.039, distance_sd: 0.077, turn_sd: 0.267, cycles: 12}
      - {gait: 12, distance: 4.619, turn: 5.957, distance_sd: 0.152, turn_sd: 0.383, cycles: 12}
      - {gait: 13, distance: 5.111, turn: 3.17, distance_sd: 0.107, turn_sd: 0.399, cycles: 12}
      - {gait: 14, distance: 5.575, turn: 1.434, distance_sd: 0.133, turn_sd: 0.464, cycles: 12}
      - {gait: 15, distance: 6.066, turn: -1.296, distance_sd: 0.077, turn_sd: 0.538, cycles: 12}
      - {gait: 16, distance: 6.702, turn: -3.318, distance_sd: 0.106, turn_sd: 0.411, cycles: 12}
      - {gait: 17, distance: 5.489, turn: -7.492, distance_sd: 0.117, turn_sd: 0.561, cycles: 12}
      - {gait: 18, distance: 5.399, turn: -7.775, distance_sd: 0.075, turn_sd: 0.514, cycles: 12}
      - {gait: 19, distance: 4.286, turn: -11.921, distance_sd: 0.075, turn_sd: 0.374, cycles: 12}
      - {gait: 20, distance: 4.202, turn: -12.212, distance_sd: 0.073, turn_sd: 0.377, cycles: 12}
      - {gait: 21, distance: 3.571, turn: -14.062, distance_sd: 0.056, turn_sd: 0.304, cycles: 12}
      - {gait: 22, distance: 3.47, turn: -14.307, distance_sd: 0.066, turn_sd: 0.358, cycles: 12}
      - {gait: 23, distance: 3.328, turn: -14.568, distance_sd: 0.086, turn_sd: 0.401, cycles: 12}
      - {gait: 24, distance: 3.248, turn: -14.835, distance_sd: 0.073, turn_sd: 0.39, cycles: 12}
      - {gait: 25, distance: 3.272, turn: -14.645, distance_sd: 0.101, turn_sd: 0.517, cycles: 12}
      - {gait: 26, distance: 3.298, turn: -14.931, distance_sd: 0.056, turn_sd: 0.288, cycles: 12}
      - {gait: 27, distance: 3.283, turn: -14.664, distance_sd: 0.076, turn_sd: 0.383, cycles: 12}
      - {gait: 28, distance: 3.313, turn: -14.991, distance_sd: 0.058, turn_sd: 0.293, cycles: 12}
      - {gait: 29, distance: 3.298, turn: -14.884, distance_sd: 0.09, turn_sd: 0.422, cycles: 12}
      - {gait: 30, distance: 3.283, turn: -14.968, distance_sd: 0.065, turn_sd: 0.329, cycles: 12}
      - {gait: 31, distance: 3.28, turn: -14.953, distance_sd: 0.089, turn_sd: 0.443, cycles: 12}
  - speed: 3
    gaits:
      - {gait: 1, distance: 1.48, turn: 6.796, distance_sd: 0.082, turn_sd: 0.313, cycles: 12}
      - {gait: 2, distance: 1.492, turn: 6.7, distance_sd: 0.098, turn_sd: 0.397, cycles: 12}
      - {gait: 3, distance: 1.513, turn: 6.586, distance_sd: 0.066, turn_sd: 0.251, cycles: 12}
      - {gait: 4, distance: 1.497, turn: 6.385, distance_sd: 0.095, turn_sd: 0.369, cycles: 12}
      - {gait: 5, distance: 1.561, turn: 6.588, distance_sd: 0.094, turn_sd: 0.373, cycles: 12}
      - {gait: 6, distance: 1.602, turn: 6.467, distance_sd: 0.11, turn_sd: 0.428, cycles: 12}
      - {gait: 7, distance: 1.673, turn: 6.827, distance_sd: 0.108, turn_sd: 0.422, cycles: 12}
      - {gait: 8, distance: 1.74, turn: 6.908, distance_sd: 0.115, turn_sd: 0.453, cycles: 12}
      - {gait: 9, distance: 1.813, turn: 7.321, distance_sd: 0.118, turn_sd: 0.468, cycles: 12}
      - {gait: 10, distance: 1.873, turn: 7.408, distance_sd: 0.067, turn_sd: 0.263, cycles: 12}
      - {gait: 11, distance: 2.256, turn: 5.624, distance_sd: 0.088, turn_sd: 0.359, cycles: 12}
      - {gait: 12, distance: 2.535, turn: 5.473, distance_sd: 0.117, turn_sd: 0.463, cycles: 12}
      - {gait: 13, distance: 3.034, turn: 2.768, distance_sd: 0.107, turn_sd: 0.408, cycles: 12}
      - {gait: 14, distance: 3.405, turn: 1.09, distance_sd: 0.103, turn_sd: 0.364, cycles: 12}
      - {gait: 15, distance: 3.959, turn: -1.62, distance_sd: 0.117, turn_sd: 0.285, cycles: 12}
      - {gait: 16, distance: 4.478, turn: -3.342, distance_sd: 0.114, turn_sd: 0.548, cycles: 12}
      - {gait: 17, distance: 3.345, turn: -7.695, distance_sd: 0.05, turn_sd: 0.25, cycles: 12}
      - {gait: 18, distance: 3.268, turn: -7.857, distance_sd: 0.056, turn_sd: 0.272, cycles: 12}
      - {gait: 19, distance: 2.653, turn: -9.973, distance_sd: 0.036, turn_sd: 0.185, cycles: 12}
      - {gait: 20, distance: 2.583, turn: -10.2, distance_sd: 0.093, turn_sd: 0.388, cycles: 12}
      - {gait: 21, distance: 2.4, turn: -10.414, distance_sd: 0.045, turn_sd: 0.219, cycles: 12}
      - {gait: 22, distance: 2.343, turn: -10.711, distance_sd: 0.064, turn_sd: 0.308, cycles: 12}
      - {gait: 23, distance: 2.352, turn: -10.55, distance_sd: 0.07, turn_sd: 0.323, cycles: 12}
      - {gait: 24, distance: 2.348, turn: -10.615, distance_sd: 0.046, turn_sd: 0.237, cycles: 12}
      - {gait: 25, distance: 2.348, turn: -10.469, distance_sd: 0.075, turn_sd: 0.369, cycles: 12}
      - {gait: 26, distance: 2.345, turn: -10.569, distance_sd: 0.058, turn_sd: 0.293, cycles: 12}
      - {gait: 27, distance: 2.335, turn: -10.414, distance_sd: 0.066, turn_sd: 0.33, cycles: 12}
      - {gait: 28, distance: 2.35, turn: -10.679, distance_sd: 0.086, turn_sd: 0.418, cycles: 12}
      - {gait: 29, distance: 2.331, turn: -10.318, distance_sd: 0.025, turn_sd: 0.127, cycles: 12}
      - {gait: 30, distance: 2.347, turn: -10.73, distance_sd: 0.055, turn_sd: 0.268, cycles: 12}
      - {gait: 31, distance: 2.319, turn: -10.385, distance_sd: 0.054, turn_sd: 0.261, cycles: 12}

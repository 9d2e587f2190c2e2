# ServoBot gait table: what one gait cycle (29 pulses) of each gait does, as measured.
# gait: index as Gene.turn (1..15 left sharpest->gentlest, 16 straight, 17..31 right
#       gentlest->sharpest; 0 = stand still is implicit and not listed)
# distance: units (~1 cm) the robot's centre moves per gait cycle, along the cycle's mean heading
# turn: degrees the heading changes per gait cycle, + = left (counter-clockwise)
# distance_sd (units), turn_sd (degrees): spread of one steady gait cycle; cycles: how many
#
# lateral, lateral_sd: units to the left of the mean heading per steady cycle, and its spread
# first_distance, first_turn, first_lateral: the gait's first cycle from rest
# transitions: the first cycle of gait `to` right after gait `from` (from 1..31; to 0 is the
# stand-still cycle that settles the legs); pairs not listed are interpolated (doc/model.md)
#
# Measured by `servobot_lab calibrate`: robot a, virtual lab, in-process; 3 repetitions of 5 gait
# cycles from rest per gait, the first cycle of each dropped; distance and turn are the means of
# the steady cycles, distance_sd and turn_sd their spread.
#
# The first cycle of each repetition is the first cycle from rest; transitions by the nodes
# design: each measured cycle follows 2 cycles of the previous gait.
#
# This robot is the virtual lab's leg model (servobot_lab/leg_model.py,
# config/servobot_robot.yaml, deviation seed 1), not hardware: see doc/lab.md, "Leg model".
#
# In-process the lab is deterministic (its noise is seeded): the command below reproduces this
# file, and servobot_lab/test/test_gait_table_servobot.py holds the shipped table to it within
# 0.002 units and degrees (the values are rounded to 0.001).
#
# Command: calibrate --in-process --robot a -o ros2_ws/src/servobot_sim/config/gait_table_servobot_full.yaml
description: 'measured: robot a, virtual lab, in-process, every term: 3 repetitions of 5 cycles from
  rest, transitions by the nodes design'
calibration:
  robot: a
  source: virtual lab, in-process
  tool: servobot_lab calibrate
  repetitions: 3
  cycles_per_repetition: 5
  dropped_cycles: 1
  transitions: nodes
  date: '2026-12-22'
  deviation_seed: 1
  model: servobot_robot.yaml
  pulse_s: 0.025
gaits:
  - {gait: 1, distance: 4.591, turn: 19.009, lateral: 1.069, distance_sd: 0.107, turn_sd: 0.443, lateral_sd: 0.037, cycles: 12, first_distance: 4.387, first_turn: 18.472, first_lateral: 0.555}
  - {gait: 2, distance: 4.656, turn: 18.924, lateral: 1.022, distance_sd: 0.056, turn_sd: 0.23, lateral_sd: 0.024, cycles: 12, first_distance: 4.558, first_turn: 18.564, first_lateral: 0.581}
  - {gait: 3, distance: 4.682, turn: 18.917, lateral: 0.978, distance_sd: 0.097, turn_sd: 0.411, lateral_sd: 0.028, cycles: 12, first_distance: 4.639, first_turn: 18.68, first_lateral: 0.526}
  - {gait: 4, distance: 4.795, turn: 19.047, lateral: 0.976, distance_sd: 0.081, turn_sd: 0.323, lateral_sd: 0.033, cycles: 12, first_distance: 4.622, first_turn: 18.173, first_lateral: 0.515}
  - {gait: 5, distance: 5.251, turn: 17.708, lateral: 0.809, distance_sd: 0.117, turn_sd: 0.441, lateral_sd: 0.049, cycles: 12, first_distance: 5.14, first_turn: 16.928, first_lateral: 0.392}
  - {gait: 6, distance: 5.437, turn: 16.963, lateral: 0.863, distance_sd: 0.06, turn_sd: 0.279, lateral_sd: 0.026, cycles: 12, first_distance: 5.422, first_turn: 16.509, first_lateral: 0.488}
  - {gait: 7, distance: 6.014, turn: 14.986, lateral: 0.619, distance_sd: 0.171, turn_sd: 0.681, lateral_sd: 0.046, cycles: 12, first_distance: 6.082, first_turn: 14.872, first_lateral: 0.32}
  - {gait: 8, distance: 6.49, turn: 13.436, lateral: 0.79, distance_sd: 0.1, turn_sd: 0.382, lateral_sd: 0.045, cycles: 12, first_distance: 6.472, first_turn: 13.314, first_lateral: 0.583}
  - {gait: 9, distance: 7.083, turn: 11.343, lateral: 0.435, distance_sd: 0.115, turn_sd: 0.455, lateral_sd: 0.05, cycles: 12, first_distance: 7.129, first_turn: 10.969, first_lateral: 0.206}
  - {gait: 10, distance: 7.648, turn: 9.677, lateral: 0.626, distance_sd: 0.1, turn_sd: 0.41, lateral_sd: 0.051, cycles: 12, first_distance: 7.723, first_turn: 9.692, first_lateral: 0.533}
  - {gait: 11, distance: 8.148, turn: 7.399, lateral: 0.303, distance_sd: 0.141, turn_sd: 0.514, lateral_sd: 0.056, cycles: 12, first_distance: 8.221, first_turn: 6.767, first_lateral: 0.185}
  - {gait: 12, distance: 8.718, turn: 5.666, lateral: 0.404, distance_sd: 0.127, turn_sd: 0.584, lateral_sd: 0.059, cycles: 12, first_distance: 8.8, first_turn: 6.066, first_lateral: 0.427}
  - {gait: 13, distance: 9.224, turn: 3.142, lateral: 0.074, distance_sd: 0.173, turn_sd: 0.492, lateral_sd: 0.039, cycles: 12, first_distance: 9.104, first_turn: 3.306, first_lateral: 0.057}
  - {gait: 14, distance: 9.699, turn: 1.424, lateral: 0.338, distance_sd: 0.113, turn_sd: 0.546, lateral_sd: 0.05, cycles: 12, first_distance: 9.689, first_turn: 1.483, first_lateral: 0.359}
  - {gait: 15, distance: 10.165, turn: -1.187, lateral: -0.014, distance_sd: 0.129, turn_sd: 0.575, lateral_sd: 0.049, cycles: 12, first_distance: 10.261, first_turn: -1.727, first_lateral: -0.088}
  - {gait: 16, distance: 10.581, turn: -3.444, lateral: 0.187, distance_sd: 0.131, turn_sd: 0.447, lateral_sd: 0.049, cycles: 12, first_distance: 10.755, first_turn: -3.236, first_lateral: 0.207}
  - {gait: 17, distance: 9.553, turn: -7.293, lateral: -0.006, distance_sd: 0.075, turn_sd: 0.53, lateral_sd: 0.047, cycles: 12, first_distance: 9.671, first_turn: -7.294, first_lateral: 0.007}
  - {gait: 18, distance: 9.447, turn: -7.863, lateral: -0.044, distance_sd: 0.139, turn_sd: 0.593, lateral_sd: 0.065, cycles: 12, first_distance: 9.564, first_turn: -7.695, first_lateral: -0.003}
  - {gait: 19, distance: 8.35, turn: -11.777, lateral: -0.16, distance_sd: 0.121, turn_sd: 0.683, lateral_sd: 0.067, cycles: 12, first_distance: 8.361, first_turn: -11.733, first_lateral: -0.152}
  - {gait: 20, distance: 8.224, turn: -12.101, lateral: -0.21, distance_sd: 0.147, turn_sd: 0.522, lateral_sd: 0.055, cycles: 12, first_distance: 8.223, first_turn: -12.703, first_lateral: -0.256}
  - {gait: 21, distance: 7.082, turn: -16.106, lateral: -0.411, distance_sd: 0.103, turn_sd: 0.564, lateral_sd: 0.051, cycles: 12, first_distance: 7.348, first_turn: -14.97, first_lateral: -0.071}
  - {gait: 22, distance: 7.052, turn: -16.356, lateral: -0.461, distance_sd: 0.103, turn_sd: 0.55, lateral_sd: 0.036, cycles: 12, first_distance: 7.045, first_turn: -15.958, first_lateral: -0.187}
  - {gait: 23, distance: 5.86, turn: -19.877, lateral: -0.629, distance_sd: 0.067, turn_sd: 0.368, lateral_sd: 0.024, cycles: 12, first_distance: 6.228, first_turn: -19.058, first_lateral: -0.004}
  - {gait: 24, distance: 5.761, turn: -20.364, lateral: -0.724, distance_sd: 0.086, turn_sd: 0.426, lateral_sd: 0.029, cycles: 12, first_distance: 6.065, first_turn: -19.271, first_lateral: -0.101}
  - {gait: 25, distance: 5.161, turn: -22.079, lateral: -0.918, distance_sd: 0.11, turn_sd: 0.567, lateral_sd: 0.031, cycles: 12, first_distance: 5.799, first_turn: -20.63, first_lateral: 0.033}
  - {gait: 26, distance: 5.097, turn: -22.553, lateral: -0.999, distance_sd: 0.118, turn_sd: 0.613, lateral_sd: 0.038, cycles: 12, first_distance: 5.534, first_turn: -20.427, first_lateral: -0.043}
  - {gait: 27, distance: 4.919, turn: -22.628, lateral: -1.175, distance_sd: 0.125, turn_sd: 0.592, lateral_sd: 0.03, cycles: 12, first_distance: 5.718, first_turn: -20.22, first_lateral: 0.047}
  - {gait: 28, distance: 4.883, turn: -23.093, lateral: -1.231, distance_sd: 0.119, turn_sd: 0.609, lateral_sd: 0.042, cycles: 12, first_distance: 5.663, first_turn: -20.659, first_lateral: -0.015}
  - {gait: 29, distance: 4.902, turn: -22.946, lateral: -1.417, distance_sd: 0.076, turn_sd: 0.373, lateral_sd: 0.025, cycles: 12, first_distance: 5.964, first_turn: -19.997, first_lateral: 0.001}
  - {gait: 30, distance: 4.94, turn: -23.228, lateral: -1.462, distance_sd: 0.093, turn_sd: 0.472, lateral_sd: 0.033, cycles: 12, first_distance: 5.965, first_turn: -19.816, first_lateral: 0.02}
  - {gait: 31, distance: 4.922, turn: -22.989, lateral: -1.636, distance_sd: 0.09, turn_sd: 0.438, lateral_sd: 0.033, cycles: 12, first_distance: 6.289, first_turn: -18.978, first_lateral: 0.035}
transitions:
  - {from: 1, to: 0, distance: 0.025, turn: 0.25, lateral: 0.494, cycles: 1}
  - {from: 1, to: 2, distance: 4.816, turn: 19.406, lateral: 1.064, cycles: 1}
  - {from: 1, to: 3, distance: 4.703, turn: 18.891, lateral: 0.985, cycles: 1}
  - {from: 1, to: 4, distance: 4.873, turn: 19.168, lateral: 1.053, cycles: 1}
  - {from: 1, to: 5, distance: 5.388, turn: 18.021, lateral: 0.882, cycles: 1}
  - {from: 1, to: 6, distance: 5.502, turn: 16.635, lateral: 1.014, cycles: 1}
  - {from: 1, to: 7, distance: 6.115, turn: 14.722, lateral: 0.552, cycles: 1}
  - {from: 1, to: 8, distance: 6.827, turn: 13.68, lateral: 0.891, cycles: 1}
  - {from: 1, to: 9, distance: 7.433, turn: 11.295, lateral: 0.561, cycles: 1}
  - {from: 1, to: 10, distance: 7.967, turn: 9.944, lateral: 0.829, cycles: 1}
  - {from: 1, to: 11, distance: 8.353, turn: 7.054, lateral: 0.5, cycles: 1}
  - {from: 1, to: 12, distance: 8.8, turn: 5.636, lateral: 0.642, cycles: 1}
  - {from: 1, to: 13, distance: 8.643, turn: 6.451, lateral: 0.647, cycles: 1}
  - {from: 1, to: 14, distance: 9.33, turn: 4.296, lateral: 0.884, cycles: 1}
  - {from: 1, to: 15, distance: 8.954, turn: 4.308, lateral: 0.943, cycles: 1}
  - {from: 1, to: 16, distance: 9.564, turn: 3.729, lateral: 1.308, cycles: 1}
  - {from: 1, to: 17, distance: 8.327, turn: -1.872, lateral: 0.858, cycles: 1}
  - {from: 1, to: 18, distance: 8.359, turn: -1.603, lateral: 0.89, cycles: 1}
  - {from: 1, to: 19, distance: 6.912, turn: -6.629, lateral: 0.499, cycles: 1}
  - {from: 1, to: 20, distance: 7.288, turn: -6.21, lateral: 0.642, cycles: 1}
  - {from: 1, to: 21, distance: 6.262, turn: -9.186, lateral: 0.66, cycles: 1}
  - {from: 1, to: 22, distance: 6.139, turn: -10.021, lateral: 0.539, cycles: 1}
  - {from: 1, to: 23, distance: 5.148, turn: -13.392, lateral: 0.526, cycles: 1}
  - {from: 1, to: 24, distance: 5.026, turn: -13.447, lateral: 0.522, cycles: 1}
  - {from: 1, to: 25, distance: 4.685, turn: -14.689, lateral: 0.558, cycles: 1}
  - {from: 1, to: 26, distance: 4.437, turn: -14.102, lateral: 0.597, cycles: 1}
  - {from: 1, to: 27, distance: 4.637, turn: -14.131, lateral: 0.661, cycles: 1}
  - {from: 1, to: 28, distance: 4.476, turn: -13.779, lateral: 0.659, cycles: 1}
  - {from: 1, to: 29, distance: 4.72, turn: -12.849, lateral: 0.706, cycles: 1}
  - {from: 1, to: 30, distance: 4.926, turn: -13.836, lateral: 0.653, cycles: 1}
  - {from: 1, to: 31, distance: 5.006, turn: -12.228, lateral: 0.67, cycles: 1}
  - {from: 8, to: 0, distance: -0.047, turn: 0.437, lateral: 0.198, cycles: 1}
  - {from: 8, to: 1, distance: 4.528, turn: 19.361, lateral: 0.851, cycles: 1}
  - {from: 8, to: 2, distance: 4.424, turn: 18.465, lateral: 0.732, cycles: 1}
  - {from: 8, to: 3, distance: 4.652, turn: 19.209, lateral: 0.737, cycles: 1}
  - {from: 8, to: 4, distance: 4.748, turn: 19.301, lateral: 0.798, cycles: 1}
  - {from: 8, to: 5, distance: 5.149, turn: 17.68, lateral: 0.638, cycles: 1}
  - {from: 8, to: 6, distance: 5.383, turn: 17.029, lateral: 0.795, cycles: 1}
  - {from: 8, to: 7, distance: 6.037, turn: 15.014, lateral: 0.498, cycles: 1}
  - {from: 8, to: 9, distance: 7.142, turn: 11.206, lateral: 0.496, cycles: 1}
  - {from: 8, to: 10, distance: 7.705, turn: 10.041, lateral: 0.798, cycles: 1}
  - {from: 8, to: 11, distance: 8.383, turn: 7.634, lateral: 0.452, cycles: 1}
  - {from: 8, to: 12, distance: 8.757, turn: 5.793, lateral: 0.653, cycles: 1}
  - {from: 8, to: 13, distance: 9.132, turn: 4.249, lateral: 0.43, cycles: 1}
  - {from: 8, to: 14, distance: 9.684, turn: 2.178, lateral: 0.639, cycles: 1}
  - {from: 8, to: 15, distance: 10.113, turn: 0.441, lateral: 0.323, cycles: 1}
  - {from: 8, to: 16, distance: 10.377, turn: -1.81, lateral: 0.564, cycles: 1}
  - {from: 8, to: 17, distance: 9.175, turn: -5.343, lateral: 0.286, cycles: 1}
  - {from: 8, to: 18, distance: 9.311, turn: -6.297, lateral: 0.266, cycles: 1}
  - {from: 8, to: 19, distance: 8.18, turn: -9.631, lateral: 0.142, cycles: 1}
  - {from: 8, to: 20, distance: 7.862, turn: -9.996, lateral: 0.037, cycles: 1}
  - {from: 8, to: 21, distance: 6.961, turn: -13.926, lateral: 0.126, cycles: 1}
  - {from: 8, to: 22, distance: 6.844, turn: -14.944, lateral: 0.009, cycles: 1}
  - {from: 8, to: 23, distance: 5.968, turn: -17.736, lateral: 0.117, cycles: 1}
  - {from: 8, to: 24, distance: 5.759, turn: -17.296, lateral: 0.166, cycles: 1}
  - {from: 8, to: 25, distance: 5.437, turn: -18.904, lateral: 0.225, cycles: 1}
  - {from: 8, to: 26, distance: 5.454, turn: -19.535, lateral: 0.164, cycles: 1}
  - {from: 8, to: 27, distance: 5.568, turn: -19.183, lateral: 0.259, cycles: 1}
  - {from: 8, to: 28, distance: 5.383, turn: -19.185, lateral: 0.173, cycles: 1}
  - {from: 8, to: 29, distance: 5.614, turn: -17.31, lateral: 0.367, cycles: 1}
  - {from: 8, to: 30, distance: 5.784, turn: -19.059, lateral: 0.15, cycles: 1}
  - {from: 8, to: 31, distance: 5.912, turn: -17.762, lateral: 0.149, cycles: 1}
  - {from: 16, to: 0, distance: 0.0, turn: 0.0, lateral: 0.0, cycles: 1}
  - {from: 16, to: 1, distance: 4.434, turn: 18.432, lateral: 0.517, cycles: 1}
  - {from: 16, to: 2, distance: 4.489, turn: 18.135, lateral: 0.506, cycles: 1}
  - {from: 16, to: 3, distance: 4.581, turn: 18.423, lateral: 0.491, cycles: 1}
  - {from: 16, to: 4, distance: 4.627, turn: 18.25, lateral: 0.584, cycles: 1}
  - {from: 16, to: 5, distance: 5.155, turn: 17.258, lateral: 0.428, cycles: 1}
  - {from: 16, to: 6, distance: 5.334, turn: 16.202, lateral: 0.509, cycles: 1}
  - {from: 16, to: 7, distance: 5.995, turn: 14.616, lateral: 0.26, cycles: 1}
  - {from: 16, to: 8, distance: 6.604, turn: 14.353, lateral: 0.626, cycles: 1}
  - {from: 16, to: 9, distance: 7.159, turn: 11.936, lateral: 0.274, cycles: 1}
  - {from: 16, to: 10, distance: 7.867, turn: 9.78, lateral: 0.527, cycles: 1}
  - {from: 16, to: 11, distance: 8.042, turn: 6.906, lateral: 0.192, cycles: 1}
  - {from: 16, to: 12, distance: 8.725, turn: 6.194, lateral: 0.431, cycles: 1}
  - {from: 16, to: 13, distance: 9.205, turn: 3.317, lateral: 0.019, cycles: 1}
  - {from: 16, to: 14, distance: 10.006, turn: 1.125, lateral: 0.329, cycles: 1}
  - {from: 16, to: 15, distance: 10.079, turn: -1.114, lateral: -0.029, cycles: 1}
  - {from: 16, to: 17, distance: 9.641, turn: -7.503, lateral: -0.03, cycles: 1}
  - {from: 16, to: 18, distance: 9.38, turn: -6.464, lateral: 0.111, cycles: 1}
  - {from: 16, to: 19, distance: 8.223, turn: -12.273, lateral: -0.246, cycles: 1}
  - {from: 16, to: 20, distance: 8.409, turn: -12.053, lateral: -0.216, cycles: 1}
  - {from: 16, to: 21, distance: 7.162, turn: -15.402, lateral: -0.148, cycles: 1}
  - {from: 16, to: 22, distance: 7.047, turn: -16.171, lateral: -0.234, cycles: 1}
  - {from: 16, to: 23, distance: 6.085, turn: -18.765, lateral: -0.068, cycles: 1}
  - {from: 16, to: 24, distance: 6.09, turn: -19.532, lateral: -0.085, cycles: 1}
  - {from: 16, to: 25, distance: 5.616, turn: -19.958, lateral: 0.028, cycles: 1}
  - {from: 16, to: 26, distance: 5.543, turn: -20.651, lateral: -0.052, cycles: 1}
  - {from: 16, to: 27, distance: 5.641, turn: -20.115, lateral: 0.01, cycles: 1}
  - {from: 16, to: 28, distance: 5.642, turn: -20.526, lateral: 0.002, cycles: 1}
  - {from: 16, to: 29, distance: 5.828, turn: -18.507, lateral: 0.191, cycles: 1}
  - {from: 16, to: 30, distance: 6.069, turn: -19.936, lateral: 0.079, cycles: 1}
  - {from: 16, to: 31, distance: 6.32, turn: -18.629, lateral: 0.118, cycles: 1}
  - {from: 24, to: 0, distance: -0.388, turn: -1.465, lateral: -0.454, cycles: 1}
  - {from: 24, to: 1, distance: 3.929, turn: 16.742, lateral: 0.114, cycles: 1}
  - {from: 24, to: 2, distance: 4.234, turn: 17.364, lateral: 0.111, cycles: 1}
  - {from: 24, to: 3, distance: 4.228, turn: 16.908, lateral: 0.021, cycles: 1}
  - {from: 24, to: 4, distance: 4.229, turn: 16.741, lateral: 0.082, cycles: 1}
  - {from: 24, to: 5, distance: 4.456, turn: 14.682, lateral: -0.085, cycles: 1}
  - {from: 24, to: 6, distance: 5.167, turn: 15.921, lateral: 0.097, cycles: 1}
  - {from: 24, to: 7, distance: 5.597, turn: 13.379, lateral: -0.189, cycles: 1}
  - {from: 24, to: 8, distance: 6.039, turn: 11.824, lateral: 0.084, cycles: 1}
  - {from: 24, to: 9, distance: 6.579, turn: 10.201, lateral: -0.25, cycles: 1}
  - {from: 24, to: 10, distance: 7.276, turn: 7.394, lateral: -0.105, cycles: 1}
  - {from: 24, to: 11, distance: 7.602, turn: 5.725, lateral: -0.457, cycles: 1}
  - {from: 24, to: 12, distance: 8.207, turn: 5.301, lateral: -0.152, cycles: 1}
  - {from: 24, to: 13, distance: 8.782, turn: 1.885, lateral: -0.646, cycles: 1}
  - {from: 24, to: 14, distance: 9.293, turn: 0.146, lateral: -0.339, cycles: 1}
  - {from: 24, to: 15, distance: 9.703, turn: -3.121, lateral: -0.736, cycles: 1}
  - {from: 24, to: 16, distance: 10.092, turn: -5.258, lateral: -0.506, cycles: 1}
  - {from: 24, to: 17, distance: 8.89, turn: -8.4, lateral: -0.669, cycles: 1}
  - {from: 24, to: 18, distance: 8.989, turn: -9.246, lateral: -0.64, cycles: 1}
  - {from: 24, to: 19, distance: 7.909, turn: -13.019, lateral: -0.817, cycles: 1}
  - {from: 24, to: 20, distance: 7.768, turn: -13.34, lateral: -0.854, cycles: 1}
  - {from: 24, to: 21, distance: 6.792, turn: -16.328, lateral: -0.737, cycles: 1}
  - {from: 24, to: 22, distance: 6.693, turn: -17.867, lateral: -0.873, cycles: 1}
  - {from: 24, to: 23, distance: 5.8, turn: -19.972, lateral: -0.669, cycles: 1}
  - {from: 24, to: 25, distance: 5.47, turn: -21.956, lateral: -0.645, cycles: 1}
  - {from: 24, to: 26, distance: 5.264, turn: -21.607, lateral: -0.662, cycles: 1}
  - {from: 24, to: 27, distance: 5.533, turn: -22.044, lateral: -0.635, cycles: 1}
  - {from: 24, to: 28, distance: 5.389, turn: -21.886, lateral: -0.635, cycles: 1}
  - {from: 24, to: 29, distance: 5.675, turn: -20.682, lateral: -0.528, cycles: 1}
  - {from: 24, to: 30, distance: 5.622, turn: -20.476, lateral: -0.545, cycles: 1}
  - {from: 24, to: 31, distance: 6.006, turn: -19.975, lateral: -0.56, cycles: 1}
  - {from: 31, to: 0, distance: -1.522, turn: -5.75, lateral: -1.217, cycles: 1}
  - {from: 31, to: 1, distance: 2.717, turn: 11.809, lateral: -0.648, cycles: 1}
  - {from: 31, to: 2, distance: 2.942, turn: 12.479, lateral: -0.651, cycles: 1}
  - {from: 31, to: 3, distance: 3.106, turn: 12.972, lateral: -0.691, cycles: 1}
  - {from: 31, to: 4, distance: 3.138, turn: 12.444, lateral: -0.681, cycles: 1}
  - {from: 31, to: 5, distance: 3.472, turn: 10.962, lateral: -0.909, cycles: 1}
  - {from: 31, to: 6, distance: 3.756, turn: 10.38, lateral: -0.771, cycles: 1}
  - {from: 31, to: 7, distance: 4.324, turn: 9.03, lateral: -1.08, cycles: 1}
  - {from: 31, to: 8, distance: 4.952, turn: 7.807, lateral: -0.786, cycles: 1}
  - {from: 31, to: 9, distance: 5.362, turn: 5.766, lateral: -1.189, cycles: 1}
  - {from: 31, to: 10, distance: 5.856, turn: 3.539, lateral: -0.897, cycles: 1}
  - {from: 31, to: 11, distance: 6.394, turn: 0.617, lateral: -1.367, cycles: 1}
  - {from: 31, to: 12, distance: 6.976, turn: 1.062, lateral: -1.124, cycles: 1}
  - {from: 31, to: 13, distance: 7.356, turn: -1.792, lateral: -1.542, cycles: 1}
  - {from: 31, to: 14, distance: 8.079, turn: -3.904, lateral: -1.332, cycles: 1}
  - {from: 31, to: 15, distance: 8.499, turn: -6.67, lateral: -1.714, cycles: 1}
  - {from: 31, to: 16, distance: 9.158, turn: -9.01, lateral: -1.598, cycles: 1}
  - {from: 31, to: 17, distance: 7.812, turn: -12.537, lateral: -1.818, cycles: 1}
  - {from: 31, to: 18, distance: 7.933, turn: -12.927, lateral: -1.746, cycles: 1}
  - {from: 31, to: 19, distance: 6.961, turn: -16.976, lateral: -1.915, cycles: 1}
  - {from: 31, to: 20, distance: 6.829, turn: -16.456, lateral: -1.942, cycles: 1}
  - {from: 31, to: 21, distance: 5.878, turn: -20.137, lateral: -1.858, cycles: 1}
  - {from: 31, to: 22, distance: 5.62, turn: -20.11, lateral: -1.87, cycles: 1}
  - {from: 31, to: 23, distance: 4.781, turn: -22.755, lateral: -1.677, cycles: 1}
  - {from: 31, to: 24, distance: 4.815, turn: -23.708, lateral: -1.745, cycles: 1}
  - {from: 31, to: 25, distance: 4.348, turn: -24.271, lateral: -1.609, cycles: 1}
  - {from: 31, to: 26, distance: 4.468, turn: -25.81, lateral: -1.754, cycles: 1}
  - {from: 31, to: 27, distance: 4.248, turn: -23.611, lateral: -1.545, cycles: 1}
  - {from: 31, to: 28, distance: 4.406, turn: -24.896, lateral: -1.701, cycles: 1}
  - {from: 31, to: 29, distance: 4.549, turn: -23.416, lateral: -1.597, cycles: 1}
  - {from: 31, to: 30, distance: 4.635, turn: -23.903, lateral: -1.651, cycles: 1}

# The best team of 'evolve --no-ros --seed 3 --generations 300 --gait-table ideal --arena
# classic': on that model (not the default one) it pushes the box to 15625 in 81 steps. Test
# data for RunTeam: tests name the model (gait table ideal, arena classic) they run it on.
stage: 2
robot_a:
  approach_cycle:
  - [15, 29]
  - [15, 22]
  - [16, 16]
  - [1, 18]
  - [2, 28]
  - [20, 6]
  - [30, 19]
  - [9, 6]
  - [15, 30]
  push_cycle:
  - [18, 14]
  - [15, 17]
  - [17, 12]
  - [22, 17]
  - [14, 31]
  - [25, 20]
  - [2, 4]
  - [29, 11]
  - [25, 22]
robot_b:
  approach_cycle:
  - [17, 28]
  - [16, 13]
  - [19, 3]
  - [13, 2]
  - [16, 5]
  - [0, 12]
  - [5, 21]
  - [16, 6]
  - [30, 26]
  push_cycle:
  - [0, 5]
  - [14, 5]
  - [16, 31]
  - [24, 13]
  - [7, 20]
  - [2, 15]
  - [6, 23]
  - [0, 8]
  - [27, 2]

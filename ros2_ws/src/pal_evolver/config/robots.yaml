# The recipe for two real ServoBots (`evolve --config robots`; doc/experiments.md, "The recipe
# for real robots"): chosen by `make anytime ARGS='--conditions all'` on lab robots of deviation
# seeds 3 to 22, then measured once on seeds 23 to 42, which chose nothing (plain `make anytime`).
# Calibrate both robots first (`calibrate --form full`: every term), then
#   ./run pal_evolver evolve --config robots --gait-table gait_table_robot_a.yaml \
#       --gait-table-b gait_table_robot_b.yaml
# Every other key keeps its default (config/default.yaml).
evaluator:
  arena: robots_arena.yaml  # the paper arena, execution noise 1: the calibrated spread
  noise_trials: 8           # robust evaluation: each evaluation the mean of 8 noisy trials
  robust: mean

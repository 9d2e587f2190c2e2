# pal_evolver defaults: the paper's experiment (PAL, 5000 stage-2 generations), sized so that
# `make replicate` (5 runs) finishes in about a minute and a half on 2 cores.
# The paper gives no GA values; the reason for each default is in doc/evolution.md.
# A user config may hold any subset of these keys; the rest keep these values.
seed: 1
scheme: pal                 # pal | pal-sampled | cca | single | random
layout: paper               # paper (turn, repetitions) | speed (and a speed level per gene)
population_size: 64         # k
stage1:
  generations: 200          # approach cycles, each robot alone
  push_cycle: approach      # stand | approach | random: the lone robot's push cycle
stage2:
  generations: 5000         # push cycles, team fitness; generations 0..5000 are evaluated
pal:
  period: 10                # n: punctuated generations 0, n, 2n, ...
  credit: mean              # mean | max of an individual's row/column of the score matrix
  sample_size: 10           # pal-sampled only: partners met at a punctuated generation
ga:
  selection: sus            # sus | roulette
  crossover: two_point      # one_point | two_point | uniform
  crossover_rate: 0.7
  mutation_rate: 0.03       # per evolving bit
  elitism: 1
output:
  checkpoint_every: 100     # generations; 0: only at the end or on Ctrl-C
evaluator:
  gait_table: ''            # robot A's (and B's): ideal | servobot | a file; '' = the default
  gait_table_b: ''          # robot B's; '' = the same as gait_table
  arena: ''                 # model options: classic | paper | an arena file; '' = the default
  rescore_trials: 20        # with execution noise: noisy trials averaged for the elite's fitness
  noise_trials: 1           # robust evaluation: noisy trials behind each evaluation (1: one)
  robust: mean              # mean | qP: their mean, or a low quantile (q25: lower quartile)
anytime:                    # anytime learning with the robots in the loop (doc/anytime.md)
  robots: 'off'             # off | lab (virtual_lab's lab/run_team) | robots (deploy's run_team)
  action: ''                # RunTeam action; '' = lab/run_team for lab, run_team for robots
  update: model             # model (re-estimate the gait tables) | bias (fitness biasing)
  every: 25                 # m: a robot test every m punctuated periods of stage 2 (m * n gens)
  stage1_every: 50          # model update: a robot test every this many stage-1 generations
  extra_teams: 1            # teams run besides the elite at each robot test
  predict_trials: 1000      # noisy trials (execution noise 1) averaged: a tested team's prediction
  spread_table: ''          # prior per-cycle spread; '' = the run's table if it has one, else servobot
  scale_sd: 0.5             # model update: prior sd of a robot's scale shared by all gaits
  distance_offset_sd: 1.0   # units per cycle: prior sd of its shared distance offset
  turn_offset_sd: 5.0       # degrees per cycle: prior sd of its shared turn offset
  bias_limit: 10.0          # fitness biasing: measured / predicted kept in 1/limit..limit
  bias_halving_bits: 8.0    # fitness biasing: Hamming distance at which a tested bias halves
  server_timeout: 10.0      # s to wait for the RunTeam server before pausing
  trial_timeout: 900.0      # s a robot trial may take (placement included) before pausing

name: run-1-calibrated-robust-anytime
finished: true
spec:
  condition:
    name: calibrated-robust-anytime
    note: calibrate every term, evolve with robust evaluation and anytime learning
      (model update)
    table: calibrated
    form: full
    speeds: 1
    execution_noise: 1.0
    anytime: model
    config:
      evaluator.noise_trials: 8
      evaluator.robust: mean
  seed: 1
  robot_seeds:
  - 3
  - 4
  deploy_trials: 5
  config:
    scheme: pal
    layout: paper
    population_size: 64
    stage1:
      generations: 200
      push_cycle: approach
    stage2:
      generations: 5000
    pal:
      period: 10
      credit: mean
      sample_size: 10
    ga:
      selection: sus
      crossover: two_point
      crossover_rate: 0.7
      mutation_rate: 0.03
      elitism: 1
    output:
      checkpoint_every: 100
    evaluator:
      gait_table: servobot
      gait_table_b: ''
      arena: paper
      rescore_trials: 20
      noise_trials: 1
      robust: mean
    anytime:
      robots: 'off'
      action: ''
      update: model
      every: 25
      stage1_every: 50
      extra_teams: 1
      predict_trials: 1000
      spread_table: ''
      scale_sd: 0.5
      distance_offset_sd: 1.0
      turn_offset_sd: 5.0
      bias_limit: 10.0
      bias_halving_bits: 8.0
      server_timeout: 10.0
      trial_timeout: 900.0
  arena:
    oblique_threshold: 60.0
    contact_turn: 0.0
    face_friction: 0.0
    pusher_pace: held
    box_load: 0.5
    execution_noise: 0.0
  prior_table: 7bf1a2059235ae19c9c69167f07c665e9b31a49686082287b3a931dceee2eb93
run: 1
condition: calibrated-robust-anytime
seed: 1
robot_seeds:
- 3
- 4
predicted_fitness: 1395.12869318989
measured_fitness: 3264.5506275650664
deploy_fitness:
- 0.0
- 3622.317418640683
- 82.53868080226674
- 1317.5370399565709
- 11300.35999842581
deploy_ends:
- - left_arena
  - 66
- - left_arena
  - 64
- - left_arena
  - 43
- - left_arena
  - 120
- - left_arena
  - 155
reality_gap: 1.3399637922296896
predicted_noisy: 3267.96793221773
reality_gap_noisy: -0.0010456971192934524
robot_trials: 424
robot_cycles: 5154
curve:
- - 375
  - 0.0
- - 377
  - 130.7678882240612
- - 379
  - 8.487765056945921
- - 381
  - 4.592543720651901
- - 383
  - 26.21195322635698
- - 385
  - 436.7272895124297
- - 387
  - 0.0
- - 389
  - 4875.6251932437135
- - 391
  - 88.39623068972425
- - 393
  - 520.960273590784
- - 395
  - 78.52789659000966
- - 397
  - 44.43957298272169
- - 399
  - 0.0
- - 401
  - 2.178811817856277
- - 403
  - 15.389214009375724
- - 405
  - 176.4155736978933
- - 407
  - 26.944846245639994
- - 409
  - 32.334813064452554
- - 411
  - 48.0371611414187
- - 413
  - 215.88573656889884
- - 415
  - 74.81708751718334
- - 417
  - 170.05015009374816
- - 419
  - 30.84380558610641
- - 421
  - 14516.936217647104
- - 423
  - 140.48465555288402
wall_s: 149.089

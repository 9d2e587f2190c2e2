name: run-5-calibrated-robust-anytime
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
  seed: 5
  robot_seeds:
  - 11
  - 12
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
run: 5
condition: calibrated-robust-anytime
seed: 5
robot_seeds:
- 11
- 12
predicted_fitness: 4123.0416699762445
measured_fitness: 4.893551342044853
deploy_fitness:
- 0.0
- 0.0
- 0.0
- 0.0
- 24.46775671022427
deploy_ends:
- - left_arena
  - 83
- - left_arena
  - 86
- - left_arena
  - 83
- - left_arena
  - 78
- - left_arena
  - 102
reality_gap: -0.9988131210563116
predicted_noisy: 4549.101063766437
reality_gap_noisy: -0.9989242816825896
robot_trials: 424
robot_cycles: 5685
curve:
- - 375
  - 0.0
- - 377
  - 0.0
- - 379
  - 0.0
- - 381
  - 58.01342963863504
- - 383
  - 0.0
- - 385
  - 0.0
- - 387
  - 0.0
- - 389
  - 0.0
- - 391
  - 0.0
- - 393
  - 54.76101863297185
- - 395
  - 52.69646735051533
- - 397
  - 0.0
- - 399
  - 0.0
- - 401
  - 904.2953778956314
- - 403
  - 0.0
- - 405
  - 0.0
- - 407
  - 0.0
- - 409
  - 0.0
- - 411
  - 0.0
- - 413
  - 0.0
- - 415
  - 0.0
- - 417
  - 0.0
- - 419
  - 0.0
- - 421
  - 0.0
- - 423
  - 0.0
wall_s: 265.029

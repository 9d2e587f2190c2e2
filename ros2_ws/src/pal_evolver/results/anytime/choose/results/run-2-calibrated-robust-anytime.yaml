name: run-2-calibrated-robust-anytime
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
  seed: 2
  robot_seeds:
  - 5
  - 6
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
run: 2
condition: calibrated-robust-anytime
seed: 2
robot_seeds:
- 5
- 6
predicted_fitness: 2313.4522762043803
measured_fitness: 711.0565321432605
deploy_fitness:
- 0.0
- 3.4530680803476073
- 2084.8156518472915
- 904.2983608869504
- 562.715579901713
deploy_ends:
- - left_arena
  - 54
- - left_arena
  - 53
- - left_arena
  - 56
- - left_arena
  - 55
- - left_arena
  - 55
reality_gap: -0.6926426624586041
predicted_noisy: 3787.821415883284
reality_gap_noisy: -0.8122782322414615
robot_trials: 424
robot_cycles: 4682
curve:
- - 375
  - 0.0
- - 377
  - 0.0
- - 379
  - 43.76373377527624
- - 381
  - 0.0
- - 383
  - 37.11708709293127
- - 385
  - 540.2837888513052
- - 387
  - 18.64968803428305
- - 389
  - 1533.0719001936375
- - 391
  - 1543.0741639224138
- - 393
  - 258.1609873830157
- - 395
  - 14.570500691176367
- - 397
  - 288.9033000762235
- - 399
  - 0.0
- - 401
  - 689.7549794216268
- - 403
  - 895.903637898841
- - 405
  - 325.1725102882676
- - 407
  - 1197.8037213165446
- - 409
  - 170.19433021529403
- - 411
  - 0.0
- - 413
  - 0.0
- - 415
  - 1114.2800875876171
- - 417
  - 1695.459108773032
- - 419
  - 53.69944598274873
- - 421
  - 2078.5743345043775
- - 423
  - 0.0
wall_s: 139.074

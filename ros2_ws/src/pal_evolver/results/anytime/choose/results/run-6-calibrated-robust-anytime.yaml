name: run-6-calibrated-robust-anytime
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
  seed: 6
  robot_seeds:
  - 13
  - 14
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
run: 6
condition: calibrated-robust-anytime
seed: 6
robot_seeds:
- 13
- 14
predicted_fitness: 4543.681250690673
measured_fitness: 2569.004975835735
deploy_fitness:
- 9.187250176880516
- 0.0
- 490.2646165201448
- 44.8218962245789
- 12300.75111625707
deploy_ends:
- - left_arena
  - 47
- - left_arena
  - 57
- - left_arena
  - 57
- - left_arena
  - 57
- - left_arena
  - 64
reality_gap: -0.43459832807479015
predicted_noisy: 4091.327081379688
reality_gap_noisy: -0.3720851633867883
robot_trials: 424
robot_cycles: 4712
curve:
- - 375
  - 0.0
- - 377
  - 0.0
- - 379
  - 0.0
- - 381
  - 0.0
- - 383
  - 0.0
- - 385
  - 0.0
- - 387
  - 2815.831067262973
- - 389
  - 3798.9423731729653
- - 391
  - 10935.745307271576
- - 393
  - 0.0
- - 395
  - 87.35105079584365
- - 397
  - 3966.2360742776727
- - 399
  - 2370.5032433023025
- - 401
  - 0.0
- - 403
  - 7901.801145751518
- - 405
  - 369.7874119396554
- - 407
  - 0.0
- - 409
  - 0.0
- - 411
  - 442.72764722001824
- - 413
  - 0.0
- - 415
  - 0.0
- - 417
  - 14146.60305228291
- - 419
  - 1458.1884660353328
- - 421
  - 37.0863428519358
- - 423
  - 66.76739674590773
wall_s: 116.955

name: run-9-calibrated-robust-anytime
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
  seed: 9
  robot_seeds:
  - 19
  - 20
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
run: 9
condition: calibrated-robust-anytime
seed: 9
robot_seeds:
- 19
- 20
predicted_fitness: 6492.301434102291
measured_fitness: 1086.2500720913372
deploy_fitness:
- 123.1005054536026
- 1920.998603220892
- 1424.7862872245107
- 1961.078031409719
- 1.2869331479613888
deploy_ends:
- - left_arena
  - 35
- - left_arena
  - 36
- - left_arena
  - 35
- - left_arena
  - 35
- - left_arena
  - 33
reality_gap: -0.8326864389897917
predicted_noisy: 5084.881859111997
reality_gap_noisy: -0.7863765369209511
robot_trials: 424
robot_cycles: 3791
curve:
- - 375
  - 0.0
- - 377
  - 64.69189909352869
- - 379
  - 166.59146385183027
- - 381
  - 57.50125657939982
- - 383
  - 233.32894171483647
- - 385
  - 304.01393599089664
- - 387
  - 0.0
- - 389
  - 0.0
- - 391
  - 15038.625024696888
- - 393
  - 1767.7169004059276
- - 395
  - 3209.229098043149
- - 397
  - 11630.358908232176
- - 399
  - 1773.1383474040233
- - 401
  - 305.63746345896624
- - 403
  - 2767.494224797622
- - 405
  - 3678.80243225336
- - 407
  - 4363.411608025075
- - 409
  - 0.0
- - 411
  - 13179.055476204425
- - 413
  - 2777.532728737299
- - 415
  - 6200.858341341968
- - 417
  - 2431.8372172678914
- - 419
  - 3131.9363429211817
- - 421
  - 3204.2420354806004
- - 423
  - 101.2116273723164
wall_s: 87.26

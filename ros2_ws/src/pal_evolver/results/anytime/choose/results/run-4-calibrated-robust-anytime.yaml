name: run-4-calibrated-robust-anytime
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
  seed: 4
  robot_seeds:
  - 9
  - 10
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
run: 4
condition: calibrated-robust-anytime
seed: 4
robot_seeds:
- 9
- 10
predicted_fitness: 6691.048171737685
measured_fitness: 566.1598899019825
deploy_fitness:
- 81.95736253466663
- 2599.105526956951
- 79.20478380527565
- 0.0
- 70.53177621301931
deploy_ends:
- - left_arena
  - 63
- - left_arena
  - 76
- - left_arena
  - 65
- - left_arena
  - 61
- - left_arena
  - 63
reality_gap: -0.9153854709500695
predicted_noisy: 6480.405781297691
reality_gap_noisy: -0.9126351174588623
robot_trials: 424
robot_cycles: 5031
curve:
- - 375
  - 0.0
- - 377
  - 49.165745230333265
- - 379
  - 69.802121569247
- - 381
  - 0.0
- - 383
  - 5.072780962099275
- - 385
  - 957.1304384227409
- - 387
  - 67.84046336422924
- - 389
  - 84.58147354240262
- - 391
  - 82.98410979245533
- - 393
  - 68.27052856997277
- - 395
  - 73.44537509241091
- - 397
  - 62.46453278099932
- - 399
  - 62.709591485670636
- - 401
  - 79.19195820035745
- - 403
  - 129.88347933701561
- - 405
  - 68.36862303114216
- - 407
  - 59.46022362092743
- - 409
  - 64.18800155657026
- - 411
  - 74.23159853124892
- - 413
  - 2615.317023550905
- - 415
  - 56.03693518959787
- - 417
  - 73.36966055342594
- - 419
  - 71.10619138397954
- - 421
  - 67.33746228749334
- - 423
  - 121.02265247755307
wall_s: 224.194

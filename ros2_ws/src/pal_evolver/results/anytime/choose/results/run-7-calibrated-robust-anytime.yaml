name: run-7-calibrated-robust-anytime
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
  seed: 7
  robot_seeds:
  - 15
  - 16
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
run: 7
condition: calibrated-robust-anytime
seed: 7
robot_seeds:
- 15
- 16
predicted_fitness: 3556.0375513507156
measured_fitness: 1590.5331508438255
deploy_fitness:
- 2635.3488272953896
- 1552.7941832673157
- 2563.721122383099
- 1183.2202971038691
- 17.581324169453644
deploy_ends:
- - left_arena
  - 70
- - left_arena
  - 68
- - left_arena
  - 68
- - left_arena
  - 65
- - left_arena
  - 47
reality_gap: -0.5527231847594856
predicted_noisy: 3881.405400387619
reality_gap_noisy: -0.5902172056840581
robot_trials: 424
robot_cycles: 4976
curve:
- - 375
  - 0.0
- - 377
  - 0.0
- - 379
  - 0.0
- - 381
  - 2.103320110284065
- - 383
  - 23.018983105044022
- - 385
  - 4627.891390618084
- - 387
  - 7522.636733281925
- - 389
  - 8285.61303668076
- - 391
  - 5498.158134316471
- - 393
  - 3.93026525886588
- - 395
  - 1.7390730921218784
- - 397
  - 920.8009055529297
- - 399
  - 24.63228933281449
- - 401
  - 1249.7784062631001
- - 403
  - 2.7814404203250076
- - 405
  - 1989.3353219341197
- - 407
  - 4117.905679629281
- - 409
  - 0.0
- - 411
  - 1148.017820163416
- - 413
  - 2311.406968152513
- - 415
  - 1233.356450369321
- - 417
  - 1283.0967371485171
- - 419
  - 2034.6786845482573
- - 421
  - 2341.069205144826
- - 423
  - 6133.033863890698
wall_s: 111.364

name: run-3-calibrated-robust-anytime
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
  seed: 3
  robot_seeds:
  - 7
  - 8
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
run: 3
condition: calibrated-robust-anytime
seed: 3
robot_seeds:
- 7
- 8
predicted_fitness: 3547.0837426674525
measured_fitness: 225.36718722254614
deploy_fitness:
- 0.0
- 783.7691947024638
- 0.0
- 343.0667414102669
- 0.0
deploy_ends:
- - left_arena
  - 61
- - left_arena
  - 64
- - left_arena
  - 64
- - left_arena
  - 63
- - left_arena
  - 64
reality_gap: -0.936464091751872
predicted_noisy: 3320.115294419252
reality_gap_noisy: -0.9321206743629163
robot_trials: 424
robot_cycles: 4826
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
  - 185.71497448856198
- - 387
  - 383.5899153166794
- - 389
  - 874.2719979609169
- - 391
  - 463.44759897772616
- - 393
  - 293.0229873886515
- - 395
  - 0.0
- - 397
  - 483.6653616799916
- - 399
  - 600.135518980606
- - 401
  - 0.0
- - 403
  - 962.8847203568193
- - 405
  - 417.9942201659835
- - 407
  - 0.0
- - 409
  - 360.25580963258034
- - 411
  - 0.0
- - 413
  - 319.3704386764376
- - 415
  - 14405.578802749289
- - 417
  - 670.0767428004505
- - 419
  - 1245.4718828134085
- - 421
  - 553.5024784071304
- - 423
  - 0.0
wall_s: 178.633

name: run-8-calibrated-robust-anytime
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
  seed: 8
  robot_seeds:
  - 17
  - 18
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
run: 8
condition: calibrated-robust-anytime
seed: 8
robot_seeds:
- 17
- 18
predicted_fitness: 4317.715874126616
measured_fitness: 11.065951840658467
deploy_fitness:
- 15.550249327012109
- 14.933067552285706
- 20.695364471794033
- 4.151077852200484
- 0.0
deploy_ends:
- - left_arena
  - 56
- - left_arena
  - 55
- - left_arena
  - 58
- - left_arena
  - 57
- - left_arena
  - 56
reality_gap: -0.9974370819749929
predicted_noisy: 3722.381532670916
reality_gap_noisy: -0.9970271849504051
robot_trials: 424
robot_cycles: 4692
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
  - 0.004547559277422486
- - 385
  - 0.0
- - 387
  - 0.0
- - 389
  - 27.716274410430948
- - 391
  - 12.802058898247019
- - 393
  - 0.0
- - 395
  - 0.0
- - 397
  - 4.03719770488891
- - 399
  - 4.687717698799178
- - 401
  - 5.196607450942933
- - 403
  - 4.550574573227381
- - 405
  - 9.654127792625507
- - 407
  - 14.912458258424314
- - 409
  - 10.406453121234813
- - 411
  - 20.60549161105979
- - 413
  - 12.061281534020175
- - 415
  - 11.698373448631079
- - 417
  - 0.0
- - 419
  - 0.0
- - 421
  - 11.14936256244303
- - 423
  - 0.0
wall_s: 130.574

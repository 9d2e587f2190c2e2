name: run-10-calibrated-robust-anytime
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
  seed: 10
  robot_seeds:
  - 21
  - 22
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
run: 10
condition: calibrated-robust-anytime
seed: 10
robot_seeds:
- 21
- 22
predicted_fitness: 5077.992654519217
measured_fitness: 3740.1476494357207
deploy_fitness:
- 4.738093158806749
- 13957.25538410685
- 3915.718210668014
- 5.181180475515496
- 817.8453787694182
deploy_ends:
- - left_arena
  - 36
- - left_arena
  - 50
- - left_arena
  - 44
- - left_arena
  - 36
- - left_arena
  - 40
reality_gap: -0.2634594210948426
predicted_noisy: 4741.30024011384
reality_gap_noisy: -0.21115570412686657
robot_trials: 424
robot_cycles: 4087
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
  - 13.575644941074792
- - 385
  - 840.700450350679
- - 387
  - 98.98193630541874
- - 389
  - 1830.8937053580348
- - 391
  - 2198.9242445729
- - 393
  - 340.18458386716037
- - 395
  - 1585.9058130652347
- - 397
  - 9436.906581643989
- - 399
  - 3401.404403719582
- - 401
  - 353.33717676847664
- - 403
  - 273.1826530830958
- - 405
  - 516.0000818414837
- - 407
  - 3316.7883307821417
- - 409
  - 3507.384029701482
- - 411
  - 1754.395497539332
- - 413
  - 784.0095093069165
- - 415
  - 2856.5077641443863
- - 417
  - 4171.651347105101
- - 419
  - 4275.331828951119
- - 421
  - 64.74133671241542
- - 423
  - 611.5077552787184
wall_s: 91.501

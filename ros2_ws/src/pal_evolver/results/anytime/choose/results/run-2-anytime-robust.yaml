name: run-2-anytime-robust
finished: true
spec:
  condition:
    name: anytime-robust
    note: anytime learning, model update from the full table, robust evaluation
    table: servobot_full
    form: paper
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
condition: anytime-robust
seed: 2
robot_seeds:
- 5
- 6
predicted_fitness: 3522.0575866037893
measured_fitness: 163.08728857226438
deploy_fitness:
- 145.50295076738078
- 99.50857819563907
- 17.435698067609824
- 407.9990698537298
- 144.9901459769623
reality_gap: -0.9536954508658321
predicted_noisy: 3875.013114105201
reality_gap_noisy: -0.9579131002218754
robot_trials: 50
robot_cycles: 1791
curve:
- - 1
  - 0.0
- - 3
  - 0.0
- - 5
  - 0.0
- - 7
  - 0.0
- - 9
  - 28.577473808506365
- - 11
  - 12549.582504377788
- - 13
  - 4.733759508843454
- - 15
  - 117.40076905528322
- - 17
  - 0.0
- - 19
  - 263.64211279067706
- - 21
  - 4678.390391346616
- - 23
  - 10716.990208520281
- - 25
  - 74.60481412991473
- - 27
  - 9556.283906146158
- - 29
  - 200.05178772271478
- - 31
  - 81.23428380868404
- - 33
  - 442.9248569228709
- - 35
  - 309.12780434851635
- - 37
  - 198.6623583477773
- - 39
  - 327.6875024536119
- - 41
  - 488.6170726426888
- - 43
  - 0.0
- - 45
  - 249.50505339232177
- - 47
  - 0.0
- - 49
  - 67.82086752854313
wall_s: 143.579

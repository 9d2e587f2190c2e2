name: run-9-anytime
finished: true
spec:
  condition:
    name: anytime
    note: anytime learning, model update, from the default table
    table: default
    form: paper
    speeds: 1
    execution_noise: 0.0
    anytime: model
    config: {}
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
condition: anytime
seed: 9
robot_seeds:
- 19
- 20
predicted_fitness: 15625.0
measured_fitness: 343.4664158115786
deploy_fitness:
- 326.10117674932513
- 378.37512285703923
- 408.66611021185554
- 448.32471352294596
- 155.86495571672702
reality_gap: -0.978018149388059
predicted_noisy: 1856.7229839660022
reality_gap_noisy: -0.8150147228328447
robot_trials: 50
robot_cycles: 3232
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
  - 0.0
- - 11
  - 5.209359889507149e-06
- - 13
  - 58.445568876380804
- - 15
  - 1823.1695452743274
- - 17
  - 59.830474069317965
- - 19
  - 2324.848985635187
- - 21
  - 1185.1414545685934
- - 23
  - 19.01867561768963
- - 25
  - 42.92066241884108
- - 27
  - 44.06396598968934
- - 29
  - 116.98943228333196
- - 31
  - 40.408557390871735
- - 33
  - 396.2845530905388
- - 35
  - 616.4012123591126
- - 37
  - 986.2823993991764
- - 39
  - 2144.3369360395645
- - 41
  - 30.82829885010706
- - 43
  - 28.755996074847353
- - 45
  - 356.1317523205182
- - 47
  - 11.041784573611952
- - 49
  - 1100.3342328561803
wall_s: 36.846

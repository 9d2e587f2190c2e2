name: run-3-anytime-robust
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
condition: anytime-robust
seed: 3
robot_seeds:
- 7
- 8
predicted_fitness: 2986.271773770484
measured_fitness: 5291.4717019261625
deploy_fitness:
- 0.0
- 309.4182504399926
- 12725.30737654458
- 13422.63288264624
- 0.0
reality_gap: 0.7719323969114573
predicted_noisy: 2666.2815197328378
reality_gap_noisy: 0.9845885225414492
robot_trials: 50
robot_cycles: 3065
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
  - 22.725591324433392
- - 11
  - 448.06737415173336
- - 13
  - 210.2272569884222
- - 15
  - 0.0
- - 17
  - 3651.8766279771517
- - 19
  - 401.2033562044403
- - 21
  - 0.0
- - 23
  - 1332.8784103940602
- - 25
  - 358.9510162676087
- - 27
  - 0.0
- - 29
  - 78.74247474881923
- - 31
  - 314.6933505333048
- - 33
  - 0.0
- - 35
  - 6370.9008725744325
- - 37
  - 436.68449683076517
- - 39
  - 325.20121807066556
- - 41
  - 0.0
- - 43
  - 0.0
- - 45
  - 0.0
- - 47
  - 284.87844732536513
- - 49
  - 0.0
wall_s: 196.032

name: run-6-anytime-robust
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
condition: anytime-robust
seed: 6
robot_seeds:
- 13
- 14
predicted_fitness: 5.269791671102262
measured_fitness: 2.7915593825926854
deploy_fitness:
- 3.0135765470101723
- 2.6089994281358466
- 2.267804050127726
- 4.888349573978616
- 1.1790673137110677
reality_gap: -0.47027139651446875
predicted_noisy: 3.4546045401301733
reality_gap_noisy: -0.1919308418185844
robot_trials: 50
robot_cycles: 3331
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
  - 0.0
- - 13
  - 0.0
- - 15
  - 1.9771400547183202
- - 17
  - 2.1192631982277734
- - 19
  - 0.0
- - 21
  - 5.9056334868927
- - 23
  - 0.8442673998873442
- - 25
  - 1.575682553615702
- - 27
  - 4.869685139636882
- - 29
  - 3.7677608171109758
- - 31
  - 3.615826425394805
- - 33
  - 5.568482520529093
- - 35
  - 3.3470746780235885
- - 37
  - 0.0
- - 39
  - 1.8049789513016898
- - 41
  - 4.770385466437188
- - 43
  - 0.8370868325398868
- - 45
  - 1.468160851184605
- - 47
  - 2.591903165770777
- - 49
  - 1.5561105016745949
wall_s: 146.655

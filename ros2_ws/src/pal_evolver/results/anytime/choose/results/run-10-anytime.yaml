name: run-10-anytime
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
condition: anytime
seed: 10
robot_seeds:
- 21
- 22
predicted_fitness: 4.978897380460996
measured_fitness: 0.7072881207959865
deploy_fitness:
- 1.2891273550486948
- 0.28775207649684614
- 0.0
- 1.078342729268406
- 0.8812184431659849
reality_gap: -0.857942820116831
predicted_noisy: 10.487975925441832
reality_gap_noisy: -0.9325619999679594
robot_trials: 50
robot_cycles: 3160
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
  - 0.0003006260027091885
- - 15
  - 0.0
- - 17
  - 1.4446382482998508
- - 19
  - 0.0
- - 21
  - 1.0426540672510924
- - 23
  - 1.1089607961198624
- - 25
  - 0.7972143278745683
- - 27
  - 0.0
- - 29
  - 0.5716754901729956
- - 31
  - 0.8460535760707809
- - 33
  - 0.836539580826872
- - 35
  - 0.8062781900752897
- - 37
  - 0.5388145069461957
- - 39
  - 0.48091587799704005
- - 41
  - 0.5315496956169371
- - 43
  - 0.7802378811213436
- - 45
  - 0.5157695776989736
- - 47
  - 0.7515895085668985
- - 49
  - 0.6450675921487444
wall_s: 34.449

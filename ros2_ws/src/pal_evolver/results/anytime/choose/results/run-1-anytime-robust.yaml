name: run-1-anytime-robust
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
  seed: 1
  robot_seeds:
  - 3
  - 4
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
run: 1
condition: anytime-robust
seed: 1
robot_seeds:
- 3
- 4
predicted_fitness: 1190.3900920751987
measured_fitness: 3483.596065627943
deploy_fitness:
- 99.22502178055703
- 2434.358497000458
- 182.8211996559588
- 12913.910067860083
- 1787.6655418426585
reality_gap: 1.9264323424895236
predicted_noisy: 5504.101976610941
reality_gap_noisy: -0.3670909295592468
robot_trials: 50
robot_cycles: 2377
curve:
- - 1
  - 0.0
- - 3
  - 0.0
- - 5
  - 19.849216997529936
- - 7
  - 0.0
- - 9
  - 22.64241282463194
- - 11
  - 802.393641788057
- - 13
  - 0.0
- - 15
  - 241.47614405100452
- - 17
  - 0.0
- - 19
  - 1691.9334901081406
- - 21
  - 1708.1321974257455
- - 23
  - 0.0
- - 25
  - 0.0
- - 27
  - 147.75377993203335
- - 29
  - 135.66832107897844
- - 31
  - 4049.110061020236
- - 33
  - 2215.379815361386
- - 35
  - 132.1382460817206
- - 37
  - 6628.6576743312935
- - 39
  - 3048.591264271422
- - 41
  - 1563.4566908986576
- - 43
  - 6956.63221573828
- - 45
  - 244.96079418863178
- - 47
  - 5311.832770948825
- - 49
  - 10244.644213793277
wall_s: 160.451

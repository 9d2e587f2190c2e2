name: run-8-robots
finished: true
spec:
  condition:
    name: robots
    note: the recipe for real robots (config robots) on tables of every term
    table: calibrated
    form: full
    speeds: 1
    execution_noise: 0.0
    anytime: 'off'
    config:
      evaluator.noise_trials: 8
      evaluator.robust: mean
    arena:
      oblique_threshold: 60.0
      contact_turn: 0.0
      face_friction: 0.0
      pusher_pace: held
      box_load: 0.5
      execution_noise: 1.0
    recipe: robots
  seed: 8
  robot_seeds:
  - 37
  - 38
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
condition: robots
seed: 8
robot_seeds:
- 37
- 38
predicted_fitness: 3145.96606481133
measured_fitness: 22.258196002877064
deploy_fitness:
- 33.145326126203265
- 11.073577674203671
- 29.554911661029582
- 20.279830320907084
- 17.23733423204173
deploy_ends:
- - left_arena
  - 68
- - left_arena
  - 66
- - left_arena
  - 66
- - left_arena
  - 68
- - left_arena
  - 66
reality_gap: -0.9929248454864653
predicted_noisy: 2926.248549664363
reality_gap_noisy: -0.9923936071645623
robot_trials: 374
robot_cycles: 1890
curve: []
wall_s: 123.708

name: run-1-robots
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
  seed: 1
  robot_seeds:
  - 23
  - 24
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
condition: robots
seed: 1
robot_seeds:
- 23
- 24
predicted_fitness: 5417.048907405049
measured_fitness: 1325.0639903724834
deploy_fitness:
- 15.78303745307575
- 5669.732417873607
- 584.9902669636042
- 223.26243149117278
- 131.55179808095772
deploy_ends:
- - left_arena
  - 37
- - left_arena
  - 43
- - left_arena
  - 42
- - left_arena
  - 39
- - left_arena
  - 39
reality_gap: -0.7553900632942164
predicted_noisy: 5086.945695272041
reality_gap_noisy: -0.7395167808447342
robot_trials: 374
robot_cycles: 1890
curve: []
wall_s: 101.754

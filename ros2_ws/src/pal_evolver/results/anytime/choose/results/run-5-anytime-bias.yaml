name: run-5-anytime-bias
finished: true
spec:
  condition:
    name: anytime-bias
    note: anytime learning, fitness biasing
    table: default
    form: paper
    speeds: 1
    execution_noise: 0.0
    anytime: bias
    config: {}
  seed: 5
  robot_seeds:
  - 11
  - 12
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
run: 5
condition: anytime-bias
seed: 5
robot_seeds:
- 11
- 12
predicted_fitness: 1549.4344607560852
measured_fitness: 0.0
deploy_fitness:
- 0.0
- 0.0
- 0.0
- 0.0
- 0.0
reality_gap: -1.0
predicted_noisy: 1911.9463281990447
reality_gap_noisy: -1.0
robot_trials: 40
robot_cycles: 219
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
  - 0.0
- - 17
  - 0.0
- - 19
  - 0.0
- - 21
  - 0.0
- - 23
  - 0.0
- - 25
  - 0.0
- - 27
  - 0.0
- - 29
  - 0.0
- - 31
  - 0.0
- - 33
  - 0.0
- - 35
  - 0.0
- - 37
  - 0.0
- - 39
  - 0.0
wall_s: 26.517

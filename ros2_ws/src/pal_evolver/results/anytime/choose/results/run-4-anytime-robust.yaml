name: run-4-anytime-robust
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
  seed: 4
  robot_seeds:
  - 9
  - 10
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
run: 4
condition: anytime-robust
seed: 4
robot_seeds:
- 9
- 10
predicted_fitness: 4131.353333573809
measured_fitness: 18.28409752398983
deploy_fitness:
- 41.97070344442072
- 0.0
- 0.0
- 0.0
- 49.44978417552843
reality_gap: -0.9955743079694002
predicted_noisy: 5534.588293376802
reality_gap_noisy: -0.9966963942835875
robot_trials: 50
robot_cycles: 3118
curve:
- - 1
  - 0.0
- - 3
  - 0.0
- - 5
  - 0.0
- - 7
  - 27.679770056019493
- - 9
  - 0.0
- - 11
  - 0.0
- - 13
  - 2789.37945615137
- - 15
  - 48.975216454883004
- - 17
  - 55.69055827462076
- - 19
  - 0.0
- - 21
  - 0.0
- - 23
  - 0.0
- - 25
  - 1024.5172914174138
- - 27
  - 68.62315423790756
- - 29
  - 120.21435313788513
- - 31
  - 0.0
- - 33
  - 47.80137630613048
- - 35
  - 115.66873277017233
- - 37
  - 66.36713711197231
- - 39
  - 0.0
- - 41
  - 72.38035016212714
- - 43
  - 20.703775516580322
- - 45
  - 27.23216748601864
- - 47
  - 52.65187363402848
- - 49
  - 70.51622159152751
wall_s: 123.315

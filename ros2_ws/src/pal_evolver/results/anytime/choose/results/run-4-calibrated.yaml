name: run-4-calibrated
finished: true
spec:
  condition:
    name: calibrated
    note: calibrate (the paper's two columns), evolve on the calibrated tables, deploy
    table: calibrated
    form: paper
    speeds: 1
    execution_noise: 0.0
    anytime: 'off'
    config: {}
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
condition: calibrated
seed: 4
robot_seeds:
- 9
- 10
predicted_fitness: 14350.674321689588
measured_fitness: 28.609283919929588
deploy_fitness:
- 5.994798875006309
- 0.0
- 92.22430124940823
- 0.0
- 44.8273194752334
reality_gap: -0.9980064153587062
predicted_noisy: 2091.6046301338456
reality_gap_noisy: -0.9863218490207211
robot_trials: 192
robot_cycles: 960
curve: []
wall_s: 34.188

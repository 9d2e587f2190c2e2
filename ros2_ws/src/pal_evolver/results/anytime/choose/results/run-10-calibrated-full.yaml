name: run-10-calibrated-full
finished: true
spec:
  condition:
    name: calibrated-full
    note: calibrate every term, evolve on those tables, deploy
    table: calibrated
    form: full
    speeds: 1
    execution_noise: 0.0
    anytime: 'off'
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
condition: calibrated-full
seed: 10
robot_seeds:
- 21
- 22
predicted_fitness: 15625.0
measured_fitness: 4556.974037313616
deploy_fitness:
- 0.0
- 13792.32924730304
- 4750.98119096073
- 3152.4776975033355
- 1089.082050800976
reality_gap: -0.7083536616119286
predicted_noisy: 6447.229658524259
reality_gap_noisy: -0.2931888146269811
robot_trials: 374
robot_cycles: 1890
curve: []
wall_s: 27.751

name: run-3-calibrated-robust
finished: true
spec:
  condition:
    name: calibrated-robust
    note: calibrate every term, evolve with robust evaluation, deploy
    table: calibrated
    form: full
    speeds: 1
    execution_noise: 1.0
    anytime: 'off'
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
condition: calibrated-robust
seed: 3
robot_seeds:
- 7
- 8
predicted_fitness: 5937.427376237566
measured_fitness: 6557.047171120563
deploy_fitness:
- 3661.7666099437315
- 4298.238079970812
- 6590.832378163676
- 11439.292929424653
- 6795.105858099939
reality_gap: 0.10435829453052409
predicted_noisy: 5449.325853500353
reality_gap_noisy: 0.2032767625574582
robot_trials: 374
robot_cycles: 1890
curve: []
wall_s: 144.089

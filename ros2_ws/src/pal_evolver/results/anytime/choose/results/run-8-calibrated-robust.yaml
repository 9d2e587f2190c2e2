name: run-8-calibrated-robust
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
  seed: 8
  robot_seeds:
  - 17
  - 18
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
condition: calibrated-robust
seed: 8
robot_seeds:
- 17
- 18
predicted_fitness: 3357.9310266246416
measured_fitness: 21.77086376668787
deploy_fitness:
- 16.954615955585624
- 0.0
- 27.68026373965678
- 53.24256088440885
- 10.976878253788094
reality_gap: -0.9935165839935158
predicted_noisy: 2491.478839406036
reality_gap_noisy: -0.9912618708927594
robot_trials: 374
robot_cycles: 1890
curve: []
wall_s: 190.126

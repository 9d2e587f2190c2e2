name: run-4-calibrated-robust-regain
finished: true
spec:
  condition:
    name: calibrated-robust-regain
    note: calibrate every term, evolve the regain layout with robust evaluation, deploy
    table: calibrated
    form: full
    speeds: 1
    execution_noise: 1.0
    anytime: 'off'
    config:
      layout: regain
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
condition: calibrated-robust-regain
seed: 4
robot_seeds:
- 9
- 10
predicted_fitness: 6978.550327673169
measured_fitness: 2794.829715406592
deploy_fitness:
- 104.98114594232145
- 7691.908473095649
- 5995.350913227677
- 177.14336791975623
- 4.7646768475562356
deploy_ends:
- - left_arena
  - 100
- - left_arena
  - 46
- - left_arena
  - 46
- - left_arena
  - 70
- - left_arena
  - 102
reality_gap: -0.5995114193955435
predicted_noisy: 8105.773738293225
reality_gap_noisy: -0.655205066704085
robot_trials: 374
robot_cycles: 1890
curve: []
wall_s: 196.548

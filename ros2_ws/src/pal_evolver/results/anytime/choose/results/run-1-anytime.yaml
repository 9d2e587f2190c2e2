name: run-1-anytime
finished: true
spec:
  condition:
    name: anytime
    note: anytime learning, model update, from the default table
    table: default
    form: paper
    speeds: 1
    execution_noise: 0.0
    anytime: model
    config: {}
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
condition: anytime
seed: 1
robot_seeds:
- 3
- 4
predicted_fitness: 15176.55597040514
measured_fitness: 185.31101620191595
deploy_fitness:
- 13.880869034679609
- 301.5531768461831
- 229.01045684048006
- 9.389380814659651
- 372.7211974735773
reality_gap: -0.9877896528986365
predicted_noisy: 3508.479420234356
reality_gap_noisy: -0.9471819571939978
robot_trials: 50
robot_cycles: 2003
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
  - 26.134187291509093
- - 11
  - 9.963243341194692
- - 13
  - 0.0
- - 15
  - 384.49666712110576
- - 17
  - 0.0
- - 19
  - 18.778481931614934
- - 21
  - 57.22744418180351
- - 23
  - 0.0
- - 25
  - 0.0
- - 27
  - 2.6320646243736
- - 29
  - 0.0
- - 31
  - 130.9442133805367
- - 33
  - 0.0
- - 35
  - 0.0
- - 37
  - 0.0
- - 39
  - 13.188060225134214
- - 41
  - 16.79082542120671
- - 43
  - 141.18618631199493
- - 45
  - 0.0
- - 47
  - 207.39304587627052
- - 49
  - 11.977808808822639
wall_s: 35.866

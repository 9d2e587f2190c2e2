name: run-9-anytime-robust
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
  seed: 9
  robot_seeds:
  - 19
  - 20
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
run: 9
condition: anytime-robust
seed: 9
robot_seeds:
- 19
- 20
predicted_fitness: 380.6993052943
measured_fitness: 172.71788064402236
deploy_fitness:
- 0.0
- 31.136303879533727
- 64.57888604638104
- 0.0
- 767.874213294197
reality_gap: -0.5463141691038742
predicted_noisy: 837.9461864367901
reality_gap_noisy: -0.7938795074914382
robot_trials: 50
robot_cycles: 2825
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
  - 9.053211255073067e-06
- - 17
  - 0.16548154980185753
- - 19
  - 32.276399867957664
- - 21
  - 214.8076954963921
- - 23
  - 3.4562064149225025
- - 25
  - 0.0
- - 27
  - 25.397745518633357
- - 29
  - 75.94720792658848
- - 31
  - 0.0
- - 33
  - 93.98808039832127
- - 35
  - 0.0
- - 37
  - 0.019345776914727185
- - 39
  - 10.67567151994764
- - 41
  - 1.241834134958692e-07
- - 43
  - 0.0
- - 45
  - 2.461791322775158e-09
- - 47
  - 0.0
- - 49
  - 4.476401570434305
wall_s: 201.592

name: run-6-anytime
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
  seed: 6
  robot_seeds:
  - 13
  - 14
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
run: 6
condition: anytime
seed: 6
robot_seeds:
- 13
- 14
predicted_fitness: 1.664170866920643
measured_fitness: 9.558076874513667
deploy_fitness:
- 15.96298354161709
- 0.0
- 8.188459226501676
- 16.157488346833542
- 7.481453257616025
reality_gap: 4.7434468205778595
predicted_noisy: 27.987698080932233
reality_gap_noisy: -0.6584900677835489
robot_trials: 50
robot_cycles: 2384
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
  - 59.63101449796571
- - 11
  - 0.0
- - 13
  - 109.6133744640998
- - 15
  - 330.7768555809786
- - 17
  - 6.030205796462215
- - 19
  - 0.0
- - 21
  - 328.4690497422101
- - 23
  - 5.664245518968983
- - 25
  - 18.75512198228643
- - 27
  - 10.403497845623715
- - 29
  - 6.07080084959267
- - 31
  - 0.0
- - 33
  - 0.0
- - 35
  - 0.0
- - 37
  - 18.42723141164698
- - 39
  - 0.0
- - 41
  - 0.0
- - 43
  - 6.14834887768747
- - 45
  - 12.165847372542089
- - 47
  - 17.35333923582846
- - 49
  - 7.227877427027674
wall_s: 35.679

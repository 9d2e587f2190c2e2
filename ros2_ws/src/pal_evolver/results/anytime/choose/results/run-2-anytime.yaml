name: run-2-anytime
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
  seed: 2
  robot_seeds:
  - 5
  - 6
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
run: 2
condition: anytime
seed: 2
robot_seeds:
- 5
- 6
predicted_fitness: 13438.473613074526
measured_fitness: 107.24210293276141
deploy_fitness:
- 120.40841587880001
- 127.33667131791617
- 0.0
- 151.29169234507154
- 137.1737351220193
reality_gap: -0.9920197705468258
predicted_noisy: 1848.4683833314477
reality_gap_noisy: -0.9419832636036319
robot_trials: 50
robot_cycles: 2126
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
  - 56.15750910849492
- - 11
  - 600.5280015110478
- - 13
  - 123.5964741542064
- - 15
  - 136.22555069493635
- - 17
  - 0.0
- - 19
  - 82.60875697877678
- - 21
  - 108.80635299233747
- - 23
  - 66.50519166467579
- - 25
  - 147.45995546837742
- - 27
  - 97.61843607333978
- - 29
  - 128.66822164450025
- - 31
  - 114.0746539067005
- - 33
  - 126.96388702354211
- - 35
  - 86.96040636401999
- - 37
  - 112.93251696633041
- - 39
  - 112.46791739301818
- - 41
  - 120.34362452906336
- - 43
  - 6.134592413065724
- - 45
  - 71.54478128875047
- - 47
  - 0.0
- - 49
  - 29.680874801564414
wall_s: 60.649

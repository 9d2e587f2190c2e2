name: run-7-anytime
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
  seed: 7
  robot_seeds:
  - 15
  - 16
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
run: 7
condition: anytime
seed: 7
robot_seeds:
- 15
- 16
predicted_fitness: 15625.0
measured_fitness: 36.79846009409429
deploy_fitness:
- 75.66032390008657
- 4.844752501537736
- 34.649133823446356
- 44.62460222697092
- 24.213488018429842
reality_gap: -0.997644898553978
predicted_noisy: 1499.582368419759
reality_gap_noisy: -0.9754608610576877
robot_trials: 50
robot_cycles: 3123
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
  - 55.98121928558252
- - 15
  - 55.63588059794314
- - 17
  - 19.360821868359835
- - 19
  - 0.0
- - 21
  - 45.94193721852269
- - 23
  - 109.3401866105943
- - 25
  - 6.434675734176864
- - 27
  - 4.679857058529382
- - 29
  - 12.342426610445475
- - 31
  - 38.48820505270901
- - 33
  - 39.27620883985458
- - 35
  - 25.0144341394877
- - 37
  - 42.47272374758007
- - 39
  - 49.49491065120378
- - 41
  - 19.388683310509848
- - 43
  - 78.58857246510405
- - 45
  - 60.62954961960889
- - 47
  - 51.8073432731617
- - 49
  - 61.582340296297424
wall_s: 25.703

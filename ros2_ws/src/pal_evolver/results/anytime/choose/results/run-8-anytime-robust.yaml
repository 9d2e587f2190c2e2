name: run-8-anytime-robust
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
condition: anytime-robust
seed: 8
robot_seeds:
- 17
- 18
predicted_fitness: 3366.556494282365
measured_fitness: 1002.5936984819488
deploy_fitness:
- 677.0673609825569
- 0.0
- 1789.3862938207492
- 442.86933085134575
- 2103.6455067550914
reality_gap: -0.7021901458702039
predicted_noisy: 2791.512961754661
reality_gap_noisy: -0.640842184070767
robot_trials: 50
robot_cycles: 2313
curve:
- - 1
  - 0.0
- - 3
  - 0.0
- - 5
  - 41.23002478790564
- - 7
  - 16.018294754037672
- - 9
  - 0.0
- - 11
  - 433.0657342035315
- - 13
  - 381.3153805506937
- - 15
  - 394.4538709515582
- - 17
  - 178.93325826566
- - 19
  - 39.80332970323732
- - 21
  - 33.02430845691715
- - 23
  - 437.9656022810769
- - 25
  - 3779.2228499443872
- - 27
  - 1835.0100697793703
- - 29
  - 129.3280008144315
- - 31
  - 135.03354423691647
- - 33
  - 258.54512522796557
- - 35
  - 131.82917420986155
- - 37
  - 357.08366060254775
- - 39
  - 161.00151811341604
- - 41
  - 746.3260286395566
- - 43
  - 1736.5546033024668
- - 45
  - 276.6034593164661
- - 47
  - 133.0489818665392
- - 49
  - 2617.654701699651
wall_s: 129.838

name: run-7-anytime-robust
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
condition: anytime-robust
seed: 7
robot_seeds:
- 15
- 16
predicted_fitness: 3593.3153802775987
measured_fitness: 120.12937562018456
deploy_fitness:
- 149.5194485136932
- 0.0
- 14.301504995847825
- 82.17838959134099
- 354.6475350000408
reality_gap: -0.9665686523705849
predicted_noisy: 3208.940584663863
reality_gap_noisy: -0.9625641633272035
robot_trials: 50
robot_cycles: 3915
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
  - 53.29636431240585
- - 11
  - 626.1893690345852
- - 13
  - 93.9531100425068
- - 15
  - 89.1234011514195
- - 17
  - 46.282807603442215
- - 19
  - 392.67887687855807
- - 21
  - 215.44579510434914
- - 23
  - 132.740141024915
- - 25
  - 0.0
- - 27
  - 0.0
- - 29
  - 45.97482498143764
- - 31
  - 171.5309554124373
- - 33
  - 277.7088082470167
- - 35
  - 32.700963487945245
- - 37
  - 229.96200791210262
- - 39
  - 86.5491938105262
- - 41
  - 120.68113171844394
- - 43
  - 16.274756318310843
- - 45
  - 26.94682618991157
- - 47
  - 19.143138176253984
- - 49
  - 100.80827629491685
wall_s: 126.656

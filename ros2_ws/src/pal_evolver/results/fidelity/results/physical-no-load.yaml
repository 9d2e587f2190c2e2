cell: physical-no-load
note: ''
spec:
  runs: 5
  config:
    seed: 1
    scheme: pal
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
      rescore_trials: 20
  arena:
    oblique_threshold: 60.0
    contact_turn: 10.0
    face_friction: 0.4
    pusher_pace: held
    box_load: 0.0
    execution_noise: 1.0
  gait_tables:
    a:
      name: servobot
      sha256: 7bf1a2059235ae19c9c69167f07c665e9b31a49686082287b3a931dceee2eb93
    b:
      name: servobot
      sha256: 7bf1a2059235ae19c9c69167f07c665e9b31a49686082287b3a931dceee2eb93
generations:
- 0
- 50
- 200
- 500
- 1000
- 2000
- 5000
runs:
- name: run-1
  seed: 1
  elite_team_fitness:
  - 1884.7246069364978
  - 1953.0546389177355
  - 2111.973332677341
  - 1796.5977217785191
  - 6936.8429469139055
  - 3767.3807322030575
  - 3696.917584724425
  first_generation_14000: null
  joint_push_share: 0.2208
  circling: false
  behaviour: 'over 20 noisy trials: joint-push share 0.22, a circle in 3 of them;
    first trial: box moved in 25 of 43 steps, 0 (0%) with both pushing; A pushed in
    25 steps, B in 0; left the box and came back: A 0, B 0 times; circled away while
    the partner pushed: never'
- name: run-2
  seed: 2
  elite_team_fitness:
  - 119.49053831529413
  - 14693.855616545256
  - 14828.965501109886
  - 12680.960552468465
  - 6693.805464868438
  - 12921.108961217873
  - 11169.160167459191
  first_generation_14000: 15
  joint_push_share: 0.2238
  circling: false
  behaviour: 'over 20 noisy trials: joint-push share 0.22, a circle in 0 of them;
    first trial: box moved in 62 of 82 steps, 17 (27%) with both pushing; A pushed
    in 18 steps, B in 61; left the box and came back: A 0, B 0 times; circled away
    while the partner pushed: never'
- name: run-3
  seed: 3
  elite_team_fitness:
  - 552.9929278420452
  - 7294.690477992075
  - 8264.519629989767
  - 3198.3304126208195
  - 6180.905275861082
  - 8644.29887788629
  - 6662.720701972835
  first_generation_14000: null
  joint_push_share: 0.364
  circling: false
  behaviour: 'over 20 noisy trials: joint-push share 0.36, a circle in 0 of them;
    first trial: box moved in 23 of 60 steps, 8 (35%) with both pushing; A pushed
    in 16 steps, B in 15; left the box and came back: A 2, B 0 times; circled away
    while the partner pushed: never'
- name: run-4
  seed: 4
  elite_team_fitness:
  - 2696.720380462279
  - 8449.03948897286
  - 8435.23508163848
  - 8408.561512074531
  - 5922.51963719362
  - 11190.479271379914
  - 2700.912969127276
  first_generation_14000: 643
  joint_push_share: 0.1875
  circling: false
  behaviour: 'over 20 noisy trials: joint-push share 0.19, a circle in 0 of them;
    first trial: box moved in 34 of 55 steps, 0 (0%) with both pushing; A pushed in
    34 steps, B in 0; left the box and came back: A 0, B 0 times; circled away while
    the partner pushed: never'
- name: run-5
  seed: 5
  elite_team_fitness:
  - 394.2867949626083
  - 3583.3833787458816
  - 6233.345200462039
  - 5584.172931889187
  - 11854.356682969066
  - 9970.336666008694
  - 11225.884609209581
  first_generation_14000: 1087
  joint_push_share: 0.5739
  circling: false
  behaviour: 'over 20 noisy trials: joint-push share 0.57, a circle in 0 of them;
    first trial: box moved in 81 of 130 steps, 62 (77%) with both pushing; A pushed
    in 81 steps, B in 62; left the box and came back: A 1, B 0 times; circled away
    while the partner pushed: never'
average:
- 1129.643049703745
- 7194.804720234762
- 7974.807749175503
- 6333.724626166304
- 7517.686001561223
- 9298.720901739167
- 7091.119206498663
runs_ge_14000: 0
runs_total: 5
average_first_generation_14000: null
joint_push_share: 0.3095
teams_circling: 0
teams: 5
trials: 13769220
wall_time_s: 55.0

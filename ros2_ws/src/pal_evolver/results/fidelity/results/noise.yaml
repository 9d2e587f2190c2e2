cell: noise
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
    oblique_threshold: 90.0
    contact_turn: 0.0
    face_friction: 0.0
    pusher_pace: free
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
  - 484.02251463136946
  - 4600.188065869182
  - 4520.832150330869
  - 6911.347947108729
  - 5032.682747236297
  - 4248.371883424896
  - 3464.828998612176
  first_generation_14000: null
  joint_push_share: 0.6473
  circling: false
  behaviour: 'over 20 noisy trials: joint-push share 0.65, a circle in 0 of them;
    first trial: box moved in 5 of 56 steps, 2 (40%) with both pushing; A pushed in
    3 steps, B in 4; left the box and came back: A 2, B 2 times; circled away while
    the partner pushed: never'
- name: run-2
  seed: 2
  elite_team_fitness:
  - 174.98864758454752
  - 435.57933039965184
  - 45.11052369505904
  - 1263.3070311948863
  - 5394.064420611572
  - 6429.253749532216
  - 4517.470003245702
  first_generation_14000: null
  joint_push_share: 0.6558
  circling: false
  behaviour: 'over 20 noisy trials: joint-push share 0.66, a circle in 0 of them;
    first trial: box moved in 7 of 169 steps, 4 (57%) with both pushing; A pushed
    in 6 steps, B in 5; left the box and came back: A 2, B 3 times; circled away while
    the partner pushed: never'
- name: run-3
  seed: 3
  elite_team_fitness:
  - 154.17306638984218
  - 3378.345344111089
  - 4001.0095121069244
  - 2084.8299187757902
  - 7352.838898744002
  - 6208.831547806125
  - 5846.585855133029
  first_generation_14000: null
  joint_push_share: 0.5774
  circling: false
  behaviour: 'over 20 noisy trials: joint-push share 0.58, a circle in 0 of them;
    first trial: box moved in 18 of 53 steps, 0 (0%) with both pushing; A pushed in
    12 steps, B in 6; left the box and came back: A 1, B 0 times; circled away while
    the partner pushed: never'
- name: run-4
  seed: 4
  elite_team_fitness:
  - 199.1541937354062
  - 3036.7464616410334
  - 6459.282425946463
  - 7528.650074401497
  - 5693.631902800251
  - 7010.647400951476
  - 8439.494647440875
  first_generation_14000: null
  joint_push_share: 0.917
  circling: false
  behaviour: 'over 20 noisy trials: joint-push share 0.92, a circle in 0 of them;
    first trial: box moved in 3 of 35 steps, 0 (0%) with both pushing; A pushed in
    2 steps, B in 1; left the box and came back: A 0, B 0 times; circled away while
    the partner pushed: never'
- name: run-5
  seed: 5
  elite_team_fitness:
  - 68.16987849018551
  - 3764.3321269068692
  - 5996.785642682133
  - 5017.747896230741
  - 5358.578087502495
  - 2429.250950300294
  - 5797.840472463829
  first_generation_14000: null
  joint_push_share: 0.6197
  circling: false
  behaviour: 'over 20 noisy trials: joint-push share 0.62, a circle in 0 of them;
    first trial: box moved in 8 of 54 steps, 1 (12%) with both pushing; A pushed in
    6 steps, B in 3; left the box and came back: A 1, B 0 times; circled away while
    the partner pushed: never'
average:
- 216.10166016627016
- 3043.038265785565
- 4204.604050952289
- 4561.176573542328
- 5766.359211378923
- 5265.271106403002
- 5613.243995379123
runs_ge_14000: 0
runs_total: 5
average_first_generation_14000: null
joint_push_share: 0.6815
teams_circling: 0
teams: 5
trials: 13769220
wall_time_s: 52.0

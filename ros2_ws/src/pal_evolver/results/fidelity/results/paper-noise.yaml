cell: paper-noise
note: the lab's measured spread, which the paper's deterministic table does not have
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
    contact_turn: 0.0
    face_friction: 0.0
    pusher_pace: held
    box_load: 0.5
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
  - 185.85648282322865
  - 923.6891291133077
  - 2282.4782605394416
  - 1958.3158344808573
  - 1292.016767556046
  - 2149.180961873424
  - 4558.236793736096
  first_generation_14000: null
  joint_push_share: 0.3285
  circling: false
  behaviour: 'over 20 noisy trials: joint-push share 0.33, a circle in 4 of them;
    first trial: box moved in 33 of 51 steps, 11 (33%) with both pushing; A pushed
    in 33 steps, B in 11; left the box and came back: A 0, B 1 times; circled away
    while the partner pushed: never'
- name: run-2
  seed: 2
  elite_team_fitness:
  - 272.25958430759664
  - 855.7663578835305
  - 3243.3620433837395
  - 3988.319450531138
  - 3051.2542680905467
  - 3382.5534168545687
  - 2619.4991034001323
  first_generation_14000: null
  joint_push_share: 0.1613
  circling: false
  behaviour: 'over 20 noisy trials: joint-push share 0.16, a circle in 0 of them;
    first trial: box moved in 46 of 67 steps, 0 (0%) with both pushing; A pushed in
    46 steps, B in 0; left the box and came back: A 0, B 0 times; circled away while
    the partner pushed: never'
- name: run-3
  seed: 3
  elite_team_fitness:
  - 684.2467223926698
  - 1639.5981670512315
  - 3301.254285819587
  - 1645.1422172907555
  - 7609.9495623261755
  - 3305.540493498199
  - 2911.7585569016564
  first_generation_14000: null
  joint_push_share: 0.308
  circling: false
  behaviour: 'over 20 noisy trials: joint-push share 0.31, a circle in 0 of them;
    first trial: box moved in 8 of 33 steps, 0 (0%) with both pushing; A pushed in
    0 steps, B in 8; left the box and came back: A 0, B 0 times; circled away while
    the partner pushed: never'
- name: run-4
  seed: 4
  elite_team_fitness:
  - 302.51836708445137
  - 789.3749948444154
  - 652.0619360580483
  - 2051.3218846337977
  - 782.4228619673047
  - 1124.5321986773556
  - 1410.9744605277879
  first_generation_14000: null
  joint_push_share: 0.3248
  circling: false
  behaviour: 'over 20 noisy trials: joint-push share 0.32, a circle in 0 of them;
    first trial: box moved in 4 of 48 steps, 0 (0%) with both pushing; A pushed in
    4 steps, B in 0; left the box and came back: A 0, B 0 times; circled away while
    the partner pushed: never'
- name: run-5
  seed: 5
  elite_team_fitness:
  - 112.78546550570186
  - 1126.9781496234918
  - 2062.3389481600743
  - 1287.7170529067282
  - 2287.396631394007
  - 1675.150634450819
  - 1331.4546363959403
  first_generation_14000: null
  joint_push_share: 0.2295
  circling: false
  behaviour: 'over 20 noisy trials: joint-push share 0.23, a circle in 0 of them;
    first trial: box moved in 25 of 81 steps, 8 (32%) with both pushing; A pushed
    in 23 steps, B in 10; left the box and came back: A 2, B 2 times; circled away
    while the partner pushed: never'
average:
- 311.5333244227296
- 1067.0813597031954
- 2308.299094792178
- 2186.1632879686554
- 3004.608018266816
- 2327.3915410708737
- 2566.384710192323
runs_ge_14000: 0
runs_total: 5
average_first_generation_14000: null
joint_push_share: 0.2608
teams_circling: 0
teams: 5
trials: 13769220
wall_time_s: 44.1

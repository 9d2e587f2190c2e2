cell: physical-free-pace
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
    pusher_pace: free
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
  - 2006.1203076967352
  - 13653.452798938019
  - 14274.303986355526
  - 11873.689556357607
  - 13441.65508774292
  - 13068.911495053364
  - 9016.256056044194
  first_generation_14000: 12
  joint_push_share: 0.6644
  circling: false
  behaviour: 'over 20 noisy trials: joint-push share 0.66, a circle in 0 of them;
    first trial: box moved in 42 of 59 steps, 6 (14%) with both pushing; A pushed
    in 6 steps, B in 42; left the box and came back: A 1, B 1 times; circled away
    while the partner pushed: never'
- name: run-2
  seed: 2
  elite_team_fitness:
  - 5113.731731970737
  - 12473.591296396295
  - 7892.350702472945
  - 12804.433977105376
  - 12703.330222641876
  - 12192.850957376002
  - 11060.71030648315
  first_generation_14000: 70
  joint_push_share: 0.475
  circling: false
  behaviour: 'over 20 noisy trials: joint-push share 0.48, a circle in 0 of them;
    first trial: box moved in 44 of 66 steps, 25 (57%) with both pushing; A pushed
    in 25 steps, B in 44; left the box and came back: A 0, B 0 times; circled away
    while the partner pushed: never'
- name: run-3
  seed: 3
  elite_team_fitness:
  - 5667.102755633096
  - 12199.888999484294
  - 14622.424299547154
  - 11172.217028289779
  - 10198.420072890158
  - 15135.93083505949
  - 13809.3406557347
  first_generation_14000: 25
  joint_push_share: 0.8188
  circling: false
  behaviour: 'over 20 noisy trials: joint-push share 0.82, a circle in 0 of them;
    first trial: box moved in 27 of 66 steps, 23 (85%) with both pushing; A pushed
    in 27 steps, B in 23; left the box and came back: A 4, B 3 times; circled away
    while the partner pushed: never'
- name: run-4
  seed: 4
  elite_team_fitness:
  - 3629.37951826876
  - 14701.331315047582
  - 12613.540563243532
  - 12243.567400255732
  - 9272.10736292967
  - 10698.522759888252
  - 11508.823357101315
  first_generation_14000: 19
  joint_push_share: 0.8287
  circling: false
  behaviour: 'over 20 noisy trials: joint-push share 0.83, a circle in 0 of them;
    first trial: box moved in 15 of 54 steps, 3 (20%) with both pushing; A pushed
    in 15 steps, B in 3; left the box and came back: A 0, B 0 times; circled away
    while the partner pushed: never'
- name: run-5
  seed: 5
  elite_team_fitness:
  - 16.484991867949333
  - 10992.882837799441
  - 13824.794192277928
  - 7179.620142954004
  - 12199.314978328162
  - 9527.058885062414
  - 12452.640645218318
  first_generation_14000: 30
  joint_push_share: 0.5501
  circling: false
  behaviour: 'over 20 noisy trials: joint-push share 0.55, a circle in 0 of them;
    first trial: box moved in 19 of 71 steps, 0 (0%) with both pushing; A pushed in
    19 steps, B in 0; left the box and came back: A 0, B 0 times; circled away while
    the partner pushed: never'
average:
- 3286.5638610874557
- 12804.229449533126
- 12645.482748779415
- 11054.7056209925
- 11562.965544906558
- 12124.654986487903
- 11569.554204116333
runs_ge_14000: 0
runs_total: 5
average_first_generation_14000: 509
joint_push_share: 0.6422
teams_circling: 0
teams: 5
trials: 13769220
wall_time_s: 47.0

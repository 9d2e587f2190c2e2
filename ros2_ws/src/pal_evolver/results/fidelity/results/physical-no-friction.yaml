cell: physical-no-friction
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
  - 127.55395745232283
  - 4988.636409660405
  - 7896.347927806911
  - 5501.775304283476
  - 6759.019427009678
  - 2421.4633862118367
  - 5504.720484779534
  first_generation_14000: null
  joint_push_share: 0.4505
  circling: false
  behaviour: 'over 20 noisy trials: joint-push share 0.45, a circle in 1 of them;
    first trial: box moved in 48 of 161 steps, 0 (0%) with both pushing; A pushed
    in 54 steps, B in 0; left the box and came back: A 2, B 0 times; circled away
    while the partner pushed: never'
- name: run-2
  seed: 2
  elite_team_fitness:
  - 47.70089221389254
  - 660.8850455073023
  - 1127.5719707958976
  - 3092.69302447235
  - 2251.8520622900064
  - 5324.579815152923
  - 520.9168831568081
  first_generation_14000: null
  joint_push_share: 0.0804
  circling: false
  behaviour: 'over 20 noisy trials: joint-push share 0.08, a circle in 3 of them;
    first trial: box moved in 20 of 68 steps, 5 (25%) with both pushing; A pushed
    in 7 steps, B in 18; left the box and came back: A 2, B 2 times; circled away
    while the partner pushed: never'
- name: run-3
  seed: 3
  elite_team_fitness:
  - 32.32688521621039
  - 3615.898751118799
  - 4400.522567182369
  - 2901.0835763804307
  - 6035.56901762922
  - 2431.106214383175
  - 3645.791688387241
  first_generation_14000: null
  joint_push_share: 0.2453
  circling: true
  behaviour: 'over 20 noisy trials: joint-push share 0.25, a circle in 13 of them;
    first trial: box moved in 94 of 177 steps, 60 (64%) with both pushing; A pushed
    in 93 steps, B in 61; left the box and came back: A 1, B 0 times; circled away
    while the partner pushed: never'
- name: run-4
  seed: 4
  elite_team_fitness:
  - 836.0174433050333
  - 4174.059156174498
  - 1392.4840329842293
  - 4439.781071383921
  - 4150.631062785462
  - 5066.615954514873
  - 6606.84944937549
  first_generation_14000: null
  joint_push_share: 0.6421
  circling: false
  behaviour: 'over 20 noisy trials: joint-push share 0.64, a circle in 0 of them;
    first trial: box moved in 32 of 63 steps, 29 (91%) with both pushing; A pushed
    in 29 steps, B in 32; left the box and came back: A 7, B 7 times; circled away
    while the partner pushed: never'
- name: run-5
  seed: 5
  elite_team_fitness:
  - 177.53053380831156
  - 2414.513227549522
  - 5301.011297699876
  - 5013.464874986729
  - 4837.122321654055
  - 4056.3159402302153
  - 3257.110649802554
  first_generation_14000: null
  joint_push_share: 0.2016
  circling: false
  behaviour: 'over 20 noisy trials: joint-push share 0.20, a circle in 3 of them;
    first trial: box moved in 51 of 104 steps, 3 (6%) with both pushing; A pushed
    in 51 steps, B in 3; left the box and came back: A 0, B 0 times; circled away
    while the partner pushed: never'
average:
- 244.22594239915412
- 3170.798518002105
- 4023.5875592938564
- 4189.759570301381
- 4806.8387782736845
- 3860.016262098605
- 3907.0778311003255
runs_ge_14000: 0
runs_total: 5
average_first_generation_14000: null
joint_push_share: 0.2864
teams_circling: 1
teams: 5
trials: 13769220
wall_time_s: 91.1

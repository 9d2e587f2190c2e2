cell: oblique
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
    contact_turn: 0.0
    face_friction: 0.0
    pusher_pace: free
    box_load: 0.0
    execution_noise: 0.0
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
  - 351.68398186099455
  - 4567.20696887446
  - 4629.267253748385
  - 15558.720507758355
  - 15625.0
  - 15625.0
  - 15625.0
  first_generation_14000: 454
  joint_push_share: 0.8
  circling: false
  behaviour: 'box moved in 20 of 70 steps, 16 (80%) with both pushing; A pushed in
    19 steps, B in 17; left the box and came back: A 2, B 3 times; circled away while
    the partner pushed: never'
- name: run-2
  seed: 2
  elite_team_fitness:
  - 221.31798669340725
  - 3725.5212709250077
  - 9892.010760406329
  - 9892.010760406329
  - 9892.010760406329
  - 12778.991408710428
  - 13116.840848961358
  first_generation_14000: 1490
  joint_push_share: 0.3256
  circling: false
  behaviour: 'box moved in 43 of 81 steps, 14 (33%) with both pushing; A pushed in
    34 steps, B in 23; left the box and came back: A 5, B 2 times; circled away while
    the partner pushed: never'
- name: run-3
  seed: 3
  elite_team_fitness:
  - 1340.810690606225
  - 14995.659032553534
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  first_generation_14000: 30
  joint_push_share: 0.6538
  circling: false
  behaviour: 'box moved in 26 of 59 steps, 17 (65%) with both pushing; A pushed in
    21 steps, B in 22; left the box and came back: A 0, B 1 times; circled away while
    the partner pushed: never'
- name: run-4
  seed: 4
  elite_team_fitness:
  - 1147.1997400842713
  - 9117.605990251719
  - 12981.74486777761
  - 13478.04506730473
  - 15274.551927833267
  - 13181.159215511929
  - 15467.488193314048
  first_generation_14000: 590
  joint_push_share: 0.4
  circling: false
  behaviour: 'box moved in 35 of 61 steps, 14 (40%) with both pushing; A pushed in
    20 steps, B in 29; left the box and came back: A 4, B 4 times; circled away while
    the partner pushed: never'
- name: run-5
  seed: 5
  elite_team_fitness:
  - 478.54982370897085
  - 14655.369878848433
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  first_generation_14000: 50
  joint_push_share: 0.5862
  circling: false
  behaviour: 'box moved in 29 of 137 steps, 17 (59%) with both pushing; A pushed in
    18 steps, B in 28; left the box and came back: A 2, B 1 times; circled away while
    the partner pushed: never'
average:
- 707.9124445907738
- 9412.272628290631
- 11750.604576386464
- 14035.755267093884
- 14408.312537647918
- 14567.03012484447
- 15091.86580845508
runs_ge_14000: 4
runs_total: 5
average_first_generation_14000: 471
joint_push_share: 0.5098
teams_circling: 0
teams: 5
trials: 13269120
wall_time_s: 34.2

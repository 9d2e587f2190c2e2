cell: physical-no-noise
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
    box_load: 0.5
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
  - 7498.97705186079
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  first_generation_14000: 3
  joint_push_share: 0.8
  circling: false
  behaviour: 'box moved in 35 of 55 steps, 28 (80%) with both pushing; A pushed in
    29 steps, B in 34; left the box and came back: A 2, B 2 times; circled away while
    the partner pushed: never'
- name: run-2
  seed: 2
  elite_team_fitness:
  - 3574.3036083574334
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  first_generation_14000: 10
  joint_push_share: 0.8667
  circling: false
  behaviour: 'box moved in 30 of 78 steps, 26 (87%) with both pushing; A pushed in
    26 steps, B in 30; left the box and came back: A 5, B 5 times; circled away while
    the partner pushed: never'
- name: run-3
  seed: 3
  elite_team_fitness:
  - 6035.37273417983
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  first_generation_14000: 14
  joint_push_share: 0.8065
  circling: false
  behaviour: 'box moved in 31 of 62 steps, 25 (81%) with both pushing; A pushed in
    26 steps, B in 30; left the box and came back: A 11, B 10 times; circled away
    while the partner pushed: never'
- name: run-4
  seed: 4
  elite_team_fitness:
  - 11599.325179697338
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  first_generation_14000: 9
  joint_push_share: 0.931
  circling: false
  behaviour: 'box moved in 29 of 50 steps, 27 (93%) with both pushing; A pushed in
    29 steps, B in 27; left the box and came back: A 0, B 0 times; circled away while
    the partner pushed: never'
- name: run-5
  seed: 5
  elite_team_fitness:
  - 9057.652623801487
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  first_generation_14000: 4
  joint_push_share: 0.3514
  circling: false
  behaviour: 'box moved in 74 of 107 steps, 26 (35%) with both pushing; A pushed in
    26 steps, B in 86; left the box and came back: A 0, B 0 times; circled away while
    the partner pushed: never'
average:
- 7553.1262395793765
- 15625.0
- 15625.0
- 15625.0
- 15625.0
- 15625.0
- 15625.0
runs_ge_14000: 5
runs_total: 5
average_first_generation_14000: 10
joint_push_share: 0.6633
teams_circling: 0
teams: 5
trials: 13269120
wall_time_s: 49.1

cell: paper-friction
note: what dry friction of a robot's front on cardboard would add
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
  - 396.5542559734913
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  first_generation_14000: 12
  joint_push_share: 0.7857
  circling: false
  behaviour: 'box moved in 28 of 44 steps, 22 (79%) with both pushing; A pushed in
    22 steps, B in 28; left the box and came back: A 1, B 1 times; circled away while
    the partner pushed: never'
- name: run-2
  seed: 2
  elite_team_fitness:
  - 4362.39665232132
  - 15625.0
  - 15306.827361683172
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  first_generation_14000: 20
  joint_push_share: 0.6286
  circling: false
  behaviour: 'box moved in 35 of 63 steps, 22 (63%) with both pushing; A pushed in
    35 steps, B in 22; left the box and came back: A 0, B 0 times; circled away while
    the partner pushed: never'
- name: run-3
  seed: 3
  elite_team_fitness:
  - 3413.181212150935
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  first_generation_14000: 31
  joint_push_share: 0.8
  circling: false
  behaviour: 'box moved in 30 of 70 steps, 24 (80%) with both pushing; A pushed in
    24 steps, B in 30; left the box and came back: A 1, B 1 times; circled away while
    the partner pushed: never'
- name: run-4
  seed: 4
  elite_team_fitness:
  - 2936.3862746834466
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  first_generation_14000: 20
  joint_push_share: 0.8462
  circling: false
  behaviour: 'box moved in 26 of 43 steps, 22 (85%) with both pushing; A pushed in
    22 steps, B in 26; left the box and came back: A 0, B 0 times; circled away while
    the partner pushed: never'
- name: run-5
  seed: 5
  elite_team_fitness:
  - 1416.7295268811345
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  first_generation_14000: 20
  joint_push_share: 0.6667
  circling: false
  behaviour: 'box moved in 33 of 90 steps, 22 (67%) with both pushing; A pushed in
    30 steps, B in 25; left the box and came back: A 0, B 1 times; circled away while
    the partner pushed: never'
average:
- 2505.0495844020656
- 15625.0
- 15561.365472336634
- 15625.0
- 15625.0
- 15625.0
- 15625.0
runs_ge_14000: 5
runs_total: 5
average_first_generation_14000: 22
joint_push_share: 0.7368
teams_circling: 0
teams: 5
trials: 13269120
wall_time_s: 41.3

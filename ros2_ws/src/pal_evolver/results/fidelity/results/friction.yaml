cell: friction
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
    face_friction: 0.4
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
  - 966.819315285213
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  first_generation_14000: 10
  joint_push_share: 0.5135
  circling: false
  behaviour: 'box moved in 37 of 60 steps, 19 (51%) with both pushing; A pushed in
    31 steps, B in 25; left the box and came back: A 2, B 3 times; circled away while
    the partner pushed: never'
- name: run-2
  seed: 2
  elite_team_fitness:
  - 966.0231573914175
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  first_generation_14000: 22
  joint_push_share: 0.625
  circling: false
  behaviour: 'box moved in 32 of 65 steps, 20 (62%) with both pushing; A pushed in
    27 steps, B in 25; left the box and came back: A 1, B 0 times; circled away while
    the partner pushed: never'
- name: run-3
  seed: 3
  elite_team_fitness:
  - 2036.945940991192
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  first_generation_14000: 20
  joint_push_share: 0.8
  circling: false
  behaviour: 'box moved in 20 of 40 steps, 16 (80%) with both pushing; A pushed in
    16 steps, B in 20; left the box and came back: A 1, B 1 times; circled away while
    the partner pushed: never'
- name: run-4
  seed: 4
  elite_team_fitness:
  - 1221.9146335445214
  - 15374.982887372802
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  first_generation_14000: 20
  joint_push_share: 0.9412
  circling: false
  behaviour: 'box moved in 17 of 47 steps, 16 (94%) with both pushing; A pushed in
    16 steps, B in 17; left the box and came back: A 2, B 3 times; circled away while
    the partner pushed: never'
- name: run-5
  seed: 5
  elite_team_fitness:
  - 2670.626646585699
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  first_generation_14000: 12
  joint_push_share: 0.4667
  circling: false
  behaviour: 'box moved in 30 of 114 steps, 14 (47%) with both pushing; A pushed in
    21 steps, B in 23; left the box and came back: A 0, B 1 times; circled away while
    the partner pushed: never'
average:
- 1572.4659387596084
- 15574.996577474561
- 15625.0
- 15625.0
- 15625.0
- 15625.0
- 15625.0
runs_ge_14000: 5
runs_total: 5
average_first_generation_14000: 20
joint_push_share: 0.625
teams_circling: 0
teams: 5
trials: 13269120
wall_time_s: 35.9

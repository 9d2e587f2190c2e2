cell: held-pace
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
    pusher_pace: held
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
  - 1036.4598897493604
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  first_generation_14000: 35
  joint_push_share: 0.8182
  circling: false
  behaviour: 'box moved in 22 of 47 steps, 18 (82%) with both pushing; A pushed in
    18 steps, B in 22; left the box and came back: A 2, B 2 times; circled away while
    the partner pushed: never'
- name: run-2
  seed: 2
  elite_team_fitness:
  - 449.0118102360006
  - 7062.225144075762
  - 12595.903537115653
  - 15622.529078331134
  - 15625.0
  - 15625.0
  - 15625.0
  first_generation_14000: 82
  joint_push_share: 0.3673
  circling: true
  behaviour: 'box moved in 49 of 72 steps, 18 (37%) with both pushing; A pushed in
    49 steps, B in 18; left the box and came back: A 2, B 3 times; circled away while
    the partner pushed: B (steps 31-57, turned +298 deg, 68 units out)'
- name: run-3
  seed: 3
  elite_team_fitness:
  - 1250.9739658280043
  - 15360.189781617546
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  first_generation_14000: 40
  joint_push_share: 0.375
  circling: true
  behaviour: 'box moved in 48 of 110 steps, 18 (38%) with both pushing; A pushed in
    33 steps, B in 33; left the box and came back: A 2, B 2 times; circled away while
    the partner pushed: A (steps 58-80, turned -353 deg, 50 units out)'
- name: run-4
  seed: 4
  elite_team_fitness:
  - 838.5497825125193
  - 13163.369790531835
  - 13456.248054917573
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  first_generation_14000: 39
  joint_push_share: 0.6452
  circling: false
  behaviour: 'box moved in 31 of 64 steps, 20 (65%) with both pushing; A pushed in
    26 steps, B in 25; left the box and came back: A 1, B 1 times; circled away while
    the partner pushed: never'
- name: run-5
  seed: 5
  elite_team_fitness:
  - 1097.7996189155538
  - 11185.914508132812
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  first_generation_14000: 100
  joint_push_share: 0.4667
  circling: false
  behaviour: 'box moved in 45 of 93 steps, 21 (47%) with both pushing; A pushed in
    21 steps, B in 45; left the box and came back: A 0, B 1 times; circled away while
    the partner pushed: never'
average:
- 934.5590134482878
- 12479.33984487159
- 14585.430318406643
- 15624.505815666227
- 15625.0
- 15625.0
- 15625.0
runs_ge_14000: 5
runs_total: 5
average_first_generation_14000: 110
joint_push_share: 0.4872
teams_circling: 2
teams: 5
trials: 13269120
wall_time_s: 35.8

cell: contact-turn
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
    contact_turn: 10.0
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
  - 674.3551336373926
  - 15603.477082005962
  - 15603.477082005962
  - 15534.055421998257
  - 15625.0
  - 15625.0
  - 15415.57892580834
  first_generation_14000: 30
  joint_push_share: 0.5238
  circling: true
  behaviour: 'box moved in 42 of 67 steps, 22 (52%) with both pushing; A pushed in
    41 steps, B in 23; left the box and came back: A 2, B 2 times; circled away while
    the partner pushed: B (steps 18-45, turned +410 deg, 36 units out)'
- name: run-2
  seed: 2
  elite_team_fitness:
  - 1232.4424105473158
  - 14257.130381410596
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  first_generation_14000: 50
  joint_push_share: 0.2532
  circling: true
  behaviour: 'box moved in 79 of 123 steps, 20 (25%) with both pushing; A pushed in
    79 steps, B in 20; left the box and came back: A 5, B 5 times; circled away while
    the partner pushed: B (steps 58-101, turned +371 deg, 64 units out)'
- name: run-3
  seed: 3
  elite_team_fitness:
  - 6227.346634967127
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  first_generation_14000: 20
  joint_push_share: 0.5405
  circling: true
  behaviour: 'box moved in 37 of 86 steps, 20 (54%) with both pushing; A pushed in
    26 steps, B in 31; left the box and came back: A 3, B 3 times; circled away while
    the partner pushed: A (steps 43-58, turned -331 deg, 23 units out)'
- name: run-4
  seed: 4
  elite_team_fitness:
  - 2086.157685128721
  - 15625.0
  - 15625.0
  - 15624.044165817317
  - 15625.0
  - 15625.0
  - 15528.867023454428
  first_generation_14000: 30
  joint_push_share: 0.7692
  circling: false
  behaviour: 'box moved in 26 of 51 steps, 20 (77%) with both pushing; A pushed in
    21 steps, B in 25; left the box and came back: A 2, B 3 times; circled away while
    the partner pushed: never'
- name: run-5
  seed: 5
  elite_team_fitness:
  - 952.2657735430766
  - 15554.04820533603
  - 15625.0
  - 15625.0
  - 15625.0
  - 15278.712754420472
  - 15625.0
  first_generation_14000: 25
  joint_push_share: 0.5429
  circling: false
  behaviour: 'box moved in 35 of 85 steps, 19 (54%) with both pushing; A pushed in
    30 steps, B in 24; left the box and came back: A 3, B 4 times; circled away while
    the partner pushed: never'
average:
- 2234.5135275647267
- 15332.931133750517
- 15620.695416401193
- 15606.619917563115
- 15625.0
- 15555.742550884093
- 15563.889189852553
runs_ge_14000: 5
runs_total: 5
average_first_generation_14000: 40
joint_push_share: 0.4612
teams_circling: 3
teams: 5
trials: 13269120
wall_time_s: 37.6

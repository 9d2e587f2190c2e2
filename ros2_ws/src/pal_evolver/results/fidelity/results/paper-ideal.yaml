cell: paper-ideal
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
    pusher_pace: held
    box_load: 0.5
    execution_noise: 0.0
  gait_tables:
    a:
      name: ideal
      sha256: 27b9062fd1ea1602e8911aa3ba7684802dbf514a71c2e927d86a5b6f27114bbe
    b:
      name: ideal
      sha256: 27b9062fd1ea1602e8911aa3ba7684802dbf514a71c2e927d86a5b6f27114bbe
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
  - 465.3670819960055
  - 2464.534683183234
  - 15625.0
  - 15625.0
  - 15551.363800688687
  - 15625.0
  - 15625.0
  first_generation_14000: 103
  joint_push_share: 0.7714
  circling: false
  behaviour: 'box moved in 70 of 106 steps, 54 (77%) with both pushing; A pushed in
    69 steps, B in 55; left the box and came back: A 0, B 0 times; circled away while
    the partner pushed: never'
- name: run-2
  seed: 2
  elite_team_fitness:
  - 740.1701070812436
  - 10992.76274900415
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  first_generation_14000: 53
  joint_push_share: 0.9298
  circling: false
  behaviour: 'box moved in 57 of 93 steps, 53 (93%) with both pushing; A pushed in
    55 steps, B in 55; left the box and came back: A 0, B 0 times; circled away while
    the partner pushed: never'
- name: run-3
  seed: 3
  elite_team_fitness:
  - 665.3728888121311
  - 5926.943941913235
  - 15532.674421189238
  - 15578.087943100936
  - 15555.535051323452
  - 15593.427936352946
  - 15625.0
  first_generation_14000: 114
  joint_push_share: 0.9818
  circling: false
  behaviour: 'box moved in 55 of 91 steps, 54 (98%) with both pushing; A pushed in
    54 steps, B in 55; left the box and came back: A 0, B 0 times; circled away while
    the partner pushed: never'
- name: run-4
  seed: 4
  elite_team_fitness:
  - 266.3841429844842
  - 5459.405970621288
  - 15207.976526710692
  - 15625.0
  - 14892.387826668284
  - 15117.594481979415
  - 15625.0
  first_generation_14000: 109
  joint_push_share: 0.8387
  circling: false
  behaviour: 'box moved in 62 of 112 steps, 52 (84%) with both pushing; A pushed in
    55 steps, B in 59; left the box and came back: A 2, B 1 times; circled away while
    the partner pushed: never'
- name: run-5
  seed: 5
  elite_team_fitness:
  - 150.99519594510895
  - 14895.449692545746
  - 15625.0
  - 15625.0
  - 15625.0
  - 15523.884141861974
  - 15157.288611988153
  first_generation_14000: 49
  joint_push_share: 0.9298
  circling: false
  behaviour: 'box moved in 57 of 105 steps, 53 (93%) with both pushing; A pushed in
    53 steps, B in 57; left the box and came back: A 0, B 0 times; circled away while
    the partner pushed: never'
average:
- 457.65788336379467
- 7947.81940745353
- 15523.130189579988
- 15615.617588620187
- 15449.857335736084
- 15496.981312038868
- 15531.457722397632
runs_ge_14000: 5
runs_total: 5
average_first_generation_14000: 110
joint_push_share: 0.8837
teams_circling: 0
teams: 5
trials: 13269120
wall_time_s: 49.5

cell: physical-ideal
note: every option, ideal table (no spread, so no noise)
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
    execution_noise: 1.0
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
  - 1770.6082717052443
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  first_generation_14000: 10
  joint_push_share: 0.9796
  circling: false
  behaviour: 'box moved in 49 of 130 steps, 48 (98%) with both pushing; A pushed in
    48 steps, B in 49; left the box and came back: A 9, B 9 times; circled away while
    the partner pushed: never'
- name: run-2
  seed: 2
  elite_team_fitness:
  - 7878.97241754204
  - 15462.424084714828
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  first_generation_14000: 13
  joint_push_share: 0.8519
  circling: false
  behaviour: 'box moved in 54 of 101 steps, 46 (85%) with both pushing; A pushed in
    49 steps, B in 51; left the box and came back: A 5, B 5 times; circled away while
    the partner pushed: never'
- name: run-3
  seed: 3
  elite_team_fitness:
  - 3986.814972894987
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  first_generation_14000: 7
  joint_push_share: 1.0
  circling: false
  behaviour: 'box moved in 49 of 85 steps, 49 (100%) with both pushing; A pushed in
    49 steps, B in 49; left the box and came back: A 0, B 0 times; circled away while
    the partner pushed: never'
- name: run-4
  seed: 4
  elite_team_fitness:
  - 6229.869053285779
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  first_generation_14000: 10
  joint_push_share: 1.0
  circling: false
  behaviour: 'box moved in 47 of 93 steps, 47 (100%) with both pushing; A pushed in
    47 steps, B in 47; left the box and came back: A 9, B 9 times; circled away while
    the partner pushed: never'
- name: run-5
  seed: 5
  elite_team_fitness:
  - 1821.8108959053966
  - 15181.857745506171
  - 15625.0
  - 15543.729303592194
  - 15625.0
  - 15625.0
  - 15625.0
  first_generation_14000: 7
  joint_push_share: 0.8382
  circling: false
  behaviour: 'box moved in 68 of 105 steps, 57 (84%) with both pushing; A pushed in
    57 steps, B in 68; left the box and came back: A 0, B 0 times; circled away while
    the partner pushed: never'
average:
- 4337.6151222666895
- 15503.856366044201
- 15625.0
- 15608.745860718438
- 15625.0
- 15625.0
- 15625.0
runs_ge_14000: 5
runs_total: 5
average_first_generation_14000: 13
joint_push_share: 0.9251
teams_circling: 0
teams: 5
trials: 13269120
wall_time_s: 65.8

cell: classic-ideal
note: the model before the options (arena classic, ideal table)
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
    pusher_pace: free
    box_load: 0.0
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
  - 522.0240367121968
  - 7339.457758956424
  - 15204.234151770115
  - 15356.297151209621
  - 15625.0
  - 15625.0
  - 15625.0
  first_generation_14000: 100
  joint_push_share: 0.7609
  circling: false
  behaviour: 'box moved in 46 of 96 steps, 35 (76%) with both pushing; A pushed in
    42 steps, B in 39; left the box and came back: A 3, B 0 times; circled away while
    the partner pushed: never'
- name: run-2
  seed: 2
  elite_team_fitness:
  - 817.5876249238572
  - 7643.475277203825
  - 15145.189722454323
  - 15625.0
  - 15145.189722454323
  - 15625.0
  - 15315.606491826846
  first_generation_14000: 47
  joint_push_share: 0.6607
  circling: true
  behaviour: 'box moved in 56 of 100 steps, 37 (66%) with both pushing; A pushed in
    37 steps, B in 56; left the box and came back: A 2, B 2 times; circled away while
    the partner pushed: A (steps 73-98, turned +449 deg, 25 units out)'
- name: run-3
  seed: 3
  elite_team_fitness:
  - 2340.6232195156026
  - 15625.0
  - 15625.0
  - 15579.162775799556
  - 15046.412967185803
  - 15625.0
  - 15307.806300205293
  first_generation_14000: 30
  joint_push_share: 0.8974
  circling: false
  behaviour: 'box moved in 39 of 86 steps, 35 (90%) with both pushing; A pushed in
    39 steps, B in 35; left the box and came back: A 3, B 3 times; circled away while
    the partner pushed: never'
- name: run-4
  seed: 4
  elite_team_fitness:
  - 349.9398899783252
  - 10650.53913888942
  - 13444.464492855028
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  first_generation_14000: 123
  joint_push_share: 0.5362
  circling: true
  behaviour: 'box moved in 69 of 107 steps, 37 (54%) with both pushing; A pushed in
    63 steps, B in 43; left the box and came back: A 0, B 2 times; circled away while
    the partner pushed: B (steps 43-66, turned +343 deg, 32 units out)'
- name: run-5
  seed: 5
  elite_team_fitness:
  - 401.52994742502557
  - 15359.825694235713
  - 15549.625731328817
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  first_generation_14000: 34
  joint_push_share: 0.6863
  circling: true
  behaviour: 'box moved in 51 of 130 steps, 35 (69%) with both pushing; A pushed in
    43 steps, B in 43; left the box and came back: A 5, B 3 times; circled away while
    the partner pushed: A (steps 68-81, turned -351 deg, 15 units out)'
average:
- 886.3409437110015
- 11323.659573857076
- 14993.702819681657
- 15562.091985401834
- 15413.320537928026
- 15625.0
- 15499.68255840643
runs_ge_14000: 5
runs_total: 5
average_first_generation_14000: 130
joint_push_share: 0.6858
teams_circling: 3
teams: 5
trials: 13269120
wall_time_s: 48.6

cell: box-load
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
    pusher_pace: free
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
  - 772.0505934832428
  - 6609.844500971596
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  first_generation_14000: 70
  joint_push_share: 0.7188
  circling: false
  behaviour: 'box moved in 32 of 67 steps, 23 (72%) with both pushing; A pushed in
    27 steps, B in 28; left the box and came back: A 0, B 1 times; circled away while
    the partner pushed: never'
- name: run-2
  seed: 2
  elite_team_fitness:
  - 452.2277509549288
  - 10726.646577796211
  - 15625.0
  - 15487.860640223364
  - 15625.0
  - 15625.0
  - 15625.0
  first_generation_14000: 70
  joint_push_share: 0.8621
  circling: false
  behaviour: 'box moved in 29 of 74 steps, 25 (86%) with both pushing; A pushed in
    25 steps, B in 29; left the box and came back: A 1, B 2 times; circled away while
    the partner pushed: never'
- name: run-3
  seed: 3
  elite_team_fitness:
  - 494.5656848642011
  - 7701.024332976239
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  first_generation_14000: 56
  joint_push_share: 0.6757
  circling: false
  behaviour: 'box moved in 37 of 82 steps, 25 (68%) with both pushing; A pushed in
    28 steps, B in 34; left the box and came back: A 1, B 2 times; circled away while
    the partner pushed: never'
- name: run-4
  seed: 4
  elite_team_fitness:
  - 504.12076150430465
  - 14003.995344083953
  - 15625.0
  - 15625.0
  - 14989.317243249321
  - 15625.0
  - 12411.838240827265
  first_generation_14000: 40
  joint_push_share: 0.7879
  circling: false
  behaviour: 'box moved in 33 of 51 steps, 26 (79%) with both pushing; A pushed in
    28 steps, B in 31; left the box and came back: A 2, B 2 times; circled away while
    the partner pushed: never'
- name: run-5
  seed: 5
  elite_team_fitness:
  - 217.6510779913915
  - 6232.883546807751
  - 14831.47818752237
  - 15500.031022947269
  - 15445.287379090601
  - 15476.455652690298
  - 15625.0
  first_generation_14000: 120
  joint_push_share: 0.8378
  circling: false
  behaviour: 'box moved in 37 of 113 steps, 31 (84%) with both pushing; A pushed in
    36 steps, B in 32; left the box and came back: A 3, B 3 times; circled away while
    the partner pushed: never'
average:
- 488.12317375961374
- 9054.878860527151
- 15466.295637504474
- 15572.578332634128
- 15461.920924467984
- 15595.29113053806
- 14982.367648165451
runs_ge_14000: 4
runs_total: 5
average_first_generation_14000: 89
joint_push_share: 0.7738
teams_circling: 0
teams: 5
trials: 13269120
wall_time_s: 50.8

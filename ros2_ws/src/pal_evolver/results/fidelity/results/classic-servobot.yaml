cell: classic-servobot
note: the lab's measured table alone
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
  - 868.6635579820435
  - 4828.42183938487
  - 6333.277926212876
  - 14360.290522839665
  - 12836.533621796832
  - 15441.911590626127
  - 13383.056916242433
  first_generation_14000: 451
  joint_push_share: 0.2581
  circling: false
  behaviour: 'box moved in 62 of 137 steps, 16 (26%) with both pushing; A pushed in
    33 steps, B in 45; left the box and came back: A 3, B 7 times; circled away while
    the partner pushed: never'
- name: run-2
  seed: 2
  elite_team_fitness:
  - 432.6922797362911
  - 14070.36393209451
  - 15625.0
  - 14487.246089841
  - 15625.0
  - 15625.0
  - 15625.0
  first_generation_14000: 39
  joint_push_share: 0.4444
  circling: false
  behaviour: 'box moved in 36 of 86 steps, 16 (44%) with both pushing; A pushed in
    29 steps, B in 23; left the box and came back: A 2, B 1 times; circled away while
    the partner pushed: never'
- name: run-3
  seed: 3
  elite_team_fitness:
  - 320.57138625372545
  - 1764.9258619718314
  - 14149.194176414461
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  first_generation_14000: 180
  joint_push_share: 0.5758
  circling: false
  behaviour: 'box moved in 33 of 81 steps, 19 (58%) with both pushing; A pushed in
    30 steps, B in 22; left the box and came back: A 1, B 4 times; circled away while
    the partner pushed: never'
- name: run-4
  seed: 4
  elite_team_fitness:
  - 837.493351592156
  - 5148.758294236155
  - 13447.437625544613
  - 15221.713530637444
  - 15237.767524426981
  - 15625.0
  - 15547.840551548148
  first_generation_14000: 273
  joint_push_share: 0.5143
  circling: false
  behaviour: 'box moved in 35 of 86 steps, 18 (51%) with both pushing; A pushed in
    25 steps, B in 28; left the box and came back: A 3, B 3 times; circled away while
    the partner pushed: never'
- name: run-5
  seed: 5
  elite_team_fitness:
  - 912.8370048199433
  - 2692.684537050464
  - 15161.293257510832
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  first_generation_14000: 180
  joint_push_share: 0.6111
  circling: false
  behaviour: 'box moved in 36 of 71 steps, 22 (61%) with both pushing; A pushed in
    31 steps, B in 27; left the box and came back: A 1, B 0 times; circled away while
    the partner pushed: never'
average:
- 674.4515160768318
- 5701.030892947566
- 12943.240597136555
- 15063.85002866362
- 14989.860229244761
- 15588.382318125226
- 15161.179493558117
runs_ge_14000: 4
runs_total: 5
average_first_generation_14000: 229
joint_push_share: 0.4505
teams_circling: 0
teams: 5
trials: 13269120
wall_time_s: 37.8

cell: physical
note: every option at its physical value, measured table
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
  - 1078.0166254408127
  - 7713.553644462624
  - 9703.616985145174
  - 4153.89558608637
  - 10301.178485547456
  - 3961.000008768095
  - 10712.029290201963
  first_generation_14000: 1070
  joint_push_share: 0.374
  circling: false
  behaviour: 'over 20 noisy trials: joint-push share 0.37, a circle in 0 of them;
    first trial: box moved in 44 of 77 steps, 7 (16%) with both pushing; A pushed
    in 38 steps, B in 13; left the box and came back: A 1, B 0 times; circled away
    while the partner pushed: never'
- name: run-2
  seed: 2
  elite_team_fitness:
  - 877.7118718972919
  - 14497.079038228278
  - 12481.96106221143
  - 13407.832555126579
  - 12083.65682045514
  - 13023.243664476206
  - 12942.336171515442
  first_generation_14000: 41
  joint_push_share: 0.5065
  circling: false
  behaviour: 'over 20 noisy trials: joint-push share 0.51, a circle in 0 of them;
    first trial: box moved in 47 of 64 steps, 28 (60%) with both pushing; A pushed
    in 28 steps, B in 47; left the box and came back: A 0, B 0 times; circled away
    while the partner pushed: never'
- name: run-3
  seed: 3
  elite_team_fitness:
  - 2666.007704418004
  - 8499.610834699895
  - 11203.876443736555
  - 9207.0512324771
  - 13834.823938933216
  - 12261.40008766839
  - 12065.347145341362
  first_generation_14000: 109
  joint_push_share: 0.8876
  circling: false
  behaviour: 'over 20 noisy trials: joint-push share 0.89, a circle in 0 of them;
    first trial: box moved in 25 of 55 steps, 24 (96%) with both pushing; A pushed
    in 24 steps, B in 25; left the box and came back: A 10, B 10 times; circled away
    while the partner pushed: never'
- name: run-4
  seed: 4
  elite_team_fitness:
  - 66.49190893716232
  - 13254.291421680802
  - 13947.42545630676
  - 11783.812645954575
  - 11498.640485920385
  - 13653.329289402984
  - 14648.055066502066
  first_generation_14000: 49
  joint_push_share: 0.4667
  circling: true
  behaviour: 'over 20 noisy trials: joint-push share 0.47, a circle in 20 of them;
    first trial: box moved in 53 of 74 steps, 26 (49%) with both pushing; A pushed
    in 30 steps, B in 49; left the box and came back: A 1, B 0 times; circled away
    while the partner pushed: A (steps 34-55, turned -335 deg, 49 units out)'
- name: run-5
  seed: 5
  elite_team_fitness:
  - 927.1705678208652
  - 8817.152210852015
  - 10174.138277319373
  - 8563.172696046324
  - 7680.173789491302
  - 5812.213128906671
  - 11585.98013752046
  first_generation_14000: null
  joint_push_share: 0.4568
  circling: false
  behaviour: 'over 20 noisy trials: joint-push share 0.46, a circle in 0 of them;
    first trial: box moved in 53 of 71 steps, 29 (55%) with both pushing; A pushed
    in 53 steps, B in 29; left the box and came back: A 0, B 0 times; circled away
    while the partner pushed: never'
average:
- 1123.0797357028273
- 10556.337429984724
- 11502.203644943856
- 9423.15294313819
- 11079.6947040695
- 9742.23723584447
- 12390.749562216259
runs_ge_14000: 1
runs_total: 5
average_first_generation_14000: null
joint_push_share: 0.4954
teams_circling: 1
teams: 5
trials: 13769220
wall_time_s: 63.7

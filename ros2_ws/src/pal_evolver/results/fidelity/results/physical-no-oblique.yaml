cell: physical-no-oblique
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
  - 1836.1570671910692
  - 12141.135633285656
  - 15196.95222476251
  - 9538.17967224515
  - 12285.62599845661
  - 14032.84778966032
  - 14160.40317108125
  first_generation_14000: 14
  joint_push_share: 0.9354
  circling: false
  behaviour: 'over 20 noisy trials: joint-push share 0.94, a circle in 0 of them;
    first trial: box moved in 29 of 48 steps, 29 (100%) with both pushing; A pushed
    in 29 steps, B in 29; left the box and came back: A 1, B 1 times; circled away
    while the partner pushed: never'
- name: run-2
  seed: 2
  elite_team_fitness:
  - 2254.198563739991
  - 7609.010956596214
  - 7027.8465159775205
  - 4191.391984848113
  - 5860.27206770233
  - 12355.42153781987
  - 5682.9039229792
  first_generation_14000: 791
  joint_push_share: 0.2982
  circling: false
  behaviour: 'over 20 noisy trials: joint-push share 0.30, a circle in 0 of them;
    first trial: box moved in 50 of 73 steps, 7 (14%) with both pushing; A pushed
    in 50 steps, B in 7; left the box and came back: A 2, B 2 times; circled away
    while the partner pushed: never'
- name: run-3
  seed: 3
  elite_team_fitness:
  - 1523.6151049169446
  - 9669.211862486176
  - 11008.44021010668
  - 8184.3941430402865
  - 11647.451882028105
  - 14188.321634011032
  - 12988.400005758222
  first_generation_14000: 245
  joint_push_share: 0.8203
  circling: false
  behaviour: 'over 20 noisy trials: joint-push share 0.82, a circle in 0 of them;
    first trial: box moved in 29 of 50 steps, 19 (66%) with both pushing; A pushed
    in 21 steps, B in 27; left the box and came back: A 2, B 1 times; circled away
    while the partner pushed: never'
- name: run-4
  seed: 4
  elite_team_fitness:
  - 793.6049434249542
  - 12496.823353040374
  - 11163.894049400431
  - 12472.544671454978
  - 11420.571645423057
  - 11272.263500158575
  - 10829.867672423174
  first_generation_14000: 44
  joint_push_share: 0.779
  circling: false
  behaviour: 'over 20 noisy trials: joint-push share 0.78, a circle in 0 of them;
    first trial: box moved in 30 of 50 steps, 29 (97%) with both pushing; A pushed
    in 29 steps, B in 30; left the box and came back: A 0, B 0 times; circled away
    while the partner pushed: never'
- name: run-5
  seed: 5
  elite_team_fitness:
  - 4392.012871398763
  - 11175.163403083938
  - 11366.173554324672
  - 11367.910033549651
  - 12678.033150277313
  - 10849.491907337098
  - 12685.527008262288
  first_generation_14000: 25
  joint_push_share: 0.7795
  circling: false
  behaviour: 'over 20 noisy trials: joint-push share 0.78, a circle in 0 of them;
    first trial: box moved in 29 of 63 steps, 20 (69%) with both pushing; A pushed
    in 20 steps, B in 29; left the box and came back: A 0, B 0 times; circled away
    while the partner pushed: never'
average:
- 2159.917710134345
- 10618.269041698473
- 11152.661310914362
- 9150.884101027634
- 10778.390948777482
- 12539.669273797379
- 11269.420356100827
runs_ge_14000: 1
runs_total: 5
average_first_generation_14000: null
joint_push_share: 0.6668
teams_circling: 0
teams: 5
trials: 13769220
wall_time_s: 56.3

cell: paper
note: 'the default arena: point robots, a loaded box, glancing walks slide, held strides,
  no face friction, the paper''s deterministic table'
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
  - 1801.1960936500782
  - 14754.658953289976
  - 15494.205448690025
  - 15319.160333196834
  - 15611.596846842634
  - 15319.160333196834
  - 15319.160333196834
  first_generation_14000: 33
  joint_push_share: 0.7222
  circling: false
  behaviour: 'box moved in 36 of 77 steps, 26 (72%) with both pushing; A pushed in
    30 steps, B in 32; left the box and came back: A 3, B 3 times; circled away while
    the partner pushed: never'
- name: run-2
  seed: 2
  elite_team_fitness:
  - 891.8271649590491
  - 14694.008940763275
  - 15463.423636154768
  - 15482.017252530177
  - 15443.999471186804
  - 15314.130716636466
  - 15293.9664007002
  first_generation_14000: 42
  joint_push_share: 0.4906
  circling: false
  behaviour: 'box moved in 53 of 87 steps, 26 (49%) with both pushing; A pushed in
    50 steps, B in 29; left the box and came back: A 2, B 2 times; circled away while
    the partner pushed: never'
- name: run-3
  seed: 3
  elite_team_fitness:
  - 332.1484169464453
  - 2684.1453408255466
  - 15155.708666934515
  - 15536.468425184608
  - 15625.0
  - 15625.0
  - 15625.0
  first_generation_14000: 190
  joint_push_share: 0.3506
  circling: false
  behaviour: 'box moved in 77 of 103 steps, 27 (35%) with both pushing; A pushed in
    53 steps, B in 51; left the box and came back: A 3, B 4 times; circled away while
    the partner pushed: never'
- name: run-4
  seed: 4
  elite_team_fitness:
  - 1383.5541914025623
  - 8046.342056542133
  - 15148.080678959886
  - 15096.569733058906
  - 15310.233166190174
  - 15625.0
  - 15625.0
  first_generation_14000: 80
  joint_push_share: 0.7714
  circling: false
  behaviour: 'box moved in 35 of 51 steps, 27 (77%) with both pushing; A pushed in
    28 steps, B in 34; left the box and came back: A 0, B 0 times; circled away while
    the partner pushed: never'
- name: run-5
  seed: 5
  elite_team_fitness:
  - 569.595789904898
  - 9523.340416979021
  - 9315.013803512236
  - 11602.87313077536
  - 14811.263500179588
  - 15609.537890428503
  - 15321.342688582796
  first_generation_14000: 293
  joint_push_share: 0.2358
  circling: true
  behaviour: 'box moved in 106 of 187 steps, 25 (24%) with both pushing; A pushed
    in 67 steps, B in 64; left the box and came back: A 3, B 3 times; circled away
    while the partner pushed: A (steps 71-102, turned +314 deg, 81 units out)'
average:
- 995.6643313726066
- 9940.499141679991
- 14115.286446850287
- 14607.417774949176
- 15360.418596879837
- 15498.56578805236
- 15436.893884495967
runs_ge_14000: 5
runs_total: 5
average_first_generation_14000: 200
joint_push_share: 0.4267
teams_circling: 1
teams: 5
trials: 13269120
wall_time_s: 62.4

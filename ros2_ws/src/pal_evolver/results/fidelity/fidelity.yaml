grid: /work/main/ros2_ws/install/pal_evolver/share/pal_evolver/config/fidelity.yaml
cells:
- cell: classic-ideal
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
    behaviour: 'box moved in 46 of 96 steps, 35 (76%) with both pushing; A pushed
      in 42 steps, B in 39; left the box and came back: A 3, B 0 times; circled away
      while the partner pushed: never'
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
    behaviour: 'box moved in 56 of 100 steps, 37 (66%) with both pushing; A pushed
      in 37 steps, B in 56; left the box and came back: A 2, B 2 times; circled away
      while the partner pushed: A (steps 73-98, turned +449 deg, 25 units out)'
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
    behaviour: 'box moved in 39 of 86 steps, 35 (90%) with both pushing; A pushed
      in 39 steps, B in 35; left the box and came back: A 3, B 3 times; circled away
      while the partner pushed: never'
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
    behaviour: 'box moved in 69 of 107 steps, 37 (54%) with both pushing; A pushed
      in 63 steps, B in 43; left the box and came back: A 0, B 2 times; circled away
      while the partner pushed: B (steps 43-66, turned +343 deg, 32 units out)'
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
    behaviour: 'box moved in 51 of 130 steps, 35 (69%) with both pushing; A pushed
      in 43 steps, B in 43; left the box and came back: A 5, B 3 times; circled away
      while the partner pushed: A (steps 68-81, turned -351 deg, 15 units out)'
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
- cell: classic-servobot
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
    behaviour: 'box moved in 62 of 137 steps, 16 (26%) with both pushing; A pushed
      in 33 steps, B in 45; left the box and came back: A 3, B 7 times; circled away
      while the partner pushed: never'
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
    behaviour: 'box moved in 36 of 86 steps, 16 (44%) with both pushing; A pushed
      in 29 steps, B in 23; left the box and came back: A 2, B 1 times; circled away
      while the partner pushed: never'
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
    behaviour: 'box moved in 33 of 81 steps, 19 (58%) with both pushing; A pushed
      in 30 steps, B in 22; left the box and came back: A 1, B 4 times; circled away
      while the partner pushed: never'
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
    behaviour: 'box moved in 35 of 86 steps, 18 (51%) with both pushing; A pushed
      in 25 steps, B in 28; left the box and came back: A 3, B 3 times; circled away
      while the partner pushed: never'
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
    behaviour: 'box moved in 36 of 71 steps, 22 (61%) with both pushing; A pushed
      in 31 steps, B in 27; left the box and came back: A 1, B 0 times; circled away
      while the partner pushed: never'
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
- cell: oblique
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
    - 351.68398186099455
    - 4567.20696887446
    - 4629.267253748385
    - 15558.720507758355
    - 15625.0
    - 15625.0
    - 15625.0
    first_generation_14000: 454
    joint_push_share: 0.8
    circling: false
    behaviour: 'box moved in 20 of 70 steps, 16 (80%) with both pushing; A pushed
      in 19 steps, B in 17; left the box and came back: A 2, B 3 times; circled away
      while the partner pushed: never'
  - name: run-2
    seed: 2
    elite_team_fitness:
    - 221.31798669340725
    - 3725.5212709250077
    - 9892.010760406329
    - 9892.010760406329
    - 9892.010760406329
    - 12778.991408710428
    - 13116.840848961358
    first_generation_14000: 1490
    joint_push_share: 0.3256
    circling: false
    behaviour: 'box moved in 43 of 81 steps, 14 (33%) with both pushing; A pushed
      in 34 steps, B in 23; left the box and came back: A 5, B 2 times; circled away
      while the partner pushed: never'
  - name: run-3
    seed: 3
    elite_team_fitness:
    - 1340.810690606225
    - 14995.659032553534
    - 15625.0
    - 15625.0
    - 15625.0
    - 15625.0
    - 15625.0
    first_generation_14000: 30
    joint_push_share: 0.6538
    circling: false
    behaviour: 'box moved in 26 of 59 steps, 17 (65%) with both pushing; A pushed
      in 21 steps, B in 22; left the box and came back: A 0, B 1 times; circled away
      while the partner pushed: never'
  - name: run-4
    seed: 4
    elite_team_fitness:
    - 1147.1997400842713
    - 9117.605990251719
    - 12981.74486777761
    - 13478.04506730473
    - 15274.551927833267
    - 13181.159215511929
    - 15467.488193314048
    first_generation_14000: 590
    joint_push_share: 0.4
    circling: false
    behaviour: 'box moved in 35 of 61 steps, 14 (40%) with both pushing; A pushed
      in 20 steps, B in 29; left the box and came back: A 4, B 4 times; circled away
      while the partner pushed: never'
  - name: run-5
    seed: 5
    elite_team_fitness:
    - 478.54982370897085
    - 14655.369878848433
    - 15625.0
    - 15625.0
    - 15625.0
    - 15625.0
    - 15625.0
    first_generation_14000: 50
    joint_push_share: 0.5862
    circling: false
    behaviour: 'box moved in 29 of 137 steps, 17 (59%) with both pushing; A pushed
      in 18 steps, B in 28; left the box and came back: A 2, B 1 times; circled away
      while the partner pushed: never'
  average:
  - 707.9124445907738
  - 9412.272628290631
  - 11750.604576386464
  - 14035.755267093884
  - 14408.312537647918
  - 14567.03012484447
  - 15091.86580845508
  runs_ge_14000: 4
  runs_total: 5
  average_first_generation_14000: 471
  joint_push_share: 0.5098
  teams_circling: 0
  teams: 5
  trials: 13269120
  wall_time_s: 34.2
- cell: contact-turn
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
    behaviour: 'box moved in 42 of 67 steps, 22 (52%) with both pushing; A pushed
      in 41 steps, B in 23; left the box and came back: A 2, B 2 times; circled away
      while the partner pushed: B (steps 18-45, turned +410 deg, 36 units out)'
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
    behaviour: 'box moved in 79 of 123 steps, 20 (25%) with both pushing; A pushed
      in 79 steps, B in 20; left the box and came back: A 5, B 5 times; circled away
      while the partner pushed: B (steps 58-101, turned +371 deg, 64 units out)'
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
    behaviour: 'box moved in 37 of 86 steps, 20 (54%) with both pushing; A pushed
      in 26 steps, B in 31; left the box and came back: A 3, B 3 times; circled away
      while the partner pushed: A (steps 43-58, turned -331 deg, 23 units out)'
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
    behaviour: 'box moved in 26 of 51 steps, 20 (77%) with both pushing; A pushed
      in 21 steps, B in 25; left the box and came back: A 2, B 3 times; circled away
      while the partner pushed: never'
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
    behaviour: 'box moved in 35 of 85 steps, 19 (54%) with both pushing; A pushed
      in 30 steps, B in 24; left the box and came back: A 3, B 4 times; circled away
      while the partner pushed: never'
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
- cell: friction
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
      face_friction: 0.4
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
    - 966.819315285213
    - 15625.0
    - 15625.0
    - 15625.0
    - 15625.0
    - 15625.0
    - 15625.0
    first_generation_14000: 10
    joint_push_share: 0.5135
    circling: false
    behaviour: 'box moved in 37 of 60 steps, 19 (51%) with both pushing; A pushed
      in 31 steps, B in 25; left the box and came back: A 2, B 3 times; circled away
      while the partner pushed: never'
  - name: run-2
    seed: 2
    elite_team_fitness:
    - 966.0231573914175
    - 15625.0
    - 15625.0
    - 15625.0
    - 15625.0
    - 15625.0
    - 15625.0
    first_generation_14000: 22
    joint_push_share: 0.625
    circling: false
    behaviour: 'box moved in 32 of 65 steps, 20 (62%) with both pushing; A pushed
      in 27 steps, B in 25; left the box and came back: A 1, B 0 times; circled away
      while the partner pushed: never'
  - name: run-3
    seed: 3
    elite_team_fitness:
    - 2036.945940991192
    - 15625.0
    - 15625.0
    - 15625.0
    - 15625.0
    - 15625.0
    - 15625.0
    first_generation_14000: 20
    joint_push_share: 0.8
    circling: false
    behaviour: 'box moved in 20 of 40 steps, 16 (80%) with both pushing; A pushed
      in 16 steps, B in 20; left the box and came back: A 1, B 1 times; circled away
      while the partner pushed: never'
  - name: run-4
    seed: 4
    elite_team_fitness:
    - 1221.9146335445214
    - 15374.982887372802
    - 15625.0
    - 15625.0
    - 15625.0
    - 15625.0
    - 15625.0
    first_generation_14000: 20
    joint_push_share: 0.9412
    circling: false
    behaviour: 'box moved in 17 of 47 steps, 16 (94%) with both pushing; A pushed
      in 16 steps, B in 17; left the box and came back: A 2, B 3 times; circled away
      while the partner pushed: never'
  - name: run-5
    seed: 5
    elite_team_fitness:
    - 2670.626646585699
    - 15625.0
    - 15625.0
    - 15625.0
    - 15625.0
    - 15625.0
    - 15625.0
    first_generation_14000: 12
    joint_push_share: 0.4667
    circling: false
    behaviour: 'box moved in 30 of 114 steps, 14 (47%) with both pushing; A pushed
      in 21 steps, B in 23; left the box and came back: A 0, B 1 times; circled away
      while the partner pushed: never'
  average:
  - 1572.4659387596084
  - 15574.996577474561
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  runs_ge_14000: 5
  runs_total: 5
  average_first_generation_14000: 20
  joint_push_share: 0.625
  teams_circling: 0
  teams: 5
  trials: 13269120
  wall_time_s: 35.9
- cell: held-pace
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
    behaviour: 'box moved in 22 of 47 steps, 18 (82%) with both pushing; A pushed
      in 18 steps, B in 22; left the box and came back: A 2, B 2 times; circled away
      while the partner pushed: never'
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
    behaviour: 'box moved in 49 of 72 steps, 18 (37%) with both pushing; A pushed
      in 49 steps, B in 18; left the box and came back: A 2, B 3 times; circled away
      while the partner pushed: B (steps 31-57, turned +298 deg, 68 units out)'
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
    behaviour: 'box moved in 48 of 110 steps, 18 (38%) with both pushing; A pushed
      in 33 steps, B in 33; left the box and came back: A 2, B 2 times; circled away
      while the partner pushed: A (steps 58-80, turned -353 deg, 50 units out)'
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
    behaviour: 'box moved in 31 of 64 steps, 20 (65%) with both pushing; A pushed
      in 26 steps, B in 25; left the box and came back: A 1, B 1 times; circled away
      while the partner pushed: never'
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
    behaviour: 'box moved in 45 of 93 steps, 21 (47%) with both pushing; A pushed
      in 21 steps, B in 45; left the box and came back: A 0, B 1 times; circled away
      while the partner pushed: never'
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
- cell: box-load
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
    behaviour: 'box moved in 32 of 67 steps, 23 (72%) with both pushing; A pushed
      in 27 steps, B in 28; left the box and came back: A 0, B 1 times; circled away
      while the partner pushed: never'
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
    behaviour: 'box moved in 29 of 74 steps, 25 (86%) with both pushing; A pushed
      in 25 steps, B in 29; left the box and came back: A 1, B 2 times; circled away
      while the partner pushed: never'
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
    behaviour: 'box moved in 37 of 82 steps, 25 (68%) with both pushing; A pushed
      in 28 steps, B in 34; left the box and came back: A 1, B 2 times; circled away
      while the partner pushed: never'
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
    behaviour: 'box moved in 33 of 51 steps, 26 (79%) with both pushing; A pushed
      in 28 steps, B in 31; left the box and came back: A 2, B 2 times; circled away
      while the partner pushed: never'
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
    behaviour: 'box moved in 37 of 113 steps, 31 (84%) with both pushing; A pushed
      in 36 steps, B in 32; left the box and came back: A 3, B 3 times; circled away
      while the partner pushed: never'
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
- cell: noise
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
      box_load: 0.0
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
    - 484.02251463136946
    - 4600.188065869182
    - 4520.832150330869
    - 6911.347947108729
    - 5032.682747236297
    - 4248.371883424896
    - 3464.828998612176
    first_generation_14000: null
    joint_push_share: 0.6473
    circling: false
    behaviour: 'over 20 noisy trials: joint-push share 0.65, a circle in 0 of them;
      first trial: box moved in 5 of 56 steps, 2 (40%) with both pushing; A pushed
      in 3 steps, B in 4; left the box and came back: A 2, B 2 times; circled away
      while the partner pushed: never'
  - name: run-2
    seed: 2
    elite_team_fitness:
    - 174.98864758454752
    - 435.57933039965184
    - 45.11052369505904
    - 1263.3070311948863
    - 5394.064420611572
    - 6429.253749532216
    - 4517.470003245702
    first_generation_14000: null
    joint_push_share: 0.6558
    circling: false
    behaviour: 'over 20 noisy trials: joint-push share 0.66, a circle in 0 of them;
      first trial: box moved in 7 of 169 steps, 4 (57%) with both pushing; A pushed
      in 6 steps, B in 5; left the box and came back: A 2, B 3 times; circled away
      while the partner pushed: never'
  - name: run-3
    seed: 3
    elite_team_fitness:
    - 154.17306638984218
    - 3378.345344111089
    - 4001.0095121069244
    - 2084.8299187757902
    - 7352.838898744002
    - 6208.831547806125
    - 5846.585855133029
    first_generation_14000: null
    joint_push_share: 0.5774
    circling: false
    behaviour: 'over 20 noisy trials: joint-push share 0.58, a circle in 0 of them;
      first trial: box moved in 18 of 53 steps, 0 (0%) with both pushing; A pushed
      in 12 steps, B in 6; left the box and came back: A 1, B 0 times; circled away
      while the partner pushed: never'
  - name: run-4
    seed: 4
    elite_team_fitness:
    - 199.1541937354062
    - 3036.7464616410334
    - 6459.282425946463
    - 7528.650074401497
    - 5693.631902800251
    - 7010.647400951476
    - 8439.494647440875
    first_generation_14000: null
    joint_push_share: 0.917
    circling: false
    behaviour: 'over 20 noisy trials: joint-push share 0.92, a circle in 0 of them;
      first trial: box moved in 3 of 35 steps, 0 (0%) with both pushing; A pushed
      in 2 steps, B in 1; left the box and came back: A 0, B 0 times; circled away
      while the partner pushed: never'
  - name: run-5
    seed: 5
    elite_team_fitness:
    - 68.16987849018551
    - 3764.3321269068692
    - 5996.785642682133
    - 5017.747896230741
    - 5358.578087502495
    - 2429.250950300294
    - 5797.840472463829
    first_generation_14000: null
    joint_push_share: 0.6197
    circling: false
    behaviour: 'over 20 noisy trials: joint-push share 0.62, a circle in 0 of them;
      first trial: box moved in 8 of 54 steps, 1 (12%) with both pushing; A pushed
      in 6 steps, B in 3; left the box and came back: A 1, B 0 times; circled away
      while the partner pushed: never'
  average:
  - 216.10166016627016
  - 3043.038265785565
  - 4204.604050952289
  - 4561.176573542328
  - 5766.359211378923
  - 5265.271106403002
  - 5613.243995379123
  runs_ge_14000: 0
  runs_total: 5
  average_first_generation_14000: null
  joint_push_share: 0.6815
  teams_circling: 0
  teams: 5
  trials: 13769220
  wall_time_s: 52.0
- cell: physical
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
      in 24 steps, B in 25; left the box and came back: A 10, B 10 times; circled
      away while the partner pushed: never'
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
- cell: physical-ideal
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
    behaviour: 'box moved in 49 of 130 steps, 48 (98%) with both pushing; A pushed
      in 48 steps, B in 49; left the box and came back: A 9, B 9 times; circled away
      while the partner pushed: never'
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
    behaviour: 'box moved in 54 of 101 steps, 46 (85%) with both pushing; A pushed
      in 49 steps, B in 51; left the box and came back: A 5, B 5 times; circled away
      while the partner pushed: never'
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
    behaviour: 'box moved in 49 of 85 steps, 49 (100%) with both pushing; A pushed
      in 49 steps, B in 49; left the box and came back: A 0, B 0 times; circled away
      while the partner pushed: never'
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
    behaviour: 'box moved in 47 of 93 steps, 47 (100%) with both pushing; A pushed
      in 47 steps, B in 47; left the box and came back: A 9, B 9 times; circled away
      while the partner pushed: never'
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
    behaviour: 'box moved in 68 of 105 steps, 57 (84%) with both pushing; A pushed
      in 57 steps, B in 68; left the box and came back: A 0, B 0 times; circled away
      while the partner pushed: never'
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
- cell: physical-no-oblique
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
- cell: physical-no-contact-turn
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
    - 932.3231172035248
    - 9977.745228066295
    - 13189.616080977881
    - 8799.633437473154
    - 13269.480211431492
    - 10294.273403212104
    - 11186.938210491053
    first_generation_14000: 35
    joint_push_share: 0.6949
    circling: false
    behaviour: 'over 20 noisy trials: joint-push share 0.69, a circle in 0 of them;
      first trial: box moved in 27 of 54 steps, 25 (93%) with both pushing; A pushed
      in 27 steps, B in 25; left the box and came back: A 2, B 2 times; circled away
      while the partner pushed: never'
  - name: run-2
    seed: 2
    elite_team_fitness:
    - 131.00331580722724
    - 14711.71045594159
    - 10791.991766060128
    - 15361.840415511047
    - 13839.910009429525
    - 14916.916125061529
    - 13492.55107983649
    first_generation_14000: 35
    joint_push_share: 0.7849
    circling: false
    behaviour: 'over 20 noisy trials: joint-push share 0.78, a circle in 0 of them;
      first trial: box moved in 28 of 69 steps, 23 (82%) with both pushing; A pushed
      in 23 steps, B in 28; left the box and came back: A 2, B 3 times; circled away
      while the partner pushed: never'
  - name: run-3
    seed: 3
    elite_team_fitness:
    - 691.5979906016403
    - 7213.511601449258
    - 11895.535344747994
    - 9312.517498216319
    - 12084.904999226987
    - 13306.524673427435
    - 10339.658699398826
    first_generation_14000: 51
    joint_push_share: 0.5966
    circling: false
    behaviour: 'over 20 noisy trials: joint-push share 0.60, a circle in 0 of them;
      first trial: box moved in 22 of 42 steps, 0 (0%) with both pushing; A pushed
      in 22 steps, B in 0; left the box and came back: A 2, B 0 times; circled away
      while the partner pushed: never'
  - name: run-4
    seed: 4
    elite_team_fitness:
    - 740.6779495588877
    - 8687.755218960632
    - 10747.808711875221
    - 6399.696446384469
    - 7501.601127781802
    - 5556.001927830916
    - 10161.76449939996
    first_generation_14000: 1291
    joint_push_share: 0.7873
    circling: false
    behaviour: 'over 20 noisy trials: joint-push share 0.79, a circle in 0 of them;
      first trial: box moved in 20 of 41 steps, 7 (35%) with both pushing; A pushed
      in 20 steps, B in 7; left the box and came back: A 0, B 0 times; circled away
      while the partner pushed: never'
  - name: run-5
    seed: 5
    elite_team_fitness:
    - 165.42479231252634
    - 308.3534938307715
    - 7020.473483609361
    - 10302.26347852311
    - 9572.091346303967
    - 6985.6486437486
    - 7821.849680712061
    first_generation_14000: null
    joint_push_share: 0.4608
    circling: false
    behaviour: 'over 20 noisy trials: joint-push share 0.46, a circle in 0 of them;
      first trial: box moved in 35 of 72 steps, 20 (57%) with both pushing; A pushed
      in 25 steps, B in 30; left the box and came back: A 1, B 0 times; circled away
      while the partner pushed: never'
  average:
  - 532.2054330967612
  - 8179.815199649709
  - 10729.085077454118
  - 10035.19025522162
  - 11253.597538834754
  - 10211.872954656119
  - 10600.55243396768
  runs_ge_14000: 0
  runs_total: 5
  average_first_generation_14000: null
  joint_push_share: 0.6635
  teams_circling: 0
  teams: 5
  trials: 13769220
  wall_time_s: 55.0
- cell: physical-no-friction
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
      contact_turn: 10.0
      face_friction: 0.0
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
    - 127.55395745232283
    - 4988.636409660405
    - 7896.347927806911
    - 5501.775304283476
    - 6759.019427009678
    - 2421.4633862118367
    - 5504.720484779534
    first_generation_14000: null
    joint_push_share: 0.4505
    circling: false
    behaviour: 'over 20 noisy trials: joint-push share 0.45, a circle in 1 of them;
      first trial: box moved in 48 of 161 steps, 0 (0%) with both pushing; A pushed
      in 54 steps, B in 0; left the box and came back: A 2, B 0 times; circled away
      while the partner pushed: never'
  - name: run-2
    seed: 2
    elite_team_fitness:
    - 47.70089221389254
    - 660.8850455073023
    - 1127.5719707958976
    - 3092.69302447235
    - 2251.8520622900064
    - 5324.579815152923
    - 520.9168831568081
    first_generation_14000: null
    joint_push_share: 0.0804
    circling: false
    behaviour: 'over 20 noisy trials: joint-push share 0.08, a circle in 3 of them;
      first trial: box moved in 20 of 68 steps, 5 (25%) with both pushing; A pushed
      in 7 steps, B in 18; left the box and came back: A 2, B 2 times; circled away
      while the partner pushed: never'
  - name: run-3
    seed: 3
    elite_team_fitness:
    - 32.32688521621039
    - 3615.898751118799
    - 4400.522567182369
    - 2901.0835763804307
    - 6035.56901762922
    - 2431.106214383175
    - 3645.791688387241
    first_generation_14000: null
    joint_push_share: 0.2453
    circling: true
    behaviour: 'over 20 noisy trials: joint-push share 0.25, a circle in 13 of them;
      first trial: box moved in 94 of 177 steps, 60 (64%) with both pushing; A pushed
      in 93 steps, B in 61; left the box and came back: A 1, B 0 times; circled away
      while the partner pushed: never'
  - name: run-4
    seed: 4
    elite_team_fitness:
    - 836.0174433050333
    - 4174.059156174498
    - 1392.4840329842293
    - 4439.781071383921
    - 4150.631062785462
    - 5066.615954514873
    - 6606.84944937549
    first_generation_14000: null
    joint_push_share: 0.6421
    circling: false
    behaviour: 'over 20 noisy trials: joint-push share 0.64, a circle in 0 of them;
      first trial: box moved in 32 of 63 steps, 29 (91%) with both pushing; A pushed
      in 29 steps, B in 32; left the box and came back: A 7, B 7 times; circled away
      while the partner pushed: never'
  - name: run-5
    seed: 5
    elite_team_fitness:
    - 177.53053380831156
    - 2414.513227549522
    - 5301.011297699876
    - 5013.464874986729
    - 4837.122321654055
    - 4056.3159402302153
    - 3257.110649802554
    first_generation_14000: null
    joint_push_share: 0.2016
    circling: false
    behaviour: 'over 20 noisy trials: joint-push share 0.20, a circle in 3 of them;
      first trial: box moved in 51 of 104 steps, 3 (6%) with both pushing; A pushed
      in 51 steps, B in 3; left the box and came back: A 0, B 0 times; circled away
      while the partner pushed: never'
  average:
  - 244.22594239915412
  - 3170.798518002105
  - 4023.5875592938564
  - 4189.759570301381
  - 4806.8387782736845
  - 3860.016262098605
  - 3907.0778311003255
  runs_ge_14000: 0
  runs_total: 5
  average_first_generation_14000: null
  joint_push_share: 0.2864
  teams_circling: 1
  teams: 5
  trials: 13769220
  wall_time_s: 91.1
- cell: physical-free-pace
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
      contact_turn: 10.0
      face_friction: 0.4
      pusher_pace: free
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
    - 2006.1203076967352
    - 13653.452798938019
    - 14274.303986355526
    - 11873.689556357607
    - 13441.65508774292
    - 13068.911495053364
    - 9016.256056044194
    first_generation_14000: 12
    joint_push_share: 0.6644
    circling: false
    behaviour: 'over 20 noisy trials: joint-push share 0.66, a circle in 0 of them;
      first trial: box moved in 42 of 59 steps, 6 (14%) with both pushing; A pushed
      in 6 steps, B in 42; left the box and came back: A 1, B 1 times; circled away
      while the partner pushed: never'
  - name: run-2
    seed: 2
    elite_team_fitness:
    - 5113.731731970737
    - 12473.591296396295
    - 7892.350702472945
    - 12804.433977105376
    - 12703.330222641876
    - 12192.850957376002
    - 11060.71030648315
    first_generation_14000: 70
    joint_push_share: 0.475
    circling: false
    behaviour: 'over 20 noisy trials: joint-push share 0.48, a circle in 0 of them;
      first trial: box moved in 44 of 66 steps, 25 (57%) with both pushing; A pushed
      in 25 steps, B in 44; left the box and came back: A 0, B 0 times; circled away
      while the partner pushed: never'
  - name: run-3
    seed: 3
    elite_team_fitness:
    - 5667.102755633096
    - 12199.888999484294
    - 14622.424299547154
    - 11172.217028289779
    - 10198.420072890158
    - 15135.93083505949
    - 13809.3406557347
    first_generation_14000: 25
    joint_push_share: 0.8188
    circling: false
    behaviour: 'over 20 noisy trials: joint-push share 0.82, a circle in 0 of them;
      first trial: box moved in 27 of 66 steps, 23 (85%) with both pushing; A pushed
      in 27 steps, B in 23; left the box and came back: A 4, B 3 times; circled away
      while the partner pushed: never'
  - name: run-4
    seed: 4
    elite_team_fitness:
    - 3629.37951826876
    - 14701.331315047582
    - 12613.540563243532
    - 12243.567400255732
    - 9272.10736292967
    - 10698.522759888252
    - 11508.823357101315
    first_generation_14000: 19
    joint_push_share: 0.8287
    circling: false
    behaviour: 'over 20 noisy trials: joint-push share 0.83, a circle in 0 of them;
      first trial: box moved in 15 of 54 steps, 3 (20%) with both pushing; A pushed
      in 15 steps, B in 3; left the box and came back: A 0, B 0 times; circled away
      while the partner pushed: never'
  - name: run-5
    seed: 5
    elite_team_fitness:
    - 16.484991867949333
    - 10992.882837799441
    - 13824.794192277928
    - 7179.620142954004
    - 12199.314978328162
    - 9527.058885062414
    - 12452.640645218318
    first_generation_14000: 30
    joint_push_share: 0.5501
    circling: false
    behaviour: 'over 20 noisy trials: joint-push share 0.55, a circle in 0 of them;
      first trial: box moved in 19 of 71 steps, 0 (0%) with both pushing; A pushed
      in 19 steps, B in 0; left the box and came back: A 0, B 0 times; circled away
      while the partner pushed: never'
  average:
  - 3286.5638610874557
  - 12804.229449533126
  - 12645.482748779415
  - 11054.7056209925
  - 11562.965544906558
  - 12124.654986487903
  - 11569.554204116333
  runs_ge_14000: 0
  runs_total: 5
  average_first_generation_14000: 509
  joint_push_share: 0.6422
  teams_circling: 0
  teams: 5
  trials: 13769220
  wall_time_s: 47.0
- cell: physical-no-load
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
      contact_turn: 10.0
      face_friction: 0.4
      pusher_pace: held
      box_load: 0.0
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
    - 1884.7246069364978
    - 1953.0546389177355
    - 2111.973332677341
    - 1796.5977217785191
    - 6936.8429469139055
    - 3767.3807322030575
    - 3696.917584724425
    first_generation_14000: null
    joint_push_share: 0.2208
    circling: false
    behaviour: 'over 20 noisy trials: joint-push share 0.22, a circle in 3 of them;
      first trial: box moved in 25 of 43 steps, 0 (0%) with both pushing; A pushed
      in 25 steps, B in 0; left the box and came back: A 0, B 0 times; circled away
      while the partner pushed: never'
  - name: run-2
    seed: 2
    elite_team_fitness:
    - 119.49053831529413
    - 14693.855616545256
    - 14828.965501109886
    - 12680.960552468465
    - 6693.805464868438
    - 12921.108961217873
    - 11169.160167459191
    first_generation_14000: 15
    joint_push_share: 0.2238
    circling: false
    behaviour: 'over 20 noisy trials: joint-push share 0.22, a circle in 0 of them;
      first trial: box moved in 62 of 82 steps, 17 (27%) with both pushing; A pushed
      in 18 steps, B in 61; left the box and came back: A 0, B 0 times; circled away
      while the partner pushed: never'
  - name: run-3
    seed: 3
    elite_team_fitness:
    - 552.9929278420452
    - 7294.690477992075
    - 8264.519629989767
    - 3198.3304126208195
    - 6180.905275861082
    - 8644.29887788629
    - 6662.720701972835
    first_generation_14000: null
    joint_push_share: 0.364
    circling: false
    behaviour: 'over 20 noisy trials: joint-push share 0.36, a circle in 0 of them;
      first trial: box moved in 23 of 60 steps, 8 (35%) with both pushing; A pushed
      in 16 steps, B in 15; left the box and came back: A 2, B 0 times; circled away
      while the partner pushed: never'
  - name: run-4
    seed: 4
    elite_team_fitness:
    - 2696.720380462279
    - 8449.03948897286
    - 8435.23508163848
    - 8408.561512074531
    - 5922.51963719362
    - 11190.479271379914
    - 2700.912969127276
    first_generation_14000: 643
    joint_push_share: 0.1875
    circling: false
    behaviour: 'over 20 noisy trials: joint-push share 0.19, a circle in 0 of them;
      first trial: box moved in 34 of 55 steps, 0 (0%) with both pushing; A pushed
      in 34 steps, B in 0; left the box and came back: A 0, B 0 times; circled away
      while the partner pushed: never'
  - name: run-5
    seed: 5
    elite_team_fitness:
    - 394.2867949626083
    - 3583.3833787458816
    - 6233.345200462039
    - 5584.172931889187
    - 11854.356682969066
    - 9970.336666008694
    - 11225.884609209581
    first_generation_14000: 1087
    joint_push_share: 0.5739
    circling: false
    behaviour: 'over 20 noisy trials: joint-push share 0.57, a circle in 0 of them;
      first trial: box moved in 81 of 130 steps, 62 (77%) with both pushing; A pushed
      in 81 steps, B in 62; left the box and came back: A 1, B 0 times; circled away
      while the partner pushed: never'
  average:
  - 1129.643049703745
  - 7194.804720234762
  - 7974.807749175503
  - 6333.724626166304
  - 7517.686001561223
  - 9298.720901739167
  - 7091.119206498663
  runs_ge_14000: 0
  runs_total: 5
  average_first_generation_14000: null
  joint_push_share: 0.3095
  teams_circling: 0
  teams: 5
  trials: 13769220
  wall_time_s: 55.0
- cell: physical-no-noise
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
      contact_turn: 10.0
      face_friction: 0.4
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
    - 7498.97705186079
    - 15625.0
    - 15625.0
    - 15625.0
    - 15625.0
    - 15625.0
    - 15625.0
    first_generation_14000: 3
    joint_push_share: 0.8
    circling: false
    behaviour: 'box moved in 35 of 55 steps, 28 (80%) with both pushing; A pushed
      in 29 steps, B in 34; left the box and came back: A 2, B 2 times; circled away
      while the partner pushed: never'
  - name: run-2
    seed: 2
    elite_team_fitness:
    - 3574.3036083574334
    - 15625.0
    - 15625.0
    - 15625.0
    - 15625.0
    - 15625.0
    - 15625.0
    first_generation_14000: 10
    joint_push_share: 0.8667
    circling: false
    behaviour: 'box moved in 30 of 78 steps, 26 (87%) with both pushing; A pushed
      in 26 steps, B in 30; left the box and came back: A 5, B 5 times; circled away
      while the partner pushed: never'
  - name: run-3
    seed: 3
    elite_team_fitness:
    - 6035.37273417983
    - 15625.0
    - 15625.0
    - 15625.0
    - 15625.0
    - 15625.0
    - 15625.0
    first_generation_14000: 14
    joint_push_share: 0.8065
    circling: false
    behaviour: 'box moved in 31 of 62 steps, 25 (81%) with both pushing; A pushed
      in 26 steps, B in 30; left the box and came back: A 11, B 10 times; circled
      away while the partner pushed: never'
  - name: run-4
    seed: 4
    elite_team_fitness:
    - 11599.325179697338
    - 15625.0
    - 15625.0
    - 15625.0
    - 15625.0
    - 15625.0
    - 15625.0
    first_generation_14000: 9
    joint_push_share: 0.931
    circling: false
    behaviour: 'box moved in 29 of 50 steps, 27 (93%) with both pushing; A pushed
      in 29 steps, B in 27; left the box and came back: A 0, B 0 times; circled away
      while the partner pushed: never'
  - name: run-5
    seed: 5
    elite_team_fitness:
    - 9057.652623801487
    - 15625.0
    - 15625.0
    - 15625.0
    - 15625.0
    - 15625.0
    - 15625.0
    first_generation_14000: 4
    joint_push_share: 0.3514
    circling: false
    behaviour: 'box moved in 74 of 107 steps, 26 (35%) with both pushing; A pushed
      in 26 steps, B in 86; left the box and came back: A 0, B 0 times; circled away
      while the partner pushed: never'
  average:
  - 7553.1262395793765
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  runs_ge_14000: 5
  runs_total: 5
  average_first_generation_14000: 10
  joint_push_share: 0.6633
  teams_circling: 0
  teams: 5
  trials: 13269120
  wall_time_s: 49.1
- cell: paper
  note: 'the default arena: point robots, a loaded box, glancing walks slide, held
    strides, no face friction, the paper''s deterministic table'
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
    behaviour: 'box moved in 36 of 77 steps, 26 (72%) with both pushing; A pushed
      in 30 steps, B in 32; left the box and came back: A 3, B 3 times; circled away
      while the partner pushed: never'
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
    behaviour: 'box moved in 53 of 87 steps, 26 (49%) with both pushing; A pushed
      in 50 steps, B in 29; left the box and came back: A 2, B 2 times; circled away
      while the partner pushed: never'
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
    behaviour: 'box moved in 77 of 103 steps, 27 (35%) with both pushing; A pushed
      in 53 steps, B in 51; left the box and came back: A 3, B 4 times; circled away
      while the partner pushed: never'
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
    behaviour: 'box moved in 35 of 51 steps, 27 (77%) with both pushing; A pushed
      in 28 steps, B in 34; left the box and came back: A 0, B 0 times; circled away
      while the partner pushed: never'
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
- cell: paper-friction
  note: what dry friction of a robot's front on cardboard would add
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
      face_friction: 0.4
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
    - 396.5542559734913
    - 15625.0
    - 15625.0
    - 15625.0
    - 15625.0
    - 15625.0
    - 15625.0
    first_generation_14000: 12
    joint_push_share: 0.7857
    circling: false
    behaviour: 'box moved in 28 of 44 steps, 22 (79%) with both pushing; A pushed
      in 22 steps, B in 28; left the box and came back: A 1, B 1 times; circled away
      while the partner pushed: never'
  - name: run-2
    seed: 2
    elite_team_fitness:
    - 4362.39665232132
    - 15625.0
    - 15306.827361683172
    - 15625.0
    - 15625.0
    - 15625.0
    - 15625.0
    first_generation_14000: 20
    joint_push_share: 0.6286
    circling: false
    behaviour: 'box moved in 35 of 63 steps, 22 (63%) with both pushing; A pushed
      in 35 steps, B in 22; left the box and came back: A 0, B 0 times; circled away
      while the partner pushed: never'
  - name: run-3
    seed: 3
    elite_team_fitness:
    - 3413.181212150935
    - 15625.0
    - 15625.0
    - 15625.0
    - 15625.0
    - 15625.0
    - 15625.0
    first_generation_14000: 31
    joint_push_share: 0.8
    circling: false
    behaviour: 'box moved in 30 of 70 steps, 24 (80%) with both pushing; A pushed
      in 24 steps, B in 30; left the box and came back: A 1, B 1 times; circled away
      while the partner pushed: never'
  - name: run-4
    seed: 4
    elite_team_fitness:
    - 2936.3862746834466
    - 15625.0
    - 15625.0
    - 15625.0
    - 15625.0
    - 15625.0
    - 15625.0
    first_generation_14000: 20
    joint_push_share: 0.8462
    circling: false
    behaviour: 'box moved in 26 of 43 steps, 22 (85%) with both pushing; A pushed
      in 22 steps, B in 26; left the box and came back: A 0, B 0 times; circled away
      while the partner pushed: never'
  - name: run-5
    seed: 5
    elite_team_fitness:
    - 1416.7295268811345
    - 15625.0
    - 15625.0
    - 15625.0
    - 15625.0
    - 15625.0
    - 15625.0
    first_generation_14000: 20
    joint_push_share: 0.6667
    circling: false
    behaviour: 'box moved in 33 of 90 steps, 22 (67%) with both pushing; A pushed
      in 30 steps, B in 25; left the box and came back: A 0, B 1 times; circled away
      while the partner pushed: never'
  average:
  - 2505.0495844020656
  - 15625.0
  - 15561.365472336634
  - 15625.0
  - 15625.0
  - 15625.0
  - 15625.0
  runs_ge_14000: 5
  runs_total: 5
  average_first_generation_14000: 22
  joint_push_share: 0.7368
  teams_circling: 0
  teams: 5
  trials: 13269120
  wall_time_s: 41.3
- cell: paper-ideal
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
    behaviour: 'box moved in 70 of 106 steps, 54 (77%) with both pushing; A pushed
      in 69 steps, B in 55; left the box and came back: A 0, B 0 times; circled away
      while the partner pushed: never'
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
    behaviour: 'box moved in 57 of 93 steps, 53 (93%) with both pushing; A pushed
      in 55 steps, B in 55; left the box and came back: A 0, B 0 times; circled away
      while the partner pushed: never'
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
    behaviour: 'box moved in 55 of 91 steps, 54 (98%) with both pushing; A pushed
      in 54 steps, B in 55; left the box and came back: A 0, B 0 times; circled away
      while the partner pushed: never'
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
    behaviour: 'box moved in 62 of 112 steps, 52 (84%) with both pushing; A pushed
      in 55 steps, B in 59; left the box and came back: A 2, B 1 times; circled away
      while the partner pushed: never'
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
    behaviour: 'box moved in 57 of 105 steps, 53 (93%) with both pushing; A pushed
      in 53 steps, B in 57; left the box and came back: A 0, B 0 times; circled away
      while the partner pushed: never'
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
- cell: paper-noise
  note: the lab's measured spread, which the paper's deterministic table does not
    have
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
    - 185.85648282322865
    - 923.6891291133077
    - 2282.4782605394416
    - 1958.3158344808573
    - 1292.016767556046
    - 2149.180961873424
    - 4558.236793736096
    first_generation_14000: null
    joint_push_share: 0.3285
    circling: false
    behaviour: 'over 20 noisy trials: joint-push share 0.33, a circle in 4 of them;
      first trial: box moved in 33 of 51 steps, 11 (33%) with both pushing; A pushed
      in 33 steps, B in 11; left the box and came back: A 0, B 1 times; circled away
      while the partner pushed: never'
  - name: run-2
    seed: 2
    elite_team_fitness:
    - 272.25958430759664
    - 855.7663578835305
    - 3243.3620433837395
    - 3988.319450531138
    - 3051.2542680905467
    - 3382.5534168545687
    - 2619.4991034001323
    first_generation_14000: null
    joint_push_share: 0.1613
    circling: false
    behaviour: 'over 20 noisy trials: joint-push share 0.16, a circle in 0 of them;
      first trial: box moved in 46 of 67 steps, 0 (0%) with both pushing; A pushed
      in 46 steps, B in 0; left the box and came back: A 0, B 0 times; circled away
      while the partner pushed: never'
  - name: run-3
    seed: 3
    elite_team_fitness:
    - 684.2467223926698
    - 1639.5981670512315
    - 3301.254285819587
    - 1645.1422172907555
    - 7609.9495623261755
    - 3305.540493498199
    - 2911.7585569016564
    first_generation_14000: null
    joint_push_share: 0.308
    circling: false
    behaviour: 'over 20 noisy trials: joint-push share 0.31, a circle in 0 of them;
      first trial: box moved in 8 of 33 steps, 0 (0%) with both pushing; A pushed
      in 0 steps, B in 8; left the box and came back: A 0, B 0 times; circled away
      while the partner pushed: never'
  - name: run-4
    seed: 4
    elite_team_fitness:
    - 302.51836708445137
    - 789.3749948444154
    - 652.0619360580483
    - 2051.3218846337977
    - 782.4228619673047
    - 1124.5321986773556
    - 1410.9744605277879
    first_generation_14000: null
    joint_push_share: 0.3248
    circling: false
    behaviour: 'over 20 noisy trials: joint-push share 0.32, a circle in 0 of them;
      first trial: box moved in 4 of 48 steps, 0 (0%) with both pushing; A pushed
      in 4 steps, B in 0; left the box and came back: A 0, B 0 times; circled away
      while the partner pushed: never'
  - name: run-5
    seed: 5
    elite_team_fitness:
    - 112.78546550570186
    - 1126.9781496234918
    - 2062.3389481600743
    - 1287.7170529067282
    - 2287.396631394007
    - 1675.150634450819
    - 1331.4546363959403
    first_generation_14000: null
    joint_push_share: 0.2295
    circling: false
    behaviour: 'over 20 noisy trials: joint-push share 0.23, a circle in 0 of them;
      first trial: box moved in 25 of 81 steps, 8 (32%) with both pushing; A pushed
      in 23 steps, B in 10; left the box and came back: A 2, B 2 times; circled away
      while the partner pushed: never'
  average:
  - 311.5333244227296
  - 1067.0813597031954
  - 2308.299094792178
  - 2186.1632879686554
  - 3004.608018266816
  - 2327.3915410708737
  - 2566.384710192323
  runs_ge_14000: 0
  runs_total: 5
  average_first_generation_14000: null
  joint_push_share: 0.2608
  teams_circling: 0
  teams: 5
  trials: 13769220
  wall_time_s: 44.1
missing: []

cell: physical-no-contact-turn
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
    first trial: box moved in 22 of 42 steps, 0 (0%) with both pushing; A pushed in
    22 steps, B in 0; left the box and came back: A 2, B 0 times; circled away while
    the partner pushed: never'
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

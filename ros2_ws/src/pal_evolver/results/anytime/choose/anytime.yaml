date: '2026-12-22'
model:
  arena: paper
  arena_options:
    oblique_threshold: 60.0
    contact_turn: 0.0
    face_friction: 0.0
    pusher_pace: held
    box_load: 0.5
    execution_noise: 0.0
  gait_table: servobot
  gait_table_sha256: 7bf1a2059235ae19c9c69167f07c665e9b31a49686082287b3a931dceee2eb93
runs: 10
conditions:
- ideal
- default
- calibrated
- calibrated-full
- calibrated-robust
- calibrated-robust-regain
- calibrated-speed
- anytime
- anytime-robust
- calibrated-robust-anytime
- anytime-bias
condition_specs:
- name: ideal
  note: evolve on the ideal table, deploy
  table: ideal
  form: paper
  speeds: 1
  execution_noise: 0.0
  anytime: 'off'
  config: {}
- name: default
  note: evolve on the default table, deploy
  table: default
  form: paper
  speeds: 1
  execution_noise: 0.0
  anytime: 'off'
  config: {}
- name: calibrated
  note: calibrate (the paper's two columns), evolve on the calibrated tables, deploy
  table: calibrated
  form: paper
  speeds: 1
  execution_noise: 0.0
  anytime: 'off'
  config: {}
- name: calibrated-full
  note: calibrate every term, evolve on those tables, deploy
  table: calibrated
  form: full
  speeds: 1
  execution_noise: 0.0
  anytime: 'off'
  config: {}
- name: calibrated-robust
  note: calibrate every term, evolve with robust evaluation, deploy
  table: calibrated
  form: full
  speeds: 1
  execution_noise: 1.0
  anytime: 'off'
  config:
    evaluator.noise_trials: 8
    evaluator.robust: mean
- name: calibrated-robust-regain
  note: calibrate every term, evolve the regain layout with robust evaluation, deploy
  table: calibrated
  form: full
  speeds: 1
  execution_noise: 1.0
  anytime: 'off'
  config:
    layout: regain
    evaluator.noise_trials: 8
    evaluator.robust: mean
- name: calibrated-speed
  note: calibrate every speed level, evolve the speed layout, deploy
  table: calibrated
  form: paper
  speeds: 4
  execution_noise: 0.0
  anytime: 'off'
  config:
    layout: speed
- name: anytime
  note: anytime learning, model update, from the default table
  table: default
  form: paper
  speeds: 1
  execution_noise: 0.0
  anytime: model
  config: {}
- name: anytime-robust
  note: anytime learning, model update from the full table, robust evaluation
  table: servobot_full
  form: paper
  speeds: 1
  execution_noise: 1.0
  anytime: model
  config:
    evaluator.noise_trials: 8
    evaluator.robust: mean
- name: calibrated-robust-anytime
  note: calibrate every term, evolve with robust evaluation and anytime learning (model
    update)
  table: calibrated
  form: full
  speeds: 1
  execution_noise: 1.0
  anytime: model
  config:
    evaluator.noise_trials: 8
    evaluator.robust: mean
- name: anytime-bias
  note: anytime learning, fitness biasing
  table: default
  form: paper
  speeds: 1
  execution_noise: 0.0
  anytime: bias
  config: {}
robot_seed: 3
deploy_trials: 5
config:
  seed: 1
  scheme: pal
  layout: paper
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
    gait_table: servobot
    gait_table_b: ''
    arena: paper
    rescore_trials: 20
    noise_trials: 1
    robust: mean
  anytime:
    robots: 'off'
    action: ''
    update: model
    every: 25
    stage1_every: 50
    extra_teams: 1
    predict_trials: 1000
    spread_table: ''
    scale_sd: 0.5
    distance_offset_sd: 1.0
    turn_offset_sd: 5.0
    bias_limit: 10.0
    bias_halving_bits: 8.0
    server_timeout: 10.0
    trial_timeout: 900.0
paper: '"at every n generations the computer runs tests on the actual robot and uses
  these results for fitness biasing in the GA [5] or in the co-evolution of model
  parameters [3]"; future work: "tests on the actual robot"'
summary:
  ideal:
    runs: 10
    measured_median: 0.0
    measured_iqr:
    - 0.0
    - 0.0
    runs_measured_above_1000: 0
    predicted_median: 1123.1356966633216
    reality_gap_median: -1.0
    reality_gap_iqr:
    - -1.0
    - -1.0
    gap_defined: 10
    predicted_run_median: 15625.0
    reality_gap_run_median: -1.0
    robot_trials_median: 0.0
    robot_minutes_median: 0.0
    hand_placements_median: 0.0
    runs_measured_above_0: 0
    deploy_trials_above_0: 0
    deploy_trials: 50
    deploy_ends: {}
  default:
    runs: 10
    measured_median: 0.0
    measured_iqr:
    - 0.0
    - 0.0
    runs_measured_above_1000: 0
    predicted_median: 1512.5084244703257
    reality_gap_median: -1.0
    reality_gap_iqr:
    - -1.0
    - -1.0
    gap_defined: 10
    predicted_run_median: 15561.202431987516
    reality_gap_run_median: -1.0
    robot_trials_median: 0.0
    robot_minutes_median: 0.0
    hand_placements_median: 0.0
    runs_measured_above_0: 0
    deploy_trials_above_0: 0
    deploy_trials: 50
    deploy_ends: {}
  calibrated:
    runs: 10
    measured_median: 27.3368177880952
    measured_iqr:
    - 11.010351804974654
    - 170.11581762941313
    runs_measured_above_1000: 1
    predicted_median: 1718.1368160598834
    reality_gap_median: -0.9793858747768995
    reality_gap_iqr:
    - -0.9958948261069391
    - -0.8726146212385328
    gap_defined: 10
    predicted_run_median: 15625.0
    reality_gap_run_median: -0.9981691484263527
    robot_trials_median: 192.0
    robot_minutes_median: 11.600000000000001
    hand_placements_median: 192.0
    runs_measured_above_0: 9
    deploy_trials_above_0: 27
    deploy_trials: 50
    deploy_ends: {}
  calibrated-full:
    runs: 10
    measured_median: 41.208531679530005
    measured_iqr:
    - 6.426519115929821
    - 282.70160389576
    runs_measured_above_1000: 2
    predicted_median: 1495.8613316203118
    reality_gap_median: -0.9744751725226464
    reality_gap_iqr:
    - -0.9929186210963552
    - -0.8779272657529698
    gap_defined: 10
    predicted_run_median: 15625.0
    reality_gap_run_median: -0.9970934206759009
    robot_trials_median: 374.0
    robot_minutes_median: 22.837500000000002
    hand_placements_median: 374.0
    runs_measured_above_0: 8
    deploy_trials_above_0: 23
    deploy_trials: 50
    deploy_ends: {}
  calibrated-robust:
    runs: 10
    measured_median: 1209.6906336354436
    measured_iqr:
    - 257.76675919313686
    - 2250.725354646841
    runs_measured_above_1000: 6
    predicted_median: 4649.183169705944
    reality_gap_median: -0.7341238552046038
    reality_gap_iqr:
    - -0.9566595991897052
    - -0.4962268599126044
    gap_defined: 10
    predicted_run_median: 4839.620328152087
    reality_gap_run_median: -0.7441152772371309
    robot_trials_median: 374.0
    robot_minutes_median: 22.837500000000002
    hand_placements_median: 374.0
    runs_measured_above_0: 10
    deploy_trials_above_0: 42
    deploy_trials: 50
    deploy_ends: {}
  calibrated-robust-regain:
    runs: 10
    measured_median: 810.7539454198081
    measured_iqr:
    - 347.18881499420814
    - 2792.3132942775665
    runs_measured_above_1000: 4
    predicted_median: 4151.450929204693
    reality_gap_median: -0.858575167454682
    reality_gap_iqr:
    - -0.9128271164140516
    - -0.09545758133636018
    gap_defined: 10
    predicted_run_median: 3629.6461448321397
    reality_gap_run_median: -0.8409358433931222
    robot_trials_median: 374.0
    robot_minutes_median: 22.837500000000002
    hand_placements_median: 374.0
    runs_measured_above_0: 10
    deploy_trials_above_0: 42
    deploy_trials: 50
    deploy_ends:
      left_arena: 49
      max_steps: 1
  calibrated-speed:
    runs: 10
    measured_median: 0.0
    measured_iqr:
    - 0.0
    - 0.0
    runs_measured_above_1000: 0
    predicted_median: 813.2287207879358
    reality_gap_median: -1.0
    reality_gap_iqr:
    - -1.0
    - -1.0
    gap_defined: 10
    predicted_run_median: 15625.0
    reality_gap_run_median: -1.0
    robot_trials_median: 750.0
    robot_minutes_median: 45.31250000000001
    hand_placements_median: 750.0
    runs_measured_above_0: 2
    deploy_trials_above_0: 3
    deploy_trials: 50
    deploy_ends: {}
  anytime:
    runs: 10
    measured_median: 5.132682497654827
    measured_iqr:
    - 0.0
    - 89.63119222309463
    runs_measured_above_1000: 0
    predicted_median: 1432.4963962536676
    reality_gap_median: -0.9613214091258427
    reality_gap_iqr:
    - -1.0
    - -0.9349173158768775
    gap_defined: 10
    predicted_run_median: 15175.260207049436
    reality_gap_run_median: -0.9948323345504019
    robot_trials_median: 50.0
    robot_minutes_median: 30.80041666666667
    hand_placements_median: 50.0
    runs_measured_above_0: 6
    deploy_trials_above_0: 27
    deploy_trials: 50
    deploy_ends: {}
  anytime-robust:
    runs: 10
    measured_median: 141.60833209622447
    measured_iqr:
    - 6.664693917941971
    - 795.1247440224672
    runs_measured_above_1000: 3
    predicted_median: 2728.8972407437495
    reality_gap_median: -0.8758963038566567
    reality_gap_iqr:
    - -0.9881633365444915
    - -0.43552874318712687
    gap_defined: 10
    predicted_run_median: 2088.3309329228414
    reality_gap_run_median: -0.827942798368018
    robot_trials_median: 50.0
    robot_minutes_median: 35.585416666666674
    hand_placements_median: 50.0
    runs_measured_above_0: 8
    deploy_trials_above_0: 31
    deploy_trials: 50
    deploy_ends: {}
  calibrated-robust-anytime:
    runs: 10
    measured_median: 898.6533021172988
    measured_iqr:
    - 310.56536289240523
    - 2324.3870195877575
    runs_measured_above_1000: 5
    predicted_median: 3986.3662408836535
    reality_gap_median: -0.7993273845812063
    reality_gap_iqr:
    - -0.9272492851369029
    - -0.4266181739611058
    gap_defined: 10
    predicted_run_median: 4220.37877205143
    reality_gap_run_median: -0.7626645507241978
    robot_trials_median: 424.0
    robot_minutes_median: 57.62541666666667
    hand_placements_median: 424.0
    runs_measured_above_0: 10
    deploy_trials_above_0: 38
    deploy_trials: 50
    deploy_ends:
      left_arena: 50
  anytime-bias:
    runs: 10
    measured_median: 0.0
    measured_iqr:
    - 0.0
    - 0.0
    runs_measured_above_1000: 0
    predicted_median: 1305.0161606520244
    reality_gap_median: -1.0
    reality_gap_iqr:
    - -1.0
    - -1.0
    gap_defined: 10
    predicted_run_median: 1562.5000000000011
    reality_gap_run_median: -1.0
    robot_trials_median: 40.0
    robot_minutes_median: 10.887083333333335
    hand_placements_median: 40.0
    runs_measured_above_0: 0
    deploy_trials_above_0: 0
    deploy_trials: 50
    deploy_ends: {}
wall_s: 2.3
jobs_wall_s_sum: 8277.9

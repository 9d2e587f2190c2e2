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
- calibrated
- robots
condition_specs:
- name: ideal
  note: evolve on the ideal table, deploy
  table: ideal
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
- name: robots
  note: the recipe for real robots (config robots) on tables of every term
  table: calibrated
  form: full
  speeds: 1
  execution_noise: 0.0
  anytime: 'off'
  config:
    evaluator.noise_trials: 8
    evaluator.robust: mean
  arena:
    oblique_threshold: 60.0
    contact_turn: 0.0
    face_friction: 0.0
    pusher_pace: held
    box_load: 0.5
    execution_noise: 1.0
  recipe: robots
robot_seed: 23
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
    deploy_ends:
      left_arena: 50
  calibrated:
    runs: 10
    measured_median: 186.78919321209366
    measured_iqr:
    - 13.656897610576662
    - 620.258513115607
    runs_measured_above_1000: 1
    predicted_median: 645.1453870046623
    reality_gap_median: -0.8512702986260827
    reality_gap_iqr:
    - -0.9912710473708737
    - 0.02419024752464073
    gap_defined: 10
    predicted_run_median: 15578.370212382797
    reality_gap_run_median: -0.9880121794838548
    robot_trials_median: 192.0
    robot_minutes_median: 11.600000000000001
    hand_placements_median: 192.0
    runs_measured_above_0: 9
    deploy_trials_above_0: 31
    deploy_trials: 50
    deploy_ends:
      left_arena: 49
      max_steps: 1
  robots:
    runs: 10
    measured_median: 590.3733372318538
    measured_iqr:
    - 201.50358211127474
    - 1077.5784385834909
    runs_measured_above_1000: 3
    predicted_median: 3364.0245428496764
    reality_gap_median: -0.8513624403408033
    reality_gap_iqr:
    - -0.9182618680736003
    - -0.7530882760302475
    gap_defined: 10
    predicted_run_median: 3926.524638299299
    reality_gap_run_median: -0.8687618200580385
    robot_trials_median: 374.0
    robot_minutes_median: 22.837500000000002
    hand_placements_median: 374.0
    runs_measured_above_0: 10
    deploy_trials_above_0: 38
    deploy_trials: 50
    deploy_ends:
      left_arena: 50
wall_s: 0.9
jobs_wall_s_sum: 1745.5

# `make anytime`: the conditions it compares on the same runs and lab robots, and how each gets
# its model (doc/experiments.md, "The experiment: `make anytime`"). Validated on load
# (pal_evolver/anytime_experiment.py, load_conditions). A condition's keys:
#   name            its name in --conditions, results files and BENCH lines
#   note            what it does, for the table
#   table           ideal | default (servobot_sim's default, robot A's) | calibrated (both
#                   robots calibrated in-process before evolving) | a gait table's name
#   form            calibrated only: paper (the paper's two columns) | full (every term)
#   speeds          calibrated only: speed levels measured, 1 (the paper's) .. 4
#   execution_noise evolution's arena gets this execution noise (0: the arena's own); 1 is
#                   the spread the table measured
#   anytime         off | model (model update) | bias (fitness biasing): robot tests in the run
#   recipe          a shipped named config (pal_evolver/config/NAME.yaml) laid first, its arena
#                   included: the recipe a user runs, as they run it
#   config          evolver keys laid over the experiment's config (never the table, arena
#                   or anytime.robots keys, which the condition sets)
# Robust evaluation: the mean of K = 8 noisy trials. The mean, because what deployment measures
# is a team's mean over its trials; K = 8 from probes on robot seeds 3 to 10 (doc/experiments.md,
# "Teams that work on the robots").
description: the models a team can be evolved on before it meets the lab robots
# plain `make anytime`: the recipe against the ideal table and the paper's calibration, on the
# held-out robots (--robot-seed 23); `--conditions all` is every condition but the recipe
default: [ideal, calibrated, robots]
conditions:
  - name: ideal
    note: evolve on the ideal table, deploy
    table: ideal
  - name: default
    note: evolve on the default table, deploy
    table: default
  - name: calibrated
    note: calibrate (the paper's two columns), evolve on the calibrated tables, deploy
    table: calibrated
    form: paper
  - name: calibrated-full
    note: calibrate every term, evolve on those tables, deploy
    table: calibrated
    form: full
  - name: calibrated-robust
    note: calibrate every term, evolve with robust evaluation, deploy
    table: calibrated
    form: full
    execution_noise: 1.0
    config: {evaluator: {noise_trials: 8, robust: mean}}
  - name: calibrated-robust-regain
    note: calibrate every term, evolve the regain layout with robust evaluation, deploy
    table: calibrated
    form: full
    execution_noise: 1.0
    config: {layout: regain, evaluator: {noise_trials: 8, robust: mean}}
  - name: calibrated-speed
    note: calibrate every speed level, evolve the speed layout, deploy
    table: calibrated
    form: paper
    speeds: 4
    config: {layout: speed}
  - name: anytime
    note: anytime learning, model update, from the default table
    table: default
    anytime: model
  - name: anytime-robust
    note: anytime learning, model update from the full table, robust evaluation
    table: servobot_full
    anytime: model
    execution_noise: 1.0
    config: {evaluator: {noise_trials: 8, robust: mean}}
  - name: calibrated-robust-anytime
    note: calibrate every term, evolve with robust evaluation and anytime learning (model update)
    table: calibrated
    form: full
    anytime: model
    execution_noise: 1.0
    config: {evaluator: {noise_trials: 8, robust: mean}}
  - name: anytime-bias
    note: anytime learning, fitness biasing
    table: default
    anytime: bias
  - name: robots
    note: the recipe for real robots (config robots) on tables of every term
    table: calibrated
    form: full
    recipe: robots

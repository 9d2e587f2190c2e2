"""`make anytime`: does learning with the robots in the loop beat a model made without them?

doc/experiments.md, "The experiment: `make anytime`", gives what this module runs: the
conditions (ideal, default, calibrated, calibrated-speed, anytime, anytime-bias), the seeds of
each run's evolution and lab robots, the deployment with its measured fitness and reality gap,
and the output. The robot trials run in-process through servobot_lab.lab.run_team, the code of the
lab/run_team server, without the action. Each trial builds the lab afresh with its foot-slip
noise seeded by the trial, and every (run, condition) keeps its own evolve folder and writes its
result file when deployed: the experiment is reproducible and continues where it stopped.
"""
import argparse
import csv
import datetime
import math
import pathlib
import re
import sys
import time

import numpy as np
import yaml

from pal_evolver import anytime, cli, runner
from pal_evolver import config as config_mod
from pal_evolver.errors import RunError
from pal_evolver.evaluator import (
    STREAM_DEPLOYED,
    make_evaluator,
    model_from_resolved,
    resolve_model,
)
from pal_evolver.evolution import Evolution
from pal_evolver.plots import pyplot
from pal_evolver.run_files import atomic_write
from pal_evolver.runner import spec_difference, spec_label
from servobot_lab import calibrate, lab_robots
from servobot_lab import lab as lab_module
from servobot_sim import arena_config, gait_tables, genes, team_trial, yaml_files
from servobot_sim.resources import config_file
from servobot_sim.team_io import load_team_yaml

CONDITIONS_FILE = 'anytime.yaml'     # pal_evolver/config/: the conditions, as data
DEFAULT_RUNS = 10
DEFAULT_DEPLOY_TRIALS = 5
DEFAULT_ROBOT_SEED = 23         # held out: seeds 3 to 22 chose the recipe
SHIPPED_TABLE_SEED = 1          # the lab robot gait_table_servobot.yaml was measured on
STREAM_DEPLOY, STREAM_CALIBRATE, STREAM_LEARN = 1, 2, 3
CYCLE_S = 29 * 0.025            # s of one gait cycle at the Stamp's 25 ms pulse
ABOVE = 1000.0                  # a run "works" on the robots when it measures above this
PREDICT_TRIALS = 1000           # noisy trials of a deployed team's honest prediction
PAPER = ('"at every n generations the computer runs tests on the actual robot and uses these '
         'results for fitness biasing in the GA [5] or in the co-evolution of model parameters '
         '[3]"; future work: "tests on the actual robot"')


CONDITION_KEYS = ('name', 'note', 'table', 'form', 'speeds', 'execution_noise', 'anytime',
                  'recipe', 'config')
TABLE_SOURCES = ('ideal', 'default', 'calibrated')
# keys a condition's config may not set: the condition chooses them (a recipe, a named
# config of a user's, may set its arena and its anytime learning)
CONDITION_OWNS = ('evaluator.gait_table', 'evaluator.gait_table_b', 'evaluator.arena',
                  'anytime.robots', 'anytime.update')
RECIPE_OWNS = ('evaluator.gait_table', 'evaluator.gait_table_b', 'anytime.robots')
_NAME = re.compile(r'^[a-z][a-z0-9-]*$')


def load_conditions(path=None):
    """({name: condition}, default names) of the conditions file (default: the shipped
    config/anytime.yaml), validated; ValueError names the field and the allowed values."""
    path = pathlib.Path(path) if path is not None else config_file('pal_evolver',
                                                                   CONDITIONS_FILE)
    data = yaml_files.load_file(path)
    if not isinstance(data, dict) or set(data) - {'description', 'default', 'conditions'}:
        raise ValueError(f'{path}: a mapping of description, default and conditions')
    items = data.get('conditions')
    if not isinstance(items, list) or not items:
        raise ValueError(f'{path}: conditions must be a list of conditions')
    conditions = {}
    for i, item in enumerate(items):
        field = f'{path}: conditions[{i}]'
        condition = check_condition(item, field)
        if condition['name'] in conditions:
            raise ValueError(f'{field}.name = {condition["name"]!r} is listed twice')
        conditions[condition['name']] = condition
    default = data.get('default')
    if not isinstance(default, list) or not default or \
            any(name not in conditions for name in default):
        raise ValueError(f'{path}: default must list conditions of this file '
                         f'({", ".join(conditions)})')
    return conditions, list(default)


def check_condition(item, field):
    runner.check_entry(item, field, CONDITION_KEYS)
    name = item.get('name')
    if not isinstance(name, str) or not _NAME.match(name):
        raise ValueError(f'{field}.name = {name!r} must be lower-case letters, digits and -')
    field = f'{field} ({name})'
    out = {'name': name, 'note': item.get('note', ''), 'table': item.get('table'),
           'form': item.get('form', 'paper'), 'speeds': item.get('speeds', 1),
           'execution_noise': item.get('execution_noise', 0.0),
           'anytime': item.get('anytime', 'off'), 'config': {}}
    if not isinstance(out['note'], str):
        raise ValueError(f'{field}.note must be a string')
    table = out['table']
    if table not in TABLE_SOURCES and table not in gait_tables.GAIT_TABLES:
        raise ValueError(f'{field}.table = {table!r} is not one of '
                         f'{", ".join(TABLE_SOURCES + tuple(gait_tables.GAIT_TABLES))}')
    if table != 'calibrated' and ('form' in item or 'speeds' in item):
        raise ValueError(f'{field}: form and speeds are for table calibrated only')
    if out['form'] not in calibrate.FORMS:
        raise ValueError(f'{field}.form = {out["form"]!r} is not one of '
                         f'{", ".join(calibrate.FORMS)}')
    speeds = out['speeds']
    if isinstance(speeds, bool) or not isinstance(speeds, int) or \
            not 1 <= speeds <= genes.SPEED_LEVELS:
        raise ValueError(f'{field}.speeds = {speeds!r} is out of range 1..{genes.SPEED_LEVELS}')
    noise = out['execution_noise']
    out['execution_noise'] = arena_config.OPTIONS['execution_noise'].check(
        f'{field}.execution_noise', noise)
    if out['anytime'] not in ('off',) + config_mod.ANYTIME_UPDATES:
        raise ValueError(f'{field}.anytime = {out["anytime"]!r} is not one of off, '
                         f'{", ".join(config_mod.ANYTIME_UPDATES)}')
    overrides = item.get('config', {})
    try:
        flat = config_mod.flatten(overrides if overrides is not None else {}, f'{field}.config')
    except ValueError as exc:
        raise ValueError(str(exc)) from None
    owned = sorted(set(flat) & set(CONDITION_OWNS))
    if owned:
        raise ValueError(f'{field}.config.{owned[0]}: the condition sets it (table, '
                         'execution_noise, anytime)')
    for key, value in flat.items():
        flat[key] = config_mod.SCHEMA[key].check(f'{field}.config.{key}', value)
    recipe = item.get('recipe')
    if recipe is not None:
        if recipe not in config_mod.NAMED_CONFIGS:
            raise ValueError(f'{field}.recipe = {recipe!r} is not one of '
                             f'{", ".join(config_mod.NAMED_CONFIGS)}')
        if out['execution_noise'] > 0:
            raise ValueError(f'{field}: a recipe brings its own arena (no execution_noise)')
        laid = config_mod.read_file(recipe)
        owned = sorted(set(laid) & set(RECIPE_OWNS))
        if owned:
            raise ValueError(f"recipe {recipe}: {owned[0]} is the condition's (its table, "
                             'its robots)')
        update = laid.get('anytime.update')
        if update is not None and out['anytime'] not in ('off', update):
            raise ValueError(f'{field}.anytime = {out["anytime"]!r}: the recipe {recipe} '
                             f'learns by anytime.update = {update!r}')
        if 'evaluator.arena' in laid:   # by content: the spec holds no installed path
            out['arena'] = arena_config.arena_options(laid.pop('evaluator.arena'),
                                                      f'recipe {recipe}: evaluator.arena')
        flat = dict(laid, **flat)
        out['recipe'] = recipe
    out['config'] = flat
    return out


def parser():
    p = argparse.ArgumentParser(
        prog='anytime', description='Anytime learning on lab robots against a model made '
        'without them (the default table) and a calibration: the fitness measured on the '
        'robots, the reality gap and the robot trials each spent.')
    cli.add_config_flags(p)
    p.add_argument('--runs', type=int, default=DEFAULT_RUNS,
                   help=f'runs per condition, 1..{runner.RUNS_MAX} (default {DEFAULT_RUNS})')
    p.add_argument('--conditions', default=None,
                   help='comma-separated names of conditions of config/anytime.yaml, or all '
                   "(every one but the recipe; default: the file's default list, default "
                   'only when the default table is not ideal)')
    p.add_argument('--robot-seed', type=int, default=DEFAULT_ROBOT_SEED,
                   help='run i uses lab robots of deviation seeds S + 2i and S + 2i + 1 '
                   f'(default {DEFAULT_ROBOT_SEED}, the held-out robots; 3 chose the recipe; '
                   'at least 2: seed 1 is the robot the shipped table was measured on)')
    p.add_argument('--deploy-trials', type=int, default=DEFAULT_DEPLOY_TRIALS,
                   help=f'robot trials of each final team, 1..100 (default '
                   f'{DEFAULT_DEPLOY_TRIALS})')
    p.add_argument('--jobs', type=int, default=None, help='jobs at a time (default: the cores)')
    p.add_argument('--output', metavar='DIR', help='output folder (default '
                   'runs/anytime-<arena>-<table>/); '
                   'running again with the same folder continues it')
    p.add_argument('--quiet', action='store_true', help='no progress line')
    return p


def check_options(args):
    runner.check_runs(args.runs)
    if not 1 <= args.deploy_trials <= 100:
        raise ValueError(f'--deploy-trials = {args.deploy_trials} is out of range 1..100')
    if args.robot_seed < 2 or args.robot_seed + 2 * args.runs > 2 ** 62:
        raise ValueError(f'--robot-seed = {args.robot_seed} is out of range 2..2^62 (seed '
                         f'{SHIPPED_TABLE_SEED} is the robot the shipped table was measured on)')
    if args.jobs is not None and not 1 <= args.jobs <= 256:
        raise ValueError(f'--jobs = {args.jobs} is out of range 1..256')
    known, default = load_conditions()
    if args.conditions is None:
        names = [c for c in default if c != 'default' or gait_tables.DEFAULT_GAIT_TABLE != 'ideal']
    elif args.conditions.strip() == 'all':
        names = [name for name, c in known.items() if 'recipe' not in c]
    else:
        names = [c.strip() for c in args.conditions.split(',') if c.strip()]
        bad = [c for c in names if c not in known]
        if bad or not names or len(set(names)) != len(names):
            raise ValueError(f'--conditions = {args.conditions!r}: give all, or distinct names '
                             f'of {", ".join(known)}')
    return [known[name] for name in names]


# --------------------------------------------------------------------------------------------
# One job: one condition of one run

def _atomic_yaml(path, data):
    atomic_write(path, yaml.safe_dump(data, sort_keys=False), encoding='utf-8')


def _finite(x):
    return None if x is None or not math.isfinite(float(x)) else float(x)


def calibrate_robots(seeds, arena, folder, speeds=(0,), form='paper'):
    """Both robots calibrated in-process (the calibration's noise seeded per robot), at the
    speed levels `speeds`, in table form `form`; returns the tables' files, and the robot
    trials (runs from a hand placement) and gait cycles the calibration spent."""
    files, runs, cycles = {}, 0, 0
    design = 'none' if form == 'paper' else 'nodes'
    gaits = calibrate.speed_codes(calibrate.GAITS, speeds)
    for robot in ('a', 'b'):
        noise = {robot: lab_robots.noise_seed(seeds[robot], STREAM_CALIBRATE)}
        lab = lab_module.Lab(lab_module.LabConfig(), seeds=seeds, noise_seeds=noise)
        result = calibrate.calibrate_lab(robot, lab=lab, form=form, gaits=gaits, design=design)
        path = folder / f'gait_table_{robot}.yaml'
        calibrate.write_table(result, path, [f'in-process lab robot {robot}, deviation seed '
                                             f'{seeds[robot]} (pal_evolver anytime)'])
        files[robot] = str(path.resolve())
        n, placements, _ = calibrate.robot_time(gaits, result.repetitions, result.cycles,
                                                design)
        runs += placements
        cycles += n
    return files, runs, cycles


def _arena_file(options, folder, description):
    path = folder / 'arena.yaml'
    _atomic_yaml(path, {'description': description, **options})
    return str(path.resolve())


def _noisy_arena(config, noise, folder):
    """An arena file: the config's arena with this execution noise; its path."""
    options = arena_config.arena_options(config['evaluator.arena'], 'evaluator.arena')
    options['execution_noise'] = noise
    return _arena_file(options, folder, f"the experiment's arena, execution noise {noise:g}")


def condition_config(condition, config, seeds, arena, folder):
    """(the evolver config, robot trials and gait cycles spent before evolving) of a
    condition: its table (calibrating both robots first for table calibrated), its arena's
    execution noise, its anytime learning and its config keys."""
    config = dict(config, **condition['config'])
    trials = cycles = 0
    table = condition['table']
    if table == 'calibrated':
        files, trials, cycles = calibrate_robots(seeds, arena, folder,
                                                 range(condition['speeds']), condition['form'])
        config['evaluator.gait_table'], config['evaluator.gait_table_b'] = files['a'], files['b']
    elif table != 'default':
        config['evaluator.gait_table'], config['evaluator.gait_table_b'] = table, ''
    if condition['execution_noise'] > 0:
        config['evaluator.arena'] = _noisy_arena(config, condition['execution_noise'], folder)
    if 'arena' in condition:
        config['evaluator.arena'] = _arena_file(condition['arena'], folder,
                                                f'the arena of recipe {condition["recipe"]}')
    if condition['anytime'] != 'off':
        config['anytime.robots'], config['anytime.update'] = 'lab', condition['anytime']
    return config_mod.absolute_paths(config_mod.validate(config)), trials, cycles


def final_model(output):
    """(arena, tables) of the model an evolve folder's run ended on: its last model version
    (anytime learning's model update), else the model it started with."""
    with open(output / 'config.yaml') as f:
        saved = yaml_files.load(f)
    arena, tables = model_from_resolved(saved['resolved'], str(output / 'config.yaml'))
    models = output / anytime.MODELS_CSV
    if models.exists():
        with open(models, newline='') as f:
            last = list(csv.DictReader(f))[-1]
        if int(last['version']) > 0:
            tables = tuple(gait_tables.load_gait_table(str(output / last[f'file_{r}']))
                           for r in ('a', 'b'))
    return arena, tables


def honest_prediction(output, team, seed):
    """The deployed team's honest prediction: its mean fitness under the noise of the model it
    was evolved on (a table without a spread takes servobot's, as anytime learning does),
    on the experiment's own stream."""
    arena, tables = final_model(output)
    spread = gait_tables.load_gait_table('servobot')
    return anytime.honest_prediction(arena, tables, (spread, spread), team.genes_a, team.genes_b,
                                     (seed, STREAM_DEPLOYED, 0), PREDICT_TRIALS)


def run_condition(job):
    """Run one job (runner.run_local's worker function); returns its result, or {'finished':
    False} when stopped. The result file is written once the team is deployed."""
    result_path = pathlib.Path(job['result'])
    if result_path.exists():
        with open(result_path) as f:
            return yaml.safe_load(f)
    started = time.perf_counter()
    folder = pathlib.Path(job['folder'])
    folder.mkdir(parents=True, exist_ok=True)
    arena = arena_config.ArenaConfig(**job['arena'])
    seeds = {'a': job['robot_seeds'][0], 'b': job['robot_seeds'][1]}
    condition = job['condition']
    robots = None
    config, learn_trials, learn_cycles = condition_config(condition, job['config'], seeds,
                                                          arena, folder)
    if condition['anytime'] != 'off':
        robots = lab_robots.LabRobots((seeds['a'], seeds['b']), stream=STREAM_LEARN)
    output = folder / 'evolve'

    def report(evolution, record, changed):
        runner.report(job['name'], record['stage'], record['generation'], record['trials'],
                      evolution.finished)
    if (output / 'result.yaml').exists():
        evolution = None
    elif (output / 'checkpoint.npz').exists():
        evolution = Evolution.resume(output, on_generation=report, robots=robots)
    else:
        config = config_mod.validate(config)
        evolution = Evolution(config, make_evaluator(config), output, report, robots=robots)
        evolution.start(restart=True)
    if evolution is not None:
        evolution.run(runner.stop_event())
        if not evolution.finished:
            return {'name': job['name'], 'finished': False}
    team = load_team_yaml(output / 'elite_team.yaml')
    predicted = float(team.fitness)
    curve = []
    if condition['anytime'] != 'off':
        with open(output / anytime.ROWS_CSV, newline='') as f:
            rows = list(csv.DictReader(f))
        before = learn_trials          # a calibration's runs, if it had one
        learn_trials += len(rows)
        learn_cycles += sum(int(r['steps']) for r in rows)
        curve = [[before + int(r['robot_trial']), float(r['measured_fitness'])] for r in rows
                 if int(r['team']) == 0]
    honest = honest_prediction(output, team, job['config']['seed'])
    deploy = lab_robots.LabRobots((seeds['a'], seeds['b']), stream=STREAM_DEPLOY)
    trials = [deploy.run_team(team.genes_a, team.genes_b, arena.max_steps, (0, 0, j))
              for j in range(job['deploy_trials'])]
    measured = [t.fitness for t in trials]
    mean = float(np.mean(measured))
    result = {'name': job['name'], 'finished': True, 'spec': job['spec'],
              'run': job['run'], 'condition': condition['name'], 'seed': job['config']['seed'],
              'robot_seeds': list(job['robot_seeds']),
              'predicted_fitness': predicted, 'measured_fitness': mean,
              'deploy_fitness': [float(m) for m in measured],
              'deploy_ends': [[t.end_reason, int(t.steps)] for t in trials],
              'reality_gap': _finite(team_trial.reality_gap(mean, predicted)),
              'predicted_noisy': honest,
              'reality_gap_noisy': _finite(team_trial.reality_gap(mean, honest)),
              'robot_trials': int(learn_trials), 'robot_cycles': int(learn_cycles),
              'curve': curve, 'wall_s': round(time.perf_counter() - started, 3)}
    _atomic_yaml(result_path, result)
    return result


# --------------------------------------------------------------------------------------------
# The experiment

def default_table_and_arena():
    """The names servobot_sim uses by default, the arena's option values and the table's
    sha256: what the figures were made on."""
    resolved = resolve_model(config_mod.default_config())
    return {'arena': arena_config.DEFAULT_ARENA, 'arena_options': dict(resolved['arena']),
            'gait_table': gait_tables.DEFAULT_GAIT_TABLE,
            'gait_table_sha256': resolved['gait_tables']['a']['sha256']}


def jobs_for(config, conditions, runs, robot_seed, deploy_trials, output, model_info):
    jobs = []
    for i in range(runs):
        seed = (config['seed'] + i) % (config_mod.SEED_MAX + 1)
        seeds = (robot_seed + 2 * i, robot_seed + 2 * i + 1)
        for condition in conditions:
            name = f'run-{i + 1}-{condition["name"]}'
            spec = {'condition': condition, 'seed': seed, 'robot_seeds': list(seeds),
                    'deploy_trials': deploy_trials,
                    'config': config_mod.nest({k: v for k, v in config.items()
                                               if k != 'seed'}),
                    'arena': model_info['arena_options'],
                    'prior_table': model_info['gait_table_sha256']}
            jobs.append({'name': name, 'run': i + 1, 'condition': condition,
                         'config': dict(config, seed=seed), 'robot_seeds': seeds,
                         'deploy_trials': deploy_trials, 'arena': model_info['arena_options'],
                         'spec': spec, 'folder': str(output / 'runs' / f'run-{i + 1}' /
                                                     condition['name']),
                         'result': str(output / 'results' / f'{name}.yaml')})
    return jobs


def check_saved(jobs):
    """Refuse a results file made with other settings (naming the field), before any work."""
    for job in jobs:
        path = pathlib.Path(job['result'])
        if not path.exists():
            continue
        try:
            with open(path) as f:
                saved = yaml.safe_load(f)
        except (OSError, yaml.YAMLError) as exc:
            raise ValueError(f'{path}: cannot read it ({exc}); delete it to run that job '
                             'again') from None
        differs = spec_difference((saved or {}).get('spec'), job['spec'])
        if differs:
            raise ValueError(f'{path} was made with other settings ({differs} differs): use '
                             'another --output, or the settings it was made with')


def quartiles(values):
    v = [x for x in values if x is not None and math.isfinite(x)]
    if not v:
        return math.nan, math.nan, math.nan
    q1, med, q3 = np.percentile(v, [25, 50, 75])
    return float(med), float(q1), float(q3)


def summarise(results, conditions):
    """Per condition (in order): the measured fitness on the lab robots, the prediction and
    the reality gap, and what learning cost on the robots."""
    out = {}
    for condition in conditions:
        c = condition['name']
        rs = [r for r in results if r['condition'] == c]
        measured = quartiles([r['measured_fitness'] for r in rs])
        gap = quartiles([r['reality_gap_noisy'] for r in rs])
        predicted = quartiles([r['predicted_noisy'] for r in rs])
        trials = quartiles([r['robot_trials'] for r in rs])[0]
        out[c] = {'runs': len(rs), 'measured_median': measured[0],
                  'measured_iqr': [measured[1], measured[2]],
                  'runs_measured_above_1000': sum(1 for r in rs
                                                  if r['measured_fitness'] > ABOVE),
                  # against the honest (noisy) prediction; the run's own figure beside it
                  'predicted_median': predicted[0],
                  'reality_gap_median': gap[0], 'reality_gap_iqr': [gap[1], gap[2]],
                  'gap_defined': sum(1 for r in rs if r['reality_gap_noisy'] is not None),
                  'predicted_run_median': quartiles([r['predicted_fitness'] for r in rs])[0],
                  'reality_gap_run_median': quartiles([r['reality_gap'] for r in rs])[0],
                  'robot_trials_median': trials,
                  'robot_minutes_median': quartiles([r['robot_cycles'] * CYCLE_S / 60.0
                                                     for r in rs])[0],
                  # every robot trial, calibration run or team trial, starts from one
                  'hand_placements_median': trials,
                  'runs_measured_above_0': sum(1 for r in rs if r['measured_fitness'] > 0),
                  'deploy_trials_above_0': sum(1 for r in rs for m in r['deploy_fitness']
                                               if m > 0),
                  'deploy_trials': sum(len(r['deploy_fitness']) for r in rs),
                  'deploy_ends': _ends(rs)}
    return out


def _ends(results):
    """How the deployment trials ended: {end reason: trials}."""
    ends = {}
    for r in results:
        for reason, _ in r.get('deploy_ends', ()):
            ends[reason] = ends.get(reason, 0) + 1
    return dict(sorted(ends.items()))


def bench_name(condition):
    return condition.replace('-', '_')


def _n(v, fmt='{:,.0f}'):
    return 'n/a' if v is None or not math.isfinite(v) else fmt.format(v)


def format_table(summary, model_info, notes):
    lines = [f'arena {model_info["arena"]}, default table {model_info["gait_table"]}', '',
             '| condition | runs | measured fitness: median (IQR) | runs measured > 1,000 | '
             'predicted, noisy (median) | reality gap against it: median (IQR) | '
             'predicted by the run (median) | robot trials spent (median) | '
             'robot time (min, median) | hand placements (median) |',
             '|---|---|---|---|---|---|---|---|---|---|']
    for c, s in summary.items():
        lines.append(
            f'| {c}: {notes[c]} | {s["runs"]} | {_n(s["measured_median"])} '
            f'({_n(s["measured_iqr"][0])} - {_n(s["measured_iqr"][1])}) | '
            f'{s["runs_measured_above_1000"]} | '
            f'{_n(s["predicted_median"])} | {_n(s["reality_gap_median"], "{:+.3f}")} '
            f'({_n(s["reality_gap_iqr"][0], "{:+.3f}")} - '
            f'{_n(s["reality_gap_iqr"][1], "{:+.3f}")}) | {_n(s["predicted_run_median"])} | '
            f'{_n(s["robot_trials_median"])} | {_n(s["robot_minutes_median"], "{:.1f}")} | '
            f'{_n(s["hand_placements_median"])} |')
    ends = [f'{c} ' + ', '.join(f'{reason} {n}' for reason, n in s['deploy_ends'].items())
            for c, s in summary.items() if s['deploy_ends']]
    if ends:
        lines += ['', 'How the deployment trials ended: ' + '; '.join(ends) + '.']
    return '\n'.join(lines)


def plot(results, summary, path, model_info):
    plt = pyplot()
    fig, (ax, gx) = plt.subplots(1, 2, figsize=(14, 5.5), gridspec_kw={'width_ratios': [3, 2]})
    palette = plt.get_cmap('tab20')
    colours = {c: palette(i % 20) for i, c in enumerate(summary)}
    top = [1000.0]
    for c, s in summary.items():
        rs = [r for r in results if r['condition'] == c]
        if rs and rs[0]['curve']:
            length = min(len(r['curve']) for r in rs)
            x = [float(np.median([r['curve'][j][0] for r in rs])) for j in range(length)]
            values = np.array([[r['curve'][j][1] for j in range(length)] for r in rs])
            med = np.median(values, axis=0)
            q1, q3 = np.percentile(values, [25, 75], axis=0)
            ax.plot(x, med, color=colours[c], lw=1.2,
                    label=f'{c}: elite at each robot test (median)')
            ax.fill_between(x, q1, q3, color=colours[c], alpha=0.15)
            top.append(float(np.max(q3)))
        x = s['robot_trials_median']
        lo, hi = s['measured_iqr']
        top.append(float(hi))
        ax.errorbar([x], [s['measured_median']],
                    yerr=[[s['measured_median'] - lo], [hi - s['measured_median']]],
                    fmt='o', ms=7, capsize=4, color=colours[c],
                    label=f'{c}: final team deployed (median, IQR)')
    ax.set(xlabel='robot trials spent learning (calibration runs or team trials)',
           ylabel='fitness measured on the lab robots (max 15,625)',
           ylim=(-0.03 * min(15625.0, 1.15 * max(top)), min(15625.0, 1.15 * max(top))),
           title=f'measured fitness against robot trials (arena {model_info["arena"]}, '
           f'default table {spec_label(model_info["gait_table"])})')
    ax.legend(fontsize=6, loc='upper left', bbox_to_anchor=(0.0, -0.16), ncol=2)
    data = [[r['reality_gap_noisy'] for r in results if r['condition'] == c and
             r['reality_gap_noisy'] is not None] for c in summary]
    gx.boxplot([d if d else [math.nan] for d in data])
    gx.set_xticks(range(1, len(summary) + 1), list(summary), rotation=30, ha='right',
                  fontsize=8)
    gx.axhline(0.0, color='grey', lw=0.8, ls=':')
    gx.set(ylabel='reality gap (measured - predicted) / predicted',
           title='reality gap per run, against the noisy prediction')
    fig.tight_layout()
    fig.savefig(path, dpi=100, bbox_inches='tight')
    plt.close(fig)


def main(argv=None):
    args = parser().parse_args(sys.argv[1:] if argv is None else argv)
    try:
        conditions = check_options(args)
        config = cli.config_from(args)
        if config['anytime.robots'] != 'off':
            raise ValueError('anytime.robots: the experiment chooses its robots per condition '
                             '(leave it off)')
        model_info = default_table_and_arena()
        resolved = resolve_model(config)
        model_info['arena_options'] = dict(resolved['arena'])
        model_info['gait_table'] = config['evaluator.gait_table']
        model_info['gait_table_sha256'] = resolved['gait_tables']['a']['sha256']
        output = pathlib.Path(args.output or f'runs/anytime-{spec_label(model_info["arena"])}-'
                              f'{spec_label(model_info["gait_table"])}')
        jobs = jobs_for(config, conditions, args.runs, args.robot_seed, args.deploy_trials,
                        output, model_info)
        check_saved(jobs)
        (output / 'results').mkdir(parents=True, exist_ok=True)
    except (ValueError, RunError, OSError) as exc:
        return cli.fail('anytime', exc)
    started = time.perf_counter()
    processes = args.jobs or cli.cpu_count()
    per_job = config['stage2.generations'] + 1
    progress = runner.MultiProgress(jobs, per_job, enabled=False if args.quiet else None)
    try:
        results = runner.run_local(jobs, processes, progress, function=run_condition)
    except (RuntimeError, RunError, ValueError, OSError) as exc:
        progress.close()
        return cli.fail('anytime', exc, code=1)
    progress.close()
    wall = time.perf_counter() - started
    unfinished = [r for r in results if not r.get('finished')]
    if unfinished:
        print(f'anytime: stopped with {len(unfinished)} of {len(jobs)} jobs unfinished; run '
              f'the same command again to continue (--output {output})', file=sys.stderr)
        return cli.EXIT_STOPPED
    summary = summarise(results, conditions)
    table = format_table(summary, model_info, {c['name']: c['note'] for c in conditions})
    print(table)
    plot(results, summary, output / 'anytime.png', model_info)
    jobs_wall = sum(r['wall_s'] for r in results)
    record = {'date': datetime.date.today().isoformat(), 'model': model_info,
              'runs': args.runs, 'conditions': [c['name'] for c in conditions],
              'condition_specs': conditions, 'robot_seed': args.robot_seed,
              'deploy_trials': args.deploy_trials, 'config': config_mod.nest(config),
              'paper': PAPER, 'summary': summary, 'wall_s': round(wall, 1),
              'jobs_wall_s_sum': round(jobs_wall, 1)}
    _atomic_yaml(output / 'anytime.yaml', record)
    with open(output / 'anytime.md', 'w', encoding='utf-8') as f:
        f.write(f'# Anytime learning on lab robots\n\n{table}\n\nThe paper: {PAPER}.\n\n'
                f'Wall time {wall:.1f} s for this invocation (jobs done earlier are read '
                f'back), {jobs_wall:.1f} s of job time in all.\n')
    print(f'plot: {output / "anytime.png"}; tables: {output / "anytime.md"}')
    for c, s in summary.items():
        print(f'BENCH anytime_measured_fitness_{bench_name(c)} {s["measured_median"]:.1f}')
    for c, s in summary.items():
        print(f'BENCH anytime_runs_above_1000_{bench_name(c)} {s["runs_measured_above_1000"]}')
    for c, s in summary.items():
        print(f'BENCH anytime_reality_gap_{bench_name(c)} {s["reality_gap_median"]:.4f}')
    if 'anytime' in summary:
        print(f'BENCH anytime_robot_trials {summary["anytime"]["robot_trials_median"]:.0f}')
    print(f'BENCH anytime_jobs_wall_s {jobs_wall:.1f}')
    print(f'BENCH anytime_wall_s {wall:.1f}')
    return cli.EXIT_OK


if __name__ == '__main__':
    sys.exit(main())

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
import sys
import time

import numpy as np
import yaml

from pal_evolver import anytime, cli, runner
from pal_evolver import config as config_mod
from pal_evolver.errors import RunError
from pal_evolver.evaluator import make_evaluator, resolve_model
from pal_evolver.evolution import Evolution
from pal_evolver.plots import pyplot
from pal_evolver.run_files import atomic_write
from pal_evolver.runner import spec_difference, spec_label
from servobot_lab import calibrate, lab_robots
from servobot_lab import lab as lab_module
from servobot_sim import arena_config, gait_tables, genes, team_trial
from servobot_sim.team_io import load_team_yaml

CONDITIONS = ('ideal', 'default', 'calibrated', 'calibrated-speed', 'anytime', 'anytime-bias')
DEFAULT_CONDITIONS = ('ideal', 'default', 'calibrated', 'anytime')
DEFAULT_RUNS = 10
DEFAULT_DEPLOY_TRIALS = 5
DEFAULT_ROBOT_SEED = 3
SHIPPED_TABLE_SEED = 1          # the lab robot gait_table_servobot.yaml was measured on
STREAM_DEPLOY, STREAM_CALIBRATE, STREAM_LEARN = 1, 2, 3
CYCLE_S = 29 * 0.025            # s of one gait cycle at the Stamp's 25 ms pulse
BENCH_NAMES = {'ideal': 'ideal', 'default': 'default', 'calibrated': 'calibrated',
               'calibrated-speed': 'calibrated_speed', 'anytime': 'anytime',
               'anytime-bias': 'anytime_bias'}
PAPER = ('"at every n generations the computer runs tests on the actual robot and uses these '
         'results for fitness biasing in the GA [5] or in the co-evolution of model parameters '
         '[3]"; future work: "tests on the actual robot"')


def parser():
    p = argparse.ArgumentParser(
        prog='anytime', description='Anytime learning on lab robots against a model made '
        'without them (the default table) and a calibration: the fitness measured on the '
        'robots, the reality gap and the robot trials each spent.')
    cli.add_config_flags(p)
    p.add_argument('--runs', type=int, default=DEFAULT_RUNS,
                   help=f'runs per condition, 1..{runner.RUNS_MAX} (default {DEFAULT_RUNS})')
    p.add_argument('--conditions', default=None,
                   help=f'comma-separated, of {", ".join(CONDITIONS)} (default '
                   f'{",".join(DEFAULT_CONDITIONS)}; default only when the default table is not '
                   'ideal)')
    p.add_argument('--robot-seed', type=int, default=DEFAULT_ROBOT_SEED,
                   help='run i uses lab robots of deviation seeds S + 2i and S + 2i + 1 '
                   f'(default {DEFAULT_ROBOT_SEED}; at least 2: seed 1 is the robot the shipped '
                   'table was measured on)')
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
    if args.conditions is None:
        return [c for c in DEFAULT_CONDITIONS
                if c != 'default' or gait_tables.DEFAULT_GAIT_TABLE != 'ideal']
    conditions = [c.strip() for c in args.conditions.split(',') if c.strip()]
    bad = [c for c in conditions if c not in CONDITIONS]
    if bad or not conditions or len(set(conditions)) != len(conditions):
        raise ValueError(f'--conditions = {args.conditions!r}: give distinct names of '
                         f'{", ".join(CONDITIONS)}')
    return conditions


# --------------------------------------------------------------------------------------------
# One job: one condition of one run

def _atomic_yaml(path, data):
    atomic_write(path, yaml.safe_dump(data, sort_keys=False), encoding='utf-8')


def _finite(x):
    return None if x is None or not math.isfinite(float(x)) else float(x)


# The calibrated condition's table: the paper's two columns, as the experiment's figures
# (doc/experiments.md) were made; a condition on the full table is still to come.
CALIBRATION_FORM = 'paper'


def calibrate_robots(seeds, arena, folder, speeds=(0,)):
    """Both robots calibrated in-process (the calibration's noise seeded per robot), at the
    speed levels `speeds`; returns the tables' files and the robot trials (runs) and gait
    cycles the calibration spent."""
    files, runs, cycles = {}, 0, 0
    for robot in ('a', 'b'):
        noise = {robot: lab_robots.noise_seed(seeds[robot], STREAM_CALIBRATE)}
        lab = lab_module.Lab(lab_module.LabConfig(), seeds=seeds, noise_seeds=noise)
        result = calibrate.calibrate_lab(robot, lab=lab, form=CALIBRATION_FORM,
                                         gaits=calibrate.speed_codes(calibrate.GAITS, speeds))
        path = folder / f'gait_table_{robot}.yaml'
        calibrate.write_table(result, path, [f'in-process lab robot {robot}, deviation seed '
                                             f'{seeds[robot]} (pal_evolver anytime)'])
        files[robot] = str(path.resolve())
        runs += len(result.results) * result.repetitions
        cycles += len(result.results) * result.repetitions * result.cycles
    return files, runs, cycles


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
    config = dict(job['config'])
    learn_trials, learn_cycles, robots = 0, 0, None
    if condition == 'ideal':
        config['evaluator.gait_table'], config['evaluator.gait_table_b'] = 'ideal', ''
    elif condition.startswith('calibrated'):
        # calibrated-speed: the paper's speed variation, its levels measured on these robots
        speeds = range(genes.SPEED_LEVELS) if condition == 'calibrated-speed' else (0,)
        files, learn_trials, learn_cycles = calibrate_robots(seeds, arena, folder, speeds)
        config['evaluator.gait_table'], config['evaluator.gait_table_b'] = files['a'], files['b']
        if condition == 'calibrated-speed':
            config['layout'] = genes.SPEED_LAYOUT.name
    elif condition.startswith('anytime'):
        config['anytime.robots'] = 'lab'
        config['anytime.update'] = 'bias' if condition == 'anytime-bias' else 'model'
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
    if condition.startswith('anytime'):
        with open(output / anytime.ROWS_CSV, newline='') as f:
            rows = list(csv.DictReader(f))
        learn_trials = len(rows)
        learn_cycles = sum(int(r['steps']) for r in rows)
        curve = [[int(r['robot_trial']), float(r['measured_fitness'])] for r in rows
                 if int(r['team']) == 0]
    deploy = lab_robots.LabRobots((seeds['a'], seeds['b']), stream=STREAM_DEPLOY)
    measured = [deploy.run_team(team.genes_a, team.genes_b, arena.max_steps, (0, 0, j)).fitness
                for j in range(job['deploy_trials'])]
    mean = float(np.mean(measured))
    result = {'name': job['name'], 'finished': True, 'spec': job['spec'],
              'run': job['run'], 'condition': condition, 'seed': job['config']['seed'],
              'robot_seeds': list(job['robot_seeds']),
              'predicted_fitness': predicted, 'measured_fitness': mean,
              'deploy_fitness': [float(m) for m in measured],
              'reality_gap': _finite(team_trial.reality_gap(mean, predicted)),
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
            name = f'run-{i + 1}-{condition}'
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
                                                     condition),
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
    out = {}
    for c in conditions:
        rs = [r for r in results if r['condition'] == c]
        measured = quartiles([r['measured_fitness'] for r in rs])
        gap = quartiles([r['reality_gap'] for r in rs])
        predicted = quartiles([r['predicted_fitness'] for r in rs])
        out[c] = {'runs': len(rs), 'measured_median': measured[0],
                  'measured_iqr': [measured[1], measured[2]],
                  'predicted_median': predicted[0],
                  'reality_gap_median': gap[0], 'reality_gap_iqr': [gap[1], gap[2]],
                  'gap_defined': sum(1 for r in rs if r['reality_gap'] is not None),
                  'robot_trials_median': quartiles([r['robot_trials'] for r in rs])[0],
                  'robot_minutes_median': quartiles([r['robot_cycles'] * CYCLE_S / 60.0
                                                     for r in rs])[0],
                  'runs_measured_above_0': sum(1 for r in rs if r['measured_fitness'] > 0),
                  'deploy_trials_above_0': sum(1 for r in rs for m in r['deploy_fitness']
                                               if m > 0),
                  'deploy_trials': sum(len(r['deploy_fitness']) for r in rs)}
    return out


LABELS = {'ideal': 'evolve on the ideal table, deploy',
          'default': 'evolve on the default table, deploy', 'calibrated':
          'calibrate, evolve on the calibrated tables, deploy',
          'calibrated-speed': 'calibrate every speed level, evolve the speed layout, deploy',
          'anytime':
          'anytime learning, model update', 'anytime-bias': 'anytime learning, fitness biasing'}


def _n(v, fmt='{:,.0f}'):
    return 'n/a' if v is None or not math.isfinite(v) else fmt.format(v)


def format_table(summary, model_info):
    lines = [f'arena {model_info["arena"]}, default table {model_info["gait_table"]}', '',
             '| condition | runs | measured fitness: median (IQR) | predicted (median) | '
             'reality gap: median (IQR) | runs measured > 0 | robot trials spent (median) | '
             'robot time (min, median) |', '|---|---|---|---|---|---|---|---|']
    for c, s in summary.items():
        lines.append(
            f'| {c}: {LABELS[c]} | {s["runs"]} | {_n(s["measured_median"])} '
            f'({_n(s["measured_iqr"][0])} - {_n(s["measured_iqr"][1])}) | '
            f'{_n(s["predicted_median"])} | {_n(s["reality_gap_median"], "{:+.3f}")} '
            f'({_n(s["reality_gap_iqr"][0], "{:+.3f}")} - '
            f'{_n(s["reality_gap_iqr"][1], "{:+.3f}")}) | {s["runs_measured_above_0"]} | '
            f'{_n(s["robot_trials_median"])} | {_n(s["robot_minutes_median"], "{:.1f}")} |')
    return '\n'.join(lines)


def plot(results, summary, path, model_info):
    plt = pyplot()
    fig, (ax, gx) = plt.subplots(1, 2, figsize=(12, 4.5), gridspec_kw={'width_ratios': [3, 2]})
    colours = {'ideal': 'tab:grey', 'default': 'tab:green', 'calibrated': 'tab:blue',
               'calibrated-speed': 'tab:purple', 'anytime': 'tab:red',
               'anytime-bias': 'tab:orange'}
    top = [1000.0]
    for c, s in summary.items():
        rs = [r for r in results if r['condition'] == c]
        if c.startswith('anytime') and rs and rs[0]['curve']:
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
    ax.legend(fontsize=7, loc='upper left')
    data = [[r['reality_gap'] for r in results if r['condition'] == c and
             r['reality_gap'] is not None] for c in summary]
    gx.boxplot([d if d else [math.nan] for d in data])
    gx.set_xticks(range(1, len(summary) + 1), list(summary))
    gx.axhline(0.0, color='grey', lw=0.8, ls=':')
    gx.set(ylabel='reality gap (measured - predicted) / predicted', title='reality gap per run')
    fig.tight_layout()
    fig.savefig(path, dpi=100)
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
    table = format_table(summary, model_info)
    print(table)
    plot(results, summary, output / 'anytime.png', model_info)
    jobs_wall = sum(r['wall_s'] for r in results)
    record = {'date': datetime.date.today().isoformat(), 'model': model_info,
              'runs': args.runs, 'conditions': conditions, 'robot_seed': args.robot_seed,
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
        print(f'BENCH anytime_measured_fitness_{BENCH_NAMES[c]} {s["measured_median"]:.1f}')
    for c, s in summary.items():
        print(f'BENCH anytime_reality_gap_{BENCH_NAMES[c]} {s["reality_gap_median"]:.4f}')
    if 'anytime' in summary:
        print(f'BENCH anytime_robot_trials {summary["anytime"]["robot_trials_median"]:.0f}')
    print(f'BENCH anytime_jobs_wall_s {jobs_wall:.1f}')
    print(f'BENCH anytime_wall_s {wall:.1f}')
    return cli.EXIT_OK


if __name__ == '__main__':
    sys.exit(main())

"""`make replicate`: the paper's experiment, 5 PAL runs of 5000 stage-2 generations.

For each run and their average: the elite team's fitness (the generation's best evaluated team)
at generations 0, 50, 200, 500, 1000, 2000 and 5000, as a table and as the paper's Figure 5.
The paper's result is that at least 4 of the 5 runs reach 14,000 by generation 5000; whether
this replication does is written to the output folder. It also says what the robots of each
run's final elite team do (pal_evolver.behaviour): the joint-push share (BENCH
replicate_joint_push_share) and whether one robot circles away and comes back while the other
pushes, as the paper saw. The runs go in parallel on the local cores, each with its own seed
(config seed + run index) and its own resumable folder.
"""
import argparse
import datetime
import math
import pathlib
import sys
import time

import yaml

from pal_evolver import behaviour, cli
from pal_evolver import config as config_mod
from pal_evolver.errors import RunError
from pal_evolver.evaluator import resolve_model
from pal_evolver.plots import FIGURE5_GENERATIONS, TARGET, plot_figure5
from pal_evolver.run_files import fitness_at
from pal_evolver.runner import RUNS_MAX, MultiProgress, check_runs, run_local
from servobot_sim import yaml_files

PAPER_RUNS_AT_TARGET = 4
DEFAULT_RUNS = 5


def parser():
    p = argparse.ArgumentParser(
        prog='replicate', description="Replicate the paper's Figure 5: several PAL runs, "
        "the elite team's fitness at generations 0..5000, and how many reach 14,000.")
    cli.add_config_flags(p)
    p.add_argument('--runs', type=int, default=None,
                   help=f'independent runs, 1..{RUNS_MAX} (default {DEFAULT_RUNS})')
    p.add_argument('--jobs', type=int, default=None,
                   help='runs at a time (default: all of them, sharing the cores, so no core '
                   'idles while the last run finishes)')
    p.add_argument('--output', metavar='DIR',
                   help='output folder (default runs/replicate-<time>/)')
    p.add_argument('--resume', metavar='DIR', help='continue an interrupted replicate')
    p.add_argument('--quiet', action='store_true', help='no progress line')
    return p


def jobs_for(config, runs, output, resolved=None):
    """The runs of a replicate: seeds seed .. seed + runs - 1, one folder each, all on the
    same resolved model."""
    seeds = [(config['seed'] + i) % (config_mod.SEED_MAX + 1) for i in range(runs)]
    return [{'name': f'run-{i + 1}', 'output': str(output / f'run-{i + 1}-seed{seed}'),
             'config': dict(config, seed=seed), 'resolved': resolved}
            for i, seed in enumerate(seeds)]


def table(results, generations):
    """Rows of the elite team's fitness at `generations`: one per run, then the average."""
    rows = []
    for r in results:
        at = fitness_at(r['rows'], generations)
        rows.append((r['name'], r['config']['seed'], [at[g] for g in generations]))
    columns = list(zip(*[v for _, _, v in rows]))
    average = [sum(c) / len(c) for c in columns]
    return rows, average


def format_table(rows, average, generations):
    head = '| run | seed | ' + ' | '.join(f'gen {g}' for g in generations) + ' |'
    sep = '|' + '---|' * (len(generations) + 2)
    lines = [head, sep]
    for name, seed, values in rows:
        lines.append(f'| {name} | {seed} | ' + ' | '.join(_num(v) for v in values) + ' |')
    lines.append('| **average** | | ' + ' | '.join(_num(v) for v in average) + ' |')
    return '\n'.join(lines)


def _num(v):
    return 'n/a' if math.isnan(v) else f'{v:,.0f}'


def main(argv=None):
    args = parser().parse_args(sys.argv[1:] if argv is None else argv)
    prog = 'replicate'
    started = time.perf_counter()
    if args.jobs is not None and args.jobs < 1:
        return cli.fail(prog, f'--jobs = {args.jobs} is out of range 1..')
    try:
        if args.resume:
            refused = cli.resume_refusal(args, 'a replicate with its own replicate.yaml',
                                         extra=[('--runs', args.runs is not None)])
            if refused:
                return cli.fail(prog, refused)
            output = pathlib.Path(args.resume)
            config, runs, resolved = load_saved(output)
        else:
            try:
                runs = DEFAULT_RUNS if args.runs is None else check_runs(args.runs)
            except ValueError as exc:
                return cli.fail(prog, str(exc))
            config = cli.config_from(args)
            output = pathlib.Path(args.output) if args.output else pathlib.Path('runs') / (
                'replicate-' + datetime.datetime.now().strftime('%Y%m%d-%H%M%S'))
            if (output / 'replicate.yaml').exists():
                return cli.fail(prog, f'{output} already holds a replicate: use --resume '
                                f'{output} or another --output')
            resolved = resolve_model(config)
            try:
                output.mkdir(parents=True, exist_ok=True)
                with open(output / 'replicate.yaml', 'w') as f:
                    yaml.safe_dump({'runs': runs, 'config': config_mod.nest(config),
                                    config_mod.RESOLVED: resolved}, f, sort_keys=False)
            except OSError as exc:
                return cli.fail(prog, f'--output {output}: {exc.strerror or exc}')
    except ValueError as exc:
        return cli.fail(prog, str(exc))
    jobs = jobs_for(config, runs, output, resolved)
    processes = args.jobs or len(jobs)
    progress = MultiProgress(jobs, config['stage2.generations'] + 1,
                             enabled=False if args.quiet else None)
    try:
        results = run_local(jobs, processes, progress)
    except (RunError, ValueError, OSError, RuntimeError) as exc:
        return cli.fail(prog, str(exc))
    finally:
        progress.close()
    wall = time.perf_counter() - started
    if not all(r['finished'] for r in results):
        print(f'{prog}: stopped; resume with --resume {output}', file=sys.stderr)
        return cli.EXIT_STOPPED
    return report(results, config, output, wall)


def load_saved(output):
    """(config, runs, resolved) of the replicate in `output`, from its replicate.yaml
    (ValueError). A record from before the arena options resumes as it ran."""
    path = output / 'replicate.yaml'
    try:
        saved = yaml_files.load(yaml_files.read_bytes(path))
    except FileNotFoundError:
        raise ValueError(f'{output} has no replicate.yaml: nothing to resume') from None
    except OSError as exc:
        raise ValueError(f'{path}: cannot read: {exc.strerror or exc}') from None
    except yaml.YAMLError as exc:
        raise ValueError(f'{path}: not valid YAML ({exc})') from None
    if not isinstance(saved, dict) or not {'config', 'runs'} <= set(saved):
        raise ValueError(f'{path} is not a replicate record: it must be a mapping with keys '
                         'config and runs')
    runs = check_runs(saved['runs'], f'{path}: runs')
    config = config_mod.upgrade(config_mod.flatten(saved['config'], str(path)), str(path))
    resolved = saved.get(config_mod.RESOLVED) or resolve_model(config)
    return config, runs, resolved


def report(results, config, output, wall):
    last = config['stage2.generations']
    generations = [g for g in FIGURE5_GENERATIONS if g < last] + [last]
    rows, average = table(results, generations)
    finals = [v[-1] for _, _, v in rows]
    at_target = sum(1 for v in finals if v >= TARGET)
    trials = sum(r['trials'] for r in results)
    reproduced = (last == 5000 and len(results) == 5 and at_target >= PAPER_RUNS_AT_TARGET)
    plot_figure5([(f'{name} (seed {seed})', v) for name, seed, v in rows],
                 output / 'figure5.png', generations)
    text = format_table(rows, average, generations)
    verdict = (f'{at_target} of {len(results)} runs reached a team fitness of 14,000 or more at '
               f'generation {last}; the paper: all but one of 5 (4 of 5) by generation 5000. '
               + ('Paper result reproduced.' if reproduced else
                  'Paper result NOT reproduced' + ('' if last == 5000 and len(results) == 5
                                                   else " (not the paper's 5 x 5000)") + '.'))
    summary = {
        'generations': generations,
        'runs': [{'name': n, 'seed': s, 'elite_team_fitness': v} for n, s, v in rows],
        'average': average, 'runs_ge_14000': at_target, 'runs_total': len(results),
        'paper_result_reproduced': reproduced, 'verdict': verdict,
        'wall_time_s': round(wall, 2), 'trials': trials,
        'trials_per_s': round(trials / wall, 1) if wall > 0 else 0.0,
        'config': config_mod.nest(config),
    }
    teams = [behaviour.run_summary(r, r['config']) for r in results]
    share, circling, total = behaviour.pooled(teams)
    doing = describe_teams(results, teams, share, circling, total)
    summary['behaviour'] = {
        'joint_push_share': None if math.isnan(share) else round(share, 4),
        'teams_circling': circling, 'teams': total,
        'runs': [{'name': t.name, 'team': t.kind, 'joint_push_share':
                  None if math.isnan(t.joint_share) else round(t.joint_share, 4),
                  'circling': t.circling, 'description': t.describe()} for t in teams]}
    with open(output / 'results.yaml', 'w') as f:
        yaml.safe_dump(summary, f, sort_keys=False)
    with open(output / 'results.md', 'w') as f:
        f.write(f'# Replication of Figure 5 ({config["scheme"]}, k = '
                f'{config["population_size"]}, period {config["pal.period"]})\n\n'
                f'Elite team fitness (the best team evaluated in that generation):\n\n'
                f'{text}\n\n{verdict}\n\n## What the robots do\n\n{doing}\n\n'
                f'Wall time {wall:.1f} s, {trials:,} trials.\n')
    print(text)
    print(verdict)
    print(doing)
    print(f'output: {output}')
    print(f'BENCH replicate_wall_s {wall:.1f}')
    print(f'BENCH replicate_trials_per_s {trials / wall:.0f}')
    print(f'BENCH replicate_runs_ge_14000 {at_target}')
    print(f'BENCH replicate_joint_push_share {share:.3f}')
    print(f'BENCH replicate_circling_teams {circling}')
    return cli.EXIT_OK


PAPER_BEHAVIOUR = ('the paper: "no test evolved a team in which both robots simultaneously '
                   'pushed the box for the entire duration ... The solution produced by the '
                   'evolution is for one to continue to push the box, while the other makes a '
                   'circle and regains timing."')


def describe_teams(results, teams, share, circling, total):
    """What each run's final elite team does, and the pooled figures, as Markdown lines."""
    lines = []
    for r, t in zip(results, teams):
        kind = '' if t.kind == 'elite' else ' (its best team: the folder predates ' \
            'elite_team.yaml)'
        lines.append(f'- {t.name} (seed {r["config"]["seed"]}){kind}: {t.describe()}')
    joint = 'n/a (no box moved)' if math.isnan(share) else f'{share:.0%}'
    lines.append(f'\nJoint pushes: {joint} of the box-moving steps of the {total} final elite '
                 f'teams. One robot circling away and back while the other pushes: {circling} '
                 f'of {total} teams. For comparison, {PAPER_BEHAVIOUR}')
    return '\n'.join(lines)


if __name__ == '__main__':
    sys.exit(main())

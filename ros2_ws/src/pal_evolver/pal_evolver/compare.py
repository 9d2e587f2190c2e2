"""`compare`: the partner schemes on the same seeds, the comparison the paper only promised.

Every scheme runs on seeds base .. base + n - 1 (stage 1 is the same for all schemes with one
seed, since it does not depend on the scheme). The table gives, per scheme, the median and the
interquartile range of the final fitness (the best team found in the run) and of the last
generation's elite (the paper's measure), how many runs reached 14,000, the trials used until
then and in all, and the wall time; the plot shows the median best-so-far team fitness against
the trials spent. With --arena A,B every scheme runs on each arena (model options preset or
file), and the table has a row per arena and scheme. Runs go on the local cores, or with --ray
ADDRESS on a Ray cluster.
"""
import argparse
import datetime
import math
import os
import pathlib
import sys
import time

import numpy as np
import yaml

from pal_evolver import cli
from pal_evolver import config as config_mod
from pal_evolver.errors import RunError
from pal_evolver.evaluator import resolve_model
from pal_evolver.plots import TARGET, plot_compare
from pal_evolver.runner import MultiProgress, ray_refusal, run_local, run_ray
from pal_evolver.schemes import SCHEMES

CURVE_POINTS = 200


def parser():
    p = argparse.ArgumentParser(
        prog='compare', description='Run the partner schemes (pal, pal-sampled, cca, single, '
        'random) on the same seeds; print a table and draw one plot.')
    cli.add_config_flags(p)
    for action in p._actions:
        if action.dest == 'arena':     # compare takes a list of arenas
            action.metavar = 'A[,B...]'
            action.help = ('arenas to compare the schemes on, comma-separated: presets '
                           "(classic, paper, default) or arena YAML files (default: the config's)")
    p.add_argument('--schemes', default=','.join(SCHEMES),
                   help=f'comma-separated schemes (default {",".join(SCHEMES)})')
    p.add_argument('--seeds', type=int, default=10, help='seeds per scheme (default 10)')
    p.add_argument('--jobs', type=int, default=None,
                   help='runs at a time on this machine (default: the number of cores)')
    p.add_argument('--ray', metavar='ADDRESS', help='run on an existing Ray cluster '
                   '(e.g. auto or ray://host:10001); needs `pip install ray`')
    p.add_argument('--output', metavar='DIR', help='output folder (default '
                   'runs/compare-<time>/); an existing one is resumed')
    p.add_argument('--quiet', action='store_true', help='no progress line')
    return p


def best_curve(rows, trials_grid):
    """Best-so-far team fitness (stage 2) at each trial count of `trials_grid`."""
    stage2 = [r for r in rows if r['stage'] == 2]
    trials = np.array([r['trials'] for r in stage2], dtype=float)
    best = np.array([r['best_so_far_team_fitness'] for r in stage2], dtype=float)
    idx = np.searchsorted(trials, trials_grid, side='right') - 1
    return np.where(idx >= 0, best[np.clip(idx, 0, None)], 0.0)


def trials_to(rows, target=TARGET):
    """Trials spent when the best team first reached `target` (inf if never)."""
    for r in rows:
        if r['stage'] == 2 and r['best_so_far_team_fitness'] >= target:
            return float(r['trials'])
    return math.inf


def summarise(results, schemes):
    """{scheme: figures} of the runs of one arena."""
    out = {}
    for scheme in schemes:
        runs = [r for r in results if r['config']['scheme'] == scheme]
        finals = np.array([max((x['best_so_far_team_fitness'] for x in r['rows']
                                if x['stage'] == 2), default=0.0) for r in runs])
        elites = np.array([r['rows'][-1]['elite_team_fitness'] for r in runs])
        q1, med, q3 = np.percentile(finals, [25, 50, 75])
        e1, emed, e3 = np.percentile(elites, [25, 50, 75])
        to_target = float(np.median([trials_to(r['rows']) for r in runs]))
        out[scheme] = {
            'runs': len(runs), 'median_final': float(med), 'iqr': [float(q1), float(q3)],
            'runs_ge_14000': int((finals >= TARGET).sum()),
            'median_last_elite': float(emed), 'last_elite_iqr': [float(e1), float(e3)],
            'median_trials_to_14000': to_target if math.isfinite(to_target) else None,
            'median_trials': float(np.median([r['trials'] for r in runs])),
            'wall_time_s': float(sum(r['wall_time'] for r in runs)),
            'finals': [float(f) for f in finals],
        }
    return out


def format_table(summaries):
    """One Markdown table; summaries: {arena label: summarise(...)}."""
    lines = ['| arena | scheme | runs | median final | IQR | runs >= 14,000 | median trials to '
             '14,000 | median last elite | last elite IQR | trials per run | wall time (s, '
             'sum) |', '|' + '---|' * 11]
    for arena, summary in summaries.items():
        for scheme, s in summary.items():
            to = s['median_trials_to_14000']
            lines.append(f'| {arena} | {scheme} | {s["runs"]} | {s["median_final"]:,.0f} | '
                         f'{s["iqr"][0]:,.0f} - {s["iqr"][1]:,.0f} | {s["runs_ge_14000"]} | '
                         f'{"not reached" if to is None else f"{to:,.0f}"} | '
                         f'{s["median_last_elite"]:,.0f} | {s["last_elite_iqr"][0]:,.0f} - '
                         f'{s["last_elite_iqr"][1]:,.0f} | '
                         f'{s["median_trials"]:,.0f} | {s["wall_time_s"]:.1f} |')
    return '\n'.join(lines)


def arena_label(spec):
    """A short name for an arena spec: the preset, or the file's stem."""
    return spec if os.sep not in spec else pathlib.Path(spec).stem


def main(argv=None):
    args = parser().parse_args(sys.argv[1:] if argv is None else argv)
    prog = 'compare'
    try:
        if args.scheme:
            raise ValueError(f'--scheme: compare runs every scheme in --schemes; give '
                             f'--schemes {args.scheme} instead')
        schemes = [s.strip() for s in args.schemes.split(',') if s.strip()]
        if not schemes:
            raise ValueError(f'--schemes = {args.schemes!r} names no scheme; give some of '
                             f'{", ".join(SCHEMES)}')
        for i, s in enumerate(schemes):
            if s not in SCHEMES:
                raise ValueError(f'--schemes: {s!r} is not one of {", ".join(SCHEMES)}')
            if s in schemes[:i]:   # its runs would share folders and count twice
                raise ValueError(f'--schemes: {s!r} is given twice')
        if args.jobs is not None and args.jobs < 1:
            raise ValueError(f'--jobs = {args.jobs} is out of range 1..')
        if not 1 <= args.seeds <= 10000:
            raise ValueError(f'--seeds = {args.seeds} is out of range 1..10000')
        specs = [a.strip() for a in (args.arena or '').split(',') if a.strip()]
        if args.arena is not None and not specs:
            raise ValueError(f'--arena = {args.arena!r} names no arena; give presets or '
                             'arena files, comma-separated, or leave --arena out')
        args.arena = None
        base = cli.config_from(args)
        arenas = {}                      # label -> (config of that arena, resolved model)
        for spec in specs or [base['evaluator.arena']]:
            cfg = config_mod.load(args.config, {**cli.overrides_from(args),
                                                'evaluator.arena': spec})
            label = arena_label(cfg['evaluator.arena'])
            if label in arenas:
                if arenas[label][0]['evaluator.arena'] != cfg['evaluator.arena']:
                    raise ValueError(f'--arena: two arenas are both named {label!r}')
                continue                 # e.g. default and classic while they are the same
            arenas[label] = (cfg, resolve_model(cfg))
    except ValueError as exc:
        return cli.fail(prog, str(exc))
    if ray_refusal(args.ray):
        return cli.fail(prog, ray_refusal(args.ray))
    output = pathlib.Path(args.output) if args.output else pathlib.Path('runs') / (
        'compare-' + datetime.datetime.now().strftime('%Y%m%d-%H%M%S'))
    jobs = []
    try:
        for label, (arena_config, resolved) in arenas.items():
            # one arena: the folders as before arenas existed; several: a folder per arena
            runs = output / 'runs' / (label if specs else '')
            for scheme in schemes:
                for i in range(args.seeds):
                    seed = (base['seed'] + i) % (config_mod.SEED_MAX + 1)
                    cfg = config_mod.validate(dict(arena_config, scheme=scheme, seed=seed))
                    jobs.append({'name': f'{label}/{scheme}-seed{seed}', 'config': cfg,
                                 'arena': label, 'resolved': resolved,
                                 'output': str(runs / f'{scheme}-seed{seed}')})
    except ValueError as exc:
        return cli.fail(prog, f'scheme {scheme}: {exc}')
    try:
        output.mkdir(parents=True, exist_ok=True)
        with open(output / 'compare.yaml', 'w') as f:
            yaml.safe_dump({'schemes': schemes, 'seeds': args.seeds,
                            'arenas': {label: r for label, (_, r) in arenas.items()},
                            'config': config_mod.nest(base)}, f, sort_keys=False)
    except OSError as exc:
        return cli.fail(prog, f'--output {output}: {exc.strerror or exc}')
    started = time.perf_counter()
    progress = None
    try:
        if args.ray:
            try:
                results = run_ray(jobs, args.ray)
            except KeyboardInterrupt:   # run_ray cancelled the tasks; Ray runs live in memory
                print(f'{prog}: stopped; the Ray runs are dropped: run the same command to run '
                      'them again', file=sys.stderr)
                return cli.EXIT_STOPPED
        else:
            progress = MultiProgress(jobs, base['stage2.generations'] + 1,
                                     enabled=False if args.quiet else None)
            results = run_local(jobs, args.jobs or cli.cpu_count(), progress)
    except (RunError, ValueError, OSError, RuntimeError) as exc:
        return cli.fail(prog, str(exc))
    finally:
        if progress is not None:
            progress.close()
    wall = time.perf_counter() - started
    if not all(r['finished'] for r in results):
        print(f'{prog}: stopped; run the same command with --output {output} to continue',
              file=sys.stderr)
        return cli.EXIT_STOPPED
    for job, result in zip(jobs, results):
        result['arena'] = job['arena']
    summaries = {label: summarise([r for r in results if r['arena'] == label], schemes)
                 for label in arenas}
    top = max(r['rows'][-1]['trials'] for r in results)
    start = min(next(x['trials'] for x in r['rows'] if x['stage'] == 2) for r in results)
    grid = np.unique(np.geomspace(start, max(top, start + 1), CURVE_POINTS).astype(np.int64))
    curves = {(s if len(arenas) == 1 else f'{label}: {s}'):
              (grid, [best_curve(r['rows'], grid) for r in results
                      if r['config']['scheme'] == s and r['arena'] == label])
              for label in arenas for s in schemes}
    plot_compare(curves, output / 'compare.png')
    text = format_table(summaries)
    single = next(iter(summaries.values())) if len(summaries) == 1 else None
    with open(output / 'results.yaml', 'w') as f:
        yaml.safe_dump({'arena': next(iter(summaries)), 'summary': single,
                        'wall_time_s': round(wall, 2)} if single is not None else
                       {'arenas': summaries, 'wall_time_s': round(wall, 2)}, f, sort_keys=False)
    with open(output / 'results.md', 'w') as f:
        f.write(f'# Partner schemes, {args.seeds} seeds each, stage 2 to generation '
                f'{base["stage2.generations"]}, arenas {", ".join(arenas)}\n\nFinal fitness '
                f"= the best team found in the run; last elite = the elite team of the last "
                f"generation (the paper's measure); trials count both stages.\n\n{text}\n")
    print(text)
    print(f'plot: {output / "compare.png"}')
    print(f'wall time {wall:.1f} s')
    return cli.EXIT_OK


if __name__ == '__main__':
    sys.exit(main())

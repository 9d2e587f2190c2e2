"""`make speed`: the paper's proposed cure for its robots' timing, tested in the simulator.

"Some gait cycles are faster than others so the robots cannot coordinate their speeds. ... In
future work, we could rectify this problem by creating a speed variation for each gait cycle."
The paper's replicate and the partner schemes run on the default arena twice, on the same
seeds: with the paper's chromosome layout on `servobot`, and with the speed layout (a speed
level per gene, doc/evolution.md "Chromosome layouts") on `servobot_speed`, the same robot's
table at every speed level (its speed-0 rows are `servobot`'s). The report sets the paper's
three statements beside the two layouts' figures: runs at 14,000 and the pace, the joint-push
share, and the circling teams; and the scheme tables. Every part is its own replicate or
compare folder under --output, so an interrupted experiment resumes where it stopped.
"""
import argparse
import math
import pathlib
import statistics
import sys
import time

import yaml

from pal_evolver import compare, replicate
from pal_evolver.plots import TARGET
from pal_evolver.run_files import GENERATIONS_CSV, read_csv
from servobot_sim import gait_tables

LAYOUTS = {'paper': gait_tables.DEFAULT_GAIT_TABLE, 'speed': gait_tables.SPEED_GAIT_TABLE}
PAPER = {
    'runs': '"all but one of the five tests reached a fitness of 14,000 by generation 5000"',
    'joint': '"no test evolved a team in which both robots simultaneously pushed the box for '
             'the entire duration"',
    'circling': '"The solution produced by the evolution is for one to continue to push the '
                'box, while the other makes a circle and regains timing."',
    'cure': '"we could rectify this problem by creating a speed variation for each gait '
            'cycle"',
}


def parser():
    p = argparse.ArgumentParser(
        prog='speed', description="The paper's speed variation in the simulator: replicate "
        "and compare on the default arena with the paper's layout and with the speed layout, "
        'on the same seeds; BENCH lines and a report.')
    p.add_argument('--output', metavar='DIR', default='runs/speed',
                   help='output folder (default runs/speed); an existing one is resumed')
    p.add_argument('--runs', type=int, default=replicate.DEFAULT_RUNS,
                   help=f'replicate runs per layout (default {replicate.DEFAULT_RUNS})')
    p.add_argument('--generations', type=int, default=None,
                   help="last stage-2 generation (default: the config's, 5000)")
    p.add_argument('--compare-seeds', type=int, default=5,
                   help='seeds per partner scheme and layout (default 5; 0: no scheme table)')
    p.add_argument('--quiet', action='store_true', help='no progress lines')
    return p


def _flags(layout, args):
    out = ['--set', f'layout={layout}', '--gait-table', LAYOUTS[layout]]
    if args.generations is not None:
        out += ['--generations', str(args.generations)]
    return out + (['--quiet'] if args.quiet else [])


def _part(main, folder, record, fresh):
    """Run (or resume, or take as done) one replicate or compare in `folder`; its results."""
    results = folder / 'results.yaml'
    if not results.exists():
        argv = ['--resume', str(folder)] if (folder / record).exists() and record == \
            'replicate.yaml' else ['--output', str(folder)] + fresh
        code = main(argv)
        if code != 0:
            raise SystemExit(code)
    return yaml.safe_load(results.read_text())


def pace(folder):
    """Per run of a replicate folder, the first stage-2 generation whose elite team reached
    14,000 (None: it never did)."""
    out = []
    for run in sorted(p for p in folder.iterdir() if (p / GENERATIONS_CSV).is_file()):
        rows = read_csv(run / GENERATIONS_CSV)
        out.append(next((int(r['generation']) for r in rows if int(r['stage']) == 2
                         and float(r['elite_team_fitness']) >= TARGET), None))
    return out


def summary(layout, rep, folder):
    behaviour = rep['behaviour']
    first = pace(folder)
    reached = [g for g in first if g is not None]
    return {'layout': layout, 'gait_table': LAYOUTS[layout], 'runs': rep['runs_total'],
            'runs_ge_14000': rep['runs_ge_14000'],
            'median_generation_to_14000': statistics.median(reached) if reached else None,
            'generation_to_14000': first,
            'joint_push_share': behaviour['joint_push_share'],
            'teams_circling': behaviour['teams_circling'], 'teams': behaviour['teams'],
            'final_average': rep['average'][-1], 'last_generation': rep['generations'][-1],
            'wall_time_s': rep['wall_time_s']}


def report(rows, tables):
    """The report's Markdown: the paper's statements beside each layout's figures."""
    def share(v):
        return 'n/a' if v is None else f'{v:.0%}'

    def when(v):
        return 'never' if v is None else f'{v:g}'
    p, s = rows['paper'], rows['speed']
    lines = ["# Speed variation: the paper's cure, in the simulator", '',
             f'The paper: {PAPER["cure"]}. Both layouts on the default arena, on the same '
             'seeds.', '',
             '| the paper says | paper layout (`servobot`) | speed layout (`servobot_speed`) |',
             '| --- | --- | --- |',
             f'| {PAPER["runs"]} | {p["runs_ge_14000"]} of {p["runs"]} runs; median first '
             f'generation at 14,000: {when(p["median_generation_to_14000"])} | '
             f'{s["runs_ge_14000"]} of {s["runs"]}; {when(s["median_generation_to_14000"])} |',
             f'| {PAPER["joint"]} | joint pushes: {share(p["joint_push_share"])} of the '
             f'box-moving steps | {share(s["joint_push_share"])} |',
             f'| {PAPER["circling"]} | {p["teams_circling"]} of {p["teams"]} final teams '
             f'circle | {s["teams_circling"]} of {s["teams"]} |',
             f'| (the final elite, average) | {p["final_average"]:.0f} | '
             f'{s["final_average"]:.0f} |', '']
    for layout, text in tables.items():
        lines += [f'## Partner schemes, {layout} layout', '', text, '']
    return '\n'.join(lines)


def main(argv=None):
    args = parser().parse_args(sys.argv[1:] if argv is None else argv)
    if not 1 <= args.runs <= 100:
        print(f'speed: --runs = {args.runs} is out of range 1..100', file=sys.stderr)
        return 2
    if not 0 <= args.compare_seeds <= 100:
        print(f'speed: --compare-seeds = {args.compare_seeds} is out of range 0..100',
              file=sys.stderr)
        return 2
    output = pathlib.Path(args.output)
    started = time.perf_counter()
    rows, tables = {}, {}
    for layout in LAYOUTS:
        folder = output / f'replicate-{layout}'
        rep = _part(replicate.main, folder, 'replicate.yaml',
                    ['--runs', str(args.runs)] + _flags(layout, args))
        rows[layout] = summary(layout, rep, folder)
    if args.compare_seeds:
        for layout in LAYOUTS:
            folder = output / f'compare-{layout}'
            _part(compare.main, folder, 'compare.yaml',
                  ['--seeds', str(args.compare_seeds)] + _flags(layout, args))
            tables[layout] = _scheme_table(folder / 'results.md')
    text = report(rows, tables)
    (output / 'results.md').write_text(text + '\n')
    with open(output / 'results.yaml', 'w') as f:
        yaml.safe_dump({'layouts': rows}, f, sort_keys=False)
    print(text)
    for layout, row in rows.items():
        value = row['joint_push_share']
        print(f'BENCH speed_joint_push_share_{layout} '
              f'{math.nan if value is None else value:.3f}')
    for layout, row in rows.items():
        print(f'BENCH speed_runs_ge_14000_{layout} {row["runs_ge_14000"]}')
    print(f'BENCH speed_wall_s {time.perf_counter() - started:.1f}')
    return 0


def _scheme_table(path):
    """The table of a compare's results.md (its lines that start with '|')."""
    return '\n'.join(line for line in path.read_text().splitlines() if line.startswith('|'))


if __name__ == '__main__':
    sys.exit(main())

"""`make fidelity`: which model choices reproduce the paper? The replicate protocol on a grid.

Every cell of a grid (a YAML file, default config/fidelity.yaml) names a setting of the arena's
model options and gait tables; each cell runs the replicate protocol (`runs` PAL runs, seeds
seed .. seed + runs - 1, 5000 stage-2 generations by default) and reports, against the paper's
three statements about its results:

- the runs whose elite team reached 14,000 by the last generation (paper: 4 of 5 by 5000);
- the first generation at which the runs' average elite reaches 14,000 (Figure 5: thousands);
- the joint-push share of the runs' final elite teams (paper: no team pushed together all the
  way), and how many of those teams circle: one robot pushes while the other circles away and
  comes back (paper: "the solution produced by the evolution").

Cells are resumable one by one: a finished cell's figures go to DIR/results/<cell>.yaml (small,
meant to be committed), its runs to DIR/runs/<cell>/ (each a resumable evolve folder). A cell
whose results file exists, for the same spec, is not run again, so a long grid can span
sessions: commit DIR/results/ as cells finish and run the same command again. With --ray
ADDRESS every run of every pending cell goes to a Ray cluster at once (runs stay in memory
there), and each cell's results are written as soon as its runs are back.

Output: DIR/fidelity.md (one table and the average curves), DIR/fidelity.yaml, DIR/fidelity.png
(each cell's average elite at Figure 5's generations), and BENCH lines for one cell (the grid's
bench_cell, or --bench-cell).
"""
import argparse
import copy
import math
import os
import pathlib
import re
import sys
import time

import yaml

from pal_evolver import behaviour, cli
from pal_evolver import config as config_mod
from pal_evolver.errors import RunError
from pal_evolver.evaluator import resolve_model
from pal_evolver.plots import FIGURE5_GENERATIONS, TARGET, plot_fidelity
from pal_evolver.run_files import fitness_at
from pal_evolver.runner import (
    RUNS_MAX,
    MultiProgress,
    check_entry,
    check_runs,
    ray_refusal,
    run_local,
    run_ray,
    spec_difference,
    spec_label,
)
from servobot_sim import arena_config, yaml_files
from servobot_sim.resources import config_file

GRID_KEYS = ('description', 'runs', 'config', 'bench_cell', 'cells')
CELL_KEYS = ('name', 'note', 'arena', 'gait_table', 'gait_table_b', 'config')
NAME = re.compile(r'^[A-Za-z0-9][A-Za-z0-9_.+-]{0,63}$')


class Cell:
    """One grid cell: a name, its model options and tables, and config overrides."""

    def __init__(self, name, note='', arena='', gait_table='', gait_table_b='', config=None):
        self.name, self.note = name, note
        self.arena, self.gait_table, self.gait_table_b = arena, gait_table, gait_table_b
        self.config = config or {}


class Grid:
    def __init__(self, description, runs, config, bench_cell, cells, source):
        self.description, self.runs, self.config = description, runs, config
        self.bench_cell, self.cells, self.source = bench_cell, cells, source


def load_grid(path):
    """A Grid from a YAML file; ValueError naming the file and the field."""
    path = pathlib.Path(path)
    try:
        data = yaml_files.load(yaml_files.read_bytes(path))
    except OSError as exc:
        raise ValueError(f'--grid {path}: cannot read: {exc.strerror or exc}') from None
    except yaml.YAMLError as exc:
        raise ValueError(f'--grid {path}: not valid YAML ({yaml_files.describe(exc)})') from None
    try:
        return grid_from_dict(data, str(path))
    except ValueError as exc:
        raise ValueError(f'grid {path}: {exc}') from None


def grid_from_dict(data, source='grid'):
    if not isinstance(data, dict):
        raise ValueError(f'must be a mapping with keys {", ".join(GRID_KEYS)}')
    unknown = sorted(str(k) for k in set(data) - set(GRID_KEYS))
    if unknown:
        raise ValueError(f'{unknown[0]} is not a known key; allowed: {", ".join(GRID_KEYS)}')
    runs = check_runs(data.get('runs', 5), 'runs')
    config = config_mod.flatten(data.get('config') or {}, 'config')
    cells = data.get('cells')
    if not isinstance(cells, list) or not cells:
        raise ValueError('cells must be a non-empty list of cells (name, arena, gait_table, '
                         '...)')
    out, seen = [], set()
    for i, entry in enumerate(cells):
        field = f'cells[{i}]'
        check_entry(entry, field, CELL_KEYS)
        name = entry.get('name')
        if not isinstance(name, str) or not NAME.match(name):
            raise ValueError(f'{field}.name = {name!r} must be 1..64 letters, digits, _ . + - '
                             '(it names folders)')
        if name in seen:
            raise ValueError(f'{field}.name = {name!r} is used twice')
        seen.add(name)
        field = f'cells[{name}]'
        arena = entry.get('arena', '')
        if isinstance(arena, dict):
            arena_config.arena_options_from_dict(arena, f'{field}.arena')
        elif not isinstance(arena, str):
            raise ValueError(f'{field}.arena must be a preset name, an arena file or a mapping '
                             'of options')
        for key in ('gait_table', 'gait_table_b', 'note'):
            if not isinstance(entry.get(key, ''), str):
                raise ValueError(f'{field}.{key} must be a string')
        overrides = config_mod.flatten(entry.get('config') or {}, f'{field}.config')
        for key, value in overrides.items():
            if key in config_mod.FILE_KEYS:
                raise ValueError(f"{field}.config.{key}: give it as the cell's "
                                 f'{key.split(".")[1]}')
            config_mod.SCHEMA[key].check(f'{field}.config.{key}', value)
        out.append(Cell(name, entry.get('note', ''), arena, entry.get('gait_table', ''),
                        entry.get('gait_table_b', ''), overrides))
    bench = data.get('bench_cell', out[0].name)
    if bench not in seen:
        raise ValueError(f'bench_cell = {bench!r} is not a cell; cells: {", ".join(seen)}')
    return Grid(data.get('description', ''), runs, config, bench, out, source)


def cell_config(base, cell, output):
    """(config, resolved) of a cell: the base config, the cell's overrides, its arena (a
    mapping is written to DIR/arenas/<cell>.yaml) and tables."""
    config = dict(base)
    config.update(cell.config)
    arena = cell.arena
    if isinstance(arena, dict):
        path = output / 'arenas' / f'{cell.name}.yaml'
        path.parent.mkdir(parents=True, exist_ok=True)
        text = yaml.safe_dump(dict(arena), sort_keys=False)
        if not path.exists() or path.read_text() != text:
            path.write_text(text)
        arena = str(path.resolve())
    config.update({'evaluator.arena': arena, 'evaluator.gait_table': cell.gait_table,
                   'evaluator.gait_table_b': cell.gait_table_b})
    try:
        config = config_mod.absolute_paths(config_mod.validate(config))
    except ValueError as exc:    # the keys' relations, with the grid's and flags' values
        raise ValueError(f'cells[{cell.name}].config: {exc}') from None
    try:
        resolved = resolve_model(config)
    except ValueError as exc:
        raise ValueError(f'cell {cell.name}: {exc}') from None
    return config, resolved


def cell_spec(config, resolved, runs):
    """What identifies a cell's results: the protocol, the config (files by content) and the
    concrete model."""
    # anytime.* never runs here (no robots): left out, so results from before those keys hold
    flat = {k: v for k, v in config.items()
            if k not in config_mod.FILE_KEYS and not k.startswith('anytime.')}
    return {'runs': runs, 'config': config_mod.nest(flat),
            'arena': dict(resolved['arena']),
            'gait_tables': {r: {'name': spec_label(t['name']), 'sha256': t['sha256']}
                            for r, t in resolved['gait_tables'].items()}}


# spec fields that cannot change a cell's results (how often a run checkpoints): recorded,
# but left out when a saved cell is compared, so changing them still re-uses it
RESULT_NEUTRAL = {'config': ('output',)}


def _result_fields(spec):
    if not isinstance(spec, dict):
        return spec
    out = dict(spec)
    for section, keys in RESULT_NEUTRAL.items():
        if isinstance(out.get(section), dict):
            out[section] = {k: v for k, v in out[section].items() if k not in keys}
    return out


def summarise_cell(cell, spec, results, generations, wall):
    """A cell's figures from its runs' summaries (runner.run_one's)."""
    last = generations[-1]
    per_run, curves = [], []
    for r in results:
        at = fitness_at(r['rows'], generations)
        stage2 = [x for x in r['rows'] if x['stage'] == 2]
        curves.append({x['generation']: x['elite_team_fitness'] for x in stage2})
        reached = next((x['generation'] for x in stage2
                        if x['elite_team_fitness'] >= TARGET), None)
        per_run.append({'name': r['name'], 'seed': r['config']['seed'],
                        'elite_team_fitness': [at[g] for g in generations],
                        'first_generation_14000': reached})
    average = [sum(run['elite_team_fitness'][i] for run in per_run) / len(per_run)
               for i in range(len(generations))]
    first_avg = None
    for g in range(last + 1):
        values = [c.get(g, math.nan) for c in curves]
        if sum(values) / len(values) >= TARGET:
            first_avg = g
            break
    teams = [behaviour.run_summary(r, r['config']) for r in results]
    share, circling, total = behaviour.pooled(teams)
    for run, team in zip(per_run, teams):
        run['joint_push_share'] = None if math.isnan(team.joint_share) else round(
            team.joint_share, 4)
        run['circling'] = team.circling
        run['behaviour'] = team.describe()
    finals = [run['elite_team_fitness'][-1] for run in per_run]
    return {
        'cell': cell.name, 'note': cell.note, 'spec': spec, 'generations': list(generations),
        'runs': per_run, 'average': average,
        'runs_ge_14000': sum(1 for f in finals if f >= TARGET), 'runs_total': len(per_run),
        'average_first_generation_14000': first_avg,
        'joint_push_share': None if math.isnan(share) else round(share, 4),
        'teams_circling': circling, 'teams': total,
        'trials': int(sum(r['trials'] for r in results)), 'wall_time_s': round(wall, 1),
    }


def parser():
    p = argparse.ArgumentParser(
        prog='fidelity', description='Run the replicate protocol on every cell of a grid of '
        'model options and gait tables; one table, one plot, BENCH lines for one cell. '
        'Resumable cell by cell: run the same command again.')
    cli.add_config_flags(p)
    p.add_argument('--grid', metavar='FILE', help='grid YAML (default: config/fidelity.yaml)')
    p.add_argument('--output', metavar='DIR', help='output folder (default runs/fidelity-'
                   '<grid>/); results/<cell>.yaml of finished cells are kept and reused')
    p.add_argument('--cells', metavar='A,B', help='run only these cells (the table covers the '
                   'finished ones)')
    p.add_argument('--runs', type=int, help=f"runs per cell (default: the grid's), 1..{RUNS_MAX}")
    p.add_argument('--bench-cell', metavar='NAME', help="the cell of the BENCH lines (default: "
                   "the grid's bench_cell)")
    p.add_argument('--jobs', type=int, default=None, help='runs at a time on this machine '
                   '(default: all runs of a cell, sharing the cores)')
    p.add_argument('--ray', metavar='ADDRESS', help='run on an existing Ray cluster (e.g. auto '
                   'or ray://host:10001); needs `pip install ray`')
    p.add_argument('--quiet', action='store_true', help='no progress line')
    return p


def main(argv=None):
    args = parser().parse_args(sys.argv[1:] if argv is None else argv)
    prog = 'fidelity'
    try:
        if args.arena or args.gait_table or args.gait_table_b:
            raise ValueError("--arena and --gait-table name a cell's model: give them in the "
                             "grid's cells")
        if args.grid:
            grid_path = pathlib.Path(args.grid)
        else:
            grid_path = config_file('pal_evolver', 'fidelity.yaml')
        grid = load_grid(grid_path)
        runs = grid.runs if args.runs is None else check_runs(args.runs)
        if args.jobs is not None and args.jobs < 1:
            raise ValueError(f'--jobs = {args.jobs} is out of range 1..')
        names = [c.name for c in grid.cells]
        chosen = names
        if args.cells:
            chosen = [n.strip() for n in args.cells.split(',') if n.strip()]
            for n in chosen:
                if n not in names:
                    raise ValueError(f'--cells: {n!r} is not a cell of {grid_path}; cells: '
                                     f'{", ".join(names)}')
        bench = args.bench_cell or grid.bench_cell
        if bench not in names:
            raise ValueError(f'--bench-cell: {bench!r} is not a cell; cells: '
                             f'{", ".join(names)}')
        # defaults < --config FILE < the grid's config < flags
        base = config_mod.load(args.config, {**grid.config, **cli.overrides_from(args)})
    except ValueError as exc:
        return cli.fail(prog, str(exc))
    if ray_refusal(args.ray):
        return cli.fail(prog, ray_refusal(args.ray))
    output = pathlib.Path(args.output) if args.output else pathlib.Path('runs') / (
        f'fidelity-{grid_path.stem}')
    cells = {}
    try:
        (output / 'results').mkdir(parents=True, exist_ok=True)
        for cell in grid.cells:
            config, resolved = cell_config(base, cell, output)
            spec = cell_spec(config, resolved, runs)
            saved = _read_result(output, cell.name)
            if saved is not None:
                differs = spec_difference(_result_fields(saved.get('spec')),
                                           _result_fields(spec))
                if differs:
                    raise ValueError(f'{output}/results/{cell.name}.yaml was made with another '
                                     f'spec ({differs} differs): use another --output, or '
                                     'remove that file to run the cell again')
            cells[cell.name] = (cell, config, resolved, spec, saved)
    except ValueError as exc:
        return cli.fail(prog, str(exc))
    except OSError as exc:
        return cli.fail(prog, f'--output {output}: {exc.strerror or exc}')
    last = base['stage2.generations']
    generations = [g for g in FIGURE5_GENERATIONS if g < last] + [last]
    pending = [n for n in chosen if cells[n][4] is None]
    try:
        if args.ray:
            stopped = _run_ray(cells, pending, runs, output, generations, args.ray)
        else:
            stopped = _run_local(cells, pending, runs, output, generations, args)
    except (RunError, ValueError, OSError, RuntimeError) as exc:
        return cli.fail(prog, str(exc))
    if stopped:
        print(f'{prog}: stopped; finished cells are in {output}/results/: run the same '
              'command again to continue', file=sys.stderr)
        return cli.EXIT_STOPPED
    return report(grid, cells, output, generations, bench)


def _read_result(output, name):
    path = output / 'results' / f'{name}.yaml'
    if not path.exists():
        return None
    try:
        data = yaml.safe_load(path.read_text())
    except yaml.YAMLError as exc:
        raise ValueError(f'{path}: not valid YAML ({yaml_files.describe(exc)}); remove it to '
                         'run the cell again') from None
    if not isinstance(data, dict) or 'spec' not in data or 'runs_ge_14000' not in data:
        raise ValueError(f'{path} is not a cell result; remove it to run the cell again')
    return data


def _jobs(cell, config, resolved, runs, output):
    folder = output / 'runs' / cell.name
    return [{'name': f'run-{i + 1}', 'cell': cell.name,
             'output': str(folder / f'run-{i + 1}-seed{config["seed"] + i}'),
             'config': dict(config, seed=(config['seed'] + i) % (config_mod.SEED_MAX + 1)),
             'resolved': resolved} for i in range(runs)]


def _finish(cells, name, results, generations, output, wall):
    cell, _, _, spec, _ = cells[name]
    summary = summarise_cell(cell, spec, results, generations, wall)
    path = output / 'results' / f'{name}.yaml'
    tmp = path.with_name(f'.{path.name}.tmp')
    tmp.write_text(yaml.safe_dump(summary, sort_keys=False))
    os.replace(tmp, path)
    cells[name] = cells[name][:4] + (summary,)
    print(f'cell {name}: {summary["runs_ge_14000"]} of {summary["runs_total"]} runs at 14,000; '
          f'written {path}', file=sys.stderr)


def _run_local(cells, pending, runs, output, generations, args):
    for name in pending:
        cell, config, resolved, _, _ = cells[name]
        jobs = _jobs(cell, config, resolved, runs, output)
        progress = MultiProgress(jobs, config['stage2.generations'] + 1,
                                 enabled=False if args.quiet else None)
        started = time.perf_counter()
        try:
            results = run_local(jobs, args.jobs or len(jobs), progress)
        finally:
            progress.close()
        if not all(r['finished'] for r in results):
            return True
        _finish(cells, name, results, generations, output, time.perf_counter() - started)
    return False


def _run_ray(cells, pending, runs, output, generations, address):
    jobs = []
    for name in pending:
        cell, config, resolved, _, _ = cells[name]
        jobs += _jobs(cell, config, resolved, runs, output)
    waiting = {name: runs for name in pending}
    done = {name: [] for name in pending}
    last = [time.perf_counter()]

    def on_result(index, result):
        name = jobs[index]['cell']
        done[name].append((index, result))
        waiting[name] -= 1
        if waiting[name] == 0:
            results = [r for _, r in sorted(done[name], key=lambda x: x[0])]
            # the cells run together: each is timed from the previous one's end, so the
            # cells' times add up to the grid's
            now = time.perf_counter()
            _finish(cells, name, results, generations, output, now - last[0])
            last[0] = now
    if not jobs:
        return False   # every chosen cell is done: no cluster needed for the report
    try:
        run_ray(jobs, address, on_result=on_result)
    except KeyboardInterrupt:
        # Ray's runs are in memory on the workers: those of unfinished cells are lost
        unfinished = [n for n in pending if waiting[n] > 0]
        print(f'\nstopping: the runs of {", ".join(unfinished)} are dropped (they start '
              'again on the next run)', file=sys.stderr)
        return True
    return False


def _arena_label(options):
    changed = {k: v for k, v in options.items() if arena_config.OPTIONS[k].off != v}
    preset = next((n for n, p in arena_config.ARENA_PRESETS.items() if p == options), None)
    if preset:
        return preset
    return ', '.join(f'{k} {v:g}' if isinstance(v, float) else f'{k} {v}'
                     for k, v in changed.items())


def _tables_label(tables):
    a, b = tables['a'], tables['b']
    if a['sha256'] == b['sha256']:
        return a['name']
    return f'A {a["name"]}, B {b["name"]}'


def _num(v):
    return 'n/a' if v is None or (isinstance(v, float) and math.isnan(v)) else f'{v:,.0f}'


def format_tables(rows, generations):
    """The grid's table and the average curves, as Markdown."""
    last = generations[-1]
    head = ('| cell | arena options | gait tables | runs >= 14,000 | average elite first >= '
            f'14,000 (gen) | average elite at gen {last} | joint-push share | teams circling |')
    lines = [head, '|' + '---|' * 8]
    for s in rows:
        first = s['average_first_generation_14000']
        share = s['joint_push_share']
        lines.append(
            f'| {s["cell"]} | {_arena_label(s["spec"]["arena"])} | '
            f'{_tables_label(s["spec"]["gait_tables"])} | {s["runs_ge_14000"]} of '
            f'{s["runs_total"]} | {"never" if first is None else first} | '
            f'{_num(s["average"][-1])} | {"n/a" if share is None else f"{share:.2f}"} | '
            f'{s["teams_circling"]} of {s["teams"]} |')
    curve = ['| cell | ' + ' | '.join(f'gen {g}' for g in generations) + ' |',
             '|' + '---|' * (len(generations) + 1)]
    for s in rows:
        curve.append(f'| {s["cell"]} | ' + ' | '.join(_num(v) for v in s['average']) + ' |')
    return '\n'.join(lines), '\n'.join(curve)


def report(grid, cells, output, generations, bench):
    rows = [cells[c.name][4] for c in grid.cells if cells[c.name][4] is not None]
    if rows and rows[0]['generations'] != list(generations):
        generations = rows[0]['generations']
    table, curve = format_tables(rows, generations)
    missing = [c.name for c in grid.cells if cells[c.name][4] is None]
    plot_fidelity([(s['cell'], s['generations'], s['average']) for s in rows],
                  output / 'fidelity.png')
    note = (f'\n\nNot run yet: {", ".join(missing)}.' if missing else '')
    with open(output / 'fidelity.md', 'w') as f:
        f.write(f'# Fidelity grid: {grid.description or grid.source}\n\n'
                f'Each cell: the replicate protocol ({rows[0]["runs_total"] if rows else "?"} '
                f'PAL runs); the elite team is the best team evaluated in a generation; '
                f"behaviour is that of the runs' final elite teams.\n\n{table}\n\n"
                f"Average elite team fitness at Figure 5's generations:\n\n{curve}{note}\n")
    with open(output / 'fidelity.yaml', 'w') as f:
        yaml.safe_dump({'grid': str(grid.source), 'cells': copy.deepcopy(rows),
                        'missing': missing}, f, sort_keys=False)
    print(table)
    print()
    print(curve)
    if missing:
        print(f'not run yet: {", ".join(missing)}')
    print(f'output: {output}')
    print(f'BENCH fidelity_cells_done {len(rows)}')
    # the grid's wall time: each finished cell's, timed when it ran (cells read back count)
    print(f'BENCH fidelity_wall_s {sum(r["wall_time_s"] for r in rows):.1f}')
    s = cells[bench][4]
    if s is None:
        print(f'fidelity: bench cell {bench} has not run yet: no BENCH figures for it',
              file=sys.stderr)
        return cli.EXIT_OK
    first = s['average_first_generation_14000']
    share = s['joint_push_share']
    print(f'# bench cell: {bench}')
    print(f'BENCH fidelity_runs_ge_14000 {s["runs_ge_14000"]}')
    print(f'BENCH fidelity_first_generation_avg_14000 {-1 if first is None else first}')
    print(f'BENCH fidelity_joint_push_share {math.nan if share is None else share:.3f}')
    print(f'BENCH fidelity_teams_circling {s["teams_circling"]}')
    return cli.EXIT_OK


if __name__ == '__main__':
    sys.exit(main())

"""`make model-check`: how well the simulator's gait table predicts the lab robots' paths.

For lab robots of several deviation seeds (never 1, the robot the shipped tables were measured
on): calibrate each one in-process (every term), then walk approach cycles on the lab and in
servobot_sim on that robot's own table, each robot alone, and compare the paths.

- Chromosomes: the approach cycles of the stage-1 elites of short evolve runs on the robot's
  table (robot A's and B's), and random approach cycles. A cycle repeats, as the CGA runs it.
- Starts: the paper's start poses in the lab's own arena, and poses in the open on a larger
  floor, where 30 straight cycles (about 318 units) fit. The robots and their physics are the
  lab's; only the room is bigger.
- The lab walks each path several times with slip seeds of its own, apart from the
  calibration's. A path counts up to its first box contact or its exit from the arena, in
  every repeat; the model's path is its free motion (no box, no wall).
- Error: per table form (the paper's two columns, each term alone, all of them), the median
  over paths of the distance between the model's position and the mean of the lab's repeats,
  at gait cycles 12 and 30. Scatter: the median distance of each repeat from that mean.

doc/experiments.md, "A model that predicts the robots", has the protocol's figures. No rclpy.
"""
import argparse
import dataclasses
import math
import pathlib
import sys
import tempfile
import time

import numpy as np

from servobot_sim import arena_config, gait_tables, genes
from servobot_sim.model import ArenaModel

from . import config as config_mod
from .evaluator import make_evaluator
from .evolution import Evolution
from .run_files import team_genes

SEEDS = (3, 4, 5, 6, 7, 8)
CHECKPOINTS = (12, 30)
CYCLES = max(CHECKPOINTS)
REPEATS = 5
RANDOM_CHROMOSOMES = 10
EVOLVE_SEEDS = (1, 2)
FORMS = {'paper': (), 'lateral': ('lateral',), 'first': ('first',),
         'transitions': ('transitions',), 'full': gait_tables.TERMS}
OPEN_FLOOR = 1000.0
OPEN_STARTS = ((500.0, 500.0, 0.0), (500.0, 500.0, 2.0 * math.pi / 3),
               (500.0, 500.0, -2.0 * math.pi / 3))
CALIBRATION_STREAM = 11    # the slip-noise streams: the calibration's and the check's
CHECK_STREAM = 12


@dataclasses.dataclass
class Path:
    """One (chromosome, start) of one robot: its gaits, the lab's repeats, where it counts."""

    robot: int
    label: str
    start: tuple
    gaits: list
    lab: np.ndarray      # (repeats, cycles + 1, 2): positions
    valid: int           # cycles every repeat ran without box contact and inside the arena


def approach_gaits(chromosome, cycles=CYCLES):
    """The gait of each of the first `cycles` cycles of a chromosome's approach cycle, as the
    CGA repeats it (a cycle of no repetitions stands)."""
    cycle = [int(t) for t, r in chromosome[genes.APPROACH] for _ in range(int(r))]
    if not cycle:
        return [genes.TURN_STAND_STILL] * cycles
    return [cycle[i % len(cycle)] for i in range(cycles)]


def runs_of(gaits):
    """[(turn, repetitions)] of a gait list (consecutive equal gaits merged)."""
    out = []
    for g in gaits:
        if out and out[-1][0] == g:
            out[-1] = (g, out[-1][1] + 1)
        else:
            out.append((g, 1))
    return out


def lab_modules():
    # the lab (its numba leg model) is heavy: loaded when the check runs, not on --help
    from servobot_lab import calibrate, lab, lab_config, lab_robots
    return calibrate, lab, lab_config, lab_robots


def calibrate_robot(seed):
    """The full table of lab robot `seed`, measured in-process on its own slip stream."""
    calibrate, lab, _, lab_robots = lab_modules()
    noise = lab_robots.noise_seed(seed, CALIBRATION_STREAM)
    the_lab = lab.Lab(robots=('a',), seeds={'a': seed}, noise_seeds={'a': noise})
    cal = calibrate.calibrate_lab('a', lab=the_lab)
    return gait_tables.GaitTable.from_dict(cal.table(), source=f'lab robot seed {seed}')


def elite_cycles(table, seeds=EVOLVE_SEEDS, generations=60, population=48):
    """[(robot index, chromosome)]: the stage-1 elites (robots A and B) of short evolve runs
    on `table`, in memory."""
    out = []
    with tempfile.TemporaryDirectory() as folder:
        path = pathlib.Path(folder) / 'table.yaml'
        import yaml
        path.write_text(yaml.safe_dump(table.to_dict()))
        for seed in seeds:
            cfg = config_mod.default_config()
            cfg.update({'seed': seed, 'population_size': population,
                        'stage1.generations': generations, 'stage2.generations': 0,
                        'evaluator.gait_table': str(path)})
            cfg = config_mod.validate(cfg)
            run = Evolution(cfg, make_evaluator(cfg))
            run.run()
            genes_a, genes_b = team_genes(run.elite_team or run.best_team)
            out += [(0, genes_a), (1, genes_b)]
    return out


def random_cycles(rng, n):
    chromosomes = []
    while len(chromosomes) < n:
        c = rng.integers(0, genes.TURN_MAX + 1, genes.GENOME_SHAPE).astype(np.uint8)
        if c[genes.APPROACH, :, genes.REPETITIONS].sum() > 0:
            chromosomes.append((len(chromosomes) % 2, c))
    return chromosomes


def walk_lab(seed, gaits, start, repeats, key, open_floor):
    """The lab's repeats of one path: positions (repeats, cycles + 1, 2) and the cycles that
    every repeat ran clear of the box and inside the arena."""
    _, lab, lab_config, lab_robots = lab_modules()
    config = lab_config.LabConfig()
    if open_floor:
        arena = dataclasses.replace(config.arena, arena_size=OPEN_FLOOR,
                                    box_start=(OPEN_FLOOR - 20.0, OPEN_FLOOR - 20.0))
        config = dataclasses.replace(config, arena=arena)
    out = np.full((repeats, len(gaits) + 1, 2), np.nan)
    valid = len(gaits)
    for r in range(repeats):
        noise = lab_robots.noise_seed(seed, CHECK_STREAM, *key, r)
        the_lab = lab.Lab(config, robots=('a',), seeds={'a': seed}, noise_seeds={'a': noise})
        the_lab.place(robot_a=start, rest_legs=True)
        run = lab.run_gaits(the_lab, 'a', runs_of(gaits))
        path = np.asarray(run.path)[:, :2]
        out[r, :len(path)] = path
        ran = len(run.gaits) - (1 if run.end_reason else 0)
        touched = [k for k, c in enumerate(run.contact) if c]
        valid = min(valid, ran, touched[0] if touched else ran)
    return out, valid


def model_path(table, gaits, start):
    """servobot_sim's free motion of one robot walking `gaits` from `start`: (cycles + 1, 2)."""
    shift = 5e5     # the model's floor is shifted so that no path leaves it
    config = arena_config.ArenaConfig(
        **arena_config.preset_options('classic'), arena_size=2 * shift,
        box_start=(1.9 * shift, 1.9 * shift), start_a=(start[0] + shift, start[1] + shift,
                                                       start[2]), max_steps=len(gaits) + 1)
    model = ArenaModel(config, table, stage=1, present=('a',))
    out = [(model.a.x, model.a.y)]
    for g in gaits:
        model.step({'a': g})
        out.append((model.a.x, model.a.y))
    return np.array(out) - shift


def check(seeds=SEEDS, repeats=REPEATS, random_n=RANDOM_CHROMOSOMES, evolve_seeds=EVOLVE_SEEDS,
          progress=print):
    """Per robot seed: its table and its paths. Returns (tables, paths)."""
    _, _, lab_config, _ = lab_modules()
    starts = lab_config.LabConfig().arena
    paper_starts = (starts.start('a'), starts.start('b'))
    rng = np.random.default_rng(20261222)
    tables, paths = {}, []
    for seed in seeds:
        t0 = time.perf_counter()
        table = calibrate_robot(seed)
        tables[seed] = table
        chromosomes = [('elite', r, c) for r, c in elite_cycles(table, evolve_seeds)]
        chromosomes += [('random', r, c) for r, c in random_cycles(rng, random_n)]
        for i, (kind, robot, chromosome) in enumerate(chromosomes):
            gaits = approach_gaits(chromosome)
            for j, (start, floor) in enumerate([(paper_starts[robot], False)]
                                               + [(s, True) for s in OPEN_STARTS]):
                lab_paths, valid = walk_lab(seed, gaits, start, repeats, (i, j), floor)
                where = 'open' if floor else 'paper start'
                paths.append(Path(seed, f'{kind} {i} ({where})', start, gaits, lab_paths,
                                  valid))
        progress(f'# robot seed {seed}: calibrated and {len(chromosomes)} chromosomes walked '
                 f'from {1 + len(OPEN_STARTS)} starts x {repeats} repeats in '
                 f'{time.perf_counter() - t0:.0f} s')
    return tables, paths


def summarise(tables, paths, checkpoints=CHECKPOINTS):
    """{form: {k: median error}}, {k: median scatter}, {k: paths counted}."""
    errors = {form: {k: [] for k in checkpoints} for form in FORMS}
    scatter = {k: [] for k in checkpoints}
    counted = {k: 0 for k in checkpoints}
    for path in paths:
        for k in checkpoints:
            if path.valid < k:
                continue
            counted[k] += 1
            mean = path.lab[:, k].mean(axis=0)
            scatter[k] += list(np.hypot(*(path.lab[:, k] - mean).T))
            for form, terms in FORMS.items():
                table = tables[path.robot].with_terms(*terms)
                predicted = model_path(table, path.gaits[:k], path.start)[k]
                errors[form][k].append(float(np.hypot(*(predicted - mean))))
    med = {form: {k: float(np.median(v)) if v else math.nan for k, v in e.items()}
           for form, e in errors.items()}
    return med, {k: float(np.median(v)) if v else math.nan for k, v in scatter.items()}, counted


def report(med, scatter, counted, out=print):
    out(f'| table form | error at cycle {CHECKPOINTS[0]} | error at cycle {CHECKPOINTS[1]} |')
    out('|---|---|---|')
    for form, by_k in med.items():
        out(f'| {form} | {by_k[CHECKPOINTS[0]]:.2f} | {by_k[CHECKPOINTS[1]]:.2f} |')
    out(f'| lab scatter | {scatter[CHECKPOINTS[0]]:.2f} | {scatter[CHECKPOINTS[1]]:.2f} |')
    out(f'| paths counted | {counted[CHECKPOINTS[0]]} | {counted[CHECKPOINTS[1]]} |')
    for k in CHECKPOINTS:
        out(f'BENCH model_path_error_{k} {med["full"][k]:.3f}')
        out(f'BENCH lab_path_scatter_{k} {scatter[k]:.3f}')
        out(f'BENCH model_path_error_{k}_paper {med["paper"][k]:.3f}')


def main(argv=None):
    parser = argparse.ArgumentParser(prog='model_check', description=__doc__.split('\n')[0])
    parser.add_argument('--seeds', default=','.join(map(str, SEEDS)),
                        help='lab robot deviation seeds (default 3..8; never 1)')
    parser.add_argument('--repeats', type=int, default=REPEATS,
                        help=f'lab repeats per path (default {REPEATS})')
    parser.add_argument('--random', type=int, default=RANDOM_CHROMOSOMES,
                        help=f'random chromosomes per robot (default {RANDOM_CHROMOSOMES})')
    args = parser.parse_args(argv)
    try:
        seeds = tuple(int(s) for s in args.seeds.split(','))
    except ValueError:
        print(f'model_check: --seeds = {args.seeds!r} must be integers like 3,4,5',
              file=sys.stderr)
        return 2
    if 1 in seeds or any(not 2 <= s <= 2**31 for s in seeds):
        print('model_check: --seeds must be lab robot seeds 2..2^31, not 1 (the robot the '
              'shipped tables were measured on)', file=sys.stderr)
        return 2
    if not 2 <= args.repeats <= 50 or not 0 <= args.random <= 200:
        print('model_check: --repeats must be 2..50 and --random 0..200', file=sys.stderr)
        return 2
    started = time.perf_counter()
    tables, paths = check(seeds, args.repeats, args.random)
    med, scatter, counted = summarise(tables, paths)
    print(f'# {len(paths)} paths on {len(seeds)} robots (seeds {args.seeds}), '
          f'{args.repeats} lab repeats each, in {time.perf_counter() - started:.0f} s')
    report(med, scatter, counted)
    return 0


if __name__ == '__main__':
    sys.exit(main())

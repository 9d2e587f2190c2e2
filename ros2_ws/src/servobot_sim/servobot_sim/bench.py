"""Benchmark of the batch kernel against the scalar reference (`make bench`).

Prints `BENCH <name> <value>` lines: full-length (max_steps) trials per second of the kernel at
batch 4096, 64 and 1, of the scalar reference on the same trials, and their ratio, in the
classic arena on the ideal table. The trials are teams that really run all steps (asserted),
most of them reaching and pushing the box. With --options, the same for each model option.
"""
import argparse
import dataclasses
import math
import time

import numpy as np

from . import arena_config, gait_tables, genes, model
from .batch import BatchEvaluator

BATCH = 4096


def random_genes(rng, n):
    """n uniformly random chromosomes (N, 2, 9, 2)."""
    chromosomes = rng.integers(0, genes.TURN_MAX + 1, (n,) + genes.GENOME_SHAPE)
    return chromosomes.astype(np.uint8)


def approach_genes(rng, n, robot, config=None, table=None, jitter=3.0):
    """n chromosomes whose approach cycle walks robot 'a' or 'b' to the box.

    The first gene turns toward a point on the robot's own face of the box (A: the bottom face,
    B: the left face, so the two do not meet on the way), give or take `jitter` degrees; the
    other approach genes walk mostly straight for random repetitions. Push cycles are random
    near-straight gaits. Used by tests (to exercise box contact) and by the benchmark.
    """
    config = arena_config.ArenaConfig() if config is None else config
    table = gait_tables.load_gait_table() if table is None else table
    straight, turn, per_cycle = genes.TURN_STRAIGHT, genes.TURN, genes.GENES_PER_CYCLE
    x, y, heading = config.start(robot)
    bx, by = config.box_start
    h = config.half_box
    chromosomes = random_genes(rng, n)
    for j in range(n):
        along = rng.uniform(-h, h)
        tx, ty = (bx + along, by - h - 3.0) if robot == 'a' else (bx - h - 3.0, by + along)
        want = math.degrees(math.atan2(ty - y, tx - x) - heading) + rng.normal(0.0, jitter)
        if want > 0:
            gaits = np.arange(1, straight)
        else:
            gaits = np.arange(straight + 1, genes.TURN_MAX + 1)
        # One or two repetitions of the sharpest fitting gait: turning on the spot, nearly.
        reps = np.clip(np.round(want / table.turn[gaits]), 1, 2)
        best = int(np.argmin(np.abs(reps * table.turn[gaits] - want)))
        chromosomes[j, genes.APPROACH, 0] = (int(gaits[best]), int(reps[best]))
        ahead = rng.random(per_cycle - 1) < 0.8
        drift = rng.integers(straight - 2, straight + 3, per_cycle - 1)
        chromosomes[j, genes.APPROACH, 1:, turn] = np.where(ahead, straight, drift)
        chromosomes[j, genes.PUSH, :, turn] = rng.integers(straight - 6, straight + 7, per_cycle)
    return chromosomes


def full_length_teams(evaluator, rng, n):
    """n teams (genes_a, genes_b, trial_ids) that run all max_steps steps, about a third of
    them pushing the box: drawn from box-approaching teams, half of whose push cycles wander
    (so they stay in the arena), and kept only if the kernel runs them to the end (with
    execution noise: under their trial ids)."""
    found_a, found_b, found_ids, count, drawn = [], [], [], 0, 0
    while count < n:
        m = 4 * n
        genes_a = approach_genes(rng, m, 'a', evaluator.config, evaluator.table)
        genes_b = approach_genes(rng, m, 'b', evaluator.config, evaluator.table)
        for chromosomes in (genes_a, genes_b):
            wander = rng.random(m) < 0.5
            shape = (int(wander.sum()), genes.GENES_PER_CYCLE)
            chromosomes[wander, genes.PUSH, :, genes.TURN] = rng.integers(1, genes.TURN_MAX + 1,
                                                                          shape)
        ids = np.arange(drawn, drawn + m, dtype=np.int64)
        drawn += m
        full = (evaluator.run(genes_a, genes_b, trial_ids=ids).steps
                == evaluator.config.max_steps)
        found_a.append(genes_a[full])
        found_b.append(genes_b[full])
        found_ids.append(ids[full])
        count += int(full.sum())
    return tuple(np.concatenate(found)[:n] for found in (found_a, found_b, found_ids))


def _best_rate(function, trials, repeats, budget):
    best = math.inf
    start = time.perf_counter()
    for i in range(repeats):
        t0 = time.perf_counter()
        function()
        best = min(best, time.perf_counter() - t0)
        if i >= 2 and time.perf_counter() - start > budget:
            break
    return trials / best


# Each model option at a representative setting (doc/model.md, "Model options"), for --options.
BENCH_OPTIONS = {
    'oblique_threshold': {'oblique_threshold': 60.0},
    'contact_turn': {'contact_turn': 10.0},
    'face_friction': {'face_friction': 0.5},
    'pusher_pace': {'pusher_pace': 'held'},
    'box_load': {'box_load': 0.4},
    'execution_noise': {'execution_noise': 1.0},
    'all': {'oblique_threshold': 60.0, 'contact_turn': 10.0, 'face_friction': 0.5,
            'pusher_pace': 'held', 'box_load': 0.4, 'execution_noise': 1.0},
}
BENCH_SPREAD = (0.2, 1.5)   # distance_sd (units), turn_sd (degrees) if the table has none


def spread_table(table, distance_sd=BENCH_SPREAD[0], turn_sd=BENCH_SPREAD[1]):
    """`table` itself if it has a measured spread, else a copy with this spread on every gait
    (so that execution noise has something to draw)."""
    if table.has_spread:
        return table
    rows = [{'gait': g, 'distance': float(table.distance[g]), 'turn': float(table.turn[g]),
             'distance_sd': distance_sd, 'turn_sd': turn_sd} for g in range(1, genes.TURN_MAX + 1)]
    return gait_tables.GaitTable.from_rows(rows, source=f'{table.source} + bench spread')


def measure(evaluator, rng, reference_trials):
    """Kernel trials/s at batch 4096, 64 and 1, the reference's trials/s on the same trials
    (asserted equal to the kernel), and the share of teams that push."""
    evaluator.warmup()  # JIT compile (or cache load) outside the timed region
    genes_a, genes_b, ids = full_length_teams(evaluator, rng, BATCH)
    max_steps = evaluator.config.max_steps
    result = evaluator.run(genes_a, genes_b, trial_ids=ids)
    assert (result.steps == max_steps).all(), 'benchmark trials must run all steps'
    pushing = float(np.mean(result.field('a_pushes') + result.field('b_pushes') > 0))
    rates = {}
    for batch, repeats, budget in ((BATCH, 15, 3.0), (64, 200, 1.5), (1, 2000, 1.5)):
        a, b, t = genes_a[:batch], genes_b[:batch], ids[:batch]
        rates[batch] = _best_rate(lambda a=a, b=b, t=t: evaluator.evaluate_team(a, b,
                                                                                trial_ids=t),
                                  batch, repeats, budget)
    n_ref = max(1, min(reference_trials, BATCH))
    picks = np.linspace(0, BATCH - 1, n_ref).astype(int)
    t0 = time.perf_counter()
    for i in picks:
        trial = model.run_trial(genes_a[i], genes_b[i], config=evaluator.config,
                                table=evaluator.tables, noise_key=(0, 0, 0, int(ids[i])))
        assert trial.steps == max_steps and trial.fitness == result.fitness[i]
    reference = n_ref / (time.perf_counter() - t0)
    return rates, reference, pushing


def level_table(table):
    """`table` with a speed axis whose every level is the table itself."""
    level = gait_tables.GaitTable(table.distance, table.turn, f'{table.source} (a level)',
                                  table.distance_sd, table.turn_sd, table.cycles)
    return gait_tables.GaitTable(table.distance, table.turn, f'{table.source} at every speed',
                                 table.distance_sd, table.turn_sd, table.cycles,
                                 speeds=[level] * genes.SPEED_MAX)


def layout_rates(config, table, rng):
    """Kernel trials/s at batch BATCH of the same full-length teams in the paper's layout and
    in the speed layout (at random levels of a table whose levels all move alike), measured in
    turn."""
    paper = BatchEvaluator(config, table)
    speed = BatchEvaluator(config, level_table(table))
    paper.warmup()
    speed.warmup()
    genes_a, genes_b, ids = full_length_teams(paper, rng, BATCH)
    with_speed = [np.concatenate([g, rng.integers(0, genes.SPEED_LEVELS, g.shape[:-1] + (1,),
                                                  dtype=np.uint8)], axis=-1)
                  for g in (genes_a, genes_b)]
    assert np.array_equal(speed.run(*with_speed, trial_ids=ids).state,
                          paper.run(genes_a, genes_b, trial_ids=ids).state)
    rates = {'paper': [], 'speed': []}
    for _ in range(3):   # in turn, so that both see the same machine
        rates['paper'].append(_best_rate(lambda: paper.evaluate_team(genes_a, genes_b,
                                                                     trial_ids=ids),
                                         BATCH, 5, 1.0))
        rates['speed'].append(_best_rate(lambda: speed.evaluate_team(*with_speed,
                                                                     trial_ids=ids),
                                         BATCH, 5, 1.0))
    return max(rates['paper']), max(rates['speed'])


def main(argv=None):
    parser = argparse.ArgumentParser(prog='servobot_sim.bench', description=__doc__)
    parser.add_argument('--reference-trials', type=int, default=40,
                        help='trials the scalar reference runs (default 40)')
    parser.add_argument('--seed', type=int, default=1)
    parser.add_argument('--options', action='store_true',
                        help='also measure each model option (and all of them) at a '
                        'representative setting: BENCH ..._<option> lines')
    args, _ = parser.parse_known_args(argv)

    # The targets hold for the classic arena on the ideal table, whatever the defaults are (on
    # the measured table few box-approaching teams stay in the arena for all 200 steps).
    classic = arena_config.ArenaConfig(**arena_config.preset_options('classic'))
    table = gait_tables.load_gait_table('ideal')
    rates, reference, pushing = measure(BatchEvaluator(classic, table),
                                        np.random.default_rng(args.seed), args.reference_trials)
    print(f'# classic arena, {table.source}: {BATCH} teams, all run {classic.max_steps} '
          f'steps; {pushing:.0%} of them push the box')
    print(f'BENCH sim_kernel_trials_per_s {rates[BATCH]:.0f}')
    print(f'BENCH sim_reference_trials_per_s {reference:.1f}')
    print(f'BENCH sim_kernel_vs_reference {rates[BATCH] / reference:.1f}')
    print(f'BENCH sim_kernel_trials_per_s_batch64 {rates[64]:.0f}')
    print(f'BENCH sim_kernel_trials_per_s_batch1 {rates[1]:.0f}')
    paper, speed = layout_rates(classic, table, np.random.default_rng(args.seed))
    print('# the same teams in the paper layout and in the speed layout (random levels; every '
          'level moves as speed 0, so both run the same paths), timed in turn')
    print(f'BENCH sim_kernel_trials_per_s_paper_layout {paper:.0f}')
    print(f'BENCH sim_kernel_trials_per_s_speed_layout {speed:.0f}')
    print(f'BENCH sim_kernel_speed_vs_paper_layout {speed / paper:.3f}')
    if not args.options:
        return
    noisy = spread_table(table)
    for name, options in BENCH_OPTIONS.items():
        config = dataclasses.replace(classic, **options)
        tables = noisy if config.execution_noise > 0.0 else table
        rates, reference, pushing = measure(BatchEvaluator(config, tables),
                                            np.random.default_rng(args.seed),
                                            args.reference_trials)
        print(f'# {name}: {options}; {pushing:.0%} push')
        print(f'BENCH sim_kernel_trials_per_s_{name} {rates[BATCH]:.0f}')
        print(f'BENCH sim_kernel_vs_reference_{name} {rates[BATCH] / reference:.1f}')


if __name__ == '__main__':
    main()

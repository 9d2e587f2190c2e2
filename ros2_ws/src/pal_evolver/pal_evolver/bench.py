"""`make bench` figures of the evolver: one short replicate-sized PAL run, in this process.

Prints BENCH evolve_trials_per_s (trials of the whole run per second of wall time),
BENCH evolve_generations_per_s (stage-2 generations per second) and
BENCH evolve_evaluator_share (fraction of the time spent in the batch evaluator; the rest is
the GA, bookkeeping and output). The full figures of the paper's experiment come from
`make replicate` (BENCH replicate_*).

Then the kernel in the default arena on that run's last populations (every pair of them):
BENCH sim_kernel_trials_per_s_default_arena on the full table (servobot_full) beside
BENCH sim_kernel_trials_per_s_default_arena_two_column on the paper's two columns (servobot),
timed in turn, and their ratio. Evolved teams end when a robot leaves the arena, so the rates
are in full-length trial equivalents: gait cycles (steps) run per second over max_steps. The
two tables' paths differ, so BENCH sim_kernel_terms_cost times the terms alone: servobot with
every term present and zero (the same paths, asserted) over servobot, as a time ratio.

Then robust evaluation on those pairs, in the default arena with execution noise 1 on
servobot, timed in turn: BENCH evolve_robust_trials_per_s_noiseless (no noise),
_k1 (one noisy trial per evaluation) and _k8 (evaluator.noise_trials 8, batched in one kernel
call), each in simulated trials per second, and BENCH evolve_robust_k8_vs_k1, their ratio.
"""
import argparse
import math
import time

import numpy as np

from pal_evolver import config as config_mod
from pal_evolver.evaluator import make_evaluator
from pal_evolver.evolution import Evolution
from pal_evolver.runner import single_threaded_numba


class _TimedEvaluator:
    def __init__(self, inner):
        self.inner, self.seconds = inner, 0.0

    def evaluate_team(self, *args, **kwargs):
        t = time.perf_counter()
        try:
            return self.inner.evaluate_team(*args, **kwargs)
        finally:
            self.seconds += time.perf_counter() - t

    def evaluate_solo(self, *args, **kwargs):
        t = time.perf_counter()
        try:
            return self.inner.evaluate_solo(*args, **kwargs)
        finally:
            self.seconds += time.perf_counter() - t


def main(argv=None):
    p = argparse.ArgumentParser(prog='pal_evolver.bench')
    p.add_argument('--bench-generations', type=int, default=1000,
                   help='stage-2 generations of the measured run (default 1000)')
    args, _ = p.parse_known_args(argv or [])
    single_threaded_numba()   # as each replicate worker runs
    cfg = config_mod.default_config()
    cfg.update({'stage1.generations': 100, 'stage2.generations': args.bench_generations,
                'output.checkpoint_every': 100})
    cfg = config_mod.validate(cfg)
    evaluator = _TimedEvaluator(make_evaluator(cfg))
    evaluator.inner.warmup()   # numba's compile or cache load is not part of the figure
    run = Evolution(cfg, evaluator)     # in memory: the figure is the GA and the kernel
    started = time.perf_counter()
    run.run()
    wall = time.perf_counter() - started
    print(f'BENCH evolve_trials_per_s {run.trials / wall:.0f}')
    print(f'BENCH evolve_generations_per_s {(cfg["stage2.generations"] + 1) / wall:.1f}')
    print(f'BENCH evolve_evaluator_share {evaluator.seconds / wall:.3f}')
    table_cost(*run.genes())
    robust_cost(cfg, *run.genes())
    return 0


def robust_cost(cfg, genes_a, genes_b, budget=8.0, k=8):
    """Trials per second of evaluation without noise, with one noisy trial, and with k
    (module docstring)."""
    import os
    import tempfile

    from pal_evolver.evaluator import resolve_model
    with tempfile.TemporaryDirectory() as folder:
        arena = os.path.join(folder, 'noisy.yaml')
        with open(arena, 'w') as f:
            f.write('execution_noise: 1.0\n')
        base = dict(cfg, **{'evaluator.gait_table': 'servobot'})
        noisy = dict(base, **{'evaluator.arena': arena})
        cases = {'noiseless': (base, 1), 'k1': (noisy, 1), f'k{k}': (noisy, k)}
        evaluators = {}
        for name, (config, trials) in cases.items():
            config = dict(config, **{'evaluator.noise_trials': trials})
            evaluators[name] = make_evaluator(config, resolve_model(config))
            evaluators[name].warmup()
            evaluators[name].set_noise_key((1, 2, 0))
    k_a, k_b = len(genes_a), len(genes_b)
    index_a, index_b = (np.repeat(np.arange(k_a), k_b), np.tile(np.arange(k_b), k_a))
    best = _best_times(evaluators, genes_a, genes_b, index_a, index_b, budget)
    n = len(index_a)
    rate = {name: n * evaluators[name].trials_per_evaluation / best[name] for name in best}
    print(f"# robust evaluation: the {n} pairs of the run's last populations in the default "
          f'arena on servobot, execution noise 1, timed in turn; trials per second')
    for name in evaluators:
        print(f'BENCH evolve_robust_trials_per_s_{name} {rate[name]:.0f}')
    print(f'BENCH evolve_robust_k{k}_vs_k1 {rate[f"k{k}"] / rate["k1"]:.3f}')


def _best_times(evaluators, genes_a, genes_b, index_a, index_b, budget):
    """Each evaluator's best time for the pairs, timed in turn: 5 to 40 rounds, `budget` s."""
    best = dict.fromkeys(evaluators, math.inf)
    start = time.perf_counter()
    for i in range(40):
        for name, evaluator in evaluators.items():
            t0 = time.perf_counter()
            evaluator.evaluate_team(genes_a, genes_b, index_a, index_b)
            best[name] = min(best[name], time.perf_counter() - t0)
        if i >= 4 and time.perf_counter() - start > budget:
            break
    return best


def table_cost(genes_a, genes_b, budget=8.0):
    """The kernel's rate in the default arena on the full table and on the two columns: every
    pair of the two populations, timed in turn (module docstring)."""
    from servobot_sim import arena_config, gait_tables
    from servobot_sim.batch import BatchEvaluator
    config = arena_config.ArenaConfig()
    two = gait_tables.load_gait_table(gait_tables.DEFAULT_GAIT_TABLE)
    # the two columns with every term present but zero: the full kernel path, the same paths
    zero = gait_tables.GaitTable(
        two.distance, two.turn, 'servobot, zero terms', two.distance_sd, two.turn_sd,
        two.cycles, lateral=np.zeros_like(two.distance), lateral_sd=np.zeros_like(two.distance),
        first=np.stack([two.distance, two.turn, np.zeros_like(two.distance)], axis=1))
    evaluators = {'full': BatchEvaluator(config, gait_tables.ROBOT_GAIT_TABLE),
                  'two': BatchEvaluator(config, two), 'zero': BatchEvaluator(config, zero)}
    k_a, k_b = len(genes_a), len(genes_b)
    index_a, index_b = (np.repeat(np.arange(k_a), k_b), np.tile(np.arange(k_b), k_a))
    steps, states = {}, {}
    for name, evaluator in evaluators.items():
        evaluator.warmup()
        result = evaluator.run(genes_a, genes_b, index_a, index_b)
        steps[name], states[name] = int(result.steps.sum()), result.state
    assert np.array_equal(states['zero'], states['two']), 'zero terms must change no path'
    best = _best_times(evaluators, genes_a, genes_b, index_a, index_b, budget)
    n = len(index_a)
    rate = {name: steps[name] / config.max_steps / best[name] for name in best}
    print(f"# default arena ({config.preset}): the {n} pairs of the run's last populations, "
          f'timed in turn; {steps["full"] / n:.0f} and {steps["two"] / n:.0f} steps a trial on '
          f'the full and the two-column table; rates in {config.max_steps}-step trial '
          'equivalents')
    print(f'BENCH sim_kernel_trials_per_s_default_arena {rate["full"]:.0f}')
    print(f'BENCH sim_kernel_trials_per_s_default_arena_two_column {rate["two"]:.0f}')
    print(f'BENCH sim_kernel_full_table_vs_two_column {rate["full"] / rate["two"]:.3f}')
    # the cost of the terms alone, on identical paths (the terms present, all zero)
    print(f'BENCH sim_kernel_terms_cost {best["zero"] / best["two"]:.3f}')

"""`make bench` figures of the evolver: one short replicate-sized PAL run, in this process.

Prints BENCH evolve_trials_per_s (trials of the whole run per second of wall time),
BENCH evolve_generations_per_s (stage-2 generations per second) and
BENCH evolve_evaluator_share (fraction of the time spent in the batch evaluator; the rest is
the GA, bookkeeping and output). The full figures of the paper's experiment come from
`make replicate` (BENCH replicate_*).
"""
import argparse
import time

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
    return 0

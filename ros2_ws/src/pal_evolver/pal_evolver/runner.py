"""Many runs at once, on the local cores (multiprocessing) or on a Ray cluster.

Used by replicate and compare. Each run is a plain Evolution (no rclpy) with its own seed and
output folder; a run folder that already holds a checkpoint is resumed, one that holds a
result is read back, so an interrupted batch of runs continues where it stopped.
"""
from concurrent.futures import FIRST_EXCEPTION, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
import multiprocessing
import os
import pathlib
import queue
import signal
import socket
import sys
import threading
import time

import yaml

from pal_evolver.evaluator import make_evaluator
from pal_evolver.evolution import Evolution
from pal_evolver.run_files import read_csv, team_genes
from servobot_sim.team_io import load_team_yaml

RUNS_MAX = 1000   # runs of one experiment (replicate, fidelity cell, anytime condition)


def check_runs(runs, field='--runs'):
    """The runs of one experiment: an integer in 1..RUNS_MAX, or ValueError naming `field`."""
    if isinstance(runs, bool) or not isinstance(runs, int):
        raise ValueError(f'{field} = {runs!r} must be an integer in 1..{RUNS_MAX}')
    if not 1 <= runs <= RUNS_MAX:
        raise ValueError(f'{field} = {runs!r} is out of range 1..{RUNS_MAX}')
    return runs

def check_entry(entry, field, keys):
    """An entry of an experiment's file: a mapping of `keys` only, or ValueError naming the
    field and the allowed keys."""
    if not isinstance(entry, dict):
        raise ValueError(f'{field} must be a mapping with keys {", ".join(keys)}')
    unknown = sorted(str(k) for k in set(entry) - set(keys))
    if unknown:
        raise ValueError(f'{field}.{unknown[0]} is not a known key; allowed: {", ".join(keys)}')
    return entry


_progress_queue = None
_stop_event = None


def set_numba_threads(threads):
    """Threads of the batch kernel in this process (at most numba's maximum)."""
    try:
        # lazy: numba is heavy, and a process that runs no kernel need not load it
        import numba
        numba.set_num_threads(max(1, min(threads, numba.config.NUMBA_NUM_THREADS)))
    except (ImportError, ValueError):
        pass


def single_threaded_numba():
    set_numba_threads(1)


def _init_worker(threads, progress_queue, stop_event):
    global _progress_queue, _stop_event
    _progress_queue, _stop_event = progress_queue, stop_event
    set_numba_threads(threads)
    # Ctrl-C goes to the parent, which sets the stop event: runs end at a generation boundary.
    signal.signal(signal.SIGINT, signal.SIG_IGN)


def run_one(job):
    """Run (or resume, or read back) one job: {'name', 'config', 'output'} and optionally
    'resolved' (the concrete model, evaluator.resolve_model's record); returns a summary.

    The summary holds the run's generations.csv rows (or the in-memory rows without output),
    its resolved model and its final elite team ('elite': genes_a, genes_b, fitness,
    generation and kind: 'elite', or 'best' for a run folder written before elite_team.yaml).
    """
    if job['config'].get('anytime.robots', 'off') != 'off':
        raise ValueError(f'anytime.robots = {job["config"]["anytime.robots"]}: these runs have '
                         'no robots (anytime learning is evolve --anytime, or make anytime)')
    output = pathlib.Path(job['output']) if job.get('output') else None
    last_report = [0.0]

    def report(evolution, record, changed):
        now = time.monotonic()
        if _progress_queue is not None and (now - last_report[0] > 0.25 or evolution.finished):
            last_report[0] = now
            try:
                _progress_queue.put_nowait((job['name'], record['stage'], record['generation'],
                                            record['trials'], evolution.finished))
            except queue.Full:
                pass
    if output is not None and (output / 'result.yaml').exists():
        evolution = None
    elif output is not None and (output / 'checkpoint.npz').exists():
        evolution = Evolution.resume(output, on_generation=report)
    else:
        evaluator = make_evaluator(job['config'], job.get('resolved'))
        evolution = Evolution(job['config'], evaluator, output, report)
        evolution.start(restart=True)   # a folder without a checkpoint has nothing to resume
    if evolution is not None:
        evolution.run(_stop_event)
        if not evolution.finished:
            return {'name': job['name'], 'finished': False}
    if output is None:
        rows, trials, wall = evolution.records, evolution.trials, evolution.wall_time
        resolved, elite = evolution.resolved, _elite(evolution.elite_team, 'elite')
    else:
        with open(output / 'result.yaml') as f:
            result = yaml.safe_load(f)
        rows, trials, wall = read_csv(output / 'generations.csv'), result['trials'], \
            result['wall_time_s']
        resolved = evolution.resolved if evolution is not None else _saved_resolved(output)
        elite = _saved_elite(output)
    return {'name': job['name'], 'finished': True, 'rows': rows, 'trials': trials,
            'wall_time': wall, 'config': job['config'], 'resolved': resolved,
            'elite': elite}


def _elite(team, kind):
    if team is None:
        return None
    genes_a, genes_b = team_genes(team)
    return {'genes_a': genes_a, 'genes_b': genes_b, 'fitness': float(team['fitness']),
            'generation': int(team['generation']), 'kind': kind}


def _saved_elite(output):
    """The final elite team of a finished run folder (its best team if it predates
    elite_team.yaml), or None."""
    for name, kind in (('elite_team.yaml', 'elite'), ('best_team.yaml', 'best')):
        if (output / name).exists():
            team = load_team_yaml(output / name)
            return {'genes_a': team.genes_a, 'genes_b': team.genes_b,
                    'fitness': float(team.fitness or 0.0),
                    'generation': int(team.generation or 0), 'kind': kind}
    return None


def _saved_resolved(output):
    """The resolved model in a run folder's config.yaml, or None (a folder from before)."""
    try:
        with open(output / 'config.yaml') as f:
            data = yaml.safe_load(f)
    except (OSError, yaml.YAMLError):
        return None
    return data.get('resolved') if isinstance(data, dict) else None


def run_local(jobs, processes, progress=None, function=None):
    """Run jobs in `processes` worker processes; returns summaries in job order.

    function: what runs one job (a module-level function of the job; default run_one). It
    may read stop_event() and report(...) for Ctrl-C and the progress line.

    Numba's threads are split between the workers so they do not oversubscribe the cores.
    Ctrl-C stops every run after its current generation (each keeps its checkpoint). A worker
    that dies (killed, out of memory) raises RuntimeError instead of hanging the batch.
    """
    cores = len(os.sched_getaffinity(0)) if hasattr(os, 'sched_getaffinity') else \
        (os.cpu_count() or 1)
    processes = max(1, min(processes, len(jobs)))
    threads = max(1, cores // processes)
    ctx = multiprocessing.get_context('spawn')   # fork would copy numba's thread pool state
    progress_queue, stop = ctx.Queue(maxsize=10000), ctx.Event()
    pool = ProcessPoolExecutor(processes, mp_context=ctx, initializer=_init_worker,
                               initargs=(threads, progress_queue, stop))
    try:
        futures = [pool.submit(function or run_one, job) for job in jobs]
        pending = set(futures)
        while pending:
            try:
                _drain(progress_queue, progress)
                _, pending = wait(pending, timeout=0.2, return_when=FIRST_EXCEPTION)
                if any(f.done() and f.exception() is not None for f in futures):
                    break
            except KeyboardInterrupt:
                stop.set()
                print('\nstopping: every run ends after its current generation',
                      file=sys.stderr)
        _drain(progress_queue, progress)
        try:
            return [f.result() for f in futures]
        except BrokenProcessPool:
            raise RuntimeError('a worker process died (killed or out of memory); the '
                               'runs keep their checkpoints: run again to resume') from None
    finally:
        stop.set()   # after an error, the other runs stop at a generation boundary too
        pool.shutdown(wait=True, cancel_futures=True)


def stop_event():
    """The event a worker's run stops at (set on Ctrl-C); None outside a worker."""
    return _stop_event


def report(*item):
    """Send a progress item (name, stage, generation, trials, finished) to the parent."""
    if _progress_queue is not None:
        try:
            _progress_queue.put_nowait(item)
        except queue.Full:
            pass


def _drain(q, progress):
    while True:
        try:
            item = q.get_nowait()
        except queue.Empty:
            return
        if progress is not None:
            progress(*item)


def ray_refusal(address):
    """The message refusing a --ray flag before any work (blank, or no ray package), or None;
    None also when the flag is not given."""
    if address is None:
        return None
    if not address.strip():
        return (f'--ray = {address!r} names no cluster: give its address (auto, host:port or '
                'ray://host:port), or leave --ray out to run on this machine')
    return ray_missing()


def ray_missing():
    """The message refusing --ray when the optional ray package is absent, or None."""
    try:
        import ray  # noqa: F401 - optional extra, checked before any work
    except ImportError:
        return '--ray needs the optional ray package: pip install ray'
    return None


def run_ray(jobs, address, on_result=None):
    """Run jobs as Ray tasks on an existing cluster at `address` (ray is an optional extra).

    on_result(index, summary) is called as each job comes back (fidelity writes a cell's
    results as soon as its runs are in); returns the summaries in job order.
    """
    if ray_missing():
        raise RuntimeError(ray_missing())
    import ray  # lazy: an optional extra (ray_missing checked it is there)
    _check_ray_address(address)
    try:
        ray.init(address=address, ignore_reinit_error=True, log_to_driver=False)
    except Exception as exc:   # ray raises ConnectionError, ValueError, RuntimeError...
        raise RuntimeError(f'--ray {address}: {_first_line(exc)}') from None
    task = ray.remote(num_cpus=1)(_ray_job)
    # Ray workers do not share our disk: runs stay in memory and return their rows.
    futures = [task.remote(dict(job, output=None)) for job in jobs]
    index = {future: i for i, future in enumerate(futures)}
    results, pending = [None] * len(futures), list(futures)
    try:
        while pending:
            ready, pending = ray.wait(pending, num_returns=1)
            for future in ready:
                i = index[future]
                results[i] = ray.get(future)
                if on_result is not None:
                    on_result(i, results[i])
    except ray.exceptions.RayError as exc:   # a task failed, or its worker died: one line
        cause = getattr(exc, 'cause', None) or exc
        os.environ.setdefault('RAY_IGNORE_UNHANDLED_ERRORS', '1')   # the others' same error
        raise RuntimeError(f'a Ray task failed: {_first_line(cause)}') from None
    finally:
        for future in pending:   # Ctrl-C or an error: the cluster stops the runs still out
            try:
                ray.cancel(future, force=True)
            except Exception:   # noqa: BLE001 - the driver's exit drops them anyway
                pass
    return results


def _first_line(exc):
    text = str(exc).strip()
    return f'{type(exc).__name__}: {text.splitlines()[0] if text else ""}'.rstrip(': ')


def _check_ray_address(address, timeout=5.0):
    """Refuse a host:port (or ray://host:port) where nothing listens: ray.init would retry
    for minutes."""
    host, _, port = address.removeprefix('ray://').rpartition(':')
    if not host or not port.isdigit():
        return   # 'auto', or a form ray.init checks itself
    try:
        socket.create_connection((host.strip('[]'), int(port)), timeout=timeout).close()
    except OSError as exc:
        raise RuntimeError(f'--ray {address}: no Ray cluster answers there '
                           f'({exc.strerror or exc}); start one with `ray start --head` or '
                           'give its address') from None


def _ray_job(job):
    _init_worker(1, None, None)
    return run_one(job)


class MultiProgress:
    """One carriage-return line for many runs: runs finished, generations done, trials/s."""

    def __init__(self, jobs, generations_per_run, enabled=None, stream=None):
        self.stream = stream or sys.stderr
        self.enabled = self.stream.isatty() if enabled is None else enabled
        self.total = generations_per_run * len(jobs)
        self.per_run = generations_per_run
        self.state = {}
        self.start = time.monotonic()
        self.lock = threading.Lock()
        self._drawn = False

    def __call__(self, name, stage, generation, trials, finished):
        self.state[name] = (stage, generation, trials, finished)
        if not self.enabled:
            return
        done = sum(self.per_run if f else (g + 1 if s == 2 else 0)
                   for s, g, _, f in self.state.values())
        finished_runs = sum(1 for *_, f in self.state.values() if f)
        trials_total = sum(t for _, _, t, _ in self.state.values())
        elapsed = time.monotonic() - self.start
        rate = trials_total / elapsed if elapsed > 0 else 0.0
        self.stream.write(f'\rruns finished {finished_runs}, stage-2 generations '
                          f'{done}/{self.total}, {rate:,.0f} trials/s, {elapsed:.0f} s   ')
        self.stream.flush()
        self._drawn = True

    def close(self):
        if self._drawn:
            self.stream.write('\n')
            self.stream.flush()


def spec_label(spec):
    """A table's or arena's short name in a label: a path becomes its file's stem."""
    return spec if os.sep not in spec else pathlib.Path(spec).stem


def spec_difference(saved, spec, prefix=''):
    """The first field at which two specs (a saved experiment's and this one's) differ, or
    None: a resumed experiment re-uses only what ran on the same spec."""
    if isinstance(saved, dict) and isinstance(spec, dict):
        for key in sorted(set(saved) | set(spec)):
            if key not in saved or key not in spec:
                return f'{prefix}{key}'
            found = spec_difference(saved[key], spec[key], f'{prefix}{key}.')
            if found:
                return found
        return None
    return None if saved == spec else prefix.rstrip('.')

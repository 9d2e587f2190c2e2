"""What a run evaluates on: the concrete model a config names, and the batch evaluator on it.

resolve_model(config) reads the arena options and both gait tables a config names into plain
data (a run stores it in config.yaml and its checkpoint, so a resume or a later default never
changes what it evaluates on); make_evaluator(config, resolved) builds servobot_sim's batch
evaluator on that record, in-process (never through topics). No rclpy here; the batch kernel
(numba) is imported only when an evaluator is made.

Execution noise is keyed on (seed, stream, generation, trial); the streams of a run are listed
here, so no two uses share one.

Robust evaluation (doc/evolution.md, "Robust evaluation"): with evaluator.noise_trials K > 1,
each evaluation is K noisy trials, batched in one kernel call, and its fitness their mean or a
low quantile (evaluator.robust). Evaluation t's k-th trial has trial id t*K + k, so K = 1 keeps
the ids, and the results, of a run without it.
"""
import numpy as np

from pal_evolver import config as config_mod
from servobot_sim import arena_config, gait_tables, genes, model

# execution-noise streams of a run
STREAM_STAGE1 = 1      # stage 1's evaluation
STREAM_STAGE2 = 2      # stage 2's evaluation
STREAM_RESCORE = 3     # the re-scoring of stage 2's elite team
STREAM_PREDICT = 4     # anytime learning: a tested team's fitness on the run's own evaluation
STREAM_BEST = 5        # anytime learning: the best team so far, judged on a new model
STREAM_HONEST = 6      # anytime learning: a tested team's mean fitness under the model's noise
STREAM_DEPLOYED = 7    # make anytime: a deployed team's mean fitness under its model's noise

PARALLEL_MIN_TRIALS = 1024
ROBUST_MEAN = config_mod.ROBUST_MEAN


def robust_fitness(scores, robust=ROBUST_MEAN):
    """Each row's fitness from its K trials, scores (n, K): their mean, or for 'qP' the
    smallest score that at least P% of the row's trials do not exceed (the k-th smallest,
    k = max(1, ceil(P * K / 100)); q0 is the worst trial)."""
    scores = np.asarray(scores, dtype=np.float64)
    percent = config_mod.robust_percent(robust)
    if percent is None:
        return scores.mean(axis=1)
    rank = max(1, -(-percent * scores.shape[1] // 100))   # ceil in integers: no float edge
    return np.partition(scores, rank - 1, axis=1)[:, rank - 1]


def _load_table(spec, field):
    try:
        return gait_tables.load_gait_table(gait_tables.gait_table_path(spec, field))
    except OSError as exc:
        raise ValueError(f'{field} = {spec!r}: cannot read: {exc.strerror or exc}') from None
    except ValueError as exc:
        message = str(exc)
        raise ValueError(message if message.startswith(field) else
                         f'{field}: {message}') from None


def resolve_model(config):
    """The concrete model a config names, as plain data: the arena options and both robots'
    gait tables (name, file, sha256 and content). A run stores it, so that a resume or a later
    default never changes what it evaluates on."""
    config = config_mod.absolute_paths(dict(config))
    arena = arena_config.arena_options(config['evaluator.arena'], 'evaluator.arena')
    table_a = _load_table(config['evaluator.gait_table'], 'evaluator.gait_table')
    spec_b = config['evaluator.gait_table_b']
    table_b = _load_table(spec_b, 'evaluator.gait_table_b') if spec_b else table_a
    layout = genes.layout_named(config.get('layout', ''))
    if layout.speed:
        for key, table in (('evaluator.gait_table', table_a),
                           ('evaluator.gait_table_b', table_b)):
            if not table.has_speed:
                spec = config[key] or config['evaluator.gait_table']
                raise ValueError(f'{key} = {spec!r} has no speed axis, which layout '
                                 f'{layout.name} needs (a table measured with calibrate '
                                 '--speeds 0..3, such as servobot_speed)')

    def record(spec, table):
        return {'name': spec, 'source': table.source, 'sha256': table.sha256,
                'table': table.to_dict()}
    return {'arena': arena, 'gait_tables': {'a': record(config['evaluator.gait_table'], table_a),
                                            'b': record(spec_b or config['evaluator.gait_table'],
                                                        table_b)}}


def model_from_resolved(resolved, source='resolved'):
    """(ArenaConfig, (table_a, table_b)) of a resolve_model record; ValueError naming the
    field. An option the record lacks (written before the option existed) is off."""
    return model.model_from_record(resolved, source)


def make_evaluator(config, resolved=None):
    """servobot_sim's batch evaluator for this config (in-process, never through topics), on
    the model `resolved` (resolve_model's record; default: what the config names now)."""
    # lazy: the batch kernel is numba's, which `--help` and the pure modules need not load
    from servobot_sim.batch import BatchEvaluator
    resolved = resolve_model(config) if resolved is None else resolved
    arena, tables = model_from_resolved(resolved)
    inner = BatchEvaluator(arena, tables)
    noise_trials = config.get('evaluator.noise_trials', 1)
    if noise_trials > 1 and not inner.noisy:
        raise ValueError(f'evaluator.noise_trials = {noise_trials} needs execution noise, and '
                         "this model has none (the arena's execution_noise is 0, or neither "
                         'gait table has a measured spread): set it to 1, or use an arena '
                         'with execution_noise > 0 and a calibrated table')
    return ThreadsBySize(inner, resolved, noise_trials,
                         config.get('evaluator.robust', ROBUST_MEAN))


def _repeated(genes, index, n, k):
    """The chromosome index of each of n*k trials: each evaluation's, k times (the batch
    evaluator's default index: one chromosome for all, else one each)."""
    if index is None:
        index = np.zeros(n, np.int64) if len(genes) == 1 else np.arange(n, dtype=np.int64)
    return np.repeat(np.asarray(index, np.int64), k)


class ThreadsBySize:
    """The batch evaluator, run on one thread for batches below PARALLEL_MIN_TRIALS.

    Waking the kernel's thread pool costs milliseconds on a loaded machine, more than a 2k
    batch of trials takes on one core; the k x k batches of punctuated generations use every
    thread the process has. Results do not depend on the thread count (the kernel's promise).

    With noise_trials K > 1, evaluate_team and evaluate_solo give each evaluation's robust
    fitness over K noisy trials (robust_fitness); each_trial=True gives one trial's fitness
    per request, as K = 1 does (the elite's rescoring and anytime learning's scores).
    """

    def __init__(self, inner, resolved=None, noise_trials=1, robust=ROBUST_MEAN):
        self.inner = inner
        self.resolved = resolved
        self.noise_trials = int(noise_trials)
        self.robust = robust
        config_mod.robust_percent(robust)
        self.noise_key = None
        # lazy, as make_evaluator's import: numba is heavy (the batch kernel loads it anyway)
        import numba
        self._numba = numba

    @property
    def trials(self):
        return self.inner.trials

    @property
    def noisy(self):
        return self.inner.noisy

    @property
    def trials_per_evaluation(self):
        """Simulated trials behind one evaluation's fitness (K with robust evaluation)."""
        return self.noise_trials if self.noisy else 1

    def set_noise_key(self, key):
        """(seed, stream, generation) of the next calls' execution noise."""
        self.noise_key = key

    def warmup(self):
        self.inner.warmup()

    def _call(self, n, fn, *args, **kwargs):
        if n >= PARALLEL_MIN_TRIALS:
            return fn(*args, **kwargs)
        before = self._numba.get_num_threads()
        self._numba.set_num_threads(1)
        try:
            return fn(*args, **kwargs)
        finally:
            self._numba.set_num_threads(before)

    def _repeat(self, n, trial_ids, each_trial):
        """(K, ids of the n*K trials or the given ones) of a request of n evaluations."""
        k = 1 if each_trial else self.trials_per_evaluation
        if k == 1:
            return 1, trial_ids
        base = np.arange(n, dtype=np.int64) if trial_ids is None else \
            np.asarray(trial_ids, dtype=np.int64)
        return k, (base[:, None] * k + np.arange(k, dtype=np.int64)).ravel()

    def evaluate_team(self, genes_a, genes_b, index_a=None, index_b=None, trial_ids=None,
                      each_trial=False):
        n = len(index_a) if index_a is not None else max(len(genes_a), len(genes_b))
        k, ids = self._repeat(n, trial_ids, each_trial)
        if k > 1:
            index_a, index_b = _repeated(genes_a, index_a, n, k), _repeated(genes_b, index_b, n, k)
        fitness = self._call(n * k, self.inner.evaluate_team, genes_a, genes_b, index_a,
                             index_b, noise_key=self.noise_key, trial_ids=ids)
        return fitness if k == 1 else robust_fitness(fitness.reshape(n, k), self.robust)

    def evaluate_solo(self, genes, robot='a', each_trial=False):
        n = len(genes)
        k, ids = self._repeat(n, None, each_trial)
        index = None if k == 1 else _repeated(genes, None, n, k)
        fitness = self._call(n * k, self.inner.evaluate_solo, genes, robot=robot, index=index,
                             noise_key=self.noise_key, trial_ids=ids)
        return fitness if k == 1 else robust_fitness(fitness.reshape(n, k), self.robust)

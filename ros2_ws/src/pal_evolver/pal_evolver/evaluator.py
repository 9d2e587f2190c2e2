"""What a run evaluates on: the concrete model a config names, and the batch evaluator on it.

resolve_model(config) reads the arena options and both gait tables a config names into plain
data (a run stores it in config.yaml and its checkpoint, so a resume or a later default never
changes what it evaluates on); make_evaluator(config, resolved) builds servobot_sim's batch
evaluator on that record, in-process (never through topics). No rclpy here; the batch kernel
(numba) is imported only when an evaluator is made.

Execution noise is keyed on (seed, stream, generation, trial); the streams of a run are listed
here, so no two uses share one.
"""
from pal_evolver import config as config_mod
from servobot_sim import arena_config, gait_tables, genes, model

# execution-noise streams of a run
STREAM_STAGE1 = 1      # stage 1's evaluation
STREAM_STAGE2 = 2      # stage 2's evaluation
STREAM_RESCORE = 3     # the re-scoring of stage 2's elite team
STREAM_PREDICT = 4     # anytime learning: a tested team's predicted fitness
STREAM_BEST = 5        # anytime learning: the best team so far, judged on a new model

PARALLEL_MIN_TRIALS = 1024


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
    return ThreadsBySize(BatchEvaluator(arena, tables), resolved)


class ThreadsBySize:
    """The batch evaluator, run on one thread for batches below PARALLEL_MIN_TRIALS.

    Waking the kernel's thread pool costs milliseconds on a loaded machine, more than a 2k
    batch of trials takes on one core; the k x k batches of punctuated generations use every
    thread the process has. Results do not depend on the thread count (the kernel's promise).
    """

    def __init__(self, inner, resolved=None):
        self.inner = inner
        self.resolved = resolved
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

    def evaluate_team(self, genes_a, genes_b, index_a=None, index_b=None, trial_ids=None):
        n = len(index_a) if index_a is not None else max(len(genes_a), len(genes_b))
        return self._call(n, self.inner.evaluate_team, genes_a, genes_b, index_a, index_b,
                          noise_key=self.noise_key, trial_ids=trial_ids)

    def evaluate_solo(self, genes, robot='a'):
        return self._call(len(genes), self.inner.evaluate_solo, genes, robot=robot,
                          noise_key=self.noise_key)

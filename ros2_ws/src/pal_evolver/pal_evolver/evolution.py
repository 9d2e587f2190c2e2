"""One evolution run: two-stage incremental learning, its output folder, checkpoint and resume.

Stage 1 evolves each population's approach cycle with the robot alone (solo fitness: A scores
the box's final y, B its final x). Stage 2 keeps every individual's approach cycle, randomises
the push cycles and evolves them under the team fitness with the configured partner scheme.
Operators are masked, so stage 1 only ever changes approach bits and stage 2 only push bits.

The output folder holds:
  config.yaml        the resolved config, with its seed, and (section `resolved`) the concrete
                     arena options and both gait tables (content and sha256) it evaluates on
  generations.csv    one row per generation, both stages; no wall-clock values, so a resumed
                     run's file is byte-identical to an uninterrupted one
  timing.csv         wall time and trials per generation (not reproducible by nature)
  best_team.yaml     the best team so far (stage 2), rewritten whenever it improves
  elite_team.yaml    the last generation's elite team, when the run has finished
  checkpoint.npz     the state after the last checkpointed generation (atomic replace)
  fitness.png        the fitness plot, at the end (or when stopped)
  result.yaml        the summary, when the run has finished
  robot_tests.jsonl, anytime.csv, models.csv, models/   anytime learning's robot tests and
                     model versions (anytime.py), when anytime.robots is not off

Generations: a stage with `generations: N` evaluates generations 0..N, with N reproductions
between them. A checkpoint holds the state after generation g's evaluation and reproduction,
so resume continues with generation g + 1 and never repeats a generation. No rclpy here.

With execution noise (the arena's execution_noise and a table with a measured spread) every
trial is noisy, keyed on (seed, stream, generation, trial): stream 1 is stage 1's evaluation,
2 stage 2's, 3 the re-scoring of stage 2's elite team. The GA selects on the noisy fitness, as
it would on robots; the generation's elite team (the best noisy pair) is then re-scored as the
mean of `evaluator.rescore_trials` fresh noisy trials, and that mean is what generations.csv
records as elite_team_fitness and what the best team is judged by, so a lucky draw does not
inflate Figure 5 or the best team. Without noise nothing is re-scored.
"""
import copy
import csv
import io
import json
import math
import os
import pathlib
import time
import zipfile

import numpy as np
import yaml

from pal_evolver import cga
from pal_evolver import config as config_mod
from pal_evolver.schemes import make_scheme
from servobot_sim.genes import APPROACH, PUSH, validate_genes

STAGE_APPROACH = 1
STAGE_TEAM = 2

CSV_FIELDS = ('stage', 'generation', 'punctuated', 'elite_team_fitness',
              'best_so_far_team_fitness', 'elite_fitness_a', 'elite_fitness_b',
              'best_so_far_fitness_a', 'best_so_far_fitness_b', 'mean_fitness_a',
              'mean_fitness_b', 'alpha_a', 'alpha_b', 'trials')
TIMING_FIELDS = ('stage', 'generation', 'wall_time', 'trials')
CHECKPOINT = 'checkpoint.npz'
CHECKPOINT_VERSION = 1
STREAM_STAGE1, STREAM_STAGE2, STREAM_RESCORE = 1, 2, 3   # execution-noise streams


class RunError(ValueError):
    """A run cannot start or resume (bad folder, mismatched checkpoint): one-line message."""


PARALLEL_MIN_TRIALS = 1024


def _load_table(spec, field):
    from servobot_sim import gait_tables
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
    from servobot_sim import arena_config
    config = config_mod.absolute_paths(dict(config))
    arena = arena_config.arena_options(config['evaluator.arena'], 'evaluator.arena')
    table_a = _load_table(config['evaluator.gait_table'], 'evaluator.gait_table')
    spec_b = config['evaluator.gait_table_b']
    table_b = _load_table(spec_b, 'evaluator.gait_table_b') if spec_b else table_a

    def record(spec, table):
        return {'name': spec, 'source': table.source, 'sha256': table.sha256,
                'table': table.to_dict()}
    return {'arena': arena, 'gait_tables': {'a': record(config['evaluator.gait_table'], table_a),
                                            'b': record(spec_b or config['evaluator.gait_table'],
                                                        table_b)}}


def model_from_resolved(resolved, source='resolved'):
    """(ArenaConfig, (table_a, table_b)) of a resolve_model record; ValueError naming the
    field. An option the record lacks (written before the option existed) is off."""
    from servobot_sim import model
    return model.model_from_record(resolved, source)


def make_evaluator(config, resolved=None):
    """servobot_sim's batch evaluator for this config (in-process, never through topics), on
    the model `resolved` (resolve_model's record; default: what the config names now)."""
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


def _reason(exc, named=None):
    """An OSError as a short reason, naming its file unless that is `named` already."""
    filename = getattr(exc, 'filename', None)
    where = f' ({filename})' if filename and str(filename) != str(named) else ''
    return f'{exc.strerror or exc}{where}'


def _float(x):
    return repr(float(x))


def _atomic_write(path, data, mode='w'):
    path = pathlib.Path(path)
    tmp = path.with_name(f'.{path.name}.tmp')
    with open(tmp, mode) as f:
        f.write(data)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


def team_dict(genes_a, genes_b, fitness, stage, generation, scheme,
              ids=(0, 0), member_fitness=(math.nan, math.nan)):
    """A team as plain data (the Team message's fields), for YAML."""
    def robot(genes, index, own):
        return {'id': int(index), 'fitness': float(own),
                'approach_cycle': [[int(t), int(r)] for t, r in genes[APPROACH]],
                'push_cycle': [[int(t), int(r)] for t, r in genes[PUSH]]}
    return {'fitness': float(fitness), 'stage': int(stage), 'generation': int(generation),
            'partner_scheme': scheme, 'robot_a': robot(genes_a, ids[0], member_fitness[0]),
            'robot_b': robot(genes_b, ids[1], member_fitness[1])}


def write_team(team, path):
    """A team dict as a servobot_sim team file (sim, render and bridge read it)."""
    from servobot_sim.team_io import TeamSpec, save_team_yaml
    genes_a, genes_b = team_genes(team)
    save_team_yaml(TeamSpec(genes_a, genes_b, team['stage'], team['fitness'],
                            team['generation'], team['partner_scheme']), path)


def team_genes(team):
    """(genes_a, genes_b) uint8 (2, 9, 2) of a team dict."""
    return tuple(np.array([team[r]['approach_cycle'], team[r]['push_cycle']], dtype=np.uint8)
                 for r in ('robot_a', 'robot_b'))


def _is_int(x):
    return isinstance(x, int) and not isinstance(x, bool)


def _is_number(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool)


def _check_checkpoint(meta, arrays, config):
    """ValueError naming the field unless a checkpoint's state fits its (validated) config:
    a hand-edited value must not surface later as a traceback or a silently different run."""
    from servobot_sim.team_io import team_from_dict
    stage = meta['stage']
    if not _is_int(stage) or stage not in (STAGE_APPROACH, STAGE_TEAM):
        raise ValueError(f'stage = {stage!r} must be {STAGE_APPROACH} or {STAGE_TEAM}')
    last = config['stage1.generations' if stage == STAGE_APPROACH else 'stage2.generations']
    top = last + 1 if stage == STAGE_TEAM else last
    generation, finished = meta['generation'], meta['finished']
    if not _is_int(generation) or not 0 <= generation <= top:
        raise ValueError(f'generation = {generation!r} must be an integer in 0..{top}')
    if not isinstance(finished, bool) or finished != (generation > last):
        raise ValueError(f'finished = {finished!r} must be {generation > last} at stage '
                         f'{stage}, generation {generation}')
    for name in ('trials', 'csv_offset', 'timing_offset'):
        if not _is_int(meta[name]) or meta[name] < 0:
            raise ValueError(f'{name} = {meta[name]!r} must be an integer >= 0')
    for name in ('wall_time', 'best_a', 'best_b'):
        if not _is_number(meta[name]) or not math.isfinite(meta[name]):
            raise ValueError(f'{name} = {meta[name]!r} must be a finite number')
    for name in ('best_team', 'elite_team'):
        team = meta.get(name)
        if team is None:
            continue
        try:
            if not isinstance(team, dict):
                raise ValueError(f'must be a mapping, got {type(team).__name__}')
            for robot in ('robot_a', 'robot_b'):
                entry = team.get(robot)
                if not isinstance(entry, dict) or not _is_int(entry.get('id')) \
                        or not _is_number(entry.get('fitness')):
                    raise ValueError(f'{robot} must be a mapping with an integer id and a '
                                     'fitness')
            if not _is_number(team.get('fitness')):
                raise ValueError(f'fitness = {team.get("fitness")!r} must be a number')
            team_from_dict({key: ({c: value[c] for c in ('approach_cycle', 'push_cycle')
                                   if c in value} if key.startswith('robot_') else value)
                            for key, value in team.items()})
        except ValueError as exc:
            raise ValueError(f'{name}: {exc}') from None
    if meta['last'] is not None and not isinstance(meta['last'], dict):
        raise ValueError(f'last = {meta["last"]!r} must be a mapping')
    k = config['population_size']
    single = config['scheme'] == 'single' and stage == STAGE_TEAM
    shapes = {'bits': (k, 2 * cga.CHROMOSOME_BITS)} if single else \
        {'bits_a': (k, cga.CHROMOSOME_BITS), 'bits_b': (k, cga.CHROMOSOME_BITS)}
    for name in ('bits_a', 'bits_b', 'bits'):
        value = arrays.get(name)
        if name not in shapes:
            if value is not None:
                raise ValueError(f'{name} must not be there at stage {stage} of scheme '
                                 f'{config["scheme"]}')
            continue
        if value is None:
            raise ValueError(f'no {name} in it')
        if value.dtype != np.uint8 or value.shape != shapes[name] or np.any(value > 1):
            raise ValueError(f'{name} must be uint8 bits 0 or 1 of shape {shapes[name]} '
                             f'(population_size = {k}), got {value.dtype} {value.shape}')
    scheme = {name[len('scheme_'):]: value for name, value in arrays.items()
              if name.startswith('scheme_')}
    prefixes = {name.rsplit('_', 1)[0] for name in scheme}
    for prefix in prefixes:
        for name in (f'{prefix}_a', f'{prefix}_b', f'{prefix}_index'):
            if name not in scheme:
                raise ValueError(f'no scheme_{name} beside scheme_{prefix}_*')
        for name in (f'{prefix}_a', f'{prefix}_b'):   # one partner chromosome each
            if scheme[name].ndim != 3:
                raise ValueError(f'scheme_{name} must be one chromosome, got shape '
                                 f'{scheme[name].shape}')
            validate_genes(scheme[name], f'scheme_{name}')
        index = scheme[f'{prefix}_index']
        if index.shape != (2,) or index.dtype.kind not in 'iu':
            raise ValueError(f'scheme_{prefix}_index must be 2 integers, got {index.dtype} '
                             f'{index.shape}')
        if index.min() < -1 or index.max() >= k:
            raise ValueError(f'scheme_{prefix}_index = {index.tolist()} must be in '
                             f'-1..{k - 1}')


class Evolution:
    """A run of both stages. `run()` evaluates generations until done or `stop` is set.

    evaluator: object with evaluate_team / evaluate_solo (servobot_sim.batch.BatchEvaluator;
    make_evaluator's wrapper also takes the noise key and carries the resolved model).
    output: folder for the run's files, or None to keep everything in memory (tests).
    on_generation(evolution, record, best_changed): called after every generation.
    resolved: the concrete model (resolve_model's record) the evaluator runs, written to
    config.yaml and the checkpoint; default: the evaluator's, else what the config names now.
    robots: with anytime.robots other than off, what runs the robot trials (anytime.py: an
    object with run_team); None: a robot test pauses the run (RobotsUnavailableError).
    """

    def __init__(self, config, evaluator, output=None, on_generation=None, resolved=None,
                 robots=None):
        self.config = config_mod.absolute_paths(config_mod.validate(dict(config)))
        if resolved is None:
            resolved = getattr(evaluator, 'resolved', None)
        self.resolved = resolve_model(self.config) if resolved is None else resolved
        self.evaluator = evaluator
        self.output = pathlib.Path(output) if output is not None else None
        self.on_generation = on_generation
        self.scheme = make_scheme(self.config)
        self.params = cga.ga_params(self.config)
        self.k = self.config['population_size']
        self.rng = np.random.Generator(np.random.PCG64(self.config['seed']))
        self.stage = STAGE_APPROACH
        self.generation = 0          # next generation to evaluate
        self.finished = False
        self.trials = 0
        self.wall_time = 0.0
        self.bits_a = cga.random_bits(self.rng, self.k)
        self.bits_b = cga.random_bits(self.rng, self.k)
        self.bits = None             # single scheme, stage 2: (k, 360)
        self.best_a = self.best_b = 0.0   # best-so-far individual fitness in this stage
        self.best_team = None        # dict from team_dict, stage 2
        self.elite_team = None       # the last generation's elite team (team_dict), stage 2
        self.records = []            # in-memory rows when output is None
        self.last = None
        self._csv = self._timing = None
        self.anytime = None          # anytime.AnytimeLearning: robot tests (anytime.robots)
        if self.config['anytime.robots'] != 'off':
            from pal_evolver.anytime import AnytimeLearning
            self.anytime = AnytimeLearning(self.config, self.resolved, self.output, robots)
            self.evaluator = self.anytime.evaluator(evaluator)

    # --- populations as genes
    def genes(self):
        """(genes_a, genes_b) of the current populations, each (k, 2, 9, 2)."""
        if self.bits is not None:
            both = cga.decode(self.bits.reshape(self.k, 2, cga.CHROMOSOME_BITS))
            return both[:, 0], both[:, 1]
        return cga.decode(self.bits_a), cga.decode(self.bits_b)

    def last_generation(self, stage=None):
        stage = self.stage if stage is None else stage
        return self.config['stage1.generations' if stage == STAGE_APPROACH
                           else 'stage2.generations']

    # --- output folder
    def start(self, restart=False):
        """Create the output folder for a new run.

        Refuses a folder that already holds a run, unless `restart` (used for a run that was
        stopped before its first checkpoint, which has nothing to resume).
        """
        if self.output is None:
            return
        if not restart and (self.output / 'generations.csv').exists():
            raise RunError(f'{self.output} already holds a run: use --resume {self.output} '
                           'to continue it, or choose another --output')
        try:
            self.output.mkdir(parents=True, exist_ok=True)
            _atomic_write(self.output / 'config.yaml',
                          config_mod.dump(self.config, self.resolved))
            self._open_logs(truncate_at=None)
            if self.anytime is not None:
                self.anytime.start()
        except OSError as exc:
            self.close()
            raise RunError(f'--output {self.output}: {_reason(exc, self.output)}') from None

    def _open_logs(self, truncate_at):
        csv_path, timing_path = self.output / 'generations.csv', self.output / 'timing.csv'
        for path, fields, offset in ((csv_path, CSV_FIELDS, truncate_at and truncate_at[0]),
                                     (timing_path, TIMING_FIELDS,
                                      truncate_at and truncate_at[1])):
            if offset is None:
                with open(path, 'w', newline='') as f:
                    f.write(','.join(fields) + '\n')
            else:
                if not path.exists() or path.stat().st_size < offset:
                    raise RunError(f'{path} is shorter than its checkpoint says '
                                   f'({offset} bytes): the folder was changed after the run')
                os.truncate(path, offset)
        self._csv = open(csv_path, 'a', newline='')
        self._timing = open(timing_path, 'a', newline='')

    def close(self):
        for f in (self._csv, self._timing):
            if f is not None:
                f.close()
        self._csv = self._timing = None

    # --- the generation loop
    def run(self, stop=None):
        """Evaluate generations until the run is finished or `stop.is_set()`; returns finished.

        On an exception the folder keeps its last periodic checkpoint (the state after a
        half-done generation is never saved).
        """
        every = self.config['output.checkpoint_every']
        completed = False
        try:
            while not self.finished and not (stop is not None and stop.is_set()):
                self.step()
                if every and self.generation % every == 0 and not self.finished:
                    self.checkpoint()
            completed = True
        finally:
            if completed and self.output is not None and self._csv is not None:
                self.checkpoint()
                self.plot()
                if self.finished:
                    self.write_result()
            self.close()
        return self.finished

    def step(self):
        """Evaluate the next generation, record it, and reproduce (or change stage).

        At a robot test generation (anytime learning) the generation is evaluated, its teams
        run on the robots, and it is evaluated again on the updated model, from the same
        random state; a checkpoint before the test means a pause loses nothing."""
        started = time.perf_counter()
        g = self.generation
        genes_a, genes_b = self.genes()
        due = self.anytime is not None and self.anytime.due(self.stage, g)
        if due:
            if self.output is not None and self._csv is not None:
                self.checkpoint()
            saved = (copy.deepcopy(self.rng.bit_generator.state),
                     {name: np.array(v, copy=True) for name, v in self.scheme.state().items()})
        fa, fb, trials, punctuated, alpha_a, alpha_b, elite, evaluation = \
            self._evaluate(g, genes_a, genes_b)
        if due:
            spent, changed = self.anytime.punctuate(self, self.stage, g, genes_a, genes_b, fa,
                                                    fb, evaluation)
            trials += spent
            if changed:
                self.evaluator = self.anytime.evaluator()
                self.rng.bit_generator.state = saved[0]
                self.scheme.restore(saved[1])
                first = trials
                fa, fb, trials, punctuated, alpha_a, alpha_b, elite, evaluation = \
                    self._evaluate(g, genes_a, genes_b)
                trials += first
                if self.best_team is not None:   # best so far, judged on the new model
                    scores, n = self.anytime.score(self.evaluator, [team_genes(
                        self.best_team)], self.anytime.stream_best, g)
                    self.best_team = dict(self.best_team, fitness=scores[0])
                    trials += n
        self.trials += trials
        self.best_a = max(self.best_a, float(fa.max()))
        self.best_b = max(self.best_b, float(fb.max()))
        best_changed = False
        if evaluation is not None:
            e = evaluation
            own = (fa[e.elite_id_a] if e.elite_in_population_a else math.nan,
                   fb[e.elite_id_b] if e.elite_in_population_b else math.nan)
            self.elite_team = team_dict(e.elite_a, e.elite_b, elite, self.stage, g,
                                        self.scheme.name, (e.elite_id_a, e.elite_id_b), own)
            if self.best_team is None or elite > self.best_team['fitness']:
                self.best_team = self.elite_team
                best_changed = True
        record = {
            'stage': self.stage, 'generation': g, 'punctuated': int(punctuated),
            'elite_team_fitness': elite,
            'best_so_far_team_fitness': self.best_team['fitness'] if evaluation else 0.0,
            'elite_fitness_a': float(fa.max()), 'elite_fitness_b': float(fb.max()),
            'best_so_far_fitness_a': self.best_a, 'best_so_far_fitness_b': self.best_b,
            'mean_fitness_a': float(fa.mean()), 'mean_fitness_b': float(fb.mean()),
            'alpha_a': alpha_a, 'alpha_b': alpha_b, 'trials': self.trials,
        }
        self._advance(fa, fb)
        self.wall_time += time.perf_counter() - started
        self._write_record(record, best_changed)
        self.last = record
        if self.on_generation is not None:
            self.on_generation(self, record, best_changed)
        return record

    def _evaluate(self, g, genes_a, genes_b):
        """Generation g's fitness on the current evaluator: (fa, fb, trials, punctuated,
        alpha_a, alpha_b, elite team fitness, the scheme's Evaluation or None in stage 1)."""
        self._noise_key(STREAM_STAGE1 if self.stage == STAGE_APPROACH else STREAM_STAGE2, g)
        if self.stage == STAGE_APPROACH:
            push = self.config['stage1.push_cycle']
            fa = np.asarray(self.evaluator.evaluate_solo(cga.stage1_genes(genes_a, push),
                                                         robot='a'), dtype=np.float64)
            fb = np.asarray(self.evaluator.evaluate_solo(cga.stage1_genes(genes_b, push),
                                                         robot='b'), dtype=np.float64)
            trials, punctuated, alpha_a, alpha_b, elite = 2 * self.k, False, -1, -1, 0.0
            evaluation = None
        else:
            evaluation = self.scheme.evaluate(self.evaluator, self.rng, g, genes_a, genes_b)
            fa, fb = evaluation.fitness_a, evaluation.fitness_b
            trials, punctuated = evaluation.trials, evaluation.punctuated
            alpha_a, alpha_b, elite = evaluation.alpha_a, evaluation.alpha_b, \
                evaluation.elite_fitness
            if getattr(self.evaluator, 'noisy', False):
                elite, rescored = self._rescore(evaluation, g)
                trials += rescored
        return fa, fb, trials, punctuated, alpha_a, alpha_b, elite, evaluation

    def _noise_key(self, stream, generation):
        setter = getattr(self.evaluator, 'set_noise_key', None)
        if setter is not None:
            setter((self.config['seed'], stream, generation))

    def _rescore(self, evaluation, generation):
        """The elite team's mean fitness over rescore_trials fresh noisy trials, and their
        number."""
        n = self.config['evaluator.rescore_trials']
        self._noise_key(STREAM_RESCORE, generation)
        try:
            none = np.zeros(n, np.int64)
            scores = self.evaluator.evaluate_team(evaluation.elite_a[None],
                                                  evaluation.elite_b[None], none, none,
                                                  trial_ids=np.arange(n, dtype=np.int64))
        finally:
            self._noise_key(STREAM_STAGE2, generation)
        return float(np.mean(scores)), n

    def _advance(self, fa, fb):
        if self.generation < self.last_generation():
            if self.bits is not None:
                self.bits = cga.next_generation(self.rng, self.bits, fa,
                                                cga.cycle_mask(PUSH, robots=2), self.params)
            else:
                mask = cga.cycle_mask(APPROACH if self.stage == STAGE_APPROACH else PUSH)
                self.bits_a = cga.next_generation(self.rng, self.bits_a, fa, mask, self.params)
                self.bits_b = cga.next_generation(self.rng, self.bits_b, fb, mask, self.params)
            self.generation += 1
        elif self.stage == STAGE_APPROACH:
            self._start_stage2()
        else:
            self.generation += 1
            self.finished = True

    def _start_stage2(self):
        """Keep each individual's approach cycle; new random push cycles."""
        push = cga.cycle_mask(PUSH)
        for bits in (self.bits_a, self.bits_b):
            bits[:, push] = self.rng.integers(0, 2, size=(self.k, int(push.sum())),
                                              dtype=np.uint8)
        if self.scheme.robots_per_chromosome == 2:
            # One team per chromosome: pair the stage-1 individuals at random.
            partner = self.rng.permutation(self.k)
            self.bits = np.concatenate([self.bits_a, self.bits_b[partner]], axis=1)
            self.bits_a = self.bits_b = None
        self.stage, self.generation = STAGE_TEAM, 0
        self.best_a = self.best_b = 0.0

    def _write_record(self, record, best_changed):
        if self.output is None:
            self.records.append(record)
            return
        row = [str(record[f]) if isinstance(record[f], int) else _float(record[f])
               for f in CSV_FIELDS]
        self._csv.write(','.join(row) + '\n')
        self._csv.flush()
        self._timing.write(f'{record["stage"]},{record["generation"]},'
                           f'{self.wall_time:.6f},{self.trials}\n')
        self._timing.flush()
        if best_changed:
            self.write_best_team()

    def write_best_team(self):
        """best_team.yaml in servobot_sim's team file format (sim, render and bridge read it)."""
        if self.output is not None and self.best_team is not None:
            write_team(self.best_team, self.output / 'best_team.yaml')

    # --- checkpoint and resume
    def checkpoint(self):
        """Write the whole state atomically (temp file, fsync, os.replace)."""
        if self.output is None:
            return
        # The offsets below must never point past data on disk, even after a power loss.
        for f in (self._csv, self._timing):
            f.flush()
            os.fsync(f.fileno())
        meta = {
            'version': CHECKPOINT_VERSION, 'stage': self.stage, 'generation': self.generation,
            'finished': self.finished, 'trials': self.trials, 'wall_time': self.wall_time,
            'best_a': self.best_a, 'best_b': self.best_b, 'best_team': self.best_team,
            'elite_team': self.elite_team, 'resolved': self.resolved,
            'rng': self.rng.bit_generator.state, 'config': self.config,
            'csv_offset': self._csv.tell(), 'timing_offset': self._timing.tell(),
            'last': self.last,
        }
        if self.anytime is not None:
            meta['anytime'] = self.anytime.state()
        arrays = {'meta': np.array(json.dumps(meta))}
        for name in ('bits_a', 'bits_b', 'bits'):
            value = getattr(self, name)
            if value is not None:
                arrays[name] = value
        for name, value in self.scheme.state().items():
            arrays['scheme_' + name] = value
        buffer = io.BytesIO()
        np.savez(buffer, **arrays)
        _atomic_write(self.output / CHECKPOINT, buffer.getvalue(), mode='wb')

    @classmethod
    def resume(cls, output, evaluator=None, on_generation=None, robots=None):
        """Reopen a run folder at its checkpoint; the logs are cut back to the checkpoint.
        robots: an anytime run's robots (see __init__); its robot test log is read again."""
        output = pathlib.Path(output)
        path = output / CHECKPOINT
        if not path.exists():
            hint = (' (it stopped before its first checkpoint: start it again with another '
                    '--output)' if (output / 'generations.csv').exists() else '')
            raise RunError(f'{output} has no {CHECKPOINT}: nothing to resume{hint}')
        try:
            with np.load(path) as data:
                arrays = {name: data[name] for name in data.files}
            meta = json.loads(str(arrays.pop('meta')))
            if not isinstance(meta, dict):
                raise ValueError('its metadata is not a mapping')
        except (OSError, ValueError, KeyError, EOFError, zipfile.BadZipFile) as exc:
            reason = _reason(exc) if isinstance(exc, OSError) else (
                str(exc) or type(exc).__name__)
            raise RunError(f'{path} is not a readable checkpoint ({reason}); it may be '
                           'truncated: start the run again with another --output') from None
        if meta.get('version') != CHECKPOINT_VERSION:
            raise RunError(f'{path}: checkpoint version {meta.get("version")} is not '
                           f'{CHECKPOINT_VERSION}')
        missing = [k for k in ('config', 'stage', 'generation', 'finished', 'trials',
                               'wall_time', 'best_a', 'best_b', 'best_team', 'last', 'rng',
                               'csv_offset', 'timing_offset') if k not in meta]
        if missing:
            raise RunError(f'{path} is not a readable checkpoint (no {missing[0]} in it)')
        if not isinstance(meta['config'], dict):
            raise RunError(f'{path} is not a readable checkpoint (config must be a mapping, '
                           f'got {type(meta["config"]).__name__})')
        try:
            # a checkpoint from before tables had names and the arena options: as it ran
            config = config_mod.upgrade(meta['config'], f'{path}')
            resolved = meta.get('resolved')
            if resolved is None:
                resolved = resolve_model(config)
            if evaluator is None:
                evaluator = make_evaluator(config, resolved)
        except ValueError as exc:
            raise RunError(f'--resume {output}: {exc}') from None
        try:
            _check_checkpoint(meta, arrays, config)
        except ValueError as exc:
            raise RunError(f'{path} is not a readable checkpoint ({exc}); it may have been '
                           'edited: start the run again with another --output') from None
        try:
            run = cls(config, evaluator, output, on_generation, resolved, robots)
        except ValueError as exc:
            raise RunError(f'--resume {output}: {exc}') from None
        try:
            run.rng.bit_generator.state = meta['rng']
        except (TypeError, ValueError, KeyError) as exc:
            raise RunError(f'{path} is not a readable checkpoint (rng: {exc}); it may have '
                           'been edited: start the run again with another --output') from None
        run.stage, run.generation = meta['stage'], meta['generation']
        run.finished, run.trials, run.wall_time = meta['finished'], meta['trials'], \
            meta['wall_time']
        run.best_a, run.best_b, run.best_team = meta['best_a'], meta['best_b'], \
            meta['best_team']
        run.elite_team = meta.get('elite_team')
        run.last = meta['last']
        run.bits_a, run.bits_b, run.bits = (arrays.get(n) for n in ('bits_a', 'bits_b', 'bits'))
        run.scheme.restore({name[len('scheme_'):]: value for name, value in arrays.items()
                            if name.startswith('scheme_')})
        if run.anytime is not None:
            try:
                if meta.get('anytime') is not None:
                    run.anytime.restore(meta['anytime'])
                else:
                    run.anytime.log.load()
            except (OSError, ValueError, KeyError, TypeError) as exc:
                raise RunError(f'--resume {output}: the anytime state cannot be read '
                               f'({exc})') from None
            run.evaluator = run.anytime.evaluator()
        try:
            run._open_logs(truncate_at=(meta['csv_offset'], meta['timing_offset']))
            run.write_best_team()
        except OSError as exc:
            run.close()
            raise RunError(f'--resume {output}: {_reason(exc, output)}') from None
        return run

    # --- end of a run
    def plot(self):
        if self.output is not None:
            from pal_evolver.plots import plot_run
            plot_run(self.output / 'generations.csv', self.output / 'fitness.png',
                     title=f'{self.config["scheme"]}, seed {self.config["seed"]}')

    def write_result(self):
        if self.elite_team is not None:
            write_team(self.elite_team, self.output / 'elite_team.yaml')
        rows = read_csv(self.output / 'generations.csv')
        stage2 = [r for r in rows if r['stage'] == STAGE_TEAM]
        result = {
            'finished': True, 'scheme': self.config['scheme'], 'seed': self.config['seed'],
            'stage1_generations': self.config['stage1.generations'],
            'stage2_generations': self.config['stage2.generations'],
            'final_elite_team_fitness': stage2[-1]['elite_team_fitness'] if stage2 else 0.0,
            'best_team_fitness': self.best_team['fitness'] if self.best_team else 0.0,
            'trials': self.trials, 'wall_time_s': round(self.wall_time, 3),
        }
        if self.anytime is not None:
            result['anytime'] = self.anytime.summary()
        _atomic_write(self.output / 'result.yaml', yaml.safe_dump(result, sort_keys=False))


def read_csv(path):
    """generations.csv as a list of dicts with typed values."""
    with open(path, newline='') as f:
        rows = list(csv.DictReader(f))
    ints = {'stage', 'generation', 'punctuated', 'alpha_a', 'alpha_b', 'trials'}
    return [{k: (int(v) if k in ints else float(v)) for k, v in row.items()} for row in rows]


def fitness_at(rows, generations, stage=STAGE_TEAM, field='elite_team_fitness'):
    """{generation: value} of `field` at the given generations of `stage` (NaN if absent)."""
    by_gen = {r['generation']: r[field] for r in rows if r['stage'] == stage}
    return {g: by_gen.get(g, math.nan) for g in generations}

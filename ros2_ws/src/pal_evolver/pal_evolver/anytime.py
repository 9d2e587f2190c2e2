"""Anytime learning with the robots in the loop: robot tests during a run, and their use.

doc/anytime.md gives what this module implements: the schedule of robot tests ("Schedule",
`test_due`), fitness biasing and its formula ("Fitness biasing", `bias_factor`, `BiasMemory`,
`BiasedEvaluator`), the honest prediction a robot test is judged by ("The honest prediction",
`AnytimeLearning.predict`, `with_spread`), the files it writes in the run folder ("Output
files") and resume ("Resume and pause"); the model update's estimator is gait_estimate.py's.

An Evolution with `anytime.robots` other than off holds an AnytimeLearning, and the run's
generation loop calls it through the narrow evolution.Learning interface, never handing it the
run. No rclpy here: the robots are a robots.Robots (action_robots.ActionRobots, the RunTeam
action's client; the experiment's in-process lab robots).
"""
import copy
import csv
import dataclasses
import io
import json
import math
import os
import pathlib

import numpy as np
import yaml

from pal_evolver import cga, gait_estimate
from pal_evolver import config as config_mod
from pal_evolver.errors import RunError
from pal_evolver.evaluator import (
    STREAM_BEST,
    STREAM_HONEST,
    STREAM_PREDICT,
    ThreadsBySize,
    make_evaluator,
    model_from_resolved,
)
from pal_evolver.robots import Robots, RobotsUnavailableError
from pal_evolver.run_files import atomic_write
from servobot_sim import gait_tables, team_trial

LOG = 'robot_tests.jsonl'
ROWS_CSV = 'anytime.csv'
MODELS_CSV = 'models.csv'
MODELS_DIR = 'models'
BIAS_EPSILON_SHARE = 0.01
# The model's noise: execution noise 1 is the spread its table measured (or its update pooled),
# the robots' own; a run's other level is a choice about evolution, not about the robots.
PREDICT_NOISE = 1.0
STAGE_TRIAL_IDS = 1 << 24    # a prediction's trial ids: stage x this + team x trials + trial
ROW_FIELDS = ('test', 'stage', 'generation', 'team', 'robot_trial', 'model_version',
              'predicted_fitness', 'measured_fitness', 'reality_gap', 'predicted_after',
              'reality_gap_after', 'predicted_run', 'steps', 'end_reason', 'cycles_a',
              'cycles_b')
MODEL_FIELDS = ('version', 'stage', 'generation', 'robot_trials', 'observed_cycles_a',
                'observed_cycles_b', 'sha256_a', 'sha256_b', 'file_a', 'file_b')


def test_due(config, stage, generation):
    """True if generation `generation` of `stage` (1 or 2) is a robot test generation."""
    if config['anytime.robots'] == 'off':
        return False
    if stage == 1:
        every = config['anytime.stage1_every']
        return config['anytime.update'] == 'model' and every > 0 and generation % every == 0
    period = config['pal.period'] * config['anytime.every']
    return generation > 0 and generation % period == 0


# --------------------------------------------------------------------------------------------
# The test log: every robot trial, durable before it is used

class TestLog:
    """robot_tests.jsonl: one JSON object per robot trial, keyed by (stage, generation, team).

    append() writes, flushes and fsyncs the line before the trial is used; a torn last line
    (a crash during the write) is dropped on load and that one trial runs again."""

    def __init__(self, path=None):
        self.path = pathlib.Path(path) if path is not None else None
        self.entries = {}

    @staticmethod
    def key(stage, generation, team):
        return (int(stage), int(generation), int(team))

    def load(self):
        self.entries = {}
        if self.path is None or not self.path.exists():
            return self
        data = self.path.read_bytes()
        good = 0
        lines = data.split(b'\n')
        for number, line in enumerate(lines, 1):
            if not line.strip():
                good += len(line) + 1
                continue
            try:
                entry = json.loads(line)
                key = self.key(*entry['key'])
            except (ValueError, KeyError, TypeError):
                if number == len(lines):   # torn last line: the trial was never logged
                    break
                raise ValueError(f'{self.path}: line {number} is not a robot test record') \
                    from None
            self.entries[key] = entry
            good += len(line) + 1
        if good < len(data):
            os.truncate(self.path, min(good, len(data)))
        return self

    def get(self, key):
        return self.entries.get(key)

    def append(self, entry):
        key = self.key(*entry['key'])
        line = json.dumps(entry, sort_keys=True, separators=(',', ':'))
        if self.path is not None:
            with open(self.path, 'a', encoding='utf-8') as f:
                f.write(line + '\n')
                f.flush()
                os.fsync(f.fileno())
        self.entries[key] = json.loads(line)
        return self.entries[key]

    def upto(self, key):
        """Entries with keys <= key, in key order (the trials a test at `key` may use)."""
        return [self.entries[k] for k in sorted(self.entries) if k <= key]


# --------------------------------------------------------------------------------------------
# Fitness biasing

def max_team_fitness(arena):
    return (arena.arena_size - arena.box_start[0]) * (arena.arena_size - arena.box_start[1])


def bias_factor(measured, predicted, epsilon, limit):
    """beta = (measured + eps) / (predicted + eps), kept within 1/limit..limit."""
    beta = (max(float(measured), 0.0) + epsilon) / (max(float(predicted), 0.0) + epsilon)
    return min(limit, max(1.0 / limit, beta))


class BiasMemory:
    """The tested teams' chromosome bits and factors; member(robot, genes) is each
    chromosome's bias share b_r (doc/anytime.md, "Fitness biasing")."""

    def __init__(self, halving_bits):
        self.halving_bits = float(halving_bits)
        self.bits = {'a': [], 'b': []}
        self.log_beta = []

    def __len__(self):
        return len(self.log_beta)

    def add(self, genes_a, genes_b, beta):
        self.bits['a'].append(cga.encode(np.asarray(genes_a, np.uint8)[None])[0])
        self.bits['b'].append(cga.encode(np.asarray(genes_b, np.uint8)[None])[0])
        self.log_beta.append(math.log(beta))

    def member(self, robot, genes):
        genes = np.asarray(genes, np.uint8)
        if genes.ndim == 3:
            genes = genes[None]
        if not self.log_beta:
            return np.ones(genes.shape[0])
        bits = cga.encode(genes).astype(np.int16)
        tested = np.asarray(self.bits[robot], dtype=np.int16)
        distance = (bits[:, None, :] != tested[None, :, :]).sum(axis=2)
        weight = np.exp2(-distance / self.halving_bits)
        total = weight.sum(axis=1)
        log_b = 0.5 * (weight @ np.asarray(self.log_beta)) / np.maximum(1.0, total)
        return np.exp(log_b)

    def state(self):
        return {'a': [b.tolist() for b in self.bits['a']],
                'b': [b.tolist() for b in self.bits['b']], 'log_beta': list(self.log_beta)}

    def restore(self, state):
        self.bits = {r: [np.asarray(b, np.uint8) for b in state[r]] for r in ('a', 'b')}
        self.log_beta = [float(v) for v in state['log_beta']]


class BiasedEvaluator:
    """An evaluator whose team fitness is the inner one's times b_a(A) * b_b(B); solo
    (stage-1) fitness passes through."""

    def __init__(self, inner, memory):
        self.inner = inner
        self.memory = memory

    def __getattr__(self, name):   # trials, noisy, resolved, set_noise_key, warmup, ...
        return getattr(self.inner, name)

    def evaluate_team(self, genes_a, genes_b, index_a=None, index_b=None, **kwargs):
        raw = np.asarray(self.inner.evaluate_team(genes_a, genes_b, index_a, index_b, **kwargs),
                         dtype=np.float64)
        if not len(self.memory):
            return raw
        ba, bb = self.memory.member('a', genes_a), self.memory.member('b', genes_b)
        if index_a is not None:
            ba, bb = ba[np.asarray(index_a)], bb[np.asarray(index_b)]
        return raw * ba * bb

    def evaluate_solo(self, genes, robot='a', **kwargs):
        return self.inner.evaluate_solo(genes, robot=robot, **kwargs)


# --------------------------------------------------------------------------------------------
# The honest prediction

def with_spread(table, spread):
    """`table`, with the per-cycle spread of `spread` (a table with a measured spread) if it
    has none of its own: each speed level's from `spread`'s level, or its speed-0 rows."""
    if table.has_spread:
        return table
    data = table.to_dict()
    levels = [data['gaits']] + [item['gaits'] for item in data.get('speeds', ())]
    for speed, rows in enumerate(levels):
        source = gait_estimate.speed_level(spread, speed)
        for row in rows:
            g = row['gait']
            row['distance_sd'] = float(source.distance_sd[g])
            row['turn_sd'] = float(source.turn_sd[g])
            if 'lateral' in row:
                row['lateral_sd'] = float(source.lateral_sd[g])
    return gait_tables.GaitTable.from_dict(data, source=f'{table.source} (spread of '
                                                        f'{spread.source})')


def predictor(arena, tables, spread_tables):
    """The batch evaluator of the honest prediction: the model (arena, tables) at execution
    noise PREDICT_NOISE, whatever the run's level, a table without a spread taking its spread
    table's (with_spread); plain trials, never the run's robust evaluation."""
    # lazy: the batch kernel is numba's, as evaluator.make_evaluator's
    from servobot_sim.batch import BatchEvaluator
    tables = [with_spread(t, s) for t, s in zip(tables, spread_tables)]
    return ThreadsBySize(BatchEvaluator(dataclasses.replace(arena, execution_noise=PREDICT_NOISE),
                                        tables))


def team_means(evaluator, teams, trials, first_id=0, noisy=True):
    """Each team's mean fitness over `trials` trials of `evaluator` at its noise key, of trial
    ids first_id + i * trials .. for team i (one trial each, unkeyed, without noise)."""
    scores = []
    for i, (ga, gb) in enumerate(teams):
        index = np.zeros(trials, np.int64)
        kwargs = {'trial_ids': np.arange(first_id + i * trials, first_id + (i + 1) * trials,
                                         dtype=np.int64), 'each_trial': True} if noisy else {}
        values = evaluator.evaluate_team(np.asarray(ga, np.uint8)[None],
                                         np.asarray(gb, np.uint8)[None], index, index, **kwargs)
        scores.append(float(np.mean(values)))
    return scores


def honest_prediction(arena, tables, spread_tables, genes_a, genes_b, key, trials):
    """A team's mean fitness over `trials` trials of the model (arena, tables) at the model's
    noise (predictor), keyed (*key, 0..trials - 1), key = (seed, stream, generation)."""
    evaluator = predictor(arena, tables, spread_tables)
    evaluator.set_noise_key(key)
    return team_means(evaluator, [(genes_a, genes_b)], trials)[0]


# --------------------------------------------------------------------------------------------
# The learning

def _same(x, y):
    return np.array_equal(np.asarray(x, np.uint8), np.asarray(y, np.uint8))


def _genes_list(genes):
    return np.asarray(genes, np.uint8).tolist()


def _fmt(value):
    if isinstance(value, float):
        return repr(value) if math.isfinite(value) else 'nan'
    return str(value)


def _atomic_text(path, text):
    atomic_write(path, text, encoding='utf-8', newline='')


def _csv_text(fields, rows):
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator='\n')
    writer.writerow(fields)
    for row in rows:
        writer.writerow([_fmt(row[f]) for f in fields])
    return buffer.getvalue()


class AnytimeLearning:
    """The robot tests of one run and what they changed (doc/anytime.md); the generation
    loop's evolution.Learning.

    config: the run's flat config; resolved: its first model (evaluator.resolve_model's record);
    output: the run folder or None; robots: a robots.Robots (run_team(genes_a, genes_b,
    max_steps, key) -> TeamTrial, raising RobotsUnavailableError or TrialInterruptedError;
    None: a test pauses the run); on_message(text): one line per robot test (progress output).
    """

    def __init__(self, config, resolved, output=None, robots=None, on_message=None):
        self.config = config
        self.mode = config['anytime.update']
        self.resolved = resolved
        self.output = pathlib.Path(output) if output is not None else None
        self.robots: Robots | None = robots
        self.on_message = on_message
        self.arena, self.start_tables = model_from_resolved(resolved)
        self.tables = list(self.start_tables)
        spread_spec = config['anytime.spread_table']
        self.spread_tables = []
        for table in self.start_tables:
            if spread_spec == '' and table.has_spread:
                self.spread_tables.append(table)
                continue
            spec = spread_spec or 'servobot'
            try:
                spread = gait_tables.load_gait_table(spec)
            except (OSError, ValueError) as exc:
                raise ValueError(f'anytime.spread_table = {spec!r}: {exc}') from None
            if not spread.has_spread:
                raise ValueError(f'anytime.spread_table = {spec!r}: the table has no measured '
                                 'spread (distance_sd, turn_sd): give a calibrated table')
            self.spread_tables.append(spread)
        self.hyper = gait_estimate.Hyper(config['anytime.scale_sd'],
                                         config['anytime.distance_offset_sd'],
                                         config['anytime.turn_offset_sd'])
        self.epsilon = BIAS_EPSILON_SHARE * max_team_fitness(self.arena)
        self.bias = BiasMemory(config['anytime.bias_halving_bits'])
        self.version = 0
        self.tests = 0
        self.robot_trials = 0
        self.rows = []
        self.models = [self._model_row(0, 0, 0, (0, 0))]
        self.log = TestLog(self.output / LOG if self.output is not None else None)
        self.base_evaluator = None
        self._predictor = None      # (model version, the honest prediction's evaluator)

    def due(self, stage, generation):
        return test_due(self.config, stage, generation)

    # --- the evaluator the run uses
    def evaluator(self, base=None):
        """The evaluator on the current model (model update) or with the biases (fitness
        biasing); base: the run's evaluator on its first model."""
        if base is not None:
            self.base_evaluator = base
        if self.mode == 'bias':
            return BiasedEvaluator(self.base_evaluator, self.bias)
        if self.version == 0:
            return self.base_evaluator
        return make_evaluator(self.config, self.current_resolved())

    def current_resolved(self):
        """The resolved-model record of the current tables (the run's arena)."""
        tables = {}
        for robot, table in zip(('a', 'b'), self.tables):
            name = (self.resolved['gait_tables'][robot]['name'] if self.version == 0 else
                    f'anytime v{self.version}')
            tables[robot] = {'name': name, 'source': table.source, 'sha256': table.sha256,
                             'table': table.to_dict()}
        return {'arena': self.resolved['arena'], 'gait_tables': tables}

    # --- files
    def start(self):
        """A new run: the first model's files and empty tables of tests."""
        if self.output is None:
            return
        if self.log.path.exists():
            os.remove(self.log.path)    # a restarted run had no checkpoint, so no robot test
        self._write_model_files(0)
        self._write_csvs()

    def _model_file(self, robot, version):
        return pathlib.Path(MODELS_DIR) / f'gait_table_{robot}-v{version:03d}.yaml'

    def _write_model_files(self, version):
        """Each robot's table of this version, a gait table file servobot_sim loads."""
        (self.output / MODELS_DIR).mkdir(parents=True, exist_ok=True)
        for robot, table in zip(('a', 'b'), self.tables):
            header = (f'# anytime learning: robot {robot}, model version {version}\n'
                      f'# sha256 {table.sha256} (servobot_sim.gait_tables.GaitTable.sha256)\n')
            _atomic_text(self.output / self._model_file(robot, version),
                         header + yaml.safe_dump(table.to_dict(), sort_keys=False, width=99))

    def _write_csvs(self):
        if self.output is None:
            return
        _atomic_text(self.output / ROWS_CSV, _csv_text(ROW_FIELDS, self.rows))
        _atomic_text(self.output / MODELS_CSV, _csv_text(MODEL_FIELDS, self.models))

    def _model_row(self, stage, generation, trials, cycles):
        return {'version': self.version, 'stage': stage, 'generation': generation,
                'robot_trials': trials, 'observed_cycles_a': cycles[0],
                'observed_cycles_b': cycles[1], 'sha256_a': self.tables[0].sha256,
                'sha256_b': self.tables[1].sha256,
                'file_a': str(self._model_file('a', self.version)),
                'file_b': str(self._model_file('b', self.version))}

    # --- one robot test
    def candidates(self, stage, genes_a, genes_b, fa, fb, evaluation):
        """The teams to run: the elite team, then the i-th fittest of A with the i-th fittest
        of B (distinct teams), 1 + anytime.extra_teams in all."""
        want = 1 + self.config['anytime.extra_teams']
        order_a = np.argsort(-np.asarray(fa), kind='stable')
        order_b = np.argsort(-np.asarray(fb), kind='stable')
        if stage == 1:
            push = self.config['stage1.push_cycle']
            pairs = [(cga.stage1_genes(genes_a[ia], push), cga.stage1_genes(genes_b[ib], push))
                     for ia, ib in zip(order_a, order_b)]
        else:
            pairs = [(evaluation.elite_a, evaluation.elite_b)]
            pairs += [(genes_a[ia], genes_b[ib]) for ia, ib in zip(order_a, order_b)]
        teams = []
        for ga, gb in pairs:
            if not any(_same(ga, ta) and _same(gb, tb) for ta, tb in teams):
                teams.append((np.array(ga, np.uint8), np.array(gb, np.uint8)))
            if len(teams) == want:
                break
        return teams

    def score(self, evaluator, teams, stream, generation, trials=None, first_id=0):
        """Team fitness of each team (with execution noise: the mean of `trials` noisy trials,
        default rescore_trials, of ids first_id..), and the trials spent."""
        noisy = bool(getattr(evaluator, 'noisy', False))
        n = (trials or self.config['evaluator.rescore_trials']) if noisy else 1
        setter = getattr(evaluator, 'set_noise_key', None)
        before = getattr(evaluator, 'noise_key', None)
        try:
            if setter is not None:
                setter((self.config['seed'], stream, generation))
            scores = team_means(evaluator, teams, n, first_id, noisy)
        finally:
            if setter is not None:
                setter(before)
        return scores, n * len(teams)

    def predict(self, stage, generation, teams, biased=False):
        """(honest prediction of each team, trials spent): its mean fitness over
        anytime.predict_trials trials of the current model at the model's noise, on a stream
        of its own (doc/anytime.md, "The honest prediction"); biased: times the fitness
        biases. The same trials before and after an update, so the two differ by the model."""
        if self._predictor is None or self._predictor[0] != self.version:
            self._predictor = (self.version,
                               predictor(self.arena, self.tables, self.spread_tables))
        evaluator = self._predictor[1]
        if biased:
            evaluator = BiasedEvaluator(evaluator, self.bias)
        return self.score(evaluator, teams, STREAM_HONEST, generation,
                          self.config['anytime.predict_trials'], stage * STAGE_TRIAL_IDS)

    def rescore(self, evaluator, genes, generation):
        """(team fitness of genes = (genes_a, genes_b) on `evaluator`, trials spent): the
        best team so far, judged on a new model."""
        scores, n = self.score(evaluator, [genes], STREAM_BEST, generation)
        return scores[0], n

    def _run_trial(self, key, ga, gb):
        if self.robots is None:
            raise RobotsUnavailableError('no robots are connected to this run (it was opened '
                                         'without its RunTeam action client)')
        trial = self.robots.run_team(ga, gb, self.arena.max_steps, key)
        if not trial.success:
            raise RobotsUnavailableError(f'the robot trial ended with {trial.end_reason}'
                                         f'{": " + trial.message if trial.message else ""}')
        return trial

    def punctuate(self, stage, generation, genes_a, genes_b, fa, fb, evaluation, evaluator):
        """Run the robot test of this generation (from the log where it already ran) and update
        the learning; genes_a, genes_b, fa, fb, evaluation: the generation's populations, fitness
        and scheme Evaluation (None in stage 1), as `evaluator` (the run's now) found them.
        Returns (simulated trials spent, whether the evaluator changed). Raises
        RobotsUnavailableError / TrialInterruptedError before anything is applied."""
        teams = self.candidates(stage, genes_a, genes_b, fa, fb, evaluation)
        raw = self.base_evaluator if self.mode == 'bias' else evaluator
        # the run's own evaluation: what a bias factor scales (doc/anytime.md)
        on_run, spent = self.score(raw, teams, STREAM_PREDICT, generation)
        honest = self.config['anytime.predict_trials'] > 0
        predicted = on_run
        if honest:
            predicted, more = self.predict(stage, generation, teams)
            spent += more
        trials = []
        for i, (ga, gb) in enumerate(teams):
            key = TestLog.key(stage, generation, i)
            entry = self.log.get(key)
            if entry is not None:
                if not (_same(entry['genes_a'], ga) and _same(entry['genes_b'], gb)):
                    raise RunError(f'{self.log.path}: the robot test of stage {stage} '
                                   f'generation {generation} team {i} ran another team than '
                                   'this run has now: the folder was changed after the run')
            else:
                trial = self._run_trial(key, ga, gb)
                entry = self.log.append({
                    'key': list(key), 'genes_a': _genes_list(ga), 'genes_b': _genes_list(gb),
                    'predicted_fitness': predicted[i], 'predicted_run': on_run[i],
                    'model_version': self.version,
                    'robots': self.config['anytime.robots'],
                    'action': config_mod.anytime_action(self.config),
                    'trial': trial.to_dict()})
            trials.append(team_trial.TeamTrial.from_dict(entry['trial']))
        # everything is logged: apply it
        self.tests += 1
        before = self.version
        if self.mode == 'model':
            counts = self._update_model(stage, generation)
        else:
            for (ga, gb), p, trial in zip(teams, on_run, trials):
                self.bias.add(ga, gb, bias_factor(trial.fitness, p, self.epsilon,
                                                  self.config['anytime.bias_limit']))
            counts = None
        if honest:
            after, more = self.predict(stage, generation, teams, biased=self.mode == 'bias')
        else:
            after, more = self.score(self.evaluator(), teams, STREAM_PREDICT, generation)
        spent += more
        for i, (p, q, own, trial) in enumerate(zip(predicted, after, on_run, trials)):
            self.robot_trials += 1
            obs = [len(gait_estimate.cycle_observations(trial, r, self.arena))
                   for r in ('a', 'b')]
            self.rows.append({
                'test': self.tests, 'stage': stage, 'generation': generation, 'team': i,
                'robot_trial': self.robot_trials, 'model_version': before,
                'predicted_fitness': p, 'measured_fitness': trial.fitness,
                'reality_gap': team_trial.reality_gap(trial.fitness, p), 'predicted_after': q,
                'reality_gap_after': team_trial.reality_gap(trial.fitness, q),
                'predicted_run': own, 'steps': trial.steps,
                'end_reason': trial.end_reason, 'cycles_a': obs[0], 'cycles_b': obs[1]})
        if counts is not None:
            self.models.append(self._model_row(stage, generation, self.robot_trials, counts))
            if self.output is not None:
                self._write_model_files(self.version)
        self._write_csvs()
        if self.on_message is not None:
            first = self.rows[-len(teams)]
            what = (f'model v{self.version}' if self.mode == 'model' else
                    f'{len(self.bias)} biases')
            gap = first['reality_gap']
            gap = f'{gap:+.2f}' if math.isfinite(gap) else 'undefined'
            self.on_message(f'robot test {self.tests} (stage {stage}, generation {generation}, '
                            f'{len(teams)} team(s)): elite measured '
                            f'{first["measured_fitness"]:.0f}, predicted '
                            f'{first["predicted_fitness"]:.0f}, reality gap {gap}; {what}')
        return spent, True

    def _update_model(self, stage, generation):
        """Re-estimate both tables from every robot trial up to this test; a new version."""
        observations = {'a': [], 'b': []}
        records = {'a': [], 'b': []}     # a table with terms is fitted from these
        for entry in self.log.upto(TestLog.key(stage, generation, 1 << 30)):
            trial = team_trial.TeamTrial.from_dict(entry['trial'])
            for robot in ('a', 'b'):
                observations[robot] += gait_estimate.cycle_observations(trial, robot, self.arena)
                records[robot] += gait_estimate.cycle_records(trial, robot, self.arena)
        self.version += 1
        new = []
        for robot, prior, spread in zip(('a', 'b'), self.start_tables, self.spread_tables):
            table, _ = gait_estimate.estimate_table(
                prior, spread, observations[robot], self.hyper,
                description=f'anytime learning: robot {robot}, model version {self.version} '
                            f'(stage {stage}, generation {generation})',
                provenance={'robot': robot, 'version': self.version, 'stage': stage,
                            'generation': generation, 'prior_sha256': prior.sha256},
                source=f'anytime v{self.version}', records=records[robot])
            new.append(table)
        self.tables = new
        return len(observations['a']), len(observations['b'])

    # --- checkpoint
    def state(self):
        return {'version': self.version, 'tests': self.tests,
                'robot_trials': self.robot_trials, 'rows': copy.deepcopy(self.rows),
                'models': copy.deepcopy(self.models),
                'tables': [t.to_dict() for t in self.tables], 'bias': self.bias.state()}

    def restore(self, state):
        """Back to a checkpoint's state (None: a checkpoint written before the state was
        stored: the log only); the log is read again (it may hold trials made after the
        checkpoint, which the resumed run uses instead of running them again)."""
        if state is None:
            self.log.load()
            return
        self.version, self.tests = int(state['version']), int(state['tests'])
        self.robot_trials = int(state['robot_trials'])
        self.rows, self.models = list(state['rows']), list(state['models'])
        for row in self.rows:       # a row from before the column: its prediction was the run's
            row.setdefault('predicted_run', row['predicted_fitness'])
        self.tables = [gait_tables.GaitTable.from_dict(t, source=f'anytime v{self.version}')
                       for t in state['tables']]
        self.bias.restore(state['bias'])
        self.log.load()
        self._write_csvs()

    def summary(self):
        elite = [r for r in self.rows if r['team'] == 0]
        return {'robot_tests': self.tests, 'robot_trials': self.robot_trials,
                'model_version': self.version, 'biases': len(self.bias),
                'last_reality_gap': elite[-1]['reality_gap'] if elite else math.nan}

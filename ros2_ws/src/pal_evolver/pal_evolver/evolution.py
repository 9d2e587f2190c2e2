"""One evolution run: two-stage incremental learning, its output folder, checkpoint and resume.

Stage 1 evolves each population's approach cycle with the robot alone (solo fitness: A scores
the box's final y, B its final x). Stage 2 keeps every individual's approach cycle, randomises
the push cycles and evolves them under the team fitness with the configured partner scheme.
Operators are masked, so stage 1 only ever changes approach bits and stage 2 only push bits.

The output folder (run_files.py: each file's fields and format) holds config.yaml (the resolved
config, with its seed and, in section `resolved`, the concrete arena options and both gait
tables it evaluates on), generations.csv (one row per generation, both stages; no wall-clock
values, so a resumed run's file is byte-identical to an uninterrupted one), timing.csv,
best_team.yaml (rewritten whenever the best team improves), elite_team.yaml and result.yaml
(when the run has finished), checkpoint.npz (the state after the last checkpointed
generation), fitness.png (at the end, or when stopped), and with anytime.robots other than off
anytime learning's robot tests and model versions (anytime.py).

Generations: a stage with `generations: N` evaluates generations 0..N, with N reproductions
between them. A checkpoint holds the state after generation g's evaluation and reproduction,
so resume continues with generation g + 1 and never repeats a generation. No rclpy here.

With execution noise (the arena's execution_noise and a table with a measured spread) every
trial is noisy, keyed on (seed, stream, generation, trial) (the streams: evaluator.py). The GA
selects on the noisy fitness, as it would on robots; the generation's elite team (the best
noisy pair) is then re-scored as the mean of `evaluator.rescore_trials` fresh noisy trials, and
that mean is what generations.csv records as elite_team_fitness and what the best team is
judged by, so a lucky draw does not inflate Figure 5 or the best team. Without noise nothing is
re-scored.
"""
import copy
import math
import os
import pathlib
import time
from typing import Protocol

import numpy as np
import yaml

from pal_evolver import cga, run_files
from pal_evolver import config as config_mod
from pal_evolver.anytime import AnytimeLearning
from pal_evolver.errors import RunError, os_reason
from pal_evolver.evaluator import (
    STREAM_RESCORE,
    STREAM_STAGE1,
    STREAM_STAGE2,
    make_evaluator,
    resolve_model,
)
from pal_evolver.plots import plot_run
from pal_evolver.run_files import CHECKPOINT, CHECKPOINT_VERSION, team_dict, team_genes, write_team
from pal_evolver.schemes import make_scheme
from servobot_sim import genes as genes_mod
from servobot_sim.team_io import STAGE_APPROACH, STAGE_TEAM


class Learning(Protocol):
    """What the generation loop asks of learning from robot tests (anytime.AnytimeLearning).
    It never sees the Evolution: at a generation the loop asks whether a robot test is due,
    hands it the generation's populations, fitness and evaluator, and then evaluates with the
    evaluator it returns; at a checkpoint it stores the learning's state."""

    def evaluator(self, base=None):
        """The evaluator to evaluate on now; base: the run's own, on its first model."""

    def due(self, stage: int, generation: int) -> bool:
        """True if this generation is a robot test generation."""

    def punctuate(self, stage, generation, genes_a, genes_b, fa, fb, evaluation,
                  evaluator) -> tuple:
        """Run this generation's robot test and learn from it: (simulated trials spent,
        whether the evaluator changed). Raises robots.RobotsUnavailableError or
        TrialInterruptedError before anything is applied."""

    def rescore(self, evaluator, genes, generation) -> tuple:
        """(team fitness of genes = (genes_a, genes_b) on `evaluator`, trials spent)."""

    def start(self):
        """A new run: its files."""

    def state(self) -> dict:
        """The state a checkpoint stores (JSON-able)."""

    def restore(self, state):
        """Back to a checkpoint's state (None: a checkpoint without one)."""

    def summary(self) -> dict:
        """What result.yaml says of it."""


class Evolution:
    """A run of both stages. `run()` evaluates generations until done or `stop` is set.

    evaluator: object with evaluate_team / evaluate_solo (servobot_sim.batch.BatchEvaluator;
    make_evaluator's wrapper also takes the noise key and carries the resolved model).
    output: folder for the run's files, or None to keep everything in memory (tests).
    on_generation(evolution, record, best_changed): called after every generation.
    resolved: the concrete model (resolve_model's record) the evaluator runs, written to
    config.yaml and the checkpoint; default: the evaluator's, else what the config names now.
    robots: with anytime.robots other than off, what runs the robot trials (a robots.Robots);
    None: a robot test pauses the run (RobotsUnavailableError).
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
        self.layout = genes_mod.layout_named(self.config['layout'], 'layout')
        self.bits_a = cga.random_bits(self.rng, self.k, layout=self.layout)
        self.bits_b = cga.random_bits(self.rng, self.k, layout=self.layout)
        self.bits = None             # single scheme, stage 2: (k, 360)
        self.best_a = self.best_b = 0.0   # best-so-far individual fitness in this stage
        self.best_team = None        # dict from team_dict, stage 2
        self.elite_team = None       # the last generation's elite team (team_dict), stage 2
        self.records = []            # in-memory rows when output is None
        self.last = None
        self._csv = self._timing = None
        self.anytime: Learning | None = None   # robot tests (anytime.robots)
        if self.config['anytime.robots'] != 'off':
            self.anytime = AnytimeLearning(self.config, self.resolved, self.output, robots)
            self.evaluator = self.anytime.evaluator(evaluator)

    # --- populations as genes
    def genes(self):
        """(genes_a, genes_b) of the current populations, each (k, *layout.shape)."""
        if self.bits is not None:
            both = cga.decode(self.bits.reshape(self.k, 2, self.layout.bits), self.layout)
            return both[:, 0], both[:, 1]
        return cga.decode(self.bits_a, self.layout), cga.decode(self.bits_b, self.layout)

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
        if not restart and (self.output / run_files.GENERATIONS_CSV).exists():
            raise RunError(f'{self.output} already holds a run: use --resume {self.output} '
                           'to continue it, or choose another --output')
        try:
            self.output.mkdir(parents=True, exist_ok=True)
            run_files.atomic_write(self.output / 'config.yaml',
                                   config_mod.dump(self.config, self.resolved))
            self._open_logs(truncate_at=None)
            if self.anytime is not None:
                self.anytime.start()
        except OSError as exc:
            self.close()
            raise RunError(f'--output {self.output}: {os_reason(exc, self.output)}') from None

    def _open_logs(self, truncate_at):
        self._csv, self._timing = run_files.open_logs(self.output, truncate_at)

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
            spent, changed = self.anytime.punctuate(self.stage, g, genes_a, genes_b, fa, fb,
                                                    evaluation, self.evaluator)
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
                    fitness, n = self.anytime.rescore(self.evaluator,
                                                      team_genes(self.best_team), g)
                    self.best_team = dict(self.best_team, fitness=fitness)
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
        trials *= getattr(self.evaluator, 'trials_per_evaluation', 1)
        if evaluation is not None and getattr(self.evaluator, 'noisy', False):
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
                                                  trial_ids=np.arange(n, dtype=np.int64),
                                                  each_trial=True)
        finally:
            self._noise_key(STREAM_STAGE2, generation)
        return float(np.mean(scores)), n

    def _advance(self, fa, fb):
        if self.generation < self.last_generation():
            if self.bits is not None:
                self.bits = cga.next_generation(self.rng, self.bits, fa,
                                                cga.stage_mask(STAGE_TEAM, 2, self.layout),
                                                self.params)
            else:
                mask = cga.stage_mask(self.stage, layout=self.layout)
                self.bits_a = cga.next_generation(self.rng, self.bits_a, fa, mask, self.params)
                self.bits_b = cga.next_generation(self.rng, self.bits_b, fb, mask, self.params)
            self.generation += 1
        elif self.stage == STAGE_APPROACH:
            self._start_stage2()
        else:
            self.generation += 1
            self.finished = True

    def _start_stage2(self):
        """Keep each individual's approach cycle; new random push (and regain) cycles."""
        push = cga.stage_mask(STAGE_TEAM, layout=self.layout)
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
        self._csv.write(run_files.csv_line(record))
        self._csv.flush()
        self._timing.write(run_files.timing_line(record, self.wall_time, self.trials))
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
        arrays = {}
        for name in ('bits_a', 'bits_b', 'bits'):
            value = getattr(self, name)
            if value is not None:
                arrays[name] = value
        for name, value in self.scheme.state().items():
            arrays['scheme_' + name] = value
        run_files.write_checkpoint(self.output / CHECKPOINT, meta, arrays)

    @classmethod
    def resume(cls, output, evaluator=None, on_generation=None, robots=None, overrides=None):
        """Reopen a run folder at its checkpoint; the logs are cut back to the checkpoint.
        robots: an anytime run's robots (see __init__); its robot test log is read again.
        overrides: values of config.RESUME_KEYS for the resumed run (when it pauses)."""
        output = pathlib.Path(output)
        path = output / CHECKPOINT
        meta, arrays = run_files.read_checkpoint(output)
        try:
            # a checkpoint from before tables had names and the arena options: as it ran
            config = config_mod.upgrade(meta['config'], f'{path}')
            for key, value in (overrides or {}).items():
                if key not in config_mod.RESUME_KEYS:
                    raise ValueError(f'{key} cannot change on a resume (only '
                                     f'{", ".join(config_mod.RESUME_KEYS)})')
                config[key] = value
            resolved = meta.get('resolved')
            if resolved is None:
                resolved = resolve_model(config)
            if evaluator is None:
                evaluator = make_evaluator(config, resolved)
        except ValueError as exc:
            raise RunError(f'--resume {output}: {exc}') from None
        try:
            run_files.check_checkpoint(meta, arrays, config)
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
                run.anytime.restore(meta.get('anytime'))
            except (OSError, ValueError, KeyError, TypeError) as exc:
                raise RunError(f'--resume {output}: the anytime state cannot be read '
                               f'({exc})') from None
            run.evaluator = run.anytime.evaluator()
        try:
            run._open_logs(truncate_at=(meta['csv_offset'], meta['timing_offset']))
            run.write_best_team()
        except OSError as exc:
            run.close()
            raise RunError(f'--resume {output}: {os_reason(exc, output)}') from None
        return run

    # --- end of a run
    def plot(self):
        if self.output is not None:
            plot_run(self.output / run_files.GENERATIONS_CSV, self.output / 'fitness.png',
                     title=f'{self.config["scheme"]}, seed {self.config["seed"]}')

    def write_result(self):
        if self.elite_team is not None:
            write_team(self.elite_team, self.output / 'elite_team.yaml')
        rows = run_files.read_csv(self.output / run_files.GENERATIONS_CSV)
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
        run_files.atomic_write(self.output / 'result.yaml',
                               yaml.safe_dump(result, sort_keys=False))

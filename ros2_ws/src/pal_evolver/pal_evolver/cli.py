"""Command-line pieces shared by evolve, replicate and compare: flags, config, progress bar.

No rclpy here: `evolve --no-ros`, replicate and compare run without a ROS graph.
"""
import argparse
import datetime
import os
import pathlib
import signal
import sys
import threading
import time

from pal_evolver import config as config_mod
from pal_evolver.errors import RunError
from pal_evolver.evaluator import make_evaluator
from pal_evolver.evolution import Evolution

EXIT_OK, EXIT_CONFIG, EXIT_STOPPED = 0, 2, 130
EXIT_PAUSED = 75   # EX_TEMPFAIL: an anytime run whose robots vanished; resume it later

# flag -> config key, for the flags that set one key
FLAG_KEYS = {
    'seed': 'seed', 'scheme': 'scheme', 'population': 'population_size',
    'generations': 'stage2.generations', 'stage1_generations': 'stage1.generations',
    'period': 'pal.period', 'credit': 'pal.credit', 'sample_size': 'pal.sample_size',
    'checkpoint_every': 'output.checkpoint_every', 'arena': 'evaluator.arena',
    'gait_table': 'evaluator.gait_table', 'gait_table_b': 'evaluator.gait_table_b',
    'anytime': 'anytime.robots',
}


def add_config_flags(parser):
    """The flags that build a config: --config FILE, the common keys, and --set KEY=VALUE."""
    g = parser.add_argument_group('configuration (defaults: config/default.yaml)')
    g.add_argument('--config', metavar='FILE|NAME', help='YAML config laid over the defaults '
                   '(any subset of the keys), or a shipped recipe: robots (for two real '
                   'ServoBots: robust evaluation in the spread of their calibrated tables, '
                   'given with --gait-table and --gait-table-b)')
    g.add_argument('--seed', type=int, help='random seed (seed)')
    g.add_argument('--scheme', help='partner scheme: pal, pal-sampled, cca, single, random')
    g.add_argument('--population', type=int, metavar='K', help='population size k')
    g.add_argument('--generations', type=int, metavar='N',
                   help='last stage-2 generation (stage2.generations)')
    g.add_argument('--stage1-generations', type=int, metavar='N',
                   help='last stage-1 generation (stage1.generations)')
    g.add_argument('--period', type=int, metavar='N', help='PAL punctuation period n')
    g.add_argument('--credit', help='credit at punctuated generations: mean or max')
    g.add_argument('--sample-size', type=int, metavar='S', help='pal-sampled partners')
    g.add_argument('--checkpoint-every', type=int, metavar='N',
                   help='checkpoint period in generations (0: at the end only)')
    g.add_argument('--arena', metavar='PRESET|FILE', help='model options of the arena: a '
                   'preset (classic, paper) or an arena YAML file (evaluator.arena)')
    g.add_argument('--gait-table', metavar='NAME|FILE', help="robot A's (and B's) gait table: "
                   'ideal, servobot, servobot_full or a YAML file (evaluator.gait_table)')
    g.add_argument('--gait-table-b', metavar='NAME|FILE', help="robot B's gait table "
                   "(evaluator.gait_table_b; default: the same as robot A's)")
    g.add_argument('--set', action='append', default=[], metavar='KEY=VALUE',
                   help='set any config key, e.g. --set ga.mutation_rate=0.02 (repeatable)')


def overrides_from(args):
    """The flat config overrides given by flags (ValueError on a bad --set)."""
    out = {}
    for text in args.set:
        name, value = config_mod.parse_assignment(text)
        out[name] = value
    for flag, key in FLAG_KEYS.items():
        value = getattr(args, flag, None)
        if value is not None:
            out[key] = value
    return out


def config_from(args):
    """Defaults < --config FILE < flags; validated (ValueError names the key)."""
    return config_mod.load(args.config, overrides_from(args))


def fail(prog, message, code=EXIT_CONFIG):
    """One line on stderr and the exit code: never a traceback for a user error."""
    message = ' '.join(str(message).split())   # one line, even for YAML's multi-line errors
    print(f'{prog}: error: {message}', file=sys.stderr)
    return code


def default_output(config, kind='evolve'):
    stamp = datetime.datetime.now().strftime('%Y%m%d-%H%M%S')
    return pathlib.Path('runs') / f'{kind}-{config["scheme"]}-seed{config["seed"]}-{stamp}'


class Progress:
    """A carriage-return progress bar on stderr: stage, generation, best fitness, trials/s.

    Disabled when stderr is not a terminal or with --quiet. Redraws at most 10 times a second.
    """

    def __init__(self, enabled=None, stream=None, width=24):
        self.stream = stream or sys.stderr
        self.enabled = (self.stream.isatty() if enabled is None else enabled)
        self.width = width
        self._last_draw = 0.0
        self._window = []        # (time, trials) of recent draws, for the rate
        self._drawn = False

    def update(self, evolution, record, force=False):
        if not self.enabled:
            return
        now = time.monotonic()
        if not force and now - self._last_draw < 0.1:
            return
        self._last_draw = now
        self._window.append((now, record['trials']))
        while len(self._window) > 2 and now - self._window[0][0] > 3.0:
            self._window.pop(0)
        (t0, n0), (t1, n1) = self._window[0], self._window[-1]
        rate = (n1 - n0) / (t1 - t0) if t1 > t0 else 0.0
        stage, g = record['stage'], record['generation']
        last = evolution.last_generation(stage)
        done = (g + 1) / (last + 1)
        filled = int(round(done * self.width))
        bar = '#' * filled + '.' * (self.width - filled)
        if stage == 1:
            best = (f'best A {record["best_so_far_fitness_a"]:.1f} '
                    f'B {record["best_so_far_fitness_b"]:.1f}')
        else:
            best = f'best team {record["best_so_far_team_fitness"]:.0f}'
        line = (f'\rstage {stage} gen {g:>{len(str(last))}}/{last} [{bar}] {best} '
                f'{rate:,.0f} trials/s')
        self.stream.write(line.ljust(90))
        self.stream.flush()
        self._drawn = True

    def close(self):
        if self.enabled and self._drawn:
            self.stream.write('\n')
            self.stream.flush()
            self._drawn = False


def open_run(args, prog, config=None, robots=None):
    """Start or resume the run named by the flags; returns (evolution, None) or (None, code).
    robots: an anytime run's robots (a robots.Robots: the evolve node's RunTeam client)."""
    if args.resume:
        refused = resume_refusal(args, allow_set=config_mod.RESUME_KEYS)
        if refused:
            return None, fail(prog, refused)
        try:
            return Evolution.resume(args.resume, robots=robots,
                                    overrides=overrides_from(args)), None
        except (RunError, ValueError, OSError) as exc:
            return None, fail(prog, str(exc))
    try:
        config = config if config is not None else config_from(args)
        output = pathlib.Path(args.output) if args.output else default_output(config)
        evolution = Evolution(config, make_evaluator(config), output, robots=robots)
        evolution.start()
    except (RunError, ValueError, OSError) as exc:
        return None, fail(prog, str(exc))
    return evolution, None


def resume_refusal(args, what='a run with its own config.yaml', extra=(), allow_set=()):
    """The message refusing config flags given with --resume, or None when there are none.

    extra: more (flag, given) pairs the tool refuses with --resume; allow_set: keys that
    --set may change on a resume (config.RESUME_KEYS: when a run pauses, not what it computes).
    """
    sets = []
    for text in args.set:
        try:
            name = config_mod.parse_assignment(text)[0]
        except ValueError as exc:
            return str(exc)
        if name not in allow_set:
            sets.append(f'--set {name}' if allow_set else '--set')
    given = [f'--{f.replace("_", "-")}' for f in FLAG_KEYS if getattr(args, f, None)
             is not None] + (['--config'] if args.config else []) + sets + \
        (['--output'] if getattr(args, 'output', None) else []) + \
        [flag for flag, present in extra if present]
    if given:
        may = (f' (--set may change only {", ".join(allow_set)}: when the run pauses, not '
               'what it computes)' if allow_set and given[0].startswith('--set') else '')
        return f'--resume continues {what}; {given[0]} cannot be given with it{may}'
    return None


def summary(evolution):
    last = evolution.last or {}
    state = 'finished' if evolution.finished else 'stopped'
    where = (f'stage {evolution.stage}, next generation {evolution.generation}'
             if not evolution.finished else
             f'best team fitness {last.get("best_so_far_team_fitness", 0.0):.1f}')
    return (f'{state}: {where}; {evolution.trials:,} trials in {evolution.wall_time:.1f} s; '
            f'output in {evolution.output}')


def _needs_ros(config):
    return (f'anytime.robots = {config["anytime.robots"]}: its robot trials go through the '
            f'RunTeam action ({config_mod.anytime_action(config)}), which needs ROS: run '
            'without --no-ros')


def run_plain(args, prog='evolve'):
    """`evolve --no-ros`: the run in this thread; SIGINT/SIGTERM stop it after a generation."""
    config = None
    if not args.resume:
        try:
            config = config_from(args)
        except ValueError as exc:
            return fail(prog, str(exc))
        if config['anytime.robots'] != 'off':
            return fail(prog, _needs_ros(config))
    stop = threading.Event()

    def handler(signum, frame):
        stop.set()
    try:   # a Ctrl-C while the run opens (a checkpoint loads, the kernel compiles): no traceback
        evolution, code = open_run(args, prog, config)
        if evolution is None:
            return code
        if evolution.anytime is not None:
            evolution.close()
            return fail(prog, _needs_ros(evolution.config))
        progress = Progress(enabled=False if args.quiet else None)
        evolution.on_generation = lambda ev, record, changed: progress.update(ev, record)
        previous = {s: signal.signal(s, handler) for s in (signal.SIGINT, signal.SIGTERM)}
    except KeyboardInterrupt:
        print(f'{prog}: stopped before the first generation', file=sys.stderr)
        return EXIT_STOPPED
    try:
        evolution.run(stop)
    finally:
        for s, h in previous.items():
            signal.signal(s, h)
        if evolution.last is not None:
            progress.update(evolution, evolution.last, force=True)
        progress.close()
    print(summary(evolution), file=sys.stderr)
    if not evolution.finished:
        print(f'{prog}: resume with --resume {evolution.output}', file=sys.stderr)
        return EXIT_STOPPED
    return EXIT_OK


def evolve_parser(prog='evolve'):
    parser = argparse.ArgumentParser(
        prog=prog,
        description='Evolve a team of two ServoBots to push the box into the corner: stage 1 '
                    'evolves approach cycles, stage 2 the push cycles with punctuated anytime '
                    'learning (or another partner scheme). ROS parameters (--ros-args -p '
                    'KEY:=VALUE, e.g. ga.mutation_rate) override the config; these flags '
                    'override both.')
    add_config_flags(parser)
    parser.add_argument('--output', metavar='DIR', help='output folder (default: '
                        'runs/evolve-<scheme>-seed<seed>-<time>/)')
    parser.add_argument('--resume', metavar='DIR', help='continue the run in DIR from its '
                        'checkpoint (same result as an uninterrupted run)')
    parser.add_argument('--anytime', choices=config_mod.ANYTIME_ROBOTS, help='anytime learning '
                        "with robot tests through the RunTeam action: lab (virtual_lab's "
                        "lab/run_team) or robots (deploy's run_team) (anytime.robots; the "
                        'update rule: --set anytime.update=model|bias)')
    parser.add_argument('--quiet', action='store_true', help='no progress bar')
    parser.add_argument('--no-ros', action='store_true',
                        help='run without rclpy (no topics): the plain run, as replicate does')
    return parser


def cpu_count():
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:
        return os.cpu_count() or 1

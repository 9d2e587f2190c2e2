"""The evolver's configuration: one schema (type, range, meaning of every key), validated on load.

A config is a nested YAML mapping (see config/default.yaml, which holds every default value).
User files are partial: they are laid over default.yaml. Internally a config is a flat dict of
dotted keys ('ga.mutation_rate'), which are also the evolve node's ROS parameter names.
Every error is a ValueError naming the key and the allowed range. No rclpy here.
"""
import copy
import difflib
import math
import os
import re

import yaml

from pal_evolver.cga import CROSSOVERS, SELECTIONS, STAGE1_PUSH
from pal_evolver.schemes import CREDITS, SCHEMES
from servobot_sim import arena_config, gait_tables, genes, yaml_files
from servobot_sim.resources import config_file
from servobot_sim.ros_names import RUN_TEAM_ACTIONS

SEED_MAX = 2**32 - 1
ANYTIME_ROBOTS = ('off', 'lab', 'robots')
ANYTIME_UPDATES = ('model', 'bias')
_ROS_NAME = re.compile(r'^[~/]?[A-Za-z_][A-Za-z0-9_]*(/[A-Za-z_][A-Za-z0-9_]*)*$')
GENERATIONS_MAX = 10_000_000
POPULATION_MAX = 4096
NOISE_TRIALS_MAX = 256
ROBUST_MEAN = 'mean'
_QUANTILE = re.compile(r'^q(\d{1,3})$')


class Key:
    """One configuration key: its type, allowed range or choices, and meaning."""

    def __init__(self, kind, description, low=None, high=None, choices=None):
        self.kind = kind            # int, float, str, bool
        self.description = description
        self.low, self.high, self.choices = low, high, choices

    def allowed(self):
        if self.choices is not None:
            return 'one of ' + ', '.join(repr(c) for c in self.choices)
        if self.kind is bool:
            return 'true or false'
        if self.kind is str:
            return 'a string'
        return f'{self.kind.__name__} in {self.low}..{self.high}'

    def check(self, name, value):
        if self.kind is bool:
            if not isinstance(value, bool):
                raise ValueError(f'{name} must be true or false, got {value!r}')
            return value
        if self.kind is str:
            if value is False and 'off' in (self.choices or ()):
                value = 'off'   # YAML 1.1 reads an unquoted off as false
            if not isinstance(value, str):
                raise ValueError(f'{name} must be {self.allowed()}, got {value!r}')
            if self.choices is not None and value not in self.choices:
                raise ValueError(f'{name} = {value!r} is not {self.allowed()}')
            return value
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ValueError(f'{name} must be {self.allowed()}, got {value!r}')
        if self.kind is int:
            if isinstance(value, float):
                if not math.isfinite(value) or value != int(value):
                    raise ValueError(f'{name} must be {self.allowed()}, got {value!r}')
                value = int(value)
        else:
            value = float(value)
            if not math.isfinite(value):
                raise ValueError(f'{name} must be {self.allowed()}, got {value!r}')
        if not self.low <= value <= self.high:
            raise ValueError(f'{name} = {value} is out of range {self.low}..{self.high}')
        return value


SCHEMA = {
    'seed': Key(int, "Seed of the run's one random generator (PCG64)", 0, SEED_MAX),
    'scheme': Key(str, 'Stage-2 partner scheme', choices=SCHEMES),
    'layout': Key(str, "Chromosome layout: paper (the paper's gene: turn and repetitions, 180 "
                  'bits), speed (each gene also a speed level 0..3, 216 bits; needs gait '
                  'tables with a speed axis, such as servobot_speed), regain (a third cycle '
                  f'that runs after {genes.REGAIN_AFTER} push gait cycles without a bumper '
                  'contact, 270 bits) or speed_regain (both, 324 bits)',
                  choices=tuple(genes.LAYOUTS)),
    'population_size': Key(int, "Individuals per population (k); the single scheme's "
                           'one population has this many two-robot chromosomes',
                           2, POPULATION_MAX),
    'stage1.generations': Key(int, 'Last generation of stage 1 (approach cycles, robot '
                              'alone); 0 evaluates the random population only',
                              0, GENERATIONS_MAX),
    'stage1.push_cycle': Key(str, 'Push cycle the lone robot runs after touching the box in '
                             'stage 1 (only the approach cycle evolves there): stand still, '
                             'repeat its approach cycle, or its random push bits',
                             choices=STAGE1_PUSH),
    'stage2.generations': Key(int, 'Last generation of stage 2 (push cycles, team); '
                              'generations 0..N are evaluated', 0, GENERATIONS_MAX),
    'pal.period': Key(int, 'n: generations 0, n, 2n, ... are punctuated (new alphas)',
                      1, GENERATIONS_MAX),
    'pal.credit': Key(str, 'Individual fitness at a punctuated generation: mean or max of its '
                      'row (A) / column (B) of the score matrix', choices=CREDITS),
    'pal.sample_size': Key(int, 'pal-sampled: partners each individual meets at a punctuated '
                           'generation (at most population_size)', 1, POPULATION_MAX),
    'ga.selection': Key(str, 'Fitness-proportional parent selection: stochastic universal '
                        'sampling or roulette wheel', choices=SELECTIONS),
    'ga.crossover': Key(str, 'Crossover operator on the evolving bits', choices=CROSSOVERS),
    'ga.crossover_rate': Key(float, 'Probability that a pair of parents is crossed', 0.0, 1.0),
    'ga.mutation_rate': Key(float, 'Probability that each evolving bit flips', 0.0, 1.0),
    'ga.elitism': Key(int, 'Best individuals copied unchanged into the next generation '
                      '(less than population_size)', 0, POPULATION_MAX - 1),
    'output.checkpoint_every': Key(int, 'Write a checkpoint every this many generations '
                                   '(0: only at the end or on Ctrl-C)', 0, GENERATIONS_MAX),
    'evaluator.gait_table': Key(str, "Robot A's (and B's) gait table: a name (ideal, "
                                "servobot) or a YAML file; empty: servobot_sim's default "
                                'table, named when the run starts'),
    'evaluator.gait_table_b': Key(str, "Robot B's gait table: a name or a YAML file; empty: "
                                  'the same as evaluator.gait_table'),
    'evaluator.arena': Key(str, 'Model options of the arena: a preset (classic, paper) or an '
                           "arena YAML file; empty: servobot_sim's default arena, named when "
                           'the run starts'),
    'evaluator.rescore_trials': Key(int, "With execution noise: fresh noisy trials whose mean "
                                    "is the generation's elite team fitness (Figure 5, best "
                                    'team)', 1, 10000),
    'evaluator.noise_trials': Key(int, 'Robust evaluation: noisy trials behind each '
                                  "evaluation's fitness, in both stages (1: one trial, as "
                                  'without it; more needs execution noise)', 1, NOISE_TRIALS_MAX),
    'evaluator.robust': Key(str, "Robust evaluation: an evaluation's fitness from its "
                            "noise_trials trials: mean, or a low quantile qP (P in 0..100: "
                            'q0 the worst trial, q25 the lower quartile)'),
    # anytime learning with the robots in the loop (pal_evolver/anytime.py, doc/anytime.md)
    'anytime.robots': Key(str, 'Anytime learning: off, lab (the virtual lab, lab/run_team) or '
                          "robots (deploy's run_team, two ServoBots); robot trials go through "
                          'the RunTeam action', choices=ANYTIME_ROBOTS),
    'anytime.action': Key(str, 'RunTeam action the robot trials go to; empty: lab/run_team for '
                          'lab, run_team for robots'),
    'anytime.update': Key(str, 'What a robot test changes: model (re-estimate both gait '
                          'tables, the co-evolution of model parameters) or bias (fitness '
                          'biasing)', choices=ANYTIME_UPDATES),
    'anytime.every': Key(int, 'm: a robot test every m punctuated periods of stage 2 '
                         '(generations m*n, 2*m*n, ... with n = pal.period)', 1,
                         GENERATIONS_MAX),
    'anytime.stage1_every': Key(int, 'Model update: a robot test every this many stage-1 '
                                'generations, from generation 0 (0: none in stage 1)', 0,
                                GENERATIONS_MAX),
    'anytime.extra_teams': Key(int, 'Teams run besides the elite team at a robot test: the '
                               'i-th fittest of A with the i-th fittest of B', 0, 16),
    'anytime.predict_trials': Key(int, "Noisy trials whose mean is a tested team's predicted "
                                  "fitness (execution noise 1: the model's measured spread, "
                                  "whatever the run's level); 0: the run's own evaluation, as "
                                  'runs before this key', 0, 10000),
    'anytime.spread_table': Key(str, 'Gait table (name or file) whose measured spread is the '
                                "model update's prior per-cycle spread, and the prediction's "
                                "for a table without one; empty: the run's own table if it "
                                'has a spread, else servobot'),
    'anytime.scale_sd': Key(float, 'Model update: prior sd of the scale shared by all gaits of '
                            'a robot (distance and turn), around 1', 0.001, 10.0),
    'anytime.distance_offset_sd': Key(float, 'Model update: prior sd of the distance offset '
                                      'shared by all gaits, units per cycle', 0.001, 100.0),
    'anytime.turn_offset_sd': Key(float, 'Model update: prior sd of the turn offset shared by '
                                  'all gaits, degrees per cycle', 0.001, 180.0),
    'anytime.bias_limit': Key(float, "Fitness biasing: a tested team's factor measured / "
                              'predicted is kept within 1/limit..limit', 1.0, 1000.0),
    'anytime.bias_halving_bits': Key(float, 'Fitness biasing: chromosome bits (Hamming '
                                     'distance) from a tested one at which its bias is halved',
                                     0.1, 180.0),
    'anytime.server_timeout': Key(float, 'Seconds to wait for the RunTeam server before the run '
                                  'pauses (also: how long it may vanish mid-trial)', 0.1,
                                  3600.0),
    'anytime.trial_timeout': Key(float, 'Seconds a robot trial may take (placing the robots '
                                 'included) before it is cancelled and the run pauses', 1.0,
                                 86400.0),
}
FILE_KEYS = ('evaluator.gait_table', 'evaluator.gait_table_b', 'evaluator.arena')
# Keys --set may change on --resume: they decide when a run pauses, never what it computes.
RESUME_KEYS = ('anytime.server_timeout', 'anytime.trial_timeout')
# configs shipped in config/ that --config may name: the recipes (doc/evolution.md)
NAMED_CONFIGS = ('robots',)
# Keys added after runs were first written, with the values that reproduce those runs: a run
# folder or replicate record without them resumes as it ran (ideal table, classic arena).
LEGACY = {'layout': genes.DEFAULT_LAYOUT,   # runs from before layouts had the paper's
          'evaluator.gait_table_b': '', 'evaluator.arena': 'classic',
          'evaluator.rescore_trials': 20,
          'evaluator.noise_trials': 1, 'evaluator.robust': 'mean',   # before robust evaluation
          # runs from before anytime learning ran without robots
          'anytime.robots': 'off', 'anytime.action': '', 'anytime.update': 'model',
          'anytime.every': 25, 'anytime.stage1_every': 50, 'anytime.extra_teams': 1,
          'anytime.predict_trials': 0, 'anytime.spread_table': '', 'anytime.scale_sd': 0.5,
          'anytime.distance_offset_sd': 1.0, 'anytime.turn_offset_sd': 5.0,
          'anytime.bias_limit': 10.0, 'anytime.bias_halving_bits': 8.0,
          'anytime.server_timeout': 10.0, 'anytime.trial_timeout': 900.0}
LEGACY_DEFAULT_TABLE = 'ideal'   # what '' meant before tables had names


def default_config():
    """The defaults, from config/default.yaml, validated."""
    path = config_file('pal_evolver', 'default.yaml')
    with open(path) as f:
        data = yaml_files.load(f)
    flat = flatten(data, str(path))
    missing = sorted(set(SCHEMA) - set(flat))
    if missing:
        raise ValueError(f'{path}: missing keys {", ".join(missing)}')
    return validate(flat)


def flatten(data, source='config'):
    """Nested mapping -> {dotted key: value}; rejects unknown keys and sections. A run's
    `resolved` section (the concrete tables and arena it ran on) is not config: skipped, so a
    run's config.yaml can be given as --config."""
    if data is None:
        return {}
    if not isinstance(data, dict):
        raise ValueError(f'{source}: a config must be a mapping of keys, '
                         f'got {type(data).__name__}')
    data = {k: v for k, v in data.items() if k != RESOLVED}
    flat = {}
    sections = {k.split('.')[0] for k in SCHEMA if '.' in k}

    def walk(node, prefix):
        for key, value in node.items():
            name = f'{prefix}{key}'
            if not isinstance(key, str):
                raise ValueError(f'{source}: key {key!r} must be a string')
            if isinstance(value, dict):
                if name not in sections:
                    _unknown(name, source)
                walk(value, name + '.')
            else:
                if name not in SCHEMA:
                    _unknown(name, source)
                if name in flat:   # 'ga.mutation_rate:' beside 'ga: {mutation_rate: }'
                    raise ValueError(f'{source}: {name} is given twice')
                flat[name] = value
    walk(data, '')
    return flat


def _unknown(name, source):
    close = difflib.get_close_matches(name, list(SCHEMA), n=1)
    hint = f' (did you mean {close[0]!r}?)' if close else ''
    raise ValueError(f'{source}: unknown key {name!r}{hint}; allowed keys: {", ".join(SCHEMA)}')


def nest(flat):
    """{dotted key: value} -> nested mapping, for writing YAML."""
    out = {}
    for key, value in flat.items():
        node = out
        *parents, last = key.split('.')
        for p in parents:
            node = node.setdefault(p, {})
        node[last] = value
    return out


def validate(flat):
    """Check every key of a flat config (types, ranges, and the keys' relations)."""
    out = {}
    for name, value in flat.items():
        if name not in SCHEMA:
            _unknown(name, 'config')
        out[name] = SCHEMA[name].check(name, value)
    k = out.get('population_size')
    if k is not None:
        if out.get('ga.elitism', 0) >= k:
            raise ValueError(f'ga.elitism = {out["ga.elitism"]} is out of range '
                             f'0..{k - 1} (must be less than population_size = {k})')
        if out.get('scheme') == 'pal-sampled' and out.get('pal.sample_size', 1) > k:
            raise ValueError(f'pal.sample_size = {out["pal.sample_size"]} is out of range '
                             f'1..{k} (at most population_size = {k})')
    if 'evaluator.robust' in out:
        robust_percent(out['evaluator.robust'])
    action = out.get('anytime.action')
    if action and not _ROS_NAME.match(action):
        raise ValueError(f'anytime.action = {action!r} is not a ROS action name (letters, '
                         "digits and _ in tokens separated by '/', e.g. lab/run_team)")
    return out


def robust_percent(robust, field='evaluator.robust'):
    """None for 'mean', else P of the quantile 'qP' (P in 0..100); ValueError naming the
    field otherwise."""
    if robust == ROBUST_MEAN:
        return None
    match = _QUANTILE.match(robust) if isinstance(robust, str) else None
    if match is None or int(match.group(1)) > 100:
        raise ValueError(f"{field} = {robust!r} is not 'mean' or a quantile 'qP' with P in "
                         "0..100 (q0: the worst trial, q50: the median, q25: the lower quartile)")
    return int(match.group(1))


def anytime_action(config):
    """The RunTeam action name of an anytime config: anytime.action, or the robots' default."""
    return config['anytime.action'] or RUN_TEAM_ACTIONS.get(config['anytime.robots'], '')


def named_config(spec):
    """The shipped config file a --config names (NAMED_CONFIGS, when no such file is in the
    working directory), else None."""
    if spec in NAMED_CONFIGS and not os.path.exists(spec):
        return str(config_file('pal_evolver', f'{spec}.yaml'))
    return None


def read_file(path):
    """The flat keys of a config file (partial), or of a NAMED_CONFIGS name, whose relative
    file keys are relative to its own folder; ValueError names the file."""
    named = named_config(path)
    try:
        data = yaml_files.load(yaml_files.read_bytes(named or path))
    except OSError as exc:
        raise ValueError(f'config file {path}: {exc.strerror}') from None
    except yaml.YAMLError as exc:
        raise ValueError(f'config file {path}: not valid YAML ({yaml_files.describe(exc)})') \
            from None
    flat = flatten(data, str(path))
    if named:
        for key in FILE_KEYS + ('anytime.spread_table',):
            value = flat.get(key)
            if isinstance(value, str) and value.endswith('.yaml') and not os.path.isabs(value):
                flat[key] = os.path.join(os.path.dirname(named), value)
    return flat


def load(path=None, overrides=None):
    """Defaults, then the YAML file at `path` (partial; or a NAMED_CONFIGS name), then
    `overrides` (flat dict)."""
    config = default_config()
    if path is not None:
        config.update(read_file(path))
    if overrides:
        config.update(flatten(nest(overrides), 'override'))
    config = absolute_paths(validate(config))
    arena_config.arena_options(config['evaluator.arena'], 'evaluator.arena')   # fail early
    return config


RESOLVED = 'resolved'


def absolute_paths(config):
    """Table and arena keys made concrete: '' becomes servobot_sim's default name (so a run's
    config never picks up a later default), names stay, files are made absolute (against the
    working directory, so that a run resumed from another directory still finds them).
    gait_table_b '' stays: the same table as robot A's. Works on a partial config too."""
    defaults = {'evaluator.gait_table': gait_tables.DEFAULT_GAIT_TABLE,
                'evaluator.arena': arena_config.DEFAULT_ARENA, 'evaluator.gait_table_b': ''}
    names = {'evaluator.gait_table': gait_tables.GAIT_TABLES, 'evaluator.gait_table_b':
             gait_tables.GAIT_TABLES, 'evaluator.arena': arena_config.ARENA_PRESETS}
    for key in FILE_KEYS:
        value = config.get(key)
        if not isinstance(value, str):
            continue
        if value in ('', 'default'):
            config[key] = defaults[key]
        elif value not in names[key]:
            config[key] = os.path.abspath(os.path.expanduser(value))
    spread = config.get('anytime.spread_table')   # '' keeps its meaning: chosen at the start
    if isinstance(spread, str) and spread and spread not in gait_tables.GAIT_TABLES:
        config['anytime.spread_table'] = os.path.abspath(os.path.expanduser(spread))
    return config


def upgrade(config, source='config'):
    """A config written before some keys existed, completed with the values that reproduce
    how it ran (LEGACY); '' as gait table then meant the table now named 'ideal'."""
    config = dict(config)
    if config.get('evaluator.gait_table', '') == '' and 'evaluator.arena' not in config:
        config['evaluator.gait_table'] = LEGACY_DEFAULT_TABLE
    for key, value in LEGACY.items():
        config.setdefault(key, value)
    missing = sorted(set(SCHEMA) - set(config))
    if missing:
        raise ValueError(f'{source}: config is missing keys {", ".join(missing)}')
    return validate(config)


def dump(config, resolved=None):
    """The config as YAML text (nested, keys in schema order), and the `resolved` section
    (the concrete tables and arena a run evaluates on) when given."""
    ordered = {k: config[k] for k in SCHEMA if k in config}
    data = nest(copy.deepcopy(ordered))
    if resolved is not None:
        data[RESOLVED] = copy.deepcopy(resolved)
    return yaml.safe_dump(data, sort_keys=False)


def parse_assignment(text):
    """'ga.mutation_rate=0.01' -> ('ga.mutation_rate', 0.01), typed by the schema."""
    if '=' not in text:
        raise ValueError(f'--set {text!r}: expected KEY=VALUE')
    name, raw = text.split('=', 1)
    name = name.strip()
    if name not in SCHEMA:
        _unknown(name, '--set')
    key = SCHEMA[name]
    if key.kind is str:
        return name, raw
    try:
        value = yaml.safe_load(raw)
    except yaml.YAMLError:
        value = raw
    return name, key.check(name, value)

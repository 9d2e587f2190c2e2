"""The paper's arena as a plain-Python model: two ServoBots push an 18 x 18 box in 250 x 250.

This is the scalar reference of the batch evaluator (batch.py). One step is one gait cycle of
each present robot, both at once. The float helpers in the "Geometry" section are plain
functions of numbers that numba can compile: the batch kernel runs these same functions, so the
two do the same float operations in the same order (only + - * /, comparisons and, for the box
load, sqrt, which IEEE 754 rounds exactly; the gaits' cos/sin are computed once, in GaitTable,
and execution noise draws from precomputed tables with an integer hash). The model choices the
paper leaves open are named options of ArenaConfig, grouped in presets (`classic`: the rules
before the options existed). README.md documents every modelling choice. No numba, no rclpy.
"""
import dataclasses
import datetime
import hashlib
import json
import math
import pathlib
import statistics

import numpy as np
import yaml

from . import genes, yaml_files
from .resources import config_file

ROBOTS = ('a', 'b')
GAITS = genes.TURN_MAX            # gaits in a table; gait 0 (stand still) is implicit
STAGE_APPROACH = 1
STAGE_TEAM = 2
MAX_STEPS_LIMIT = 100000
INF = math.inf
AXIS_NONE = -1                # box_entry: the path does not enter the box

# Gait tables by name: config/<file> of this package. The default is one name, so switching
# every user of the default table (sim node, evolver, renderer) is one line.
GAIT_TABLES = {'ideal': 'gait_table_ideal.yaml', 'servobot': 'gait_table_servobot.yaml'}
DEFAULT_GAIT_TABLE = 'servobot'   # measured on lab robot A, as the paper measured its robot

# Execution noise: each gait cycle's distance and turn are drawn from NOISE_LEVELS equiprobable
# levels of a normal distribution (8 bits of one 32-bit hash each).
NOISE_BITS = 8
NOISE_LEVELS = 1 << NOISE_BITS
NOISE_MASK = NOISE_LEVELS - 1
MASK32 = 0xFFFFFFFF


# --------------------------------------------------------------------------------------------
# Configuration

def _number(value, field):
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, float, np.number)):
        raise ValueError(f'{field} must be a finite number, got {value!r}')
    value = float(value)
    if not math.isfinite(value):
        raise ValueError(f'{field} must be a finite number, got {value!r}')
    return value


def _sequence(value, field, names):
    if isinstance(value, (str, bytes)) or not hasattr(value, '__len__'):
        raise ValueError(f'{field} must be a sequence ({", ".join(names)}), got {value!r}')
    if len(value) != len(names):
        raise ValueError(f'{field} must have {len(names)} values ({", ".join(names)}), '
                         f'got {len(value)}')
    return tuple(_number(v, f'{field}.{n}') for v, n in zip(value, names))


@dataclasses.dataclass(frozen=True)
class _Option:
    """One model option of ArenaConfig: its range (or choices), its off value and meaning."""

    low: float = None
    high: float = None
    high_open: bool = False
    choices: tuple = None
    off: object = None
    meaning: str = ''

    def allowed(self):
        if self.choices is not None:
            return 'one of ' + ', '.join(self.choices)
        return f'{self.low:g}..{self.high:g}' + (' (exclusive)' if self.high_open else '')

    def check(self, name, value):
        if self.choices is not None:
            if not isinstance(value, str) or value not in self.choices:
                raise ValueError(f'{name} = {value!r} is not {self.allowed()}')
            return value
        value = _number(value, name)
        above = value >= self.high if self.high_open else value > self.high
        if value < self.low or above:
            raise ValueError(f'{name} = {value:g} is out of range {self.allowed()}')
        return value


# The model choices the paper leaves open (README.md, "Model options", gives the physics of
# each). Every option has an `off` value; all of them off is the classic model.
OPTIONS = {
    'oblique_threshold': _Option(
        0.0, 90.0, off=90.0, meaning='degrees: a robot walking more than this from the face '
        'normal slides along the face instead of pushing; 90 = every entering walk pushes'),
    'contact_turn': _Option(
        0.0, 90.0, off=0.0, meaning='degrees per gait cycle by which a robot pressing a face '
        'is turned toward its normal; 0 = off'),
    'face_friction': _Option(
        0.0, 10.0, off=0.0, meaning='robot-box friction coefficient: the slip of a robot along '
        'the face it presses is reduced by this times its depth into the face; 0 = free slide'),
    'pusher_pace': _Option(
        choices=('free', 'held'), off='free', meaning="free: a pusher's sideways walk is kept "
        "whatever the box does; held: its whole stride is held to the box's pace"),
    'box_load': _Option(
        0.0, 1.0, high_open=True, off=0.0, meaning="the box's sliding friction as a share of "
        "one robot's stall thrust: the box moves less than the pushers walk; 0 = it follows"),
    'execution_noise': _Option(
        0.0, 10.0, off=0.0, meaning="multiple of the gait table's measured spread "
        '(distance_sd, turn_sd) by which each gait cycle varies; 0 = exact table'),
}
ARENA_PRESETS = {
    # The rules as they were before the options existed (every option off).
    'classic': {name: option.off for name, option in OPTIONS.items()},
    # Our reading of the paper's world (README.md, "The default arena"): point robots (no
    # contact turn), a box that loads its pushers, glancing walks that slide, held strides, a
    # frictionless face, and the paper's deterministic table.
    'paper': {'oblique_threshold': 60.0, 'contact_turn': 0.0, 'face_friction': 0.0,
              'pusher_pace': 'held', 'box_load': 0.5, 'execution_noise': 0.0},
}
DEFAULT_ARENA = 'paper'
_DEFAULT_OPTIONS = ARENA_PRESETS[DEFAULT_ARENA]


@dataclasses.dataclass(frozen=True)
class ArenaConfig:
    """The arena's geometry, the trial length and the model options (the paper's values and
    the DEFAULT_ARENA preset's options by default).

    Start poses are (x, y, heading): units, and radians counter-clockwise from +x.
    Raises ValueError naming the field for a bad value (e.g. 'start_b.y must be a finite number,
    got nan').
    """

    arena_size: float = 250.0
    box_size: float = 18.0
    box_start: tuple = (125.0, 125.0)
    robot_diameter: float = 6.0
    start_a: tuple = (10.0, 5.0, 0.0)
    start_b: tuple = (5.0, 10.0, math.pi / 2)
    max_steps: int = 200
    oblique_threshold: float = _DEFAULT_OPTIONS['oblique_threshold']
    contact_turn: float = _DEFAULT_OPTIONS['contact_turn']
    face_friction: float = _DEFAULT_OPTIONS['face_friction']
    pusher_pace: str = _DEFAULT_OPTIONS['pusher_pace']
    box_load: float = _DEFAULT_OPTIONS['box_load']
    execution_noise: float = _DEFAULT_OPTIONS['execution_noise']

    def __post_init__(self):
        size = _number(self.arena_size, 'arena_size')
        if size <= 0.0:
            raise ValueError(f'arena_size = {size} must be > 0')
        box = _number(self.box_size, 'box_size')
        if not 0.0 < box < size:
            raise ValueError(f'box_size = {box} is out of range: > 0 and < arena_size ({size})')
        diameter = _number(self.robot_diameter, 'robot_diameter')
        if not 0.0 <= diameter <= size:
            raise ValueError(f'robot_diameter = {diameter} is out of range 0..{size}')
        box_start = _sequence(self.box_start, 'box_start', ('x', 'y'))
        for value, axis in zip(box_start, 'xy'):
            if not 0.0 <= value <= size:
                raise ValueError(f'box_start.{axis} = {value} is outside the arena 0..{size}')
        steps = self.max_steps
        if isinstance(steps, (bool, np.bool_)) or not isinstance(steps, (int, np.integer)):
            raise ValueError(f'max_steps must be an integer in 1..{MAX_STEPS_LIMIT}, '
                             f'got {steps!r}')
        if not 1 <= steps <= MAX_STEPS_LIMIT:
            raise ValueError(f'max_steps = {steps} is out of range 1..{MAX_STEPS_LIMIT}')
        half = box / 2.0
        for name in ('start_a', 'start_b'):
            pose = _sequence(getattr(self, name), name, ('x', 'y', 'heading'))
            for value, axis in zip(pose[:2], 'xy'):
                if not 0.0 <= value <= size:
                    raise ValueError(f'{name}.{axis} = {value} is outside the arena 0..{size}')
            if (abs(pose[0] - box_start[0]) < half and abs(pose[1] - box_start[1]) < half):
                raise ValueError(f'{name} = ({pose[0]}, {pose[1]}) lies inside the box at its '
                                 f'start; robots start outside it')
            object.__setattr__(self, name, pose)
        object.__setattr__(self, 'arena_size', size)
        object.__setattr__(self, 'box_size', box)
        object.__setattr__(self, 'robot_diameter', diameter)
        object.__setattr__(self, 'box_start', box_start)
        object.__setattr__(self, 'max_steps', int(steps))
        for name, option in OPTIONS.items():
            object.__setattr__(self, name, option.check(name, getattr(self, name)))

    @classmethod
    def from_dict(cls, data, field='arena'):
        """An ArenaConfig from a mapping of its field names (e.g. a YAML section); `preset`
        names a preset whose options the other keys then override."""
        names = [f.name for f in dataclasses.fields(cls)]
        if not isinstance(data, dict):
            raise ValueError(f'{field} must be a mapping of preset, {", ".join(names)}')
        unknown = sorted(set(data) - set(names) - {'preset'})
        if unknown:
            raise ValueError(f'{field}.{unknown[0]} is not a known key; allowed: '
                             f'{", ".join(sorted(names + ["preset"]))}')
        values = dict(data)
        if 'preset' in values:
            values = {**preset_options(values.pop('preset'), f'{field}.preset'), **values}
        try:
            return cls(**values)
        except ValueError as exc:
            raise ValueError(f'{field}.{exc}') from None

    @property
    def half_box(self):
        return self.box_size / 2.0

    def start(self, robot):
        """Start pose (x, y, heading) of robot 'a' or 'b'."""
        return {'a': self.start_a, 'b': self.start_b}[_robot_name(robot)]

    def options(self):
        """The model options as a mapping {name: value}."""
        return {name: getattr(self, name) for name in OPTIONS}

    @property
    def preset(self):
        """The name of the preset whose options these are, or 'custom'."""
        mine = self.options()
        return next((name for name, values in ARENA_PRESETS.items() if values == mine),
                    'custom')

    @property
    def contact_rules(self):
        """The options as the float tuple that resolve_step reads: (cos^2 of the oblique
        threshold, cos and sin of the contact turn, face friction, pace held (1.0) or free
        (0.0), box load). Trigonometry happens here, once."""
        cos2 = 0.0
        if self.oblique_threshold < 90.0:
            cos2 = math.cos(math.radians(self.oblique_threshold)) ** 2
        turn = math.radians(self.contact_turn)
        return (cos2, math.cos(turn) if turn > 0.0 else 1.0, math.sin(turn),
                float(self.face_friction), 1.0 if self.pusher_pace == 'held' else 0.0,
                float(self.box_load))


def preset_options(name, field='arena'):
    """The option values of preset `name` ('' or 'default': DEFAULT_ARENA)."""
    if name in ('', 'default', None):
        name = DEFAULT_ARENA
    if not isinstance(name, str) or name not in ARENA_PRESETS:
        raise ValueError(f'{field} = {name!r} is not a preset; presets: '
                         f'{", ".join(ARENA_PRESETS)} (or default = {DEFAULT_ARENA})')
    return dict(ARENA_PRESETS[name])


def arena_options(spec, field='arena'):
    """Model options named by `spec`: '' or 'default' (the DEFAULT_ARENA preset), a preset
    name, or the path of an arena YAML file (`preset` and option keys, optional
    `description`). Returns {option: value}, validated; ValueError names the field."""
    if spec is None or spec in ('', 'default') or spec in ARENA_PRESETS:
        return preset_options(spec, field)
    path = pathlib.Path(str(spec)).expanduser()
    if not path.is_file():
        raise ValueError(f'{field} = {spec!r} is neither a preset ({", ".join(ARENA_PRESETS)},'
                         f' default) nor an arena file')
    try:
        data = yaml_files.load(yaml_files.read_bytes(path))
    except OSError as exc:
        raise ValueError(f'{field} = {spec!r}: cannot read: {exc.strerror or exc}') from None
    except yaml.YAMLError as exc:
        raise ValueError(f'{field} = {spec!r}: not valid YAML: '
                         f'{yaml_files.describe(exc)}') from None
    return arena_options_from_dict(data, f'{field} ({path})')


def arena_options_from_dict(data, field='arena'):
    """Options from a mapping: optional `preset` (default: DEFAULT_ARENA), option keys that
    override it, optional `description`."""
    if not isinstance(data, dict):
        raise ValueError(f'{field} must be a mapping of preset and options '
                         f'({", ".join(OPTIONS)})')
    allowed = set(OPTIONS) | {'preset', 'description'}
    unknown = sorted(str(k) for k in set(data) - allowed)
    if unknown:
        raise ValueError(f'{field}.{unknown[0]} is not a known key; allowed: '
                         f'{", ".join(sorted(allowed))}')
    description = data.get('description')
    if description is not None and not isinstance(description, str):
        raise ValueError(f'{field}.description must be a string, got {description!r}')
    options = preset_options(data.get('preset', DEFAULT_ARENA), f'{field}.preset')
    for name in OPTIONS:
        if name in data:
            options[name] = OPTIONS[name].check(f'{field}.{name}', data[name])
    return options


def heading_vector(angle):
    """Unit heading vector of `angle` radians; exact along the axes, so +y is (0.0, 1.0)."""
    c, s = math.cos(angle), math.sin(angle)
    if abs(c) < 1e-12:
        return 0.0, math.copysign(1.0, s)
    if abs(s) < 1e-12:
        return math.copysign(1.0, c), 0.0
    return c, s


def heading_angle(hx, hy):
    """Heading in (-pi, pi] of a heading vector (for display only; the model keeps vectors)."""
    angle = math.atan2(hy, hx)
    return math.pi if angle == -math.pi else angle


def _robot_name(robot):
    if robot in (0, 'a', 'A'):
        return 'a'
    if robot in (1, 'b', 'B'):
        return 'b'
    raise ValueError(f"robot must be 'a' or 'b', got {robot!r}")


# The rules resolve_contact applies when its caller names none: the default arena's.
DEFAULT_CONTACT_RULES = ArenaConfig().contact_rules


# --------------------------------------------------------------------------------------------
# Gait table

ROW_KEYS = ('gait', 'distance', 'turn', 'distance_sd', 'turn_sd', 'cycles')
TABLE_KEYS = ('description', 'calibration', 'gaits')


class GaitTable:
    """Distance (units) and turn (degrees, + = left) of each gait per gait cycle.

    Arrays are indexed by gait 0..31; gait 0 is stand still (0, 0). `cos_half`/`sin_half` are
    the cosine and sine of half of each turn, computed once here so that stepping needs no libm.
    Optionally, as a calibration measures them: `distance_sd` (units) and `turn_sd` (degrees),
    the spread of a gait cycle, which execution noise uses; `cycles`, the gait cycles measured
    per gait; `calibration`, provenance (strings and numbers).
    """

    def __init__(self, distance, turn, source='', distance_sd=None, turn_sd=None, cycles=None,
                 description='', calibration=None):
        self.distance = np.asarray(distance, dtype=np.float64).copy()
        self.turn = np.asarray(turn, dtype=np.float64).copy()
        if self.distance.shape != (GAITS + 1,) or self.turn.shape != (GAITS + 1,):
            raise ValueError(f'gaits must hold {GAITS + 1} entries (stand still and gaits '
                             f'1..{GAITS})')
        if self.distance[0] != 0.0 or self.turn[0] != 0.0:
            raise ValueError('gait 0 is stand still: distance and turn must be 0')
        spreads = []
        for name, values in (('distance_sd', distance_sd), ('turn_sd', turn_sd)):
            values = np.zeros(GAITS + 1) if values is None else \
                np.asarray(values, dtype=np.float64).copy()
            if values.shape != (GAITS + 1,) or values[0] != 0.0:
                raise ValueError(f'{name} must hold {GAITS + 1} entries, 0 for stand still')
            spreads.append(values)
        self.distance_sd, self.turn_sd = spreads
        self.cycles = [None] * (GAITS + 1) if cycles is None else list(cycles)
        if len(self.cycles) != GAITS + 1 or self.cycles[0] is not None:
            raise ValueError(f'cycles must hold {GAITS + 1} entries, None for stand still')
        for gait in range(1, GAITS + 1):
            _check_row(self.distance[gait], self.turn[gait], f'gaits[{gait - 1}]',
                       self.distance_sd[gait], self.turn_sd[gait], self.cycles[gait])
        self.source = str(source)
        self.description = str(description)
        self.calibration = _check_calibration(calibration)
        half = [math.radians(float(t)) / 2.0 for t in self.turn]
        self.cos_half = np.array([math.cos(h) for h in half], dtype=np.float64)
        self.sin_half = np.array([math.sin(h) for h in half], dtype=np.float64)
        for array in (self.distance, self.turn, self.cos_half, self.sin_half,
                      self.distance_sd, self.turn_sd):
            array.flags.writeable = False
        self._levels = {}

    @classmethod
    def from_rows(cls, rows, source='rows', field='gaits', description='', calibration=None):
        """A table from 31 rows for gaits 1..31: (distance, turn) pairs or mappings with keys
        distance, turn and optionally gait (which must then be the row's gait index),
        distance_sd, turn_sd and cycles."""
        if isinstance(rows, (str, bytes, dict)) or not hasattr(rows, '__len__'):
            raise ValueError(f'{field} must be a list of {GAITS} gaits (indices 1..{GAITS}), '
                             f'got {type(rows).__name__}')
        if len(rows) != GAITS:
            raise ValueError(f'{field} must list exactly {GAITS} gaits (indices 1..{GAITS}), '
                             f'got {len(rows)}')
        distance, turn, distance_sd, turn_sd, cycles = [0.0], [0.0], [0.0], [0.0], [None]
        for i, row in enumerate(rows):
            name = f'{field}[{i}]'
            d_sd = t_sd = 0.0
            count = None
            if isinstance(row, dict):
                unknown = sorted(str(k) for k in set(row) - set(ROW_KEYS))
                if unknown:
                    raise ValueError(f'{name}.{unknown[0]} is not a known key; allowed: '
                                     f'{", ".join(ROW_KEYS)}')
                for key in ('distance', 'turn'):
                    if key not in row:
                        raise ValueError(f'{name}.{key} is missing')
                if 'gait' in row and (isinstance(row['gait'], bool) or row['gait'] != i + 1):
                    raise ValueError(f'{name}.gait = {row["gait"]!r}: rows must list gaits '
                                     f'1..{GAITS} in order, expected {i + 1}')
                d, t = row['distance'], row['turn']
                d_sd, t_sd = row.get('distance_sd', 0.0), row.get('turn_sd', 0.0)
                count = row.get('cycles')
            else:
                try:
                    d, t = row
                except (TypeError, ValueError):
                    raise ValueError(f'{name} must be a (distance, turn) pair or a mapping, '
                                     f'got {row!r}') from None
            d, t, d_sd, t_sd, count = _check_row(d, t, name, d_sd, t_sd, count)
            distance.append(d)
            turn.append(t)
            distance_sd.append(d_sd)
            turn_sd.append(t_sd)
            cycles.append(count)
        return cls(distance, turn, source, distance_sd, turn_sd, cycles, description,
                   calibration)

    @classmethod
    def from_dict(cls, data, source='table'):
        """A table from the mapping a gait table file holds (keys description, calibration,
        gaits); ValueError naming the field."""
        if not isinstance(data, dict):
            raise ValueError(f'must be a mapping with keys {", ".join(TABLE_KEYS)} (only '
                             f'gaits is required)')
        unknown = sorted(str(k) for k in set(data) - set(TABLE_KEYS))
        if unknown:
            raise ValueError(f'{unknown[0]} is not a known key; allowed: '
                             f'{", ".join(TABLE_KEYS)}')
        if 'gaits' not in data:
            raise ValueError(f'gaits is missing: list the {GAITS} gaits 1..{GAITS}')
        description = data.get('description', '')
        if description is None:
            description = ''
        if not isinstance(description, str):
            raise ValueError(f'description must be a string, got {description!r}')
        return cls.from_rows(data['gaits'], source=source, description=description,
                             calibration=data.get('calibration'))

    def rows(self):
        """[(distance, turn)] of gaits 1..31."""
        return [(float(d), float(t)) for d, t in zip(self.distance[1:], self.turn[1:])]

    def to_dict(self):
        """The table as the mapping of a gait table file (from_dict reads it back)."""
        gaits = []
        for g in range(1, GAITS + 1):
            row = {'gait': g, 'distance': float(self.distance[g]), 'turn': float(self.turn[g])}
            if self.distance_sd[g] or self.turn_sd[g]:
                row['distance_sd'] = float(self.distance_sd[g])
                row['turn_sd'] = float(self.turn_sd[g])
            if self.cycles[g] is not None:
                row['cycles'] = int(self.cycles[g])
            gaits.append(row)
        out = {'description': self.description}
        if self.calibration:
            out['calibration'] = dict(self.calibration)
        out['gaits'] = gaits
        return out

    @property
    def sha256(self):
        """Hash of the table's content (to_dict, canonical JSON): names one table exactly."""
        text = json.dumps(self.to_dict(), sort_keys=True, separators=(',', ':'))
        return hashlib.sha256(text.encode()).hexdigest()

    @property
    def has_spread(self):
        """True if some gait has a measured spread (distance_sd or turn_sd above 0)."""
        return bool(self.distance_sd.any() or self.turn_sd.any())

    def motion_levels(self, noise=0.0):
        """Per gait (rows 0..31), the quantised motion of one gait cycle under execution noise
        `noise` (a multiple of the table's spread): arrays distance, cos_half, sin_half of
        shape (32, levels). Without noise (or spread) there is one level: the table itself.

        With noise, level i of a gait is its mean plus noise * sd * z_i, where z_i are the
        NOISE_LEVELS equiprobable quantiles of a standard normal (midpoints of equal-probability
        bins, rescaled to variance 1, so they span about +-2.9 sd). Distances are held >= 0,
        turns to -180..180 degrees. Level lookups need no libm at run time.
        """
        noise = float(noise)
        if noise not in self._levels:
            if not noise_on(noise, (self,)):
                arrays = (self.distance[:, None], self.cos_half[:, None],
                          self.sin_half[:, None])
            else:
                z = normal_levels()
                distance = np.maximum(self.distance[:, None]
                                      + noise * self.distance_sd[:, None] * z[None, :], 0.0)
                turn = np.clip(self.turn[:, None] + noise * self.turn_sd[:, None] * z[None, :],
                               -180.0, 180.0)
                half = [[math.radians(float(t)) / 2.0 for t in row] for row in turn]
                arrays = (distance, np.array([[math.cos(h) for h in row] for row in half]),
                          np.array([[math.sin(h) for h in row] for row in half]))
            arrays = tuple(np.ascontiguousarray(a, dtype=np.float64) for a in arrays)
            for a in arrays:
                a.flags.writeable = False
            self._levels[noise] = arrays
        return self._levels[noise]

    def __eq__(self, other):
        return (isinstance(other, GaitTable) and np.array_equal(self.distance, other.distance)
                and np.array_equal(self.turn, other.turn)
                and np.array_equal(self.distance_sd, other.distance_sd)
                and np.array_equal(self.turn_sd, other.turn_sd))

    __hash__ = None

    def __repr__(self):
        return f'GaitTable(source={self.source!r}, straight={self.distance[genes.TURN_STRAIGHT]})'


def normal_levels(levels=NOISE_LEVELS):
    """The equiprobable standard-normal levels execution noise draws from (variance 1)."""
    normal = statistics.NormalDist()
    z = np.array([normal.inv_cdf((i + 0.5) / levels) for i in range(levels)])
    z = (z - z[::-1]) / 2.0              # exactly symmetric, mean 0
    return z / math.sqrt(float(np.mean(z * z)))


def _check_row(distance, turn, field, distance_sd=0.0, turn_sd=0.0, cycles=None):
    distance = _number(distance, f'{field}.distance')
    turn = _number(turn, f'{field}.turn')
    if distance < 0.0:
        raise ValueError(f'{field}.distance = {distance} is out of range: >= 0 units')
    if not -180.0 <= turn <= 180.0:
        raise ValueError(f'{field}.turn = {turn} is out of range -180..180 degrees')
    distance_sd = _number(distance_sd, f'{field}.distance_sd')
    if distance_sd < 0.0:
        raise ValueError(f'{field}.distance_sd = {distance_sd} is out of range: >= 0 units')
    turn_sd = _number(turn_sd, f'{field}.turn_sd')
    if not 0.0 <= turn_sd <= 180.0:
        raise ValueError(f'{field}.turn_sd = {turn_sd} is out of range 0..180 degrees')
    if cycles is not None:
        if (isinstance(cycles, (bool, np.bool_)) or not isinstance(cycles, (int, np.integer))
                or cycles < 1):
            raise ValueError(f'{field}.cycles must be an integer >= 1 (gait cycles measured), '
                             f'got {cycles!r}')
        cycles = int(cycles)
    return distance, turn, distance_sd, turn_sd, cycles


def _check_calibration(calibration):
    if calibration is None:
        return {}
    if not isinstance(calibration, dict):
        raise ValueError(f'calibration must be a mapping of provenance (strings and numbers), '
                         f'got {type(calibration).__name__}')
    out = {}
    for key, value in calibration.items():
        if not isinstance(key, str):
            raise ValueError(f'calibration key {key!r} must be a string')
        if isinstance(value, (datetime.date, datetime.datetime)):
            value = value.isoformat()   # YAML reads an unquoted date as a date
        if isinstance(value, bool) or not isinstance(value, (str, int, float)) or (
                isinstance(value, float) and not math.isfinite(value)):
            raise ValueError(f'calibration.{key} must be a string or a finite number, '
                             f'got {value!r}')
        out[key] = value
    return out


def gait_table_path(spec=None, field='gait_table'):
    """The file of gait table `spec`: '' / None / 'default' (DEFAULT_GAIT_TABLE), a name of
    GAIT_TABLES (config/<file> of this package), or a path. A named table whose file does not
    exist (yet) raises ValueError naming it; a path is returned as given (open() reports it)."""
    if spec is None or str(spec) in ('', 'default'):
        spec = DEFAULT_GAIT_TABLE
    spec = str(spec)
    if spec in GAIT_TABLES:
        try:
            return config_file('servobot_sim', GAIT_TABLES[spec])
        except FileNotFoundError:
            hint = (" (the lab's calibration writes it: ros2 run servobot_bridge calibrate)"
                    if spec == 'servobot' else '')
            raise ValueError(f'{field} = {spec!r}: servobot_sim/config/{GAIT_TABLES[spec]} '
                             f'does not exist yet{hint}') from None
    return pathlib.Path(spec).expanduser()


def load_gait_table(path=None):
    """Load and validate a gait table: a name ('ideal', 'servobot'), a YAML file, or the
    default (None, '' or 'default': DEFAULT_GAIT_TABLE).

    The file is a mapping with `gaits` (31 rows {gait, distance, turn} and optionally
    distance_sd, turn_sd, cycles; gaits 1..31 in order) and optionally `description` and
    `calibration`; anything else is refused. Raises ValueError naming the field (OSError for a
    path that cannot be read).
    """
    path = gait_table_path(path)
    try:
        data = yaml_files.load(yaml_files.read_bytes(path))
    except yaml_files.NotRegularFileError as exc:
        raise ValueError(f'gait table {path}: {exc.strerror}') from None
    except yaml.YAMLError as exc:
        raise ValueError(f'gait table {path}: not valid YAML: '
                         f'{yaml_files.describe(exc)}') from None
    try:
        return GaitTable.from_dict(data, source=str(path))
    except ValueError as exc:
        raise ValueError(f'gait table {path}: {exc}') from None


def model_from_record(resolved, source='resolved'):
    """(ArenaConfig, (table_a, table_b)) of a run's model record (the `resolved` section of an
    evolve run's config.yaml: arena options, both gait tables with content and sha256);
    ValueError naming the field. An option the record lacks (written before the option
    existed) is off."""
    try:
        if not isinstance(resolved, dict) or not {'arena', 'gait_tables'} <= set(resolved):
            raise ValueError('must be a mapping with arena and gait_tables')
        arena = resolved['arena']
        if not isinstance(arena, dict):
            raise ValueError('arena must be a mapping of model options')
        options = {name: option.off for name, option in OPTIONS.items()}
        options.update(arena_options_from_dict({'preset': 'classic', **arena}, 'arena'))
        tables = []
        for robot in ROBOTS:
            entry = resolved['gait_tables'].get(robot) if isinstance(
                resolved['gait_tables'], dict) else None
            if not isinstance(entry, dict) or 'table' not in entry:
                raise ValueError(f'gait_tables.{robot} must hold the table')
            table = GaitTable.from_dict(entry['table'], source=entry.get('source', ''))
            if entry.get('sha256') and entry['sha256'] != table.sha256:
                raise ValueError(f'gait_tables.{robot}: its content does not match its sha256 '
                                 '(edited after the run started?)')
            tables.append(table)
        return ArenaConfig(**options), tuple(tables)
    except ValueError as exc:
        raise ValueError(f'{source}: {exc}') from None


def robot_tables(table=None):
    """(table_a, table_b) from None (the default table for both), one GaitTable or name (the
    same for both), or a pair / {'a': ..., 'b': ...} of them."""
    if isinstance(table, dict):
        unknown = sorted(set(table) - set(ROBOTS))
        if unknown:
            raise ValueError(f'table: robot {unknown[0]!r} is not a or b')
        table = (table.get('a'), table.get('b'))
    if isinstance(table, (tuple, list)):
        if len(table) != 2:
            raise ValueError(f'table must be one GaitTable or one per robot (a, b), got '
                             f'{len(table)}')
        a, b = (load_gait_table(t) if t is None or isinstance(t, (str, pathlib.Path)) else t
                for t in table)
    else:
        a = load_gait_table(table) if table is None or isinstance(table, (str, pathlib.Path)) \
            else table
        b = a
    for name, t in zip(ROBOTS, (a, b)):
        if not isinstance(t, GaitTable):
            raise ValueError(f'table of robot {name} must be a GaitTable, got '
                             f'{type(t).__name__}')
    return a, b


def noise_on(noise, tables):
    """True if execution noise `noise` draws anything from these tables (a spread to scale)."""
    return float(noise) > 0.0 and any(t.has_spread for t in tables)


def motion_arrays(tables, noise):
    """The kernel's motion tables of both robots: distance, cos_half, sin_half, each of shape
    (2, 32, levels), and the level mask (0 without noise)."""
    levels = [t.motion_levels(noise) for t in tables]
    width = max(lv[0].shape[1] for lv in levels)
    out = []
    for part in range(3):
        stack = np.empty((2, GAITS + 1, width), np.float64)
        for r, lv in enumerate(levels):
            stack[r] = np.broadcast_to(lv[part], (GAITS + 1, width))
        out.append(stack)
    return out[0], out[1], out[2], width - 1



# --------------------------------------------------------------------------------------------
# Geometry: plain float functions, compiled unchanged by numba in batch.py.

def move(distance, cos_half, sin_half, hx, hy):
    """One gait cycle from heading (hx, hy): turn half, walk `distance`, turn the other half.

    Returns the displacement (dx, dy) and the new heading vector.
    """
    ux = hx * cos_half - hy * sin_half
    uy = hx * sin_half + hy * cos_half
    return (distance * ux, distance * uy,
            ux * cos_half - uy * sin_half, ux * sin_half + uy * cos_half)


def robots_collide(xa, ya, xa1, ya1, xb, yb, xb1, yb1, min_d2):
    """True if the step from (xa, ya), (xb, yb) to (xa1, ya1), (xb1, yb1) leaves the two centres
    closer than the diameter (min_d2 = d^2).

    A pair that already overlaps (only if it started or was placed so) may still move apart:
    the step is refused only if it also brings the centres closer.
    """
    ex = xa1 - xb1
    ey = ya1 - yb1
    new2 = ex * ex + ey * ey
    if new2 >= min_d2:
        return False
    ox = xa - xb
    oy = ya - yb
    return new2 < ox * ox + oy * oy


def box_entry(x0, y0, dx, dy, lo_x, hi_x, lo_y, hi_y):
    """Where the straight path (x0, y0) -> (x0 + dx, y0 + dy) enters the box's interior.

    Returns (axis, sign, force): axis 0 (an x face) or 1 (a y face), AXIS_NONE if the path
    does not enter; sign +1/-1 is the push direction along that axis (the face's inward
    normal); force is how far the path's end lies past the face along the normal (the robot's
    would-be full force F). Starting on a face and moving inward enters; moving along a face or
    grazing a corner does not. At a corner entered exactly diagonally, the x face wins.
    """
    if dx == 0.0 and dy == 0.0:
        return AXIS_NONE, 0, 0.0
    x1 = x0 + dx
    y1 = y0 + dy
    if dx >= 0.0:
        x_min, x_max = x0, x1
    else:
        x_min, x_max = x1, x0
    if dy >= 0.0:
        y_min, y_max = y0, y1
    else:
        y_min, y_max = y1, y0
    if x_max <= lo_x or x_min >= hi_x or y_max <= lo_y or y_min >= hi_y:
        return AXIS_NONE, 0, 0.0
    if dx > 0.0:
        tx_in = (lo_x - x0) / dx
        tx_out = (hi_x - x0) / dx
    elif dx < 0.0:
        tx_in = (hi_x - x0) / dx
        tx_out = (lo_x - x0) / dx
    else:
        tx_in = -INF
        tx_out = INF
    if dy > 0.0:
        ty_in = (lo_y - y0) / dy
        ty_out = (hi_y - y0) / dy
    elif dy < 0.0:
        ty_in = (hi_y - y0) / dy
        ty_out = (lo_y - y0) / dy
    else:
        ty_in = -INF
        ty_out = INF
    t_in = tx_in if tx_in >= ty_in else ty_in
    t_out = tx_out if tx_out <= ty_out else ty_out
    if t_in >= t_out or t_out <= 0.0 or t_in >= 1.0:
        return AXIS_NONE, 0, 0.0
    if tx_in >= ty_in:
        if dx > 0.0:
            return 0, 1, x1 - lo_x
        return 0, -1, hi_x - x1
    if dy > 0.0:
        return 1, 1, y1 - lo_y
    return 1, -1, hi_y - y1


def push_box(axis_a, sign_a, force_a, scale_a, axis_b, sign_b, force_b, scale_b, load):
    """The box's move (mx, my) from this step's pushes; scale = 2^-E of a lone pusher; load =
    the box's sliding friction as a share of one robot's stall thrust (box_load).

    Both pushing: a joint push at full force; on the same face the larger push moves the box,
    on different faces the pushes add. One pushing alone: its force times 2^-E. With a load,
    each pusher is a linear force-speed actuator (stall thrust at rest, none at its free walk
    F) against the box's Coulomb friction: a lone push moves the box F (1 - load) 2^-E; two on
    one face share the friction, (2 - load) Fa Fb / (Fa + Fb) while both keep up with it;
    on perpendicular faces each axis gets F (1 - load F / |(Fa, Fb)|), the friction taken along
    the unloaded direction of the move; on opposite faces the net push times (1 - load).
    """
    mx = 0.0
    my = 0.0
    if axis_a != AXIS_NONE and axis_b != AXIS_NONE:
        if axis_a == axis_b and sign_a == sign_b:
            m = force_a if force_a >= force_b else force_b
            if load > 0.0:
                low = force_b if force_a >= force_b else force_a
                m = m * (1.0 - load)
                if m < low:
                    # the slower pusher keeps up with the box: both share its friction
                    m = (2.0 - load) * force_a * force_b / (force_a + force_b)
            m = sign_a * m
            if axis_a == 0:
                mx = m
            else:
                my = m
            return mx, my
        if load > 0.0 and axis_a != axis_b:
            norm = math.sqrt(force_a * force_a + force_b * force_b)
            force_a = force_a * (1.0 - load * force_a / norm)
            force_b = force_b * (1.0 - load * force_b / norm)
        if axis_a == 0:
            mx = sign_a * force_a
        else:
            my = sign_a * force_a
        if axis_b == 0:
            mx = mx + sign_b * force_b
        else:
            my = my + sign_b * force_b
        if load > 0.0 and axis_a == axis_b:
            mx = mx * (1.0 - load)
            my = my * (1.0 - load)
        return mx, my
    if axis_a != AXIS_NONE:
        m = force_a * scale_a
        if load > 0.0:
            m = m * (1.0 - load)
        m = sign_a * m
        if axis_a == 0:
            mx = m
        else:
            my = m
    elif axis_b != AXIS_NONE:
        m = force_b * scale_b
        if load > 0.0:
            m = m * (1.0 - load)
        m = sign_b * m
        if axis_b == 0:
            mx = m
        else:
            my = m
    return mx, my


def place_pusher(x, y, axis, sign, lo_x, hi_x, lo_y, hi_y):
    """Final position of a robot that pushed, from its walked end (x, y) and the moved box.

    It keeps its slid (tangential) coordinate and stops on the pushed face, or short of it if
    the box moved away faster than it walked (a joint push on one face): a robot is never
    carried further than it walked.
    """
    if axis == 0:
        if sign > 0:
            return (lo_x if x > lo_x else x), y
        return (hi_x if x < hi_x else x), y
    if sign > 0:
        return x, (lo_y if y > lo_y else y)
    return x, (hi_y if y < hi_y else y)


def put_back(x, y, lo_x, hi_x, lo_y, hi_y):
    """A robot left strictly inside the moved box goes to its nearest face: (x, y, moved).

    Ties go to the first of left, right, bottom, top.
    """
    if not (lo_x < x and x < hi_x and lo_y < y and y < hi_y):
        return x, y, False
    best = x - lo_x
    face = 0
    if hi_x - x < best:
        best = hi_x - x
        face = 1
    if y - lo_y < best:
        best = y - lo_y
        face = 2
    if hi_y - y < best:
        face = 3
    if face == 0:
        return lo_x, y, True
    if face == 1:
        return hi_x, y, True
    if face == 2:
        return x, lo_y, True
    return x, hi_y, True


def contact_slide(x0, y0, dx, dy, x1, y1, axis, sign, force, pushing, mx, my, friction, held):
    """Where along the face a robot in contact with it ends, from its start (x0, y0), walk
    (dx, dy), its place (x1, y1) on the moved face, its depth `force` past the face and the
    box's move (mx, my).

    The last force / dn of the walk (dn: its normal part) is in contact with the face. With
    `held` (pusher_pace held), a pusher's stride in contact is held to its normal progress: its
    sideways walk shrinks as its forward walk does. With `friction` mu, the robot's slip along
    the face relative to the box is reduced by mu * force (Coulomb: the friction impulse is at
    most mu times the normal one), so a small slip sticks and the robot moves with the face.
    Returns (x1, y1) with the tangential coordinate replaced.
    """
    if axis == 0:
        n0, n1, t0, dn, dt, mt = x0, x1, y0, sign * dx, dy, my
    else:
        n0, n1, t0, dn, dt, mt = y0, y1, x0, sign * dy, dx, mx
    walked = dt * force / dn              # the sideways walk while in contact
    if held > 0.0 and pushing:
        progress = sign * (n1 - n0) - (dn - force)   # normal progress past the entry point
        if progress < force:
            walked = dt * (progress if progress > 0.0 else 0.0) / dn
    if friction > 0.0:
        slip = walked - mt
        limit = friction * force
        if slip > limit:
            slip = slip - limit
        elif slip < -limit:
            slip = slip + limit
        else:
            slip = 0.0
        walked = mt + slip
    t1 = t0 + (dt - dt * force / dn) + walked
    if axis == 0:
        return x1, t1
    return t1, y1


def turn_to_face(hx, hy, axis, sign, cos_turn, sin_turn):
    """Heading of a robot pressing a face, turned toward the face's inward normal by the
    contact turn (cos_turn, sin_turn), or onto the normal when it is closer than that."""
    nx = 0.0
    ny = 0.0
    if axis == 0:
        nx = 1.0 * sign
    else:
        ny = 1.0 * sign
    if hx * nx + hy * ny >= cos_turn:
        return nx, ny
    if hx * ny - hy * nx >= 0.0:       # the normal lies counter-clockwise of the heading
        return hx * cos_turn - hy * sin_turn, hx * sin_turn + hy * cos_turn
    return hx * cos_turn + hy * sin_turn, hy * cos_turn - hx * sin_turn


def _oblique(dx, dy, axis, cos2):
    """True if the walk (dx, dy) into a face of `axis` is more than the oblique threshold
    (cos2 = its cos^2, 0 = off) from the face's normal: the robot then slides instead."""
    if cos2 <= 0.0:
        return False
    dn = dx if axis == 0 else dy
    return dn * dn < cos2 * (dx * dx + dy * dy)


def resolve_step(xa, ya, dxa, dya, hxa, hya, scale_a, present_a,
                 xb, yb, dxb, dyb, hxb, hyb, scale_b, present_b, box_x, box_y, h, min_d2,
                 rules):
    """One step of both robots against the box and each other, from their start positions,
    displacements, headings after the gait cycle and 2^-E; rules = ArenaConfig.contact_rules.

    The step is first resolved as if the robots could not touch each other: box entries (the
    box as it was at the start; a walk more oblique than the threshold slides instead of
    pushing), the push (with the box load), robots in contact placed on the moved faces (their
    slide along the face by the pace and friction rules), robots left inside the box put back,
    the contact turn. The robot-robot rule then judges the final positions (a pusher's walked
    end lies inside the box): if refused, both translations are cancelled, so nobody enters the
    box and it stays. An absent robot neither moves nor blocks.
    Returns (box_x, box_y, xa, ya, hxa, hya, pushed_a, touched_a, xb, ..., touched_b); touched:
    in contact without pushing (slid along a face, or put back by the box).
    """
    cos2, cos_turn, sin_turn, friction, held, load = rules
    lo_x = box_x - h
    hi_x = box_x + h
    lo_y = box_y - h
    hi_y = box_y + h
    axis_a, sign_a, force_a = AXIS_NONE, 0, 0.0
    axis_b, sign_b, force_b = AXIS_NONE, 0, 0.0
    if present_a:
        axis_a, sign_a, force_a = box_entry(xa, ya, dxa, dya, lo_x, hi_x, lo_y, hi_y)
    if present_b:
        axis_b, sign_b, force_b = box_entry(xb, yb, dxb, dyb, lo_x, hi_x, lo_y, hi_y)
    push_a = axis_a != AXIS_NONE and not _oblique(dxa, dya, axis_a, cos2)
    push_b = axis_b != AXIS_NONE and not _oblique(dxb, dyb, axis_b, cos2)
    xa1 = xa + dxa
    ya1 = ya + dya
    xb1 = xb + dxb
    yb1 = yb + dyb
    hxa1 = hxa
    hya1 = hya
    hxb1 = hxb
    hyb1 = hyb
    box_x1 = box_x
    box_y1 = box_y
    moved_a = False
    moved_b = False
    # Only a contact can move the box or place a robot.
    if axis_a != AXIS_NONE or axis_b != AXIS_NONE:
        mx, my = push_box(axis_a if push_a else AXIS_NONE, sign_a, force_a, scale_a,
                          axis_b if push_b else AXIS_NONE, sign_b, force_b, scale_b, load)
        box_x1 = box_x + mx
        box_y1 = box_y + my
        lo_x = box_x1 - h
        hi_x = box_x1 + h
        lo_y = box_y1 - h
        hi_y = box_y1 + h
        slide = held > 0.0 or friction > 0.0
        if present_a:
            if axis_a != AXIS_NONE:
                xa1, ya1 = place_pusher(xa1, ya1, axis_a, sign_a, lo_x, hi_x, lo_y, hi_y)
                if slide:
                    xa1, ya1 = contact_slide(xa, ya, dxa, dya, xa1, ya1, axis_a, sign_a,
                                             force_a, push_a, mx, my, friction, held)
                if sin_turn > 0.0:
                    hxa1, hya1 = turn_to_face(hxa, hya, axis_a, sign_a, cos_turn, sin_turn)
            xa1, ya1, moved_a = put_back(xa1, ya1, lo_x, hi_x, lo_y, hi_y)
        if present_b:
            if axis_b != AXIS_NONE:
                xb1, yb1 = place_pusher(xb1, yb1, axis_b, sign_b, lo_x, hi_x, lo_y, hi_y)
                if slide:
                    xb1, yb1 = contact_slide(xb, yb, dxb, dyb, xb1, yb1, axis_b, sign_b,
                                             force_b, push_b, mx, my, friction, held)
                if sin_turn > 0.0:
                    hxb1, hyb1 = turn_to_face(hxb, hyb, axis_b, sign_b, cos_turn, sin_turn)
            xb1, yb1, moved_b = put_back(xb1, yb1, lo_x, hi_x, lo_y, hi_y)
    if present_a and present_b and robots_collide(xa, ya, xa1, ya1, xb, yb, xb1, yb1, min_d2):
        return (box_x, box_y, xa, ya, hxa, hya, False, False,
                xb, yb, hxb, hyb, False, False)
    touched_a = moved_a or (axis_a != AXIS_NONE and not push_a)
    touched_b = moved_b or (axis_b != AXIS_NONE and not push_b)
    return (box_x1, box_y1, xa1, ya1, hxa1, hya1, push_a, touched_a,
            xb1, yb1, hxb1, hyb1, push_b, touched_b)


def resolve_contact(xa, ya, dxa, dya, scale_a, present_a, xb, yb, dxb, dyb, scale_b, present_b,
                    box_x, box_y, h, min_d2, rules=None):
    """resolve_step for callers that move robots by displacements and keep headings
    themselves (the virtual lab, once per pulse): every rule but the contact turn, which needs
    the heading. rules: ArenaConfig.contact_rules (default: the DEFAULT_ARENA preset's).
    Returns (box_x, box_y, xa, ya, pushed_a, moved_a, xb, yb, pushed_b, moved_b); moved: in
    contact without pushing (put back by the box, or slid along a face).
    """
    rules = DEFAULT_CONTACT_RULES if rules is None else rules
    rules = (rules[0], 1.0, 0.0, rules[3], rules[4], rules[5])
    r = resolve_step(xa, ya, dxa, dya, 1.0, 0.0, scale_a, present_a,
                     xb, yb, dxb, dyb, 1.0, 0.0, scale_b, present_b, box_x, box_y, h, min_d2,
                     rules)
    return r[0], r[1], r[2], r[3], r[6], r[7], r[8], r[9], r[12], r[13]


def outside(x, y, size):
    """True if (x, y) has left the arena [0, size]^2."""
    return x < 0.0 or x > size or y < 0.0 or y > size


def trial_fitness(box_x, box_y, stage, scorer, size, start_x, start_y):
    """Fitness of the box's final centre, held to the arena in each axis.

    Stage 1 (scorer 0 = robot A alone): the box's y if it moved in +y, else 0; robot B
    (scorer 1) likewise with x. Stage 2: (x - x0)(y - y0) if the box moved toward the target
    corner in both axes, else 0.
    """
    cx = 0.0 if box_x < 0.0 else (size if box_x > size else box_x)
    cy = 0.0 if box_y < 0.0 else (size if box_y > size else box_y)
    if stage == STAGE_APPROACH:
        if scorer == 0:
            return cy if cy > start_y else 0.0
        return cx if cx > start_x else 0.0
    if cx > start_x and cy > start_y:
        return (cx - start_x) * (cy - start_y)
    return 0.0


# --------------------------------------------------------------------------------------------
# Execution noise: a counter-based generator of integer operations only, compiled by numba too.

def _mul32(x, c):
    """x * c mod 2^32 for 0 <= x, c < 2^32, in pieces below 2^50, so that numba's int64 and
    Python's ints give the same bits."""
    return (x * (c & 0xFFFF) + (((x * (c >> 16)) & 0xFFFF) << 16)) & MASK32


def mix32(x):
    """A 32-bit integer hash of the low 32 bits of x (Wellons' lowbias32)."""
    x = x & MASK32
    x = x ^ (x >> 16)
    x = _mul32(x, 0x7FEB352D)
    x = x ^ (x >> 15)
    x = _mul32(x, 0x846CA68B)
    return x ^ (x >> 16)


def noise_stream(seed, stream, generation, trial):
    """The two 32-bit keys of one trial's execution noise, from (seed, stream, generation,
    trial), each below 2^32, hashed in two independent chains (a 64-bit key)."""
    k1 = mix32(mix32(mix32(mix32(seed) ^ stream) ^ generation) ^ trial)
    k2 = mix32(mix32(mix32(mix32(seed ^ 0x9E3779B9) ^ stream ^ 0x85EBCA6B)
                     ^ generation ^ 0xC2B2AE35) ^ trial ^ 0x27D4EB2F)
    return k1, k2


def noise_draw(k1, k2, counter):
    """Counter-based draw: 32 random bits for draw `counter` of the trial keyed (k1, k2). The
    model draws once per robot and step (counter = 2 * step + robot): the low NOISE_BITS pick
    the distance level, the next NOISE_BITS the turn level."""
    return mix32(k1 ^ mix32(k2 ^ counter))


def check_noise_key(key, field='noise_key'):
    """(seed, stream, generation, trial) as Python ints, each in 0..2^32 - 1."""
    if isinstance(key, (str, bytes)) or not hasattr(key, '__len__') or len(key) != 4:
        raise ValueError(f'{field} must be (seed, stream, generation, trial), got {key!r}')
    out = []
    for value, name in zip(key, ('seed', 'stream', 'generation', 'trial')):
        if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, np.integer)) \
                or not 0 <= value <= MASK32:
            raise ValueError(f'{field}.{name} must be an integer in 0..{MASK32}, got {value!r}')
        out.append(int(value))
    return tuple(out)


# Functions numba compiles for the kernel; batch.py keys its compiled cache on their source.
KERNEL_HELPERS = (move, robots_collide, box_entry, push_box, place_pusher, contact_slide,
                  turn_to_face, _oblique, put_back, resolve_step, outside, trial_fitness,
                  _mul32, mix32, noise_stream, noise_draw)


# --------------------------------------------------------------------------------------------
# The reference model

class Robot:
    """One robot's state in a trial. Heading is kept as a unit vector (hx, hy)."""

    def __init__(self, name, present, pose, controller=None):
        self.name = name
        self.index = ROBOTS.index(name)   # 0 = a, 1 = b: its noise draws and motion tables
        self.present = bool(present)
        self.controller = controller
        self.reset(pose)

    def reset(self, pose):
        self.x, self.y = float(pose[0]), float(pose[1])
        self.hx, self.hy = heading_vector(pose[2])
        self.endurance = 0       # E: unaided pushes since the last joint push
        self.gait = genes.TURN_STAND_STILL  # gait of the last step
        self.box_contact = False  # touched the box in the last step (pushed, slid, moved)
        self.pushing = False     # pushed the box in the last step
        self.pushes = 0          # steps in which it pushed, this trial
        if self.controller is not None:
            self.controller.reset()

    @property
    def heading(self):
        return heading_angle(self.hx, self.hy)

    @property
    def cycle(self):
        return self.controller.cycle if self.controller is not None else genes.APPROACH

    def snapshot(self):
        c = self.controller
        return RobotSnapshot(
            name=self.name, present=self.present, x=self.x, y=self.y, heading=self.heading,
            endurance=self.endurance, cycle=self.cycle, gene=c.gene if c else 0,
            repetition=c.repetition if c else 0, gait=self.gait,
            box_contact=self.box_contact, pushing=self.pushing)


@dataclasses.dataclass(frozen=True)
class RobotSnapshot:
    """A robot after a step. gene/repetition: where its controller's program stands (the gene
    the next gait cycle comes from, and how many cycles of it already ran); gait: last gait."""

    name: str
    present: bool
    x: float
    y: float
    heading: float
    endurance: int
    cycle: int
    gene: int
    repetition: int
    gait: int
    box_contact: bool
    pushing: bool


@dataclasses.dataclass(frozen=True)
class ArenaSnapshot:
    """The arena after `step` steps (0 = the start)."""

    step: int
    stage: int
    finished: bool
    fitness: float
    box_x: float
    box_y: float
    robots: dict

    @property
    def a(self):
        return self.robots['a']

    @property
    def b(self):
        return self.robots['b']


class ArenaModel:
    """The arena with robots 'a' and 'b' and the box; `step()` advances one gait cycle.

    A robot with genes runs a genes.CycleController; a present robot without genes walks the
    gait it is given in `step(gaits={'a': turn})` (stand still if none). Stage 1 runs one robot
    alone (the other is absent: it does not exist in the trial); by default the one with genes.
    Stage 2 runs both.

    table: one GaitTable (or name) for both robots, or one per robot (a pair, or {'a', 'b'});
    None: the default table. noise_key: (seed, stream, generation, trial), the key of this
    trial's execution noise (used when config.execution_noise > 0 and a table has a spread).
    """

    def __init__(self, config=None, table=None, genes_a=None, genes_b=None, stage=STAGE_TEAM,
                 present=None, noise_key=None):
        self.config = ArenaConfig() if config is None else config
        if not isinstance(self.config, ArenaConfig):
            raise ValueError(f'config must be an ArenaConfig, got {type(config).__name__}')
        self.tables = robot_tables(table)
        self.table = self.tables[0]
        distance, cos_half, sin_half, mask = motion_arrays(self.tables,
                                                           self.config.execution_noise)
        self.noisy = mask > 0
        self._motion = [(distance[r].tolist(), cos_half[r].tolist(), sin_half[r].tolist())
                        for r in range(len(ROBOTS))]
        self._rules = self.config.contact_rules
        self.noise_key = check_noise_key((0, 0, 0, 0) if noise_key is None else noise_key)
        if stage not in (STAGE_APPROACH, STAGE_TEAM):
            raise ValueError(f'stage = {stage!r} is out of range: 1 (robot alone) or 2 (team)')
        self.stage = int(stage)
        given = {'a': genes_a, 'b': genes_b}
        if present is None:
            if self.stage == STAGE_TEAM:
                present = ROBOTS
            else:
                present = tuple(r for r in ROBOTS if given[r] is not None)
        present = tuple(_robot_name(r) for r in present)
        need = 2 if self.stage == STAGE_TEAM else 1
        if len(set(present)) != need:
            raise ValueError(
                'present: stage 2 runs both robots' if need == 2 else
                'present: stage 1 runs exactly one robot alone (give genes for one robot, or '
                'name it with present=)')
        self.robots = {}
        for name in ROBOTS:
            controller = None
            if given[name] is not None:
                if name not in present:
                    raise ValueError(f'genes_{name}: robot {name} is absent in this trial')
                checked = genes.validate_genes(given[name], f'genes_{name}')
                controller = genes.CycleController(checked)
            self.robots[name] = Robot(name, name in present, self.config.start(name),
                                      controller)
        self.reset()

    @property
    def a(self):
        return self.robots['a']

    @property
    def b(self):
        return self.robots['b']

    def reset(self):
        """Back to the start poses; controllers restart at their approach cycle (and the noise
        draws at the trial's first)."""
        self._keys = noise_stream(*self.noise_key)
        for name, robot in self.robots.items():
            robot.reset(self.config.start(name))
        self.box_x, self.box_y = self.config.box_start
        self.steps = 0
        self.joint_pushes = 0  # steps in which both robots pushed
        self.finished = False

    def place_robot(self, robot, x, y, heading):
        """Put a robot at (x, y) facing `heading` radians (not strictly inside the box)."""
        name = _robot_name(robot)
        x, y, heading = _sequence((x, y, heading), f'robot {name} pose', ('x', 'y', 'heading'))
        h = self.config.half_box
        if abs(x - self.box_x) < h and abs(y - self.box_y) < h:
            raise ValueError(f'robot {name} pose ({x}, {y}) lies inside the box')
        r = self.robots[name]
        r.x, r.y = x, y
        r.hx, r.hy = heading_vector(heading)

    def place_box(self, x, y):
        """Put the box's centre at (x, y) (no robot may end up strictly inside it)."""
        x, y = _sequence((x, y), 'box', ('x', 'y'))
        h = self.config.half_box
        for r in self.robots.values():
            if r.present and abs(r.x - x) < h and abs(r.y - y) < h:
                raise ValueError(f'box at ({x}, {y}) would cover robot {r.name}')
        self.box_x, self.box_y = x, y

    def step(self, gaits=None):
        """Advance one gait cycle of every present robot and return the new ArenaSnapshot.

        gaits: {robot: gait index 0..31} for present robots without genes (GaitCommand mode).
        """
        self.advance(gaits)
        return self.snapshot()

    def advance(self, gaits=None):
        """step() without building the snapshot (for loops that only need the end)."""
        if self.finished:
            raise RuntimeError('the trial has finished; reset() to run another')
        commands = self._commands(gaits)
        cfg = self.config
        active = [r for r in self.robots.values() if r.present]
        moves = {r.name: (0.0, 0.0, r.hx, r.hy) for r in self.robots.values()}
        for r in active:
            g = r.controller.next_gait() if r.controller is not None else commands.get(r.name, 0)
            r.gait = g
            level_d = level_t = 0
            if self.noisy:
                bits = noise_draw(self._keys[0], self._keys[1], 2 * self.steps + r.index)
                level_d, level_t = bits & NOISE_MASK, (bits >> NOISE_BITS) & NOISE_MASK
            distance, cos_half, sin_half = self._motion[r.index]
            moves[r.name] = move(distance[g][level_d], cos_half[g][level_t],
                                 sin_half[g][level_t], r.hx, r.hy)
        a, b = self.a, self.b
        (self.box_x, self.box_y, xa, ya, hxa, hya, pushed_a, touched_a,
         xb, yb, hxb, hyb, pushed_b, touched_b) = resolve_step(
            a.x, a.y, *moves['a'], math.ldexp(1.0, -a.endurance), a.present,
            b.x, b.y, *moves['b'], math.ldexp(1.0, -b.endurance), b.present,
            self.box_x, self.box_y, cfg.half_box, cfg.robot_diameter * cfg.robot_diameter,
            self._rules)
        joint = pushed_a and pushed_b
        if joint:
            self.joint_pushes += 1
        for r, x, y, hx, hy, pushing, touched in (
                (a, xa, ya, hxa, hya, pushed_a, touched_a),
                (b, xb, yb, hxb, hyb, pushed_b, touched_b)):
            if not r.present:
                continue
            r.x, r.y, r.hx, r.hy = x, y, hx, hy
            r.pushing = pushing
            r.box_contact = pushing or touched
            if pushing:
                r.pushes += 1
            if joint:
                r.endurance = 0
            elif pushing:
                r.endurance += 1
            if r.box_contact and r.controller is not None:
                r.controller.touch_box()
        self.steps += 1
        size = cfg.arena_size
        left = outside(self.box_x, self.box_y, size) or any(
            outside(r.x, r.y, size) for r in active)
        self.finished = left or self.steps >= cfg.max_steps

    def _commands(self, gaits):
        if not gaits:
            return {}
        commands = {}
        for robot, gait in dict(gaits).items():
            name = _robot_name(robot)
            r = self.robots[name]
            if not r.present:
                raise ValueError(f'gaits[{name}]: robot {name} is absent in this trial')
            if r.controller is not None:
                raise ValueError(f'gaits[{name}]: robot {name} runs its genes; gait commands '
                                 f'drive only a robot without genes')
            commands[name] = genes.check_turn(gait, f'gaits[{name}]')
        return commands

    def fitness(self):
        """Fitness of the box's position now (final once finished)."""
        cfg = self.config
        scorer = 0 if self.a.present else 1
        return trial_fitness(self.box_x, self.box_y, self.stage, scorer, cfg.arena_size,
                             cfg.box_start[0], cfg.box_start[1])

    def snapshot(self):
        return ArenaSnapshot(step=self.steps, stage=self.stage, finished=self.finished,
                             fitness=self.fitness(), box_x=self.box_x, box_y=self.box_y,
                             robots={n: r.snapshot() for n, r in self.robots.items()})


# --------------------------------------------------------------------------------------------
# Whole trials

@dataclasses.dataclass(frozen=True)
class RobotPath:
    """One robot over a trial; row 0 is the start, row i the state after step i."""

    present: bool
    x: np.ndarray
    y: np.ndarray
    heading: np.ndarray
    gait: np.ndarray
    cycle: np.ndarray
    endurance: np.ndarray
    box_contact: np.ndarray
    pushing: np.ndarray


@dataclasses.dataclass(frozen=True)
class Trajectory:
    """Per-step record of a trial (steps + 1 rows), for plots and animations."""

    box_x: np.ndarray
    box_y: np.ndarray
    robots: dict
    snapshots: tuple

    @classmethod
    def from_snapshots(cls, snapshots):
        snapshots = tuple(snapshots)
        robots = {}
        for name in ROBOTS:
            rs = [s.robots[name] for s in snapshots]
            robots[name] = RobotPath(
                present=rs[0].present,
                x=np.array([r.x for r in rs]), y=np.array([r.y for r in rs]),
                heading=np.array([r.heading for r in rs]),
                gait=np.array([r.gait for r in rs], dtype=np.uint8),
                cycle=np.array([r.cycle for r in rs], dtype=np.uint8),
                endurance=np.array([r.endurance for r in rs], dtype=np.int64),
                box_contact=np.array([r.box_contact for r in rs], dtype=bool),
                pushing=np.array([r.pushing for r in rs], dtype=bool))
        return cls(box_x=np.array([s.box_x for s in snapshots]),
                   box_y=np.array([s.box_y for s in snapshots]), robots=robots,
                   snapshots=snapshots)

    @property
    def steps(self):
        return len(self.snapshots) - 1


@dataclasses.dataclass(frozen=True)
class TrialResult:
    fitness: float
    steps: int
    stage: int
    final: ArenaSnapshot
    trajectory: Trajectory = None


def run_trial(genes_a, genes_b, stage=STAGE_TEAM, config=None, table=None, record=False,
              noise_key=None):
    """Run one trial to its end with the scalar reference model.

    Stage 2 needs both chromosomes; stage 1 exactly one (that robot runs alone). table and
    noise_key as ArenaModel's.
    """
    if stage == STAGE_TEAM and (genes_a is None or genes_b is None):
        raise ValueError('stage 2 needs both genes_a and genes_b')
    model = ArenaModel(config, table, genes_a, genes_b, stage, noise_key=noise_key)
    snapshots = [model.snapshot()] if record else None
    while not model.finished:
        model.advance()
        if record:
            snapshots.append(model.snapshot())
    final = model.snapshot()
    return TrialResult(fitness=final.fitness, steps=model.steps, stage=model.stage,
                       final=final,
                       trajectory=Trajectory.from_snapshots(snapshots) if record else None)

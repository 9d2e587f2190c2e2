"""The arena's configuration: its geometry, the trial length and the model options that the
paper leaves open (named options of ArenaConfig, grouped in presets; `classic` is the rules
before the options existed). doc/model.md gives the physics of each option. No numba, no rclpy.
"""
import dataclasses
import math
import pathlib

import numpy as np
import yaml

from . import yaml_files

ROBOTS = ('a', 'b')
STAGE_APPROACH = 1
STAGE_TEAM = 2
MAX_STEPS_LIMIT = 100000


def check_number(value, field):
    """`value` as a finite float; ValueError naming `field` otherwise."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, float, np.number)):
        raise ValueError(f'{field} must be a finite number, got {value!r}')
    value = float(value)
    if not math.isfinite(value):
        raise ValueError(f'{field} must be a finite number, got {value!r}')
    return value


def check_sequence(value, field, names):
    """A tuple of finite floats, one per name; ValueError naming the field otherwise."""
    if isinstance(value, (str, bytes)) or not hasattr(value, '__len__'):
        raise ValueError(f'{field} must be a sequence ({", ".join(names)}), got {value!r}')
    if len(value) != len(names):
        raise ValueError(f'{field} must have {len(names)} values ({", ".join(names)}), '
                         f'got {len(value)}')
    return tuple(check_number(v, f'{field}.{n}') for v, n in zip(value, names))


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
        value = check_number(value, name)
        above = value >= self.high if self.high_open else value > self.high
        if value < self.low or above:
            raise ValueError(f'{name} = {value:g} is out of range {self.allowed()}')
        return value


# The model choices the paper leaves open (doc/model.md, "Model options", gives the physics of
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
    # Our reading of the paper's world (doc/model.md, "The default arena"): point robots (no
    # contact turn), a box that loads its pushers, glancing walks that slide, held strides, a
    # frictionless face, and the paper's deterministic table.
    'paper': {'oblique_threshold': 60.0, 'contact_turn': 0.0, 'face_friction': 0.0,
              'pusher_pace': 'held', 'box_load': 0.5, 'execution_noise': 0.0},
}
DEFAULT_ARENA = 'paper'
_DEFAULT_OPTIONS = ARENA_PRESETS[DEFAULT_ARENA]


# The bumper's reach (units) past a face of the box: the regain layouts' contact in the model
# (kernel_helpers.bumper_closed); the lab's shipped bumper_reach, which a test holds equal.
BUMPER_REACH = 0.5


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
        size = check_number(self.arena_size, 'arena_size')
        if size <= 0.0:
            raise ValueError(f'arena_size = {size} must be > 0')
        box = check_number(self.box_size, 'box_size')
        if not 0.0 < box < size:
            raise ValueError(f'box_size = {box} is out of range: > 0 and < arena_size ({size})')
        diameter = check_number(self.robot_diameter, 'robot_diameter')
        if not 0.0 <= diameter <= size:
            raise ValueError(f'robot_diameter = {diameter} is out of range 0..{size}')
        box_start = check_sequence(self.box_start, 'box_start', ('x', 'y'))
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
            pose = check_sequence(getattr(self, name), name, ('x', 'y', 'heading'))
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
        return {'a': self.start_a, 'b': self.start_b}[robot_name(robot)]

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


def robot_name(robot):
    if robot in (0, 'a', 'A'):
        return 'a'
    if robot in (1, 'b', 'B'):
        return 'b'
    raise ValueError(f"robot must be 'a' or 'b', got {robot!r}")


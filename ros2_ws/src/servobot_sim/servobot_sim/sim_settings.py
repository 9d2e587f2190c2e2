"""The sim node's parameters: their defaults, descriptions and ranges, and their validation into
one Settings (no rclpy; sim_node turns PARAMETERS into ParameterDescriptors).

build_settings checks every value and raises ValueError naming the parameter and its allowed
range, at start-up (exit 2) and for a change at runtime (refused with that reason) alike.
"""
import dataclasses
import math

from servobot_sim import arena_config, gait_tables
from servobot_sim.sim_clock import CYCLE_SECONDS

RATE_MIN, RATE_MAX = 0.01, 1000.0
COMMAND_TIMEOUT_MAX = 3600.0

_DEFAULT = arena_config.ArenaConfig()
DEFAULTS = {
    'rate': 1.0,
    'command_timeout': 25.0,
    'gait_table': '',
    'gait_table_b': '',
    'arena': '',
    'stage': 2,
    'solo_robot': 'a',
    'arena_size': _DEFAULT.arena_size,
    'box_size': _DEFAULT.box_size,
    'box_start': list(_DEFAULT.box_start),
    'robot_diameter': _DEFAULT.robot_diameter,
    'robot_a_start': [_DEFAULT.start_a[0], _DEFAULT.start_a[1],
                      math.degrees(_DEFAULT.start_a[2])],
    'robot_b_start': [_DEFAULT.start_b[0], _DEFAULT.start_b[1],
                      math.degrees(_DEFAULT.start_b[2])],
    'max_steps': _DEFAULT.max_steps,
    'team_topic': 'team',
}


@dataclasses.dataclass(frozen=True)
class Parameter:
    """What a parameter's ParameterDescriptor says: an integer range if its default is an int,
    a floating-point range otherwise (low and high None: no range)."""

    description: str
    low: float = None
    high: float = None
    read_only: bool = False


PARAMETERS = {
    'rate': Parameter('Speed as a multiple of real time (1 = one gait cycle per '
                      f'{CYCLE_SECONDS:.3f} s)', RATE_MIN, RATE_MAX),
    'command_timeout': Parameter('Seconds (wall clock) after a GaitCommand arrives when its '
                                 'robot stands even if repetitions remain; 0 = no timeout',
                                 0.0, COMMAND_TIMEOUT_MAX),
    'gait_table': Parameter("Robot A's (and B's) gait table: a name (ideal, servobot, "
                            'servobot_full) or a YAML file (31 gaits); empty = the default '
                            'table'),
    'gait_table_b': Parameter("Robot B's gait table: a name or a YAML file; empty = the same as "
                              'gait_table'),
    'arena': Parameter('Model options of the arena: a preset (classic, paper) or an arena YAML '
                       'file; empty = the default arena'),
    'stage': Parameter('Gait-command trials: 2 = both robots present, team fitness; 1 = '
                       'solo_robot alone, stage-1 fitness (teams carry their own)',
                       arena_config.STAGE_APPROACH, arena_config.STAGE_TEAM),
    'solo_robot': Parameter("Gait-command trials in stage 1: the robot present, 'a' or 'b'"),
    'arena_size': Parameter('Side of the square arena, units (~1 cm)', 1.0, 100000.0),
    'box_size': Parameter('Side of the square box, units', 0.001, 100000.0),
    'box_start': Parameter('Box centre at the start [x, y], units'),
    'robot_diameter': Parameter('Robot diameter (robot-robot contact), units', 0.0, 100000.0),
    'robot_a_start': Parameter('Robot A start pose [x, y, heading_deg] (heading '
                               'counter-clockwise from +x)'),
    'robot_b_start': Parameter('Robot B start pose [x, y, heading_deg]'),
    'max_steps': Parameter('Steps (gait cycles) after which a trial ends',
                           1, arena_config.MAX_STEPS_LIMIT),
    'team_topic': Parameter('Topic of servobot_msgs/Team to run (transient local), e.g. the '
                            "evolver's best_team", read_only=True),
}


@dataclasses.dataclass(frozen=True)
class Settings:
    """Everything the parameters decide, validated as a whole."""

    rate: float
    command_timeout: float
    stage: int
    solo_robot: str
    config: arena_config.ArenaConfig
    table: gait_tables.GaitTable
    gait_table: str
    table_b: gait_tables.GaitTable = None
    gait_table_b: str = ''

    @property
    def tables(self):
        """(robot A's, robot B's) gait table."""
        return (self.table, self.table if self.table_b is None else self.table_b)


def _finite_list(values, name, labels):
    values = list(values)
    if len(values) != len(labels):
        raise ValueError(f'{name} must be [{", ".join(labels)}], got {len(values)} values')
    for value, label in zip(values, labels):
        if not math.isfinite(value):
            raise ValueError(f'{name}.{label} = {value} must be a finite number')
    return values


_CONFIG_FIELDS = (('start_a', 'robot_a_start'), ('start_b', 'robot_b_start'))


def build_settings(values: dict, table_cache=None) -> Settings:
    """Settings from parameter values; ValueError naming the parameter and the allowed range.

    table_cache: (gait_table, table, gait_table_b, table_b) of the current Settings, so that a
    change of another parameter does not read the gait table files again.
    """
    rate = float(values['rate'])
    if not (math.isfinite(rate) and RATE_MIN <= rate <= RATE_MAX):
        raise ValueError(f'rate = {rate} is out of range {RATE_MIN}..{RATE_MAX} '
                         f'(a multiple of real time, > 0)')
    timeout = float(values['command_timeout'])
    if not (math.isfinite(timeout) and 0.0 <= timeout <= COMMAND_TIMEOUT_MAX):
        raise ValueError(f'command_timeout = {timeout} is out of range 0..3600 seconds')
    stage = int(values['stage'])
    if stage not in (arena_config.STAGE_APPROACH, arena_config.STAGE_TEAM):
        raise ValueError(f'stage = {stage} is out of range 1..2')
    solo = str(values['solo_robot'])
    if solo not in arena_config.ROBOTS:
        raise ValueError(f"solo_robot = {solo!r} must be 'a' or 'b'")
    starts = {}
    for field, name in _CONFIG_FIELDS:
        x, y, heading = _finite_list(values[name], name, ('x', 'y', 'heading_deg'))
        starts[field] = (x, y, math.radians(heading))
    box_start = _finite_list(values['box_start'], 'box_start', ('x', 'y'))
    try:
        starts.update(arena_config.arena_options(str(values['arena']), 'arena'))
        config = arena_config.ArenaConfig(arena_size=float(values['arena_size']),
                                          box_size=float(values['box_size']),
                                          box_start=tuple(box_start),
                                          robot_diameter=float(values['robot_diameter']),
                                          max_steps=int(values['max_steps']), **starts)
    except ValueError as error:
        message = str(error)
        for field, name in _CONFIG_FIELDS:
            message = message.replace(field, name)
        raise ValueError(message) from None
    tables = []
    for name, cache in (('gait_table', table_cache and table_cache[:2]),
                        ('gait_table_b', table_cache and table_cache[2:])):
        path = str(values[name])
        if name == 'gait_table_b' and not path:     # the same table as robot A's
            tables.append((path, tables[0][1]))
            continue
        if cache and cache[0] == path:
            tables.append((path, cache[1]))
            continue
        try:
            tables.append((path, gait_tables.load_gait_table(
                gait_tables.gait_table_path(path, name))))
        except OSError as error:
            raise ValueError(f'{name} = {path!r}: cannot read: '
                             f'{error.strerror or error}') from None
        except ValueError as error:
            message = str(error)
            raise ValueError(message if message.startswith(name) else
                             f'{name}: {message}') from None
    (path, table), (path_b, table_b) = tables
    return Settings(rate, timeout, stage, solo, config, table, path, table_b, path_b)


def settings_cache(settings: Settings):
    """The table_cache argument of build_settings for the current `settings`."""
    return (settings.gait_table, settings.table, settings.gait_table_b, settings.table_b)

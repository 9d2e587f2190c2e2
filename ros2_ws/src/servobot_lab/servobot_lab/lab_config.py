"""The lab's world, pinned in config/lab_arena.yaml: its arena (size, box, robot diameter, start
poses, trial length, contact rules) and its bumper reach, as a LabConfig. The lab's own copy:
servobot_sim's default arena is a model of the world and may change, the world does not. No
rclpy, no numba.
"""
import dataclasses
import functools
import math
import pathlib

import numpy as np

from servobot_sim import arena_config, yaml_files
from servobot_sim.resources import config_file


def check_finite(value, field):
    """`value` as a float; ValueError naming `field` unless it is a finite number (not a bool)."""
    if isinstance(value, bool) or not isinstance(value, (int, float, np.number)) \
            or not math.isfinite(float(value)):
        raise ValueError(f'{field} must be a finite number, got {value!r}')
    return float(value)


CONFIG_FILE = 'lab_arena.yaml'
_ARENA_KEYS = ('arena_size', 'box_size', 'box_start', 'robot_diameter', 'start_a', 'start_b',
               'max_steps', 'oblique_threshold', 'face_friction', 'pusher_pace', 'box_load')


def load_lab_config(path=None):
    """The lab's world from config/lab_arena.yaml (or `path`): its arena, contact rules and
    bumper reach, every key required; ValueError naming the key."""
    if path is None:
        path = config_file('servobot_lab', CONFIG_FILE)
    path = pathlib.Path(path)
    data = yaml_files.load_file(path)
    if not isinstance(data, dict) or set(data) != {'arena', 'bumper_reach'}:
        raise ValueError(f'{path.name}: must hold exactly arena and bumper_reach')
    arena = data['arena']
    if not isinstance(arena, dict) or set(arena) != set(_ARENA_KEYS):
        missing = sorted(set(_ARENA_KEYS) - set(arena or ())) if isinstance(arena, dict) else []
        extra = sorted(set(arena) - set(_ARENA_KEYS)) if isinstance(arena, dict) else []
        raise ValueError(f'{path.name}: arena must hold exactly {", ".join(_ARENA_KEYS)}'
                         + (f' (missing {", ".join(missing)})' if missing else '')
                         + (f' (unknown {", ".join(map(str, extra))})' if extra else ''))
    values = dict(arena, contact_turn=0.0, execution_noise=0.0)
    for name in ('start_a', 'start_b'):
        pose = arena_config.check_sequence(values[name], f'arena.{name}', ('x', 'y', 'heading'))
        values[name] = (pose[0], pose[1], math.radians(pose[2]))
    try:
        config = arena_config.ArenaConfig.from_dict(values, 'arena')
        return LabConfig(arena=config, bumper_reach=data['bumper_reach'])
    except ValueError as exc:
        raise ValueError(f'{path.name}: {exc}') from None


@functools.lru_cache(maxsize=1)
def _shipped():
    return load_lab_config()


def _shipped_arena():
    return _shipped().arena


def _shipped_reach():
    return _shipped().bumper_reach


@dataclasses.dataclass(frozen=True)
class LabConfig:
    """The lab's world: its arena (an ArenaConfig: size, box, robot diameter, start poses,
    trial length, contact rules) and its bumper reach (units: a lever switch closes a few mm
    early). By default config/lab_arena.yaml's, never the simulator's default arena."""

    arena: arena_config.ArenaConfig = dataclasses.field(default_factory=_shipped_arena)
    bumper_reach: float = dataclasses.field(default_factory=_shipped_reach)

    def __post_init__(self):
        if not isinstance(self.arena, arena_config.ArenaConfig):
            raise ValueError(f'arena must be an ArenaConfig, got {type(self.arena).__name__}')
        reach = check_finite(self.bumper_reach, 'bumper_reach')
        if not 0.0 <= reach <= 5.0:
            raise ValueError(f'bumper_reach = {reach:g} is out of range 0..5 units')
        object.__setattr__(self, 'bumper_reach', reach)

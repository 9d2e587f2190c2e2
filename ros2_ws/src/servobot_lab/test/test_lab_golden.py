"""The golden lab: today's servobot_lab reproduces, bit for bit, the world the lab had before it
had a package of its own (commit 93b9d2b, the lab in servobot_bridge).

The virtual lab stands in for the two real robots: every result on them is measured in it, so
its world must not change, by a move of code or by a change elsewhere (servobot_sim's default
arena, a gait's frames, the Stamp's pulse period). data/make_lab_golden.py holds the scenarios:
gait sequences (straight, the sharpest turns both ways, stand still, a change of gait), a pulse
trace with missed windows, a lone push and a joint push (endurance counts, the box's path), the
bumper closing, two robots that meet, two Stamps' paired pulses on the serial path, lab.run_team
trials (from the start poses, at the box, stage 1, a random team: rows, gaits, contact,
endurance, cycle, joint pushes, fitness), LabRobots' trials, the tracker, the arena and the
pulse periods; for the shipped robots (deviation seeds 1 and 2), seeds 3/4, 7/8 and 22/23, other
slip-noise seeds and the nominal robot. data/lab_golden.json is what the code at 93b9d2b
recorded of them:

    cd /work/base && tools/with_env.sh python \\
        /work/main/ros2_ws/src/servobot_lab/test/data/make_lab_golden.py --code base

Equality is exact (==, not approx): the lab is deterministic (its deviations and foot slips are
seeded, its physics one numba kernel and plain float arithmetic) and JSON keeps each float's
repr, which round-trips. A failure here means the world changed: find what changed it; rewrite
the file (`--code current`) only as a decision to change the world.
"""
import dataclasses
import importlib.util
import json
import math
import pathlib

import pytest
import yaml

from servobot_lab import lab as lab_core
from servobot_lab import lab_config
from servobot_sim import arena_config

DATA = pathlib.Path(__file__).resolve().parent / 'data'
CONFIG = pathlib.Path(__file__).resolve().parent.parent / 'config'
# the generator is a script beside its data, not a module on the path: load it from its file
_spec = importlib.util.spec_from_file_location('make_lab_golden', DATA / 'make_lab_golden.py')
generator = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(generator)
GOLDEN = json.loads(generator.GOLDEN.read_text(encoding='utf-8'))
CODE = generator.current_code()

# The lab's world at 93b9d2b: LabConfig() was servobot_sim's ArenaConfig() (the 'paper' preset
# of DEFAULT_ARENA) with a bumper reach of 0.5 units, written out here.
WORLD = {'arena_size': 250.0, 'box_size': 18.0, 'box_start': (125.0, 125.0),
         'robot_diameter': 6.0, 'start_a': (10.0, 5.0, 0.0), 'start_b': (5.0, 10.0, math.pi / 2),
         'max_steps': 200, 'oblique_threshold': 60.0, 'contact_turn': 0.0, 'face_friction': 0.0,
         'pusher_pace': 'held', 'box_load': 0.5, 'execution_noise': 0.0}
BUMPER_REACH = 0.5


def first_difference(actual, expected, where=''):
    """Where two JSON values first differ, and how (None: equal)."""
    if isinstance(expected, dict) and isinstance(actual, dict):
        if set(actual) != set(expected):
            return f'{where}: keys {sorted(actual)} != {sorted(expected)}'
        for key in expected:
            found = first_difference(actual[key], expected[key], f'{where}.{key}')
            if found:
                return found
        return None
    if isinstance(expected, list) and isinstance(actual, list):
        if len(actual) != len(expected):
            return f'{where}: {len(actual)} items != {len(expected)}'
        for i, (a, e) in enumerate(zip(actual, expected)):
            found = first_difference(a, e, f'{where}[{i}]')
            if found:
                return found
        return None
    return None if actual == expected else f'{where}: {actual!r} != {expected!r} (golden)'


def test_the_golden_file_holds_every_scenario():
    assert sorted(GOLDEN) == sorted(generator.scenarios())


@pytest.mark.parametrize('name', sorted(generator.scenarios()))
def test_the_lab_reproduces_its_world_exactly(name):
    actual = generator.record(CODE, name)
    assert actual == GOLDEN[name], first_difference(actual, GOLDEN[name], name)


def test_the_labs_arena_file_is_the_world_the_lab_had():
    cfg = lab_config.LabConfig()
    assert {f.name: getattr(cfg.arena, f.name) for f in dataclasses.fields(cfg.arena)} == WORLD
    assert cfg.bumper_reach == BUMPER_REACH
    assert lab_config.load_lab_config() == cfg
    assert lab_core.Lab().config == cfg
    # the file itself, as its reader sees it (start headings in degrees)
    data = yaml.safe_load((CONFIG / lab_config.CONFIG_FILE).read_text(encoding='utf-8'))
    world = dict(WORLD, start_b=[5.0, 10.0, 90.0], box_start=[125.0, 125.0],
                 start_a=[10.0, 5.0, 0.0])
    del world['contact_turn'], world['execution_noise']   # no meaning in the lab: not in it
    assert data == {'arena': world, 'bumper_reach': BUMPER_REACH}


@pytest.fixture()
def other_default_arena(monkeypatch):
    """servobot_sim's ArenaConfig() made another world (the 'classic' rules, a box elsewhere,
    shorter trials), with the lab's cached world dropped before and after."""
    fields = [f.name for f in dataclasses.fields(arena_config.ArenaConfig)]
    other = dict(zip(fields, arena_config.ArenaConfig.__init__.__defaults__))
    other.update(arena_config.ARENA_PRESETS['classic'], box_start=(100.0, 140.0),
                 max_steps=50, arena_size=300.0)
    monkeypatch.setattr(arena_config.ArenaConfig.__init__, '__defaults__',
                        tuple(other[name] for name in fields))
    monkeypatch.setattr(arena_config, 'DEFAULT_ARENA', 'classic')
    lab_config._shipped.cache_clear()
    yield other
    lab_config._shipped.cache_clear()


def test_the_simulators_default_arena_does_not_reach_the_lab(other_default_arena):
    assert arena_config.ArenaConfig().box_start == (100.0, 140.0)   # the simulator's changed
    cfg = lab_config.LabConfig()
    assert {f.name: getattr(cfg.arena, f.name) for f in dataclasses.fields(cfg.arena)} == WORLD
    assert cfg.bumper_reach == BUMPER_REACH
    for name in ('shipped/lone_push', 'shipped/team_at_the_box', 'config'):
        actual = generator.record(CODE, name)
        assert actual == GOLDEN[name], first_difference(actual, GOLDEN[name], name)

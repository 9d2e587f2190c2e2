"""The sim node's parameters (servobot_sim.sim_settings) beyond what test_sim_node.py checks:
the ranges the descriptors advertise are the ones build_settings holds, and the gait tables.
Plain pytest, no ROS."""
import dataclasses
import math

import pytest

from servobot_sim import arena_config, gait_tables
from servobot_sim.sim_settings import DEFAULTS, PARAMETERS, build_settings, settings_cache


def test_every_parameter_has_a_description_and_a_default():
    assert list(PARAMETERS) == list(DEFAULTS)
    assert all(spec.description for spec in PARAMETERS.values())
    assert [n for n, spec in PARAMETERS.items() if spec.read_only] == ['team_topic']


@pytest.mark.parametrize('name,outside', [
    ('rate', (0.009, 1000.5)),
    ('command_timeout', (-0.1, 3600.5)),
    ('stage', (0, 3)),
    ('max_steps', (0, arena_config.MAX_STEPS_LIMIT + 1)),
])
def test_the_advertised_range_is_the_range_held(name, outside):
    spec = PARAMETERS[name]
    for value in (spec.low, spec.high):
        build_settings({**DEFAULTS, name: type(DEFAULTS[name])(value)})
    for value in outside:
        with pytest.raises(ValueError, match=name):
            build_settings({**DEFAULTS, name: value})


def test_robot_b_shares_robot_a_table_unless_given_its_own():
    same = build_settings({**DEFAULTS, 'gait_table': 'ideal'})
    assert same.tables[0] is same.tables[1] and same.table_b is same.table
    own = build_settings({**DEFAULTS, 'gait_table': 'ideal', 'gait_table_b': 'servobot'})
    assert own.tables == (gait_tables.load_gait_table('ideal'),
                          gait_tables.load_gait_table('servobot'))


def test_a_change_of_another_parameter_keeps_the_tables_read():
    current = build_settings({**DEFAULTS, 'gait_table': 'ideal', 'gait_table_b': 'servobot'})
    marked = dataclasses.replace(current, table=object(), table_b=object())   # not re-read
    changed = build_settings({**DEFAULTS, 'gait_table': 'ideal', 'gait_table_b': 'servobot',
                              'rate': 4.0}, settings_cache(marked))
    assert changed.rate == 4.0
    assert changed.table is marked.table and changed.table_b is marked.table_b
    reread = build_settings({**DEFAULTS, 'gait_table': '', 'gait_table_b': 'servobot'},
                            settings_cache(marked))
    assert reread.table == gait_tables.load_gait_table() and reread.table_b is marked.table_b


@pytest.mark.parametrize('value,words', [
    ({'box_start': [1.0, 2.0, 3.0]}, 'box_start must be [x, y], got 3 values'),
    ({'arena': 'nope'}, 'arena'),
    ({'gait_table_b': '/no/such/table.yaml'}, "gait_table_b = '/no/such/table.yaml'"),
])
def test_more_bad_values_name_their_parameter(value, words):
    with pytest.raises(ValueError) as info:
        build_settings({**DEFAULTS, **value})
    assert words in str(info.value)


def test_the_arena_preset_and_the_start_poses():
    settings = build_settings({**DEFAULTS, 'arena': 'classic', 'robot_a_start': [20.0, 5.0, 90.0],
                               'stage': 1, 'solo_robot': 'b'})
    assert settings.config == arena_config.ArenaConfig(
        start_a=(20.0, 5.0, math.radians(90.0)),
        **arena_config.preset_options('classic'))
    assert (settings.stage, settings.solo_robot) == (1, 'b')

"""Shared fixtures of servobot_sim's model and kernel tests (plain pytest, no ROS).

`table` and `config` are the ideal table and the classic arena, named, not the defaults: the
model tests' numbers (5 units per straight gait cycle, F / 2^E, 15625 in the corner) are theirs.
"""
import numpy as np
import pytest

from servobot_sim import arena_config, batch, gait_tables, genes


@pytest.fixture(scope='session')
def table():
    return gait_tables.load_gait_table('ideal')


@pytest.fixture(scope='session')
def config():
    return arena_config.ArenaConfig(**arena_config.preset_options('classic'))


def table_with_spread(table, distance_sd, turn_sd, turn_bias=0.0):
    """`table` with a spread on every gait (as a calibration writes it), its turns shifted by
    turn_bias degrees (a robot that drifts)."""
    rows = [{'gait': g, 'distance': float(table.distance[g]),
             'turn': float(table.turn[g]) + turn_bias, 'distance_sd': distance_sd,
             'turn_sd': turn_sd, 'cycles': 5} for g in range(1, genes.TURN_MAX + 1)]
    return gait_tables.GaitTable.from_rows(rows, source='test spread',
                                           calibration={'robot': 'test', 'repetitions': 5})


@pytest.fixture(scope='session')
def spread_tables(table):
    """Per-robot tables with a measured spread: A as the ideal table, B drifting 0.15 degrees
    left per cycle and spreading more."""
    return (table_with_spread(table, 0.25, 1.5), table_with_spread(table, 0.3, 2.0, 0.15))


@pytest.fixture(scope='session')
def evaluator(config, table):
    ev = batch.BatchEvaluator(config, table)
    ev.warmup()
    return ev


@pytest.fixture
def rng():
    return np.random.default_rng(20240611)

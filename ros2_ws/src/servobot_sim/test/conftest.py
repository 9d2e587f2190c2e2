"""Shared fixtures of servobot_sim's model and kernel tests (plain pytest, no ROS)."""
import numpy as np
import pytest

from servobot_sim import batch, genes, model


@pytest.fixture(scope='session')
def table():
    return model.load_gait_table()


@pytest.fixture(scope='session')
def config():
    return model.ArenaConfig()


@pytest.fixture(scope='session')
def evaluator(config, table):
    ev = batch.BatchEvaluator(config, table)
    ev.warmup()
    return ev


def chromosome(approach, push=()):
    """A (2, 9, 2) chromosome from lists of (turn, repetitions); missing genes are (0, 0)."""
    cycles = []
    for cycle in (approach, push):
        cycle = list(cycle) + [(0, 0)] * (genes.GENES_PER_CYCLE - len(cycle))
        cycles.append(cycle)
    return genes.genes_from_cycles(*cycles)


@pytest.fixture
def make_chromosome():
    return chromosome


@pytest.fixture
def rng():
    return np.random.default_rng(20240611)

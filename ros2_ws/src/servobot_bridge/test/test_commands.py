"""The Commander: gait commands, chromosomes run by the CGA controller, box contact, the lease."""
import math

import numpy as np
import pytest

from servobot_bridge.commands import Commander, check_command_timeout
from servobot_bridge.frames import load_gait_table
from servobot_sim import genes


@pytest.fixture(scope='module')
def table():
    return load_gait_table()


def chromosome(approach, push=((16, 1),)):
    pad = [(0, 0)] * genes.GENES_PER_CYCLE
    return genes.genes_from_cycles((list(approach) + pad)[:9], (list(push) + pad)[:9])


def take(commander, n, now=0.0):
    return [commander.next_frame(now) for _ in range(n)]


def test_idle_sends_stand_still(table):
    frames = take(Commander(table), 60)
    assert {f.servos for f in frames} == {table.stand_still}
    assert {f.gait for f in frames} == {0}
    assert [f.pulse for f in frames[:30]] == list(range(29)) + [0]


def test_gait_command_runs_its_cycles_then_stands_still(table):
    commander = Commander(table)
    commander.run_gait(20, 2, 0.0)
    frames = take(commander, 29 * 3)
    assert [f.servos for f in frames[:58]] == list(table.cycle(20)) * 2
    assert [f.gait for f in frames[:58]] == [20] * 58
    assert [f.pulse for f in frames[:58]] == list(range(29)) * 2
    assert {f.servos for f in frames[58:]} == {table.stand_still}
    commander.run_gait(5, 31, 0.0)
    take(commander, 3)
    commander.run_gait(5, 0, 0.0)   # repetitions 0 cancels
    assert commander.next_frame(0.0).servos == table.stand_still


@pytest.mark.parametrize('turn, repetitions, field', [
    (40, 1, 'gait_command.turn'), (16, 32, 'gait_command.repetitions'),
    (math.nan, 1, 'gait_command.turn'), (16, math.nan, 'gait_command.repetitions'),
    (-1, 1, 'gait_command.turn')])
def test_bad_gait_command_is_rejected_and_changes_nothing(table, turn, repetitions, field):
    commander = Commander(table)
    commander.run_gait(16, 3, 0.0)
    first = commander.next_frame(0.0)
    with pytest.raises(ValueError, match=field):
        commander.run_gait(turn, repetitions, 0.0)
    assert commander.next_frame(0.0).servos == table.cycle(16)[1]
    assert first.servos == table.cycle(16)[0]


def expected_frames(table, genome, cycles, contact_after=None):
    controller = genes.CycleController(genome)
    out = []
    for k in range(cycles):
        if contact_after is not None and k == contact_after:
            controller.touch_box()
        out.extend(table.cycle(controller.next_gait()))
    return out


def test_chromosome_runs_as_the_cga_controller(table):
    genome = chromosome([(16, 1), (20, 2), (7, 0), (5, 1), (31, 1), (1, 1)])  # (7, 0) is skipped
    commander = Commander(table, command_timeout=60)
    assert commander.run_chromosome(genome, 0.0)
    frames = take(commander, 29 * 8)
    assert [f.servos for f in frames] == expected_frames(table, genome, 8)
    assert [f.gait for f in frames[::29]] == [16, 20, 20, 5, 31, 1, 16, 20]
    assert not commander.run_chromosome(genome, 1.0), 'the same chromosome only renews'
    assert commander.next_frame(1.0).servos == expected_frames(table, genome, 9)[29 * 8]


def test_box_contact_switches_to_push_cycle_after_the_gait_cycle(table):
    genome = chromosome([(16, 5)], push=[(31, 2), (1, 2)])
    commander = Commander(table, command_timeout=60)
    commander.run_chromosome(genome, 0.0)
    frames = take(commander, 29 + 10)
    commander.box_contact(True, 0.0)     # mid cycle: the cycle finishes first
    frames += take(commander, 19 + 29 * 4)
    assert [f.gait for f in frames[::29]] == [16, 16, 31, 31, 1, 1]
    assert [f.servos for f in frames] == expected_frames(table, genome, 6, contact_after=2)
    assert commander.status()['cycle'] == 'push'


def test_chromosome_lease_times_out_to_stand_still(table):
    commander = Commander(table, command_timeout=1.0)
    commander.run_chromosome(chromosome([(16, 31)]), 0.0)
    assert commander.next_frame(0.5).servos == table.cycle(16)[0]
    commander.box_contact(False, 0.9)   # renews until 1.9
    assert commander.next_frame(1.8).gait == 16
    frame = commander.next_frame(2.0)
    assert frame.servos == table.stand_still and frame.gait == 0
    assert 'command timeout' in commander.last_stop_reason
    assert commander.status()['mode'] == 'idle'
    commander.box_contact(True, 2.1)    # no controller: nothing to renew or switch
    assert commander.next_frame(2.2).servos == table.stand_still


def test_bad_chromosomes(table):
    commander = Commander(table)
    bad = np.full(genes.GENOME_SHAPE, 1, dtype=np.int64)
    bad[1, 3, 0] = 40
    with pytest.raises(ValueError, match=r'\[push\]\[3\].turn = 40 is out of range 0..31'):
        commander.run_chromosome(bad, 0.0)
    with pytest.raises(ValueError, match='shape'):
        commander.run_chromosome(np.ones((2, 100, 2)), 0.0)
    assert commander.status()['mode'] == 'idle'


@pytest.mark.parametrize('value', [math.nan, math.inf, -1.0, 0.0, 0.05, 4000, 'x', True])
def test_command_timeout_is_validated(table, value):
    with pytest.raises(ValueError, match='command_timeout'):
        check_command_timeout(value)
    with pytest.raises(ValueError, match='command_timeout'):
        Commander(table, command_timeout=value)
    commander = Commander(table, command_timeout=2.0)
    with pytest.raises(ValueError):
        commander.set_command_timeout(value)
    assert commander.command_timeout == 2.0

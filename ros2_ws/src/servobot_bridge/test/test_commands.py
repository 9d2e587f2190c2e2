"""The Commander: gait commands, arming and runs, the schedule and its re-alignment, the bumper."""
import math

import numpy as np
import pytest

from servobot_bridge.commands import (
    ALIGN_TOLERANCE_PULSES,
    Commander,
    Debounce,
    check_command_timeout,
)
from servobot_bridge.frames import PULSES_PER_CYCLE, load_gait_table
from servobot_sim import gait_command, genes
from servobot_testing.genes import chromosome, regain_chromosome

P = 0.025
SHORT = ((16, 1),)   # a push cycle of one straight gait cycle


@pytest.fixture(scope='module')
def table():
    return load_gait_table()


def take(commander, n, t0=0.0, skip=()):
    """n frames, one per pulse slot from t0; slots in `skip` are lost (a resend, a stall)."""
    out = []
    k = 0
    while len(out) < n:
        if k not in skip:
            out.append(commander.next_frame(t0 + k * P))
        k += 1
    return out


class Driver:
    """The link's side for a run: one next_frame per pulse slot, on a clock that keeps going."""

    def __init__(self, commander, t0=0.0):
        self.commander, self.t0, self.k = commander, t0, 0

    @property
    def now(self):
        return self.t0 + self.k * P

    def take(self, n):
        out = []
        for _ in range(n):
            out.append(self.commander.next_frame(self.now))
            self.k += 1
        return out


def started(commander, genome, kind='trial', start=0.0, now=0.0, max_steps=None):
    assert commander.arm(genome, kind, 7, 'test', now) == 'armed'
    return commander.start(now, start, max_steps)


def test_idle_sends_stand_still(table):
    frames = take(Commander(table), 60)
    assert {f.servos for f in frames} == {table.stand_still}
    assert {f.gait for f in frames} == {0}
    assert [f.pulse for f in frames[:30]] == list(range(29)) + [0]


def test_gait_command_runs_its_cycles_then_stands_still(table):
    commander = Commander(table)
    assert commander.run_gait(20, 2, 0.0) == gait_command.START
    frames = take(commander, 29 * 3)
    assert [f.servos for f in frames[:58]] == list(table.cycle(20)) * 2
    assert [f.gait for f in frames[:58]] == [20] * 58
    assert [f.pulse for f in frames[:58]] == list(range(29)) * 2
    assert {f.servos for f in frames[58:]} == {table.stand_still}
    commander.run_gait(5, 31, 0.0)
    take(commander, 3)
    assert commander.run_gait(5, 0, 0.0) == gait_command.STOP   # repetitions 0 stands at once
    assert commander.next_frame(0.0).servos == table.stand_still


def test_resent_gait_command_keeps_the_cycle_and_the_last_one_ends(table):
    """Item 2: a teleop at 10 Hz (every 4 pulses) must not restart the cycle at pulse 0."""
    commander = Commander(table)
    frames = []
    for k in range(29 * 4):
        if k % 4 == 0:
            commander.run_gait(16, 1, k * P)
        frames.append(commander.next_frame(k * P))
    walk = list(table.cycle(16)) * 5
    assert [f.servos for f in frames] == walk[:len(frames)], 'walks on, pulse by pulse'
    assert [f.pulse for f in frames] == [k % 29 for k in range(len(frames))]
    # the last command came at pulse 112 = 3 * 29 + 25: its cycle ends, then one more cycle
    rest = take(commander, 29 * 2)
    assert [f.servos for f in rest[:29 - 25 + 29 - 4]] == walk[116:116 + 29 - 25 + 29 - 4]
    more = [f.servos for f in rest[29 - 25 + 29 - 4:]]
    assert set(more) == {table.stand_still}, 'the last command still ends'


def test_a_different_turn_takes_over_at_the_end_of_the_running_cycle(table):
    commander = Commander(table)
    commander.run_gait(16, 3, 0.0)
    first = take(commander, 10)
    assert commander.run_gait(20, 1, 0.0) == gait_command.NEXT
    rest = take(commander, 19 + 29 + 5)
    assert [f.servos for f in first + rest[:19]] == list(table.cycle(16))
    assert [f.servos for f in rest[19:48]] == list(table.cycle(20))
    assert {f.servos for f in rest[48:]} == {table.stand_still}
    # the same turn: place kept, count restarted from the new value
    commander.run_gait(9, 1, 0.0)
    take(commander, 5)
    assert commander.run_gait(9, 2, 0.0) == gait_command.KEEP
    frames = take(commander, 24 + 58 + 3)
    assert [f.servos for f in frames[:24 + 58]] == (list(table.cycle(9)) * 3)[5:5 + 24 + 58]
    assert {f.servos for f in frames[24 + 58:]} == {table.stand_still}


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


def test_a_team_on_the_topic_only_arms(table):
    """Item 8: an armed team never walks on its own; start() runs it as a bounded trial."""
    # (7, 0) is skipped
    genome = chromosome([(16, 1), (20, 2), (7, 0), (5, 1), (31, 1), (1, 1)], SHORT)
    commander = Commander(table, command_timeout=60, max_steps=8)
    assert commander.arm(genome, 'trial', 3, 'team.robot_a', 0.0) == 'armed'
    assert commander.arm(genome, 'trial', 3, 'team.robot_a', 1.0) == 'same'
    idle = take(commander, 29 * 3)
    assert {f.servos for f in idle} == {table.stand_still}, 'armed, not running'
    assert commander.armed == ('trial', 3, 'team.robot_a')
    t0 = 3 * 29 * P
    info = commander.start(t0, t0 + 2 * P)
    assert info['kind'] == 'trial' and info['max_steps'] == 8
    frames = take(commander, 2 + 29 * 8 + 29, t0)
    assert [f.source for f in frames[:2]] == ['waiting'] * 2
    run = frames[2:2 + 29 * 8]
    assert [f.servos for f in run] == expected_frames(table, genome, 8)
    assert [f.gait for f in run[::29]] == [16, 20, 20, 5, 31, 1, 16, 20]
    starts = [s for f in frames for s in f.cycle_starts]
    assert [s.step for s in starts] == list(range(8)) and starts[-1].last
    assert all(s.offset_pulses == 0 and not s.skipped for s in starts)
    assert {f.servos for f in frames[2 + 29 * 8:]} == {table.stand_still}, 'trial ends'
    assert 'finished: 8 gait cycles' in commander.last_finish
    assert commander.status()['mode'] == 'idle'


def test_start_refuses_nothing_armed_and_bad_times(table):
    commander = Commander(table)
    with pytest.raises(ValueError, match='nothing is armed'):
        commander.start(10.0)
    commander.arm(chromosome([(16, 1)], SHORT), 'trial', 1, 'team', 10.0)
    with pytest.raises(ValueError, match=r'1.000 s in the past; at most half a pulse \(12.5 ms\) '
                                         'past, or zero'):
        commander.start(10.0, 9.0)
    with pytest.raises(ValueError, match='ahead; at most 60 s'):
        commander.start(10.0, 75.0)
    with pytest.raises(ValueError, match=r'start.max_steps = 0 is out of range 1..100000'):
        commander.start(10.0, None, 0)
    assert commander.status()['mode'] == 'idle'


def test_streamed_chromosome_keeps_its_lease(table):
    commander = Commander(table, command_timeout=1.0)
    genome = chromosome([(16, 31)], SHORT)
    assert commander.arm(genome, 'stream', 4, 'chromosome', 0.0) == 'armed'
    info = commander.start(0.0, 0.0)
    assert info['kind'] == 'stream' and info['max_steps'] == 0
    assert commander.next_frame(0.0).servos == table.cycle(16)[0]
    assert commander.next_frame(0.5).servos == table.cycle(16)[1]  # slots are by time
    assert commander.arm(genome, 'stream', 4, 'chromosome', 0.9) == 'renewed'  # until 1.9
    commander.bumper(True, 1.0)
    commander.bumper(True, 1.01)   # the bumper renews nothing
    assert commander.next_frame(1.8).gait == 16
    frame = commander.next_frame(2.0)
    assert frame.servos == table.stand_still and frame.gait == 0
    assert 'command timeout' in commander.last_stop_reason
    assert commander.status()['mode'] == 'idle'


def test_bumper_switches_to_the_push_cycle_at_the_next_gait_cycle(table):
    """Issue 9 item 3: the Stamp's bumper flag, debounced, starts the push cycle."""
    genome = chromosome([(16, 5)], push=[(31, 2), (1, 2)])
    commander = Commander(table, bumper_debounce=2, max_steps=6)
    started(commander, genome)
    drive = Driver(commander)
    frames = drive.take(29 + 10)
    assert not commander.bumper(True, 0.0), 'one closed status is a bounce'
    assert commander.bumper(False, 0.0) is False
    frames += drive.take(5)
    assert commander.status()['cycle'] == 'approach'
    commander.bumper(True, 0.0)
    assert commander.bumper(True, 0.0) and commander.bumper_closed
    frames += drive.take(14 + 29 * 4)
    assert [f.gait for f in frames[::29]] == [16, 16, 31, 31, 1, 1]
    assert [f.servos for f in frames] == expected_frames(table, genome, 6, contact_after=2)


def test_box_contact_switches_to_push_cycle_after_the_gait_cycle(table):
    genome = chromosome([(16, 5)], push=[(31, 2), (1, 2)])
    commander = Commander(table)
    started(commander, genome)
    drive = Driver(commander)
    frames = drive.take(29 + 10)
    commander.box_contact(True, 0.0)     # mid cycle: the cycle finishes first
    frames += drive.take(19 + 29 * 4)
    assert [f.gait for f in frames[::29]] == [16, 16, 31, 31, 1, 1]
    assert commander.status()['cycle'] == 'push'


def run_with_losses(table, lost, cycles=6, gait=16):
    commander = Commander(table, max_steps=cycles)
    started(commander, chromosome([(gait, 31)], SHORT))
    frames, k = [], 0
    while k < (cycles + 1) * 29 + 40:
        if k not in lost:
            frames.append((k, commander.next_frame(k * P)))
        k += 1
    return commander, frames


def test_a_lost_pulse_is_made_up_within_the_gait_cycle(table):
    """Item 8: a resend or a stall must not shift the robot for good."""
    commander, frames = run_with_losses(table, lost={40, 41})
    starts = {s.step: (k, s) for k, f in frames for s in f.cycle_starts}
    assert [starts[n][0] for n in range(6)] == [29 * n for n in range(6)], 'on schedule'
    assert starts[2][1].dropped_pulses == 2 and commander.status()['mode'] == 'idle'
    cycle1 = [f.servos for k, f in frames if 29 <= k < 58]
    full = table.cycle(16)
    assert len(cycle1) == 27 and cycle1[0] == full[0] and cycle1[-1] == full[-1]
    # every activation of the cycle is still held for at least two pulses
    held = [cycle1.count(s) for s in dict.fromkeys(full)]
    assert min(held) >= 2


def test_a_long_stall_skips_a_cycle_standing_and_keeps_the_schedule(table):
    stall = set(range(33, 33 + 12))          # 12 slots lost early in cycle 1
    commander, frames = run_with_losses(table, lost=stall)
    starts = [(k, s) for k, f in frames for s in f.cycle_starts]
    by_step = {s.step: (k, s) for k, s in starts}
    # cycle 1 made up 4 of the 12 pulses; 8 late at cycle 2's boundary: cycle 2 skipped
    assert by_step[1][1].offset_pulses == 0 and by_step[2][1].skipped
    assert by_step[2][1].offset_pulses == 12 - ALIGN_TOLERANCE_PULSES
    assert [by_step[n][0] for n in (3, 4, 5)] == [29 * 3, 29 * 4, 29 * 5], 'back on schedule'
    waiting = [f for k, f in frames if 29 * 2 + 8 <= k < 29 * 3]
    assert {f.servos for f in waiting} == {table.stand_still}
    assert commander.status()['mode'] == 'idle' and 'skipped' in commander.last_finish
    assert all(s.offset_pulses <= ALIGN_TOLERANCE_PULSES for _, s in starts if not s.skipped)


def test_two_robots_given_one_start_stay_within_the_tolerance(table):
    """The schedule is the same for both: a loss on one robot never shifts it for good."""
    rng = np.random.default_rng(11)
    lost = {int(k) for k in rng.choice(29 * 8, 12, replace=False)}
    _, a = run_with_losses(table, lost=set(), cycles=8, gait=5)
    _, b = run_with_losses(table, lost=lost, cycles=8, gait=27)
    start_a = {s.step: k for k, f in a for s in f.cycle_starts if not s.skipped}
    start_b = {s.step: k for k, f in b for s in f.cycle_starts if not s.skipped}
    common = set(start_a) & set(start_b)
    assert len(common) >= 6
    assert max(abs(start_a[n] - start_b[n]) for n in common) <= ALIGN_TOLERANCE_PULSES
    assert start_b[7] - start_a[7] <= ALIGN_TOLERANCE_PULSES


def test_stop_estop_and_a_gait_command_end_a_run(table):
    commander = Commander(table)
    started(commander, chromosome([(16, 31)], SHORT))
    take(commander, 10)
    commander.stop('stop service')
    assert commander.next_frame(0.0).servos == table.stand_still, 'at the next pulse'
    assert commander.armed is not None, 'still armed'
    commander.start(0.0, 0.0)
    take(commander, 3)
    assert commander.estop(True)
    assert commander.next_frame(0.1).servos == table.stand_still
    with pytest.raises(ValueError, match='e-stop engaged'):
        commander.start(0.2, 0.2)
    with pytest.raises(ValueError, match='e-stop engaged'):
        commander.run_gait(16, 1, 0.2)
    commander.run_gait(16, 0, 0.2)   # repetitions 0 is always allowed
    assert commander.estop(False) and not commander.estop(False)
    commander.start(0.3, 0.3)
    drive = Driver(commander, 0.3)
    drive.take(5)
    assert commander.run_gait(9, 1, drive.now) == gait_command.NEXT   # after the running cycle
    frames = drive.take(24 + 29)
    assert [f.servos for f in frames[24:]] == list(table.cycle(9))
    assert 'replaced by a gait command' in commander.last_stop_reason


def test_debounce():
    bumper = Debounce(3)
    assert [bumper.sample(x) for x in (1, 1, 0, 1, 1, 1, 1, 0)] == \
        [False, False, False, False, False, True, False, True]
    with pytest.raises(ValueError, match='bumper_debounce = 0 is out of range 1..10'):
        Debounce(0)


def test_bad_chromosomes(table):
    commander = Commander(table)
    bad = np.full(genes.GENOME_SHAPE, 1, dtype=np.int64)
    bad[1, 3, 0] = 40
    with pytest.raises(ValueError, match=r'\[push\]\[3\].turn = 40 is out of range 0..31'):
        commander.arm(bad, 'trial', 0, 'team', 0.0)
    with pytest.raises(ValueError, match='shape'):
        commander.start(0.0, None, None, np.ones((2, 100, 2)))
    assert commander.status()['mode'] == 'idle' and commander.armed is None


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


def test_cycles_have_enough_repeated_frames_to_make_up_the_tolerance(table):
    for gait in range(1, 32):
        frames = table.cycle(gait)
        repeats = [p for p in range(2, PULSES_PER_CYCLE - 1)
                   if frames[p] == frames[p - 1] == frames[p - 2]]
        assert len(repeats) >= ALIGN_TOLERANCE_PULSES, gait


def test_gait_commands_and_runs_at_a_speed_level(table):
    """A GaitCommand's speed and a speed-layout chromosome send that level's frames; the
    frames and cycle starts carry the gait code (bridge_node splits it into gait and speed)."""
    commander = Commander(table)
    assert commander.run_gait(20, 1, 0.0, speed=3) == gait_command.START
    frames = take(commander, 29)
    slow = genes.gait_code(20, 3)
    assert [f.servos for f in frames] == list(table.cycle(slow)) != list(table.cycle(20))
    assert {f.gait for f in frames} == {slow}
    with pytest.raises(ValueError, match=r'gait_command\.speed = 4 is out of range 0\.\.3'):
        commander.run_gait(16, 1, 0.0, speed=4)
    genome = genes.genes_from_cycles([(16, 2, 2), (20, 1, 0)] + [(0, 0, 0)] * 7,
                                     [(16, 1, 1)] + [(0, 0, 0)] * 8, layout='speed')
    commander = Commander(table, max_steps=3)
    started(commander, genome)
    frames = Driver(commander).take(29 * 3)
    assert [f.gait for f in frames[::29]] == [80, 80, 20]
    assert [f.servos for f in frames] == [s for g in (80, 80, 20) for s in table.cycle(g)]


def test_the_bumper_drives_the_regain_cycle_of_a_regain_layout(table):
    """Issue 21: in the push cycle, N gait cycles without the bumper closing start the regain
    cycle at its first gene; the bumper closing again starts the push cycle at its first gene.
    The bumper is sampled at every status, before each frame, as the bridge node does."""
    n = genes.REGAIN_AFTER
    genome = regain_chromosome([(16, 9)], push=[(17, 1), (18, 1), (19, 1), (20, 1)],
                               regain=[(1, 1), (2, 1)])
    steps = 2 + n + 4
    commander = Commander(table, bumper_debounce=2, max_steps=steps)
    started(commander, genome)
    # closed for 5 statuses mid cycle 0, and from the middle of cycle n + 3 (in regain) on
    closed = set(range(10, 15)) | set(range((n + 3) * 29 + 10, (n + 3) * 29 + 12))
    starts, k = [], 0
    while len(starts) < steps:
        commander.bumper(k in closed, k * P)
        starts += commander.next_frame(k * P).cycle_starts
        k += 1
    got = [(s.cycle, s.gait) for s in starts]
    APPROACH, PUSH, REGAIN = genes.APPROACH, genes.PUSH, genes.REGAIN
    assert got[0] == (APPROACH, 16)
    assert got[1:1 + n] == [(PUSH, 17), (PUSH, 18), (PUSH, 19)][:n]   # no contact since
    assert got[1 + n:3 + n] == [(REGAIN, 1), (REGAIN, 2)]
    assert got[3 + n] == (REGAIN, 1)            # closed during this cycle ...
    assert got[4 + n:] == [(PUSH, 17), (PUSH, 18), (PUSH, 19)][:steps - 4 - n]   # ... push again


def test_a_bumper_closed_while_pushing_keeps_the_push_cycle(table):
    genome = regain_chromosome([(16, 9)], push=[(17, 1), (18, 1)], regain=[(1, 1)])
    commander = Commander(table, bumper_debounce=2, max_steps=12)
    started(commander, genome)
    starts, k = [], 0
    while len(starts) < 12:
        commander.bumper(k > 5, k * P)
        starts += commander.next_frame(k * P).cycle_starts
        k += 1
    assert [s.cycle for s in starts] == [genes.APPROACH] + [genes.PUSH] * 11


def test_a_regain_chromosome_message_reaches_the_controller():
    from servobot_bridge.bridge_options import chromosome_genes
    from servobot_testing.genes import chromosome_msg
    msg = chromosome_msg([(16, 9)], [(17, 1)])
    msg.layout = msg.LAYOUT_REGAIN
    with pytest.raises(ValueError, match=r'start\.chromosome\.regain_cycle must have 9 genes'):
        chromosome_genes(msg, 'a', 'start.chromosome')
    msg.regain_cycle = [type(msg.approach_cycle[0])(turn=1, repetitions=2)] * 9
    got = chromosome_genes(msg, 'a', 'start.chromosome')
    assert got.shape == (3, 9, 2) and genes.layout_of(got) is genes.REGAIN_LAYOUT
    assert got[genes.REGAIN].tolist() == [[1, 2]] * 9
    msg.layout = msg.LAYOUT_PAPER
    with pytest.raises(ValueError, match=r'regain_cycle has 9 genes: a regain cycle needs a '
                                         'regain layout'):
        chromosome_genes(msg, 'a', 'start.chromosome')

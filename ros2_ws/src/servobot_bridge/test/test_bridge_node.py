"""stamp_bridge as a process, driven over ROS, against the Stamp emulator on a pty.

The emulator behaves like the hardware (instruction timing, 1 ms USB adapter, DTR reset at every
open); tests marked "item N" are issue 11's, "bumper" issue 9's, "e-stop" issue 10's.
"""
import contextlib
import math
import os
import re
import signal
import subprocess
import sys
import threading
import time

from builtin_interfaces.msg import Time
from diagnostic_msgs.msg import DiagnosticArray
import pytest
import rclpy
from rclpy.executors import SingleThreadedExecutor
from rclpy.parameter import Parameter
from rclpy.parameter_client import AsyncParameterClient
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from std_msgs.msg import Bool
from std_srvs.srv import Trigger

from servobot_bridge import protocol
from servobot_bridge.commands import ALIGN_TOLERANCE_PULSES
from servobot_bridge.emulator import StampEmulator
from servobot_bridge.frames import PULSES_PER_CYCLE, load_gait_table
from servobot_msgs.msg import ActivationFrame, Chromosome, GaitCommand, GaitCycle, Gene, Team
from servobot_msgs.srv import StartRun
from servobot_sim import genes

pytestmark = pytest.mark.slow   # processes, DDS discovery, seconds of frames

BRIDGE = [sys.executable, '-m', 'servobot_bridge.bridge_node']
TIMEOUT = 1.0   # the shared bridge's command_timeout, s
MAX_STEPS = 4   # gait cycles of the shared bridge's team trial
P = protocol.PULSE_PERIOD


@pytest.fixture(scope='module')
def table():
    return load_gait_table()


def chromosome_msg(approach, push=((16, 1),), robot=Chromosome.ROBOT_A, ident=7):
    pad = [(0, 0)] * genes.GENES_PER_CYCLE
    msg = Chromosome(robot=robot, id=ident, fitness=math.nan)
    msg.approach_cycle = [Gene(turn=t, repetitions=r) for t, r in (list(approach) + pad)[:9]]
    msg.push_cycle = [Gene(turn=t, repetitions=r) for t, r in (list(push) + pad)[:9]]
    return msg


def team_msg(robot_a, robot_b):
    return Team(robot_a=robot_a, robot_b=robot_b, fitness=math.nan, stage=Team.STAGE_TEAM,
                partner_scheme=Team.SCHEME_PAL)


def latched():
    return QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE,
                      durability=DurabilityPolicy.TRANSIENT_LOCAL)


class Harness:
    """The test's side of the ROS graph: publishers, subscribers and clients, per namespace."""

    def __init__(self, name='bridge_test', namespaces=('',)):
        self.context = rclpy.Context()
        rclpy.init(context=self.context)
        self.node = rclpy.create_node(name, context=self.context)
        self.executor = SingleThreadedExecutor(context=self.context)
        self.executor.add_node(self.node)
        self.ns = {}
        for ns in namespaces:
            p = f'{ns}/' if ns else ''
            side = {'frames': [], 'cycles': [], 'bumper': []}
            side['gait'] = self.node.create_publisher(GaitCommand, p + 'gait_command', 10)
            side['chromosome'] = self.node.create_publisher(Chromosome, p + 'chromosome', 10)
            side['team'] = self.node.create_publisher(Team, p + 'team', latched())
            side['box'] = self.node.create_publisher(Bool, p + 'box_contact', 10)
            side['start'] = self.node.create_client(StartRun, p + 'start')
            side['stop'] = self.node.create_client(Trigger, p + 'stop')
            self.node.create_subscription(ActivationFrame, p + 'activation_frame',
                                          side['frames'].append, 300)
            self.node.create_subscription(GaitCycle, p + 'gait_cycle', side['cycles'].append,
                                          100)
            self.node.create_subscription(Bool, p + 'bumper', side['bumper'].append, latched())
            self.ns[ns] = side
        default = self.ns[namespaces[0]]
        self.gait, self.chromosome, self.team, self.box = (
            default['gait'], default['chromosome'], default['team'], default['box'])
        self.frames, self.cycles, self.bumper = (default['frames'], default['cycles'],
                                                 default['bumper'])
        self.estop = self.node.create_publisher(Bool, '/estop', 10)
        self.diagnostics = []
        self.node.create_subscription(DiagnosticArray, '/diagnostics',
                                      self.diagnostics.append, 10)

    def spin_until(self, predicate, timeout):
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            if predicate():
                return True
            self.executor.spin_once(timeout_sec=0.05)
        return predicate()

    def spin_for(self, seconds, every=None, action=None):
        end = time.monotonic() + seconds
        next_at = 0.0
        while time.monotonic() < end:
            if action is not None and time.monotonic() >= next_at:
                action()
                next_at = time.monotonic() + every
            self.executor.spin_once(timeout_sec=0.01)

    def connected(self, timeout=15.0, ns=''):
        side = self.ns[ns]
        pubs = (side['gait'], side['chromosome'], side['team'], side['box'])
        return self.spin_until(lambda: all(p.get_subscription_count() > 0 for p in pubs)
                               and side['frames'], timeout)

    def call(self, client, request, timeout=10.0):
        assert self.spin_until(client.service_is_ready, timeout), client.srv_name
        future = client.call_async(request)
        assert self.spin_until(future.done, timeout), f'no answer from {client.srv_name}'
        return future.result()

    def start(self, ns='', **fields):
        return self.call(self.ns[ns]['start'], StartRun.Request(**fields))

    def diagnostic(self, key):
        for msg in reversed(self.diagnostics):
            for status in msg.status:
                for kv in status.values:
                    if kv.key == key:
                        return kv.value
        return None

    def ros_time(self, seconds_ahead):
        t = self.node.get_clock().now().nanoseconds / 1e9 + seconds_ahead
        return Time(sec=int(t), nanosec=int((t % 1) * 1e9))

    def close(self):
        self.executor.shutdown()
        self.node.destroy_node()
        rclpy.try_shutdown(context=self.context)


def start_bridge(port, log, *args):
    return subprocess.Popen(BRIDGE + ['--port', port, *args], stdout=log, stderr=log,
                            env=dict(os.environ, PYTHONUNBUFFERED='1'))


def stop(proc):
    if proc.poll() is None:
        proc.send_signal(signal.SIGINT)
        try:
            proc.wait(10)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()


@contextlib.contextmanager
def solo(tmp_path, table, name, team, *args):
    """An emulator, a harness that latched `team` first, then a stamp_bridge with `args`."""
    emulator = StampEmulator(link=str(tmp_path / 'stamp'), stand_still=table.stand_still).start()
    harness = Harness(name)
    log = open(tmp_path / 'bridge.log', 'w')
    proc = None
    try:
        harness.team.publish(team)     # before the bridge exists
        proc = start_bridge(emulator.link, log, *args)
        assert harness.connected()
        yield emulator, harness, proc, tmp_path / 'bridge.log'
    finally:
        if proc is not None:
            stop(proc)
        log.close()
        harness.close()
        emulator.stop()


class Switch:
    """The bumper's contact switch, for the emulator: closed or open."""
    closed = False

    def __call__(self):
        return self.closed


@pytest.fixture(scope='module')
def rig(tmp_path_factory, table):
    """One emulator (with a bumper), one stamp_bridge (robot a), one harness."""
    tmp = tmp_path_factory.mktemp('bridge')
    switch = Switch()
    emulator = StampEmulator(link=str(tmp / 'stamp'), stand_still=table.stand_still,
                             bumper=switch).start()
    log_path = tmp / 'bridge.log'
    log = open(log_path, 'w')
    proc = start_bridge(emulator.link, log, '--robot', 'a', '--command-timeout', str(TIMEOUT))
    harness = Harness()
    harness.switch = switch
    try:
        assert harness.connected(), 'the bridge came up and sends frames'
        yield emulator, proc, harness, log_path
    finally:
        harness.close()
        stop(proc)
        log.close()
        emulator.stop()


def standing(harness, emulator, table):
    """Wait until the bridge stands still (the last test's command is over); frames so far."""
    harness.gait.publish(GaitCommand(turn=0, repetitions=0))
    assert harness.spin_until(lambda: len(emulator.frames) > 5 and {
        f.servos for f in emulator.frames[-5:]} == {table.stand_still}, 8.0)
    return len(emulator.frames)


def run_from(emulator, start, table):
    """Executed servos from `start`, and where the first non-stand-still frame is."""
    servos = [f.servos for f in emulator.frames[start:]]
    first = next(i for i, s in enumerate(servos) if s != table.stand_still)
    return servos, first


def assert_run_frames(harness, emulator, table, response, gaits, ns=''):
    """The run's frames as the bridge published them (ActivationFrame: gait, pulse) and as the
    Stamp executed them: each frame is its gait's frame for its pulse; the cycles ran `gaits` in
    order (the GaitCycle reports, skipped cycles standing); within a cycle only held frames (equal
    to the two before) are missing, at most ALIGN_TOLERANCE_PULSES (commands._drop_frames), as a
    run behind its schedule on a loaded host does; and what was published is what the Stamp
    executed, in order."""
    side = harness.ns[ns]
    run, start_time = response.run, response.start_time
    cycles = [c for c in side['cycles'] if c.run == run]
    assert [c.gait for c in cycles if not c.skipped] == list(gaits)
    t0 = _seconds(start_time) - P / 2
    run = [f for f in side['frames'] if _seconds(f.header.stamp) >= t0]
    walked = [f for f in run if f.gait != 0]   # hold frames of waits and skipped cycles: gait 0
    assert all(f.servos == table.cycle(f.gait)[f.pulse] for f in run)
    groups = []
    for f in walked:
        if not groups or f.pulse <= groups[-1][-1].pulse:
            groups.append([])
        groups[-1].append(f)
    assert [g[0].gait for g in groups] == list(gaits)
    for g in groups:
        want = table.cycle(g[0].gait)
        pulses = [f.pulse for f in g]
        missing = sorted(set(range(PULSES_PER_CYCLE)) - set(pulses))
        assert {f.gait for f in g} == {g[0].gait} and pulses == sorted(pulses)
        assert len(missing) <= ALIGN_TOLERANCE_PULSES, (g[0].gait, missing)
        assert all(2 <= k < PULSES_PER_CYCLE - 1 and want[k] == want[k - 1] == want[k - 2]
                   for k in missing), (g[0].gait, missing)
    executed = ''.join(f' {f.servos}' for f in emulator.frames) + ' '
    assert ''.join(f' {f.servos}' for f in run) + ' ' in executed, 'published = executed'


def wait_run_end(harness, emulator, response, ns=''):
    """Until the run's last gait cycle has been executed, and some standing after it (the
    GaitCycle `last` comes as that cycle starts)."""
    side = harness.ns[ns]
    assert harness.spin_until(lambda: any(c.last for c in side['cycles']
                                          if c.run == response.run), 15.0)
    n = len(emulator.frames)
    assert harness.spin_until(lambda: len(emulator.frames) >= n + PULSES_PER_CYCLE + 10, 10.0)
    harness.spin_for(0.3)   # the last published frames arrive


def test_a_latched_team_only_arms_and_start_runs_a_bounded_trial(tmp_path, table):
    """Item 8: a fresh bridge that finds an old elite team latched must not walk away with it."""
    a = chromosome_msg([(26, 31)], robot=Chromosome.ROBOT_A)
    b = chromosome_msg([(16, 2), (20, 1)], robot=Chromosome.ROBOT_B, ident=12)
    with solo(tmp_path, table, 'bridge_test_latched', team_msg(a, b), '--robot', 'b') as (
            emulator, harness, proc, log_path):
        harness.spin_for(2.0)
        assert len(emulator.frames) > 40
        assert {f.servos for f in emulator.frames} == {table.stand_still}, 'armed, standing'
        assert harness.spin_until(lambda: 'trial 12' in (harness.diagnostic('command_armed')
                                                          or ''), 3.0)
        response = harness.start(max_steps=3)
        assert response.accepted, response.message
        assert (response.kind, response.max_steps, response.run) == ('trial', 3, 1)
        assert response.pulse_period == protocol.pulse_period(9600, 2)
        assert response.align_tolerance_pulses == ALIGN_TOLERANCE_PULSES
        wait_run_end(harness, emulator, response)
        # robot b ran its chromosome for 3 cycles, then the trial ended
        assert_run_frames(harness, emulator, table, response, [16, 16, 20])
        assert {f.servos for f in emulator.frames[-10:]} == {table.stand_still}
        assert [(c.step, c.gait) for c in harness.cycles] == [(0, 16), (1, 16), (2, 20)]
        assert {c.robot for c in harness.cycles} == {Chromosome.ROBOT_B}
        # Ctrl-C in mid walk leaves it standing
        harness.start()
        swing = table.cycle(16)[3]
        assert harness.spin_until(lambda: emulator.frames[-1].servos == swing, 5.0)
        proc.send_signal(signal.SIGINT)
        assert proc.wait(10) == 0
        assert emulator.frames[-1].servos == table.stand_still
        assert 'sent a stand-still frame' in log_path.read_text()


def test_five_gene_chromosome_frame_for_frame(rig, table):
    emulator, proc, harness, _ = rig
    approach = [(16, 1), (20, 1), (5, 1), (31, 1), (1, 1)]
    standing(harness, emulator, table)
    response = harness.start(chromosome=chromosome_msg(approach), max_steps=6)
    assert response.accepted, response.message
    assert response.kind == 'trial'
    wait_run_end(harness, emulator, response)
    assert_run_frames(harness, emulator, table, response, [16, 20, 5, 31, 1, 16])
    assert proc.poll() is None


def test_team_runs_approach_then_push_after_box_contact(rig, table):
    emulator, _, harness, _ = rig
    a = chromosome_msg([(16, 31)], push=[(31, 31)], robot=Chromosome.ROBOT_A, ident=21)
    b = chromosome_msg([(1, 31)], push=[(2, 31)], robot=Chromosome.ROBOT_B)
    standing(harness, emulator, table)
    harness.team.publish(team_msg(a, b))
    assert harness.spin_until(lambda: 'trial 21' in (harness.diagnostic('command_armed') or ''),
                              5.0)
    response = harness.start(max_steps=MAX_STEPS)
    assert response.accepted
    harness.spin_for(1.2)
    t_contact = harness.ros_time(0.0)
    harness.box.publish(Bool(data=True))
    wait_run_end(harness, emulator, response)
    cycles = [c for c in harness.cycles if c.run == response.run]
    gaits = [c.gait for c in cycles]
    k = gaits.index(31) if 31 in gaits else len(gaits)
    assert 1 <= k < MAX_STEPS and gaits == [16] * k + [31] * (MAX_STEPS - k), gaits
    # a loaded host may make the bridge skip a cycle to keep the schedule (it stands through
    # it): the frames are those of the cycles it ran
    assert_run_frames(harness, emulator, table, response,
                      [c.gait for c in cycles if not c.skipped])
    # the push cycle starts with the gait cycle after the contact (its delivery may lag)
    assert _seconds(cycles[k].header.stamp) > _seconds(t_contact)
    assert _seconds(cycles[k - 1].header.stamp) < _seconds(t_contact) + 0.3, \
        'the push cycle starts with the gait cycle after the contact'


def test_bumper_closes_publishes_and_starts_the_push_cycle(rig, table):
    """Bumper (issue 9): the firmware's status flag, on `bumper`, switches the CGA controller."""
    emulator, _, harness, _ = rig
    standing(harness, emulator, table)
    assert harness.spin_until(lambda: harness.bumper and harness.bumper[-1].data is False, 3.0)
    response = harness.start(chromosome=chromosome_msg([(16, 31)], push=[(31, 31)]),
                             max_steps=5)
    assert response.accepted
    harness.spin_for(1.0)
    t_closed = harness.ros_time(0.0)
    harness.switch.closed = True
    assert harness.spin_until(lambda: harness.bumper[-1].data is True, 3.0)
    assert harness.spin_until(lambda: any(c.gait == 31 for c in harness.cycles
                                          if c.run == response.run), 5.0)
    harness.switch.closed = False
    assert harness.spin_until(lambda: harness.bumper[-1].data is False, 3.0)
    wait_run_end(harness, emulator, response)
    cycles = [c for c in harness.cycles if c.run == response.run]
    gaits = [c.gait for c in cycles]
    k = gaits.index(31)
    assert gaits == [16] * k + [31] * (5 - k), gaits
    assert [c.cycle for c in cycles] == [0] * k + [1] * (5 - k)
    # a loaded host may make the bridge skip a cycle to keep the schedule (it stands through
    # it): the frames are those of the cycles it ran
    assert_run_frames(harness, emulator, table, response,
                      [c.gait for c in cycles if not c.skipped])
    # push from the next gait cycle: the one running when the switch closed (+ the debounce
    # and the status that reports it) finished on the approach cycle
    assert _seconds(cycles[k].header.stamp) > _seconds(t_closed)
    assert _seconds(cycles[k - 1].header.stamp) < _seconds(t_closed) + 0.3, \
        'push from the next gait cycle'
    # the bridge never listens to its own bumper
    assert harness.node.count_subscribers('/bumper') == 1, 'only the harness subscribes'


def test_bumper_messages_renew_no_lease(rig, table):
    """A streamed chromosome stops when it is no longer streamed, bumper closed or not."""
    emulator, _, harness, _ = rig
    start = standing(harness, emulator, table)
    harness.switch.closed = True
    try:
        harness.chromosome.publish(chromosome_msg([(24, 31)], push=[(24, 31)], ident=8))
        assert harness.spin_until(lambda: 'stream 8' in (harness.diagnostic('command_armed')
                                                          or ''), 5.0)
        response = harness.start()
        assert response.accepted and response.kind == 'stream' and response.max_steps == 0
        t_start = time.monotonic()
        harness.spin_for(TIMEOUT + 1.5)
    finally:
        harness.switch.closed = False
    frames = emulator.frames[start:]
    walking = [f for f in frames if f.servos != table.stand_still]
    assert walking, 'it walked first'
    after = [f for f in frames if f.t_sync > t_start + TIMEOUT + 0.6]
    assert len(after) > 10 and {f.servos for f in after} == {table.stand_still}
    assert harness.spin_until(lambda: 'command timeout' in (harness.diagnostic('last_stop')
                                                             or ''), 3.0)


def test_a_streamed_chromosome_keeps_its_lease_while_it_is_streamed(rig, table):
    emulator, _, harness, _ = rig
    start = standing(harness, emulator, table)
    msg = chromosome_msg([(18, 31)], ident=9)
    harness.chromosome.publish(msg)
    harness.spin_for(0.3)
    assert harness.start().kind == 'stream'
    harness.spin_for(TIMEOUT * 3, every=TIMEOUT / 4,
                     action=lambda: harness.chromosome.publish(msg))
    frames = emulator.frames[start:]
    last = frames[-10:]
    assert {f.servos for f in last} <= set(table.cycle(18)), 'still running'
    assert not {f.servos for f in last} <= {table.stand_still}
    harness.spin_for(TIMEOUT + 0.8)
    assert {f.servos for f in emulator.frames[-10:]} == {table.stand_still}


def test_resent_gait_commands_keep_walking_and_their_log_lines_are_throttled(rig, table):
    """Item 2: a teleop at 10 Hz must not restart the gait cycle; the last command still ends."""
    emulator, _, harness, log_path = rig
    start = standing(harness, emulator, table)
    lines_before = log_path.read_text().count('gait_command: gait 19 for 1 cycles')
    harness.spin_for(3.0, every=0.1,
                     action=lambda: harness.gait.publish(GaitCommand(turn=19, repetitions=1)))
    last_sent = len(emulator.frames)
    harness.spin_for(2.0)
    servos, first = run_from(emulator, start, table)
    walk = list(table.cycle(19)) * 10
    stop = next(first + 29 * m for m in range(1, 20)
                if set(servos[first + 29 * m:first + 29 * (m + 1)]) == {table.stand_still})
    assert servos[first:stop] == walk[:stop - first], 'one unbroken walk, pulse by pulse'
    assert stop - first >= 29 * 3
    # the last command (gait 19, 1 cycle) arrived during a cycle: that cycle ends, then one more
    assert 29 - 5 <= stop - (last_sent - start) <= 58 + 5, 'the last command still ends'
    lines = log_path.read_text().count('gait_command: gait 19 for 1 cycles') - lines_before
    assert 1 <= lines <= 2, f'{lines} log lines for ~30 identical commands'


def test_stop_service_and_estop_stand_the_robot_at_once(rig, table):
    """Issue 10 item 2, the bridges' side: `stop` (Trigger) and the /estop topic."""
    emulator, proc, harness, log_path = rig
    standing(harness, emulator, table)
    harness.gait.publish(GaitCommand(turn=16, repetitions=31))
    swing = table.cycle(16)[3]
    assert harness.spin_until(lambda: emulator.frames[-1].servos == swing, 5.0)
    assert harness.call(harness.ns['']['stop'], Trigger.Request()).success
    answered = time.monotonic()
    # the bridge stood before it answered: what the Stamp executes from the next pulse on (the
    # frame in flight may still run) stands, however long the answer took to come back
    assert emulator.wait_frames(len(emulator.frames) + 6, 2.0)
    after = [f.servos for f in emulator.frames if f.t_sync > answered + 2 * P]
    assert after and set(after) == {table.stand_still}, 'from the next pulse on'
    # the e-stop: stands, refuses commands and starts, until released
    harness.gait.publish(GaitCommand(turn=16, repetitions=31))
    assert harness.spin_until(lambda: emulator.frames[-1].servos == swing, 5.0)
    harness.estop.publish(Bool(data=True))
    # a topic: its delivery time is the host's, not the bridge's; from the moment the bridge
    # logged it (the log line comes after the stand), what the Stamp executes stands
    assert harness.spin_until(lambda: 'e-stop engaged (/estop)' in log_path.read_text(), 5.0)
    engaged = time.monotonic()
    assert emulator.wait_frames(len(emulator.frames) + 6, 2.0)
    after = [f.servos for f in emulator.frames if f.t_sync > engaged + 2 * P]
    assert after and set(after) == {table.stand_still}, 'from the next pulse on'
    harness.gait.publish(GaitCommand(turn=16, repetitions=31))
    response = harness.start(chromosome=chromosome_msg([(16, 3)]))
    assert not response.accepted and 'e-stop engaged' in response.message
    harness.spin_for(1.0)
    assert {f.servos for f in emulator.frames[-20:]} == {table.stand_still}
    assert harness.spin_until(lambda: 'e-stop engaged' in _status_message(harness), 3.0)
    harness.estop.publish(Bool(data=False))
    # another topic than gait_command: no order between them, so wait for the release
    assert harness.spin_until(lambda: 'e-stop released' in log_path.read_text(), 5.0)
    harness.gait.publish(GaitCommand(turn=16, repetitions=1))
    assert harness.spin_until(lambda: emulator.frames[-1].servos == swing, 5.0)
    log = log_path.read_text()
    assert 'e-stop engaged (/estop)' in log and 'e-stop released' in log
    assert 'rejected gait_command, not sent: e-stop engaged' in log
    assert proc.poll() is None


def _seconds(stamp):
    return stamp.sec + stamp.nanosec * 1e-9


def _status_message(harness):
    for msg in reversed(harness.diagnostics):
        for status in msg.status:
            return status.message
    return ''


def test_bad_inputs_are_rejected_and_never_sent(rig, table):
    emulator, proc, harness, log_path = rig
    harness.spin_until(lambda: harness.diagnostic('rejected_inputs') is not None, 3.0)
    rejected_before = int(harness.diagnostic('rejected_inputs'))
    start = standing(harness, emulator, table)
    harness.gait.publish(GaitCommand(turn=40, repetitions=1))
    harness.gait.publish(GaitCommand(turn=16, repetitions=40))
    long_cycle = chromosome_msg([(16, 1)])
    long_cycle.approach_cycle = [Gene(turn=16, repetitions=1)] * 100
    harness.chromosome.publish(long_cycle)
    harness.chromosome.publish(chromosome_msg([(16, 1)], robot=7))
    harness.chromosome.publish(chromosome_msg([(16, 1)], robot=Chromosome.ROBOT_B))
    bad_team = team_msg(chromosome_msg([(16, 1)], robot=Chromosome.ROBOT_B),
                        chromosome_msg([(16, 1)], robot=Chromosome.ROBOT_B))
    harness.team.publish(bad_team)
    turn_99 = chromosome_msg([(16, 1)])
    turn_99.push_cycle[2] = Gene(turn=99, repetitions=1)
    harness.chromosome.publish(turn_99)
    refused = [harness.start(chromosome=chromosome_msg([(16, 1)], robot=Chromosome.ROBOT_B)),
               harness.start(chromosome=chromosome_msg([(16, 1)]),
                             start_time=harness.ros_time(-2.0)),
               harness.start(chromosome=chromosome_msg([(16, 1)]),
                             start_time=harness.ros_time(120.0))]
    soon = harness.ros_time(1.0)   # 1 s ahead, written with 3 s of nanoseconds: not a time
    refused.append(harness.start(chromosome=chromosome_msg([(16, 1)]), start_time=Time(
        sec=soon.sec - 3, nanosec=soon.nanosec + 3 * 10 ** 9)))
    assert not any(r.accepted for r in refused)
    assert 'start_time.nanosec = ' in refused[3].message and '0..999999999' in refused[3].message
    assert 'start.chromosome.robot = 1 is robot b' in refused[0].message
    assert 's in the past' in refused[1].message and 'at most 60 s' in refused[2].message
    client = AsyncParameterClient(harness.node, 'stamp_bridge')
    assert client.wait_for_services(5.0)
    results = []
    for name, value in (('command_timeout', math.nan), ('command_timeout', -1.0),
                        ('command_timeout', math.inf), ('robot', 'c'), ('max_steps', 0),
                        ('stop_bits', 1)):
        future = client.set_parameters([Parameter(name, value=value)])
        assert harness.spin_until(future.done, 5.0)
        results.append(future.result().results[0])
    assert not any(r.successful for r in results)
    assert all(r.reason for r in results)
    assert 'max_steps' in results[4].reason and 'range' in results[4].reason
    assert harness.spin_until(
        lambda: int(harness.diagnostic('rejected_inputs')) >= rejected_before + 10, 5.0)
    harness.spin_for(0.5)
    assert {f.servos for f in emulator.frames[start:]} == {table.stand_still}, 'nothing sent'
    log = log_path.read_text()
    for reason in ('gait_command.turn = 40 is out of range 0..31',
                   'gait_command.repetitions = 40 is out of range 0..31',
                   'approach_cycle must have 9 genes, got 100',
                   'robot = 7 is an unknown robot',
                   'is robot b; this bridge drives robot a',
                   'team.robot_a.robot = 1',
                   'push_cycle[2].turn = 99 is out of range 0..31'):
        assert reason in log, reason
    assert proc.poll() is None
    future = client.get_parameters(['command_timeout'])
    assert harness.spin_until(future.done, 5.0)
    assert future.result().values[0].double_value == TIMEOUT


def test_unplug_and_replug_recovers_with_the_node(rig, table):
    emulator, proc, harness, _ = rig
    standing(harness, emulator, table)
    harness.gait.publish(GaitCommand(turn=18, repetitions=31))
    assert harness.spin_until(lambda: harness.frames[-1].gait == 18, 5.0)
    assert emulator.wait_frames(len(emulator.frames) + 20, 5.0)
    emulator.unplug()
    before = len(emulator.frames)
    harness.spin_for(0.6)
    t_replug = time.monotonic()
    emulator.replug()
    assert emulator.wait_frames(before + 40, 5.0)
    assert emulator.frames[before].t_sync - t_replug < 2.0
    assert {table.cycle(18)[0], table.cycle(18)[5]} & \
        {f.servos for f in emulator.frames[before:]}, 'the gait continues'
    assert proc.poll() is None, 'no crash, no restart'
    assert harness.spin_until(lambda: int(harness.diagnostic('reconnects') or 0) >= 1
                              and harness.diagnostic('link_state') == 'up', 3.0)
    harness.gait.publish(GaitCommand(turn=18, repetitions=0))


def test_two_bridges_given_one_start_time_start_and_stay_together(tmp_path, table):
    """Item 8: the same start time, the same pulse boundary; every gait cycle re-aligned."""
    emulators, procs, logs = {}, {}, []
    harness = Harness('bridge_test_pair', namespaces=('/robot_a', '/robot_b'))
    try:
        for name in 'ab':
            emulators[name] = StampEmulator(link=str(tmp_path / f'stamp_{name}'),
                                            stand_still=table.stand_still).start()
            logs.append(open(tmp_path / f'bridge_{name}.log', 'w'))
            procs[name] = start_bridge(emulators[name].link, logs[-1], '--robot', name,
                                       '--ros-args', '-r', f'__ns:=/robot_{name}')
        for ns in ('/robot_a', '/robot_b'):
            assert harness.connected(ns=ns)
        team = team_msg(chromosome_msg([(16, 3), (5, 3)], robot=Chromosome.ROBOT_A),
                        chromosome_msg([(27, 6)], robot=Chromosome.ROBOT_B))
        for ns in ('/robot_a', '/robot_b'):
            harness.ns[ns]['team'].publish(team)
        harness.spin_for(0.5)
        start_time = harness.ros_time(1.5)
        answers = [harness.start(ns, start_time=start_time, max_steps=6)
                   for ns in ('/robot_a', '/robot_b')]
        assert all(r.accepted for r in answers), [r.message for r in answers]
        assert answers[0].start_time == answers[1].start_time == start_time
        stall_b = emulators['b']   # one robot loses a window: a resend, a late frame
        assert harness.spin_until(lambda: len(harness.ns['/robot_b']['cycles']) >= 3, 8.0)
        stall_b.unplug()
        harness.spin_for(0.15)
        stall_b.replug()
        assert harness.spin_until(lambda: all(any(c.last for c in harness.ns[ns]['cycles'])
                                              for ns in ('/robot_a', '/robot_b')), 15.0)
        cycles = {ns: {c.step: c for c in harness.ns[ns]['cycles'] if not c.skipped}
                  for ns in ('/robot_a', '/robot_b')}
        first = [cycles[ns][0].header.stamp for ns in ('/robot_a', '/robot_b')]
        t = [s.sec + s.nanosec * 1e-9 for s in first]
        sched = start_time.sec + start_time.nanosec * 1e-9
        assert [cycles[ns][0].scheduled for ns in ('/robot_a', '/robot_b')] == [start_time] * 2
        # a loaded host may start a robot's first cycle a few pulses late (commands.py's
        # ALIGN_TOLERANCE_PULSES), never early; the offset is reported, and matches the stamp
        tol = (ALIGN_TOLERANCE_PULSES + 1) * P
        assert abs(t[0] - t[1]) <= tol, 'the first gait cycle within the align tolerance'
        for ns, ti in zip(('/robot_a', '/robot_b'), t):
            assert -P < ti - sched <= tol
            assert abs(ti - sched - cycles[ns][0].offset_pulses * P) < P
        for step in set(cycles['/robot_a']) & set(cycles['/robot_b']):
            a, b = (cycles[ns][step] for ns in ('/robot_a', '/robot_b'))
            assert a.scheduled == b.scheduled
            ta = a.header.stamp.sec + a.header.stamp.nanosec * 1e-9
            tb = b.header.stamp.sec + b.header.stamp.nanosec * 1e-9
            assert abs(ta - tb) <= (ALIGN_TOLERANCE_PULSES + 1) * P, step
        assert max(c.step for c in harness.ns['/robot_b']['cycles']) == 5
        for name in 'ab':
            assert procs[name].poll() is None
    finally:
        for proc in procs.values():
            stop(proc)
        for log in logs:
            log.close()
        harness.close()
        for emulator in emulators.values():
            emulator.stop()


def run(args, timeout=30):
    return subprocess.run(BRIDGE + args, capture_output=True, text=True, timeout=timeout)


def test_help_needs_no_ros_graph():
    out = run(['--help'])
    assert out.returncode == 0
    for option in ('--port', '--baud', '--stop-bits', '--robot', '--command-timeout',
                   '--max-steps', '--run', '--servo-config', '--dry-run'):
        assert option in out.stdout
    exe = os.path.join(os.environ.get('COLCON_PREFIX_PATH', '').split(os.pathsep)[0],
                       'servobot_bridge', 'lib', 'servobot_bridge', 'stamp_bridge')
    if os.path.exists(exe):
        assert subprocess.run([exe, '--help'], capture_output=True, timeout=30).returncode == 0


@pytest.mark.parametrize('args, message', [
    (['--robot', 'c'], "invalid choice: 'c'"),
    (['--command-timeout', 'nan'], '--command-timeout = nan is out of range 0.1..3600 s'),
    (['--command-timeout', '-1'], '--command-timeout = -1.0 is out of range'),
    (['--baud', '2400'], '--baud must be one of 4800, 9600'),
    (['--stop-bits', '3'], '--stop-bits must be 1 or 2, got 3'),
    (['--max-steps', '0'], '--max-steps = 0 is out of range 1..100000'),
    (['--servo-config', '/nonexistent/servos.yaml'], 'servo config /nonexistent/servos.yaml: '
                                                     'cannot read'),
    (['--gait', '40'], '--gait = 40 is out of range 0..31'),
    (['--dry-run', '--repetitions', '40'], '--repetitions = 40 is only for --gait'),
    (['--dry-run', '--gait', '16', '--repetitions', '32'], '--repetitions = 32 is out of range'),
    (['--port', '/dev/null', '--ros-args', '-p', 'robot:=c'], "robot = 'c' is an unknown robot"),
    (['--port', '/dev/null', '--ros-args', '-p', 'command_timeout:=nan'], 'command_timeout'),
    (['--port', '/dev/null', '--ros-args', '-p', 'prot:=/dev/ttyUSB0'],
     "unknown parameter 'prot' (did you mean 'port'?)"),
])
def test_bad_arguments_exit_2_with_one_line(args, message):
    out = run(args)
    assert out.returncode == 2, out.stderr
    assert message in out.stderr
    assert 'Traceback' not in out.stderr
    lines = out.stderr.strip().splitlines()
    message_lines = [x for x in lines if not x.startswith(('usage:', ' '))]  # argparse usage
    assert len(message_lines) == 1 and message_lines[0].startswith('stamp_bridge: ')


def test_a_bad_servo_config_names_the_field(tmp_path):
    bad = tmp_path / 'servos.yaml'
    bad.write_text("invert: '000000000000'\nback_pulse_us: 1999\n")
    out = run(['--servo-config', str(bad)])
    assert out.returncode == 2
    assert 'servos.yaml: back_pulse_us = 1999 must be an even integer in 500..1500 us' \
        in out.stderr


def test_dry_run_one_command():
    proc = subprocess.Popen(BRIDGE + ['--dry-run', '--gait', '16', '--repetitions', '2'],
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    lines = []
    reader = threading.Thread(target=lambda: lines.extend(proc.stderr), daemon=True)
    reader.start()
    try:
        # a loaded machine may take seconds to start it: time the 2 cycles (1.45 s) from the
        # link coming up, with room for late pulses
        deadline = time.monotonic() + 60.0
        while not any('link up' in line for line in lines) and time.monotonic() < deadline \
                and proc.poll() is None:
            time.sleep(0.05)
        time.sleep(3.0)
        proc.send_signal(signal.SIGINT)
        proc.wait(timeout=10)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
        reader.join(5.0)
    err = ''.join(lines)
    assert proc.returncode == 0, err
    assert 'dry run: emulated Stamp on /dev/pts/' in err
    executed = int(err.split('the emulated Stamp executed ')[1].split()[0])
    assert executed >= 58


def test_run_flag_runs_an_armed_team_as_a_trial(tmp_path, table):
    """--run: the explicit act on the command line; still a bounded trial."""
    team = team_msg(chromosome_msg([(16, 31)], ident=30),
                    chromosome_msg([(1, 1)], robot=Chromosome.ROBOT_B))
    with solo(tmp_path, table, 'bridge_test_run', team, '--robot', 'a', '--run',
              '--max-steps', '2') as (emulator, harness, _, _):
        # the run may start before this harness matched the bridge's frame topic, so the
        # frames are checked frame for frame by the StartRun tests; here the bounded trial
        assert harness.spin_until(lambda: (harness.diagnostic('last_finish') or '').startswith(
            'run 1 finished: 2 gait cycles'), 15.0), harness.diagnostic('last_finish')
        executed = [f.servos for f in emulator.frames]
        walked = [s for s in executed if s != table.stand_still]
        assert walked and set(walked) <= set(table.cycle(16))
        # the cycles it ran, less the held frames it dropped, as it reports them
        finish = re.match(r'run 1 finished: 2 gait cycles \((\d+) skipped, (\d+) pulses',
                          harness.diagnostic('last_finish'))
        skipped, dropped = map(int, finish.groups())
        per_cycle = sum(s != table.stand_still for s in table.cycle(16))
        assert (2 - skipped) * per_cycle - dropped <= len(walked) <= (2 - skipped) * per_cycle
        assert set(executed[-10:]) == {table.stand_still}

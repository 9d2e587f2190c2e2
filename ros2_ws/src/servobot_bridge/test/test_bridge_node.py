"""stamp_bridge as a process, driven over ROS, against the Stamp emulator on a pty.

The emulator behaves like the hardware (instruction timing, 1 ms USB adapter, DTR reset at every
open) and, like a Stamp, is a process of its own (the `stamp` fixtures); tests marked "item N"
are issue 11's, "bumper" issue 9's, "e-stop" issue 10's.
"""
import contextlib
import math
import os
import re
import signal
import subprocess
import sys
import time

from builtin_interfaces.msg import Time
from diagnostic_msgs.msg import DiagnosticArray
import pytest
from rclpy.parameter import Parameter
from rclpy.parameter_client import AsyncParameterClient
from std_msgs.msg import Bool
from std_srvs.srv import Trigger

from servobot_bridge import protocol
from servobot_bridge.commands import ALIGN_TOLERANCE_PULSES
from servobot_bridge.frames import PULSES_PER_CYCLE, load_gait_table
from servobot_msgs.msg import ActivationFrame, Chromosome, GaitCommand, GaitCycle, Gene, Team
from servobot_msgs.srv import StartRun
from servobot_sim import genes
from servobot_testing.genes import chromosome_msg, team_msg
from servobot_testing.graph import TestGraph, latched
from servobot_testing.processes import stop_process

pytestmark = pytest.mark.slow   # processes, DDS discovery, seconds of frames

BRIDGE = [sys.executable, '-m', 'servobot_bridge.bridge_node']
TIMEOUT = 1.0   # the shared bridge's command_timeout, s
MAX_STEPS = 4   # gait cycles of the shared bridge's team trial
P = protocol.PULSE_PERIOD
SHORT = ((16, 1),)   # a push cycle of one straight gait cycle


@pytest.fixture(scope='module')
def table():
    return load_gait_table()


def chromosome(approach, push=SHORT, robot=Chromosome.ROBOT_A, ident=7):
    """This file's chromosomes: robot A's, id 7, one straight gait cycle to push."""
    return chromosome_msg(approach, push, robot=robot, ident=ident)


def team(robot_a, robot_b):
    return team_msg(robot_a, robot_b, partner_scheme=Team.SCHEME_PAL)


class Harness(TestGraph):
    """The test's side of the ROS graph: publishers, subscribers and clients, per namespace."""

    def __init__(self, name='bridge_test', namespaces=('',)):
        super().__init__(name)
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

    def connected(self, timeout=15.0, ns=''):
        side = self.ns[ns]
        pubs = (side['gait'], side['chromosome'], side['team'], side['box'])
        self.spin_until(lambda: all(p.get_subscription_count() > 0 for p in pubs)
                        and side['frames'], timeout,
                        f'the bridge{" in " + ns if ns else ""} to subscribe and send frames')

    def call(self, client, request, timeout=10.0, what=None):
        return super().call(client, request, timeout, what)

    def start(self, ns='', **fields):
        return self.call(self.ns[ns]['start'], StartRun.Request(**fields))

    def diagnostic(self, key, port=None):
        """The newest value of `key` in a bridge's diagnostics (port: the bridge on that port;
        a module's rig may be up beside a test's own bridges)."""
        for msg in reversed(self.diagnostics):
            for status in msg.status:
                if port is not None and status.hardware_id != port:
                    continue
                for kv in status.values:
                    if kv.key == key:
                        return kv.value
        return None

    def run_cycles(self, response, ns=''):
        return [c for c in self.ns[ns]['cycles'] if c.run == response.run]

    def ros_time(self, seconds_ahead):
        t = self.node.get_clock().now().nanoseconds / 1e9 + seconds_ahead
        return Time(sec=int(t), nanosec=int((t % 1) * 1e9))


def start_bridge(port, log, *args):
    return subprocess.Popen(BRIDGE + ['--port', port, *args], stdout=log, stderr=log,
                            env=dict(os.environ, PYTHONUNBUFFERED='1'))


@contextlib.contextmanager
def solo(stamp, tmp_path, name, team_, *args):
    """An emulated Stamp, a harness that latched `team_` first, then a stamp_bridge with
    `args`."""
    emulator = stamp()
    harness = Harness(name)
    log = open(tmp_path / 'bridge.log', 'w')
    proc = None
    try:
        harness.team.publish(team_)     # before the bridge exists
        proc = start_bridge(emulator.link, log, *args)
        harness.connected()
        yield emulator, harness, proc, tmp_path / 'bridge.log'
    finally:
        if proc is not None:
            stop_process(proc)
        log.close()
        harness.close()


@pytest.fixture(scope='module')
def rig(tmp_path_factory, module_stamp, module_domain):
    """One emulated Stamp (its bumper open), one stamp_bridge (robot a), one harness."""
    tmp = tmp_path_factory.mktemp('bridge')
    emulator = module_stamp()
    log_path = tmp / 'bridge.log'
    log = open(log_path, 'w')
    proc = start_bridge(emulator.link, log, '--robot', 'a', '--command-timeout', str(TIMEOUT))
    harness = Harness()
    try:
        harness.connected()
        yield emulator, proc, harness, log_path
    finally:
        harness.close()
        stop_process(proc)
        log.close()


def standing(harness, emulator, table):
    """Wait until the bridge stands still (the last test's command is over); frames so far."""
    harness.gait.publish(GaitCommand(turn=0, repetitions=0))
    harness.spin_until(lambda: len(emulator.frames) > 5 and {
        f.servos for f in emulator.frames[-5:]} == {table.stand_still}, 8.0,
        'the Stamp to stand still')
    return len(emulator.frames)


def frames_after(emulator, t, count, harness, timeout=10.0):
    """The first `count` frames the Stamp executed after monotonic time t (awaited)."""
    harness.spin_until(lambda: sum(f.t_sync > t for f in emulator.frames) >= count, timeout,
                       f'{count} frames of the Stamp')
    return [f for f in emulator.frames if f.t_sync > t][:count]


def run_from(emulator, start, table):
    """Executed servos from `start`, and where the first non-stand-still frame is."""
    servos = [f.servos for f in emulator.frames[start:]]
    first = next(i for i, s in enumerate(servos) if s != table.stand_still)
    return servos, first


def assert_run_frames(harness, emulator, table, response, gaits, ns=''):
    """The run's frames as the bridge published them (ActivationFrame: gait, pulse) and as the
    Stamp executed them: each frame is its gait's frame for its pulse; the cycles ran `gaits` in
    order (the GaitCycle reports, skipped cycles standing); within a cycle only held frames (equal
    to the two before) are missing, at most ALIGN_TOLERANCE_PULSES (commands._drop_frames); and
    what was published is what the Stamp executed, in order. The drops and skips are the
    design's catch-up for a bridge behind its schedule: the bridge is a process of a busy host,
    as a real PC is (the Stamp is a process of its own and does not fall behind)."""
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


def wait_run_end(harness, emulator, response, table, ns=''):
    """Until the run's last gait cycle has been executed, and some standing after it (the
    GaitCycle `last` comes as that cycle starts), and the bridge's frames of it have all
    arrived here: the published frames end with 10 standing ones after the run's last walked
    one, as the executed ones do."""
    side = harness.ns[ns]
    harness.spin_until(lambda: any(c.last for c in side['cycles'] if c.run == response.run),
                       15.0, f'the last gait cycle of run {response.run}')
    n = len(emulator.frames)
    harness.spin_until(lambda: len(emulator.frames) >= n + PULSES_PER_CYCLE + 10, 10.0,
                       'the Stamp to run the last cycle and stand')
    t0 = _seconds(response.start_time) - P / 2

    def published_stand_after_the_run():
        run = [f for f in side['frames'] if _seconds(f.header.stamp) >= t0]
        walked = [k for k, f in enumerate(run) if f.gait != 0]
        return walked and len(run) - walked[-1] > 10 and \
            {f.servos for f in run[walked[-1] + 1:]} == {table.stand_still}
    harness.spin_until(published_stand_after_the_run, 10.0,
                       "the bridge's published frames of the run's end")


def test_a_latched_team_only_arms_and_start_runs_a_bounded_trial(stamp, tmp_path, table):
    """Item 8: a fresh bridge that finds an old elite team latched must not walk away with it."""
    a = chromosome([(26, 31)], robot=Chromosome.ROBOT_A)
    b = chromosome([(16, 2), (20, 1)], robot=Chromosome.ROBOT_B, ident=12)
    with solo(stamp, tmp_path, 'bridge_test_latched', team(a, b), '--robot', 'b') as (
            emulator, harness, proc, log_path):
        harness.spin_until(lambda: 'trial 12' in (harness.diagnostic('command_armed') or ''),
                           5.0, 'the bridge to arm trial 12')
        # armed, it does not walk: 40 frames of the Stamp after it said so all stand
        assert {f.servos for f in frames_after(emulator, time.monotonic(), 40, harness)} == \
            {table.stand_still}, 'armed, standing'
        assert {f.servos for f in emulator.frames} == {table.stand_still}
        response = harness.start(max_steps=3)
        assert response.accepted, response.message
        assert (response.kind, response.max_steps, response.run) == ('trial', 3, 1)
        assert response.pulse_period == protocol.pulse_period(9600, 2)
        assert response.align_tolerance_pulses == ALIGN_TOLERANCE_PULSES
        wait_run_end(harness, emulator, response, table)
        # robot b ran its chromosome for 3 cycles, then the trial ended
        assert_run_frames(harness, emulator, table, response, [16, 16, 20])
        assert {f.servos for f in emulator.frames[-10:]} == {table.stand_still}
        assert [(c.step, c.gait) for c in harness.cycles] == [(0, 16), (1, 16), (2, 20)]
        assert {c.robot for c in harness.cycles} == {Chromosome.ROBOT_B}
        # Ctrl-C in mid walk leaves it standing
        harness.start()
        swing = table.cycle(16)[3]
        harness.spin_until(lambda: emulator.frames[-1].servos == swing, 5.0, 'a swing frame')
        proc.send_signal(signal.SIGINT)
        assert proc.wait(10) == 0
        assert 'sent robot b a stand-still frame; port closed' in log_path.read_text(), \
            'the Stamp acknowledged it'
        emulator.wait(lambda: emulator.frames[-1].servos == table.stand_still, 5.0,
                      "the bridge's stand-still frame")


def test_five_gene_chromosome_frame_for_frame(rig, table):
    emulator, proc, harness, _ = rig
    approach = [(16, 1), (20, 1), (5, 1), (31, 1), (1, 1)]
    standing(harness, emulator, table)
    response = harness.start(chromosome=chromosome(approach), max_steps=6)
    assert response.accepted, response.message
    assert response.kind == 'trial'
    wait_run_end(harness, emulator, response, table)
    assert_run_frames(harness, emulator, table, response, [16, 20, 5, 31, 1, 16])
    assert proc.poll() is None


def test_team_runs_approach_then_push_after_box_contact(rig, table):
    emulator, _, harness, _ = rig
    a = chromosome([(16, 31)], push=[(31, 31)], robot=Chromosome.ROBOT_A, ident=21)
    b = chromosome([(1, 31)], push=[(2, 31)], robot=Chromosome.ROBOT_B)
    standing(harness, emulator, table)
    harness.team.publish(team(a, b))
    harness.spin_until(lambda: 'trial 21' in (harness.diagnostic('command_armed') or ''), 5.0,
                       'the bridge to arm trial 21')
    response = harness.start(max_steps=MAX_STEPS)
    assert response.accepted
    # the contact comes in the run's second gait cycle
    harness.spin_until(lambda: any(c.step >= 1 for c in harness.run_cycles(response)), 10.0,
                       "the run's second gait cycle")
    t_contact = harness.ros_time(0.0)
    harness.box.publish(Bool(data=True))
    wait_run_end(harness, emulator, response, table)
    cycles = harness.run_cycles(response)
    gaits = [c.gait for c in cycles]
    k = gaits.index(31) if 31 in gaits else len(gaits)
    assert 1 <= k < MAX_STEPS and gaits == [16] * k + [31] * (MAX_STEPS - k), gaits
    # a bridge behind its schedule may skip a cycle to keep it (it stands through it): the
    # frames are those of the cycles it ran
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
    harness.spin_until(lambda: harness.bumper and harness.bumper[-1].data is False, 3.0,
                       'bumper open on /bumper')
    response = harness.start(chromosome=chromosome([(16, 31)], push=[(31, 31)]), max_steps=5)
    assert response.accepted
    harness.spin_until(lambda: any(c.step >= 1 for c in harness.run_cycles(response)), 10.0,
                       "the run's second gait cycle")
    t_closed = harness.ros_time(0.0)
    emulator.set_bumper(True)
    harness.spin_until(lambda: harness.bumper[-1].data is True, 3.0, 'bumper closed on /bumper')
    harness.spin_until(lambda: any(c.gait == 31 for c in harness.run_cycles(response)), 5.0,
                       'the push cycle')
    emulator.set_bumper(False)
    harness.spin_until(lambda: harness.bumper[-1].data is False, 3.0, 'bumper open again')
    wait_run_end(harness, emulator, response, table)
    cycles = harness.run_cycles(response)
    gaits = [c.gait for c in cycles]
    k = gaits.index(31)
    assert gaits == [16] * k + [31] * (5 - k), gaits
    assert [c.cycle for c in cycles] == [0] * k + [1] * (5 - k)
    # a bridge behind its schedule may skip a cycle to keep it (it stands through it): the
    # frames are those of the cycles it ran
    assert_run_frames(harness, emulator, table, response,
                      [c.gait for c in cycles if not c.skipped])
    # push from the next gait cycle: the one running when the switch closed (+ the debounce
    # and the status that reports it) finished on the approach cycle
    assert _seconds(cycles[k].header.stamp) > _seconds(t_closed)
    assert _seconds(cycles[k - 1].header.stamp) < _seconds(t_closed) + 0.3, \
        'push from the next gait cycle'
    # the bridge never listens to its own bumper
    assert harness.node.count_subscribers('/bumper') == 1, 'only the harness subscribes'


def test_the_bumper_starts_and_ends_a_regain_layouts_regain_cycle(rig, table):
    """Issue 21: with a regain chromosome the bridge's controller, driven by the bumper at every
    status, runs the regain cycle after N push gait cycles without the switch closing, and the
    push cycle again after it closes, each from its first gene."""
    emulator, _, harness, _ = rig
    standing(harness, emulator, table)
    harness.spin_until(lambda: harness.bumper and harness.bumper[-1].data is False, 3.0,
                       'bumper open on /bumper')
    msg = chromosome([(16, 31)], push=[(17, 1), (18, 1), (19, 1), (20, 1), (21, 1)])
    msg.layout = Chromosome.LAYOUT_REGAIN
    msg.regain_cycle = [Gene(turn=t, repetitions=1) for t in (1, 2, 3, 4, 5, 6, 7, 8, 9)]
    response = harness.start(chromosome=msg, max_steps=14)
    assert response.accepted, response.message

    def run():
        return harness.run_cycles(response)
    harness.spin_until(lambda: any(c.step >= 1 for c in run()), 10.0, "the run's second cycle")

    emulator.set_bumper(True)
    harness.spin_until(lambda: harness.bumper[-1].data is True, 3.0, 'bumper closed')
    harness.spin_until(lambda: any(c.cycle == genes.PUSH for c in run()), 5.0, 'push cycle')
    emulator.set_bumper(False)
    harness.spin_until(lambda: harness.bumper[-1].data is False, 3.0, 'bumper open')
    harness.spin_until(lambda: any(c.cycle == genes.REGAIN for c in run()), 10.0,
                       'the regain cycle, N push gait cycles later')
    n = len(run())
    emulator.set_bumper(True)
    harness.spin_until(lambda: harness.bumper[-1].data is True, 3.0, 'bumper closed again')
    harness.spin_until(lambda: any(c.cycle == genes.PUSH for c in run()[n:]), 5.0,
                       'the push cycle again')
    emulator.set_bumper(False)
    wait_run_end(harness, emulator, response, table)
    cycles = [(c.cycle, c.gait) for c in run()]
    k = [c for c, _ in cycles].index(genes.PUSH)
    r = [c for c, _ in cycles].index(genes.REGAIN)
    assert cycles[:k] == [(genes.APPROACH, 16)] * k and cycles[k][1] == 17   # push: gene 0
    assert r - k >= genes.REGAIN_AFTER, cycles                # N push cycles, at least
    assert cycles[r][1] == 1, cycles                          # regain: gene 0
    back = [c for c, _ in cycles[r:]].index(genes.PUSH) + r
    assert all(c == genes.REGAIN for c, _ in cycles[r:back])
    assert cycles[back][1] == 17, cycles                      # push again: gene 0


def test_bumper_messages_renew_no_lease(rig, table):
    """A streamed chromosome stops when it is no longer streamed, bumper closed or not."""
    emulator, _, harness, _ = rig
    start = standing(harness, emulator, table)
    emulator.set_bumper(True)
    try:
        harness.chromosome.publish(chromosome([(24, 31)], push=[(24, 31)], ident=8))
        harness.spin_until(lambda: 'stream 8' in (harness.diagnostic('command_armed') or ''),
                           5.0, 'the bridge to arm stream 8')
        response = harness.start()
        assert response.accepted and response.kind == 'stream' and response.max_steps == 0
        t_start = time.monotonic()
        # the lease (command_timeout) ends the stream TIMEOUT after its last message, here
        # its only one: from TIMEOUT + 0.6 s on, every frame the Stamp runs stands
        after = frames_after(emulator, t_start + TIMEOUT + 0.6, 12, harness)
    finally:
        emulator.set_bumper(False)
    frames = emulator.frames[start:]
    walking = [f for f in frames if f.servos != table.stand_still]
    assert walking, 'it walked first'
    assert {f.servos for f in after} == {table.stand_still}
    harness.spin_until(lambda: 'command timeout' in (harness.diagnostic('last_stop') or ''),
                       3.0, "the bridge's report of the command timeout")


def test_a_streamed_chromosome_keeps_its_lease_while_it_is_streamed(rig, table):
    emulator, _, harness, _ = rig
    start = standing(harness, emulator, table)
    msg = chromosome([(18, 31)], ident=9)
    harness.chromosome.publish(msg)
    harness.spin_until(lambda: 'stream 9' in (harness.diagnostic('command_armed') or ''), 5.0,
                       'the bridge to arm stream 9')
    assert harness.start().kind == 'stream'
    harness.spin_for(TIMEOUT * 3, every=TIMEOUT / 4,
                     action=lambda: harness.chromosome.publish(msg))
    last_sent = time.monotonic()
    frames = emulator.frames[start:]
    last = frames[-10:]
    assert {f.servos for f in last} <= set(table.cycle(18)), 'still running'
    assert not {f.servos for f in last} <= {table.stand_still}
    # no more messages: the lease ends TIMEOUT after the last one
    after = frames_after(emulator, last_sent + TIMEOUT + 0.6, 10, harness)
    assert {f.servos for f in after} == {table.stand_still}


def walk_end(servos, first, table):
    """Where a walk that starts at `first` ends: the first gait cycle after it all standing."""
    return next((first + 29 * m for m in range(1, 20)
                 if len(servos) >= first + 29 * (m + 1)
                 and set(servos[first + 29 * m:first + 29 * (m + 1)]) == {table.stand_still}),
                None)


def test_resent_gait_commands_keep_walking_and_their_log_lines_are_throttled(rig, table):
    """Item 2: a teleop at 10 Hz must not restart the gait cycle; the last command still ends."""
    emulator, _, harness, log_path = rig
    start = standing(harness, emulator, table)
    lines_before = log_path.read_text().count('gait_command: gait 19 for 1 cycles')
    harness.spin_for(3.0, every=0.1,
                     action=lambda: harness.gait.publish(GaitCommand(turn=19, repetitions=1)))
    last_sent = len(emulator.frames)
    harness.spin_until(lambda: walk_end(*run_from(emulator, start, table), table) is not None,
                       5.0, 'the walk to end')
    servos, first = run_from(emulator, start, table)
    walk = list(table.cycle(19)) * 10
    stop = walk_end(servos, first, table)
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
    harness.spin_until(lambda: emulator.frames[-1].servos == swing, 5.0, 'a swing frame')
    assert harness.call(harness.ns['']['stop'], Trigger.Request()).success
    answered = time.monotonic()
    # the bridge stood before it answered: what the Stamp executes from the next pulse on (the
    # frame in flight may still run) stands, however long the answer took to come back
    after = frames_after(emulator, answered + 2 * P, 6, harness)
    assert set(f.servos for f in after) == {table.stand_still}, 'from the next pulse on'
    # the e-stop: stands, refuses commands and starts, until released
    harness.gait.publish(GaitCommand(turn=16, repetitions=31))
    harness.spin_until(lambda: emulator.frames[-1].servos == swing, 5.0, 'a swing frame')
    harness.estop.publish(Bool(data=True))
    # a topic: its delivery time is the host's, not the bridge's; from the moment the bridge
    # logged it (the log line comes after the stand), what the Stamp executes stands
    harness.spin_until(lambda: 'e-stop engaged (/estop)' in log_path.read_text(), 5.0,
                       "the bridge's log of the e-stop")
    engaged = time.monotonic()
    after = frames_after(emulator, engaged + 2 * P, 6, harness)
    assert set(f.servos for f in after) == {table.stand_still}, 'from the next pulse on'
    rejections = log_path.read_text().count('rejected gait_command, not sent: e-stop engaged')
    harness.gait.publish(GaitCommand(turn=16, repetitions=31))
    response = harness.start(chromosome=chromosome([(16, 3)]))
    assert not response.accepted and 'e-stop engaged' in response.message
    # the bridge's report that the command arrived and was refused; then 20 frames that stand
    harness.spin_until(lambda: log_path.read_text().count(
        'rejected gait_command, not sent: e-stop engaged') > rejections, 5.0,
        'the refused gait command in the log')
    refused = time.monotonic()
    assert {f.servos for f in frames_after(emulator, refused, 20, harness)} == \
        {table.stand_still}
    harness.spin_until(lambda: 'e-stop engaged' in _status_message(harness), 3.0,
                       'the e-stop in the diagnostics')
    harness.estop.publish(Bool(data=False))
    # another topic than gait_command: no order between them, so wait for the release
    harness.spin_until(lambda: 'e-stop released' in log_path.read_text(), 5.0,
                       "the bridge's log of the release")
    harness.gait.publish(GaitCommand(turn=16, repetitions=1))
    harness.spin_until(lambda: emulator.frames[-1].servos == swing, 5.0, 'a swing frame')
    log = log_path.read_text()
    assert 'e-stop engaged (/estop)' in log and 'e-stop released' in log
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
    harness.spin_until(lambda: harness.diagnostic('rejected_inputs') is not None, 3.0,
                       "the bridge's diagnostics")
    rejected_before = int(harness.diagnostic('rejected_inputs'))
    start = standing(harness, emulator, table)
    harness.gait.publish(GaitCommand(turn=40, repetitions=1))
    harness.gait.publish(GaitCommand(turn=16, repetitions=40))
    long_cycle = chromosome([(16, 1)])
    long_cycle.approach_cycle = [Gene(turn=16, repetitions=1)] * 100
    harness.chromosome.publish(long_cycle)
    harness.chromosome.publish(chromosome([(16, 1)], robot=7))
    harness.chromosome.publish(chromosome([(16, 1)], robot=Chromosome.ROBOT_B))
    bad_team = team(chromosome([(16, 1)], robot=Chromosome.ROBOT_B),
                    chromosome([(16, 1)], robot=Chromosome.ROBOT_B))
    harness.team.publish(bad_team)
    turn_99 = chromosome([(16, 1)])
    turn_99.push_cycle[2] = Gene(turn=99, repetitions=1)
    harness.chromosome.publish(turn_99)
    refused = [harness.start(chromosome=chromosome([(16, 1)], robot=Chromosome.ROBOT_B)),
               harness.start(chromosome=chromosome([(16, 1)]),
                             start_time=harness.ros_time(-2.0)),
               harness.start(chromosome=chromosome([(16, 1)]),
                             start_time=harness.ros_time(120.0))]
    soon = harness.ros_time(1.0)   # 1 s ahead, written with 3 s of nanoseconds: not a time
    refused.append(harness.start(chromosome=chromosome([(16, 1)]), start_time=Time(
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
        harness.spin_until(future.done, 5.0, f'the answer to setting {name}')
        results.append(future.result().results[0])
    assert not any(r.successful for r in results)
    assert all(r.reason for r in results)
    assert 'max_steps' in results[4].reason and 'range' in results[4].reason
    # the bridge's own count: all ten bad inputs arrived and were rejected; then 10 frames
    # more of the Stamp, all standing
    harness.spin_until(
        lambda: int(harness.diagnostic('rejected_inputs')) >= rejected_before + 10, 5.0,
        'the bridge to count the ten rejected inputs')
    frames_after(emulator, time.monotonic(), 10, harness)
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
    harness.spin_until(future.done, 5.0, 'the value of command_timeout')
    assert future.result().values[0].double_value == TIMEOUT


def test_unplug_and_replug_recovers_with_the_node(rig, table):
    emulator, proc, harness, log_path = rig
    standing(harness, emulator, table)
    harness.gait.publish(GaitCommand(turn=18, repetitions=31))
    harness.spin_until(lambda: harness.frames[-1].gait == 18, 5.0, 'frames of gait 18')
    assert emulator.wait_frames(len(emulator.frames) + 20, 5.0)
    lost = log_path.read_text().count('serial link lost')
    emulator.unplug()
    before = len(emulator.frames)
    harness.spin_until(lambda: log_path.read_text().count('serial link lost') > lost, 5.0,
                       'the bridge to see the unplug')
    t_replug = time.monotonic()
    emulator.replug()
    assert emulator.wait_frames(before + 40, 5.0)
    assert emulator.frames[before].t_sync - t_replug < 2.0
    assert {table.cycle(18)[0], table.cycle(18)[5]} & \
        {f.servos for f in emulator.frames[before:]}, 'the gait continues'
    assert proc.poll() is None, 'no crash, no restart'
    harness.spin_until(lambda: int(harness.diagnostic('reconnects') or 0) >= 1
                       and harness.diagnostic('link_state') == 'up', 3.0,
                       'diagnostics: reconnected and up')
    harness.gait.publish(GaitCommand(turn=18, repetitions=0))


def test_two_bridges_given_one_start_time_start_and_stay_together(stamp, tmp_path, table):
    """Item 8: the same start time, the same pulse boundary; every gait cycle re-aligned."""
    emulators, procs, logs = {}, {}, []
    harness = Harness('bridge_test_pair', namespaces=('/robot_a', '/robot_b'))
    try:
        for name in 'ab':
            emulators[name] = stamp(f'stamp_{name}')
            logs.append(open(tmp_path / f'bridge_{name}.log', 'w'))
            procs[name] = start_bridge(emulators[name].link, logs[-1], '--robot', name,
                                       '--ros-args', '-r', f'__ns:=/robot_{name}')
        for ns in ('/robot_a', '/robot_b'):
            harness.connected(ns=ns)
        pair = team(chromosome([(16, 3), (5, 3)], robot=Chromosome.ROBOT_A),
                    chromosome([(27, 6)], robot=Chromosome.ROBOT_B))
        for ns in ('/robot_a', '/robot_b'):
            harness.ns[ns]['team'].publish(pair)
        harness.spin_until(lambda: all('trial 7' in (harness.diagnostic(
            'command_armed', emulators[r].link) or '') for r in 'ab'), 5.0,
                           'both bridges to arm the team')
        start_time = harness.ros_time(1.5)
        answers = [harness.start(ns, start_time=start_time, max_steps=6)
                   for ns in ('/robot_a', '/robot_b')]
        assert all(r.accepted for r in answers), [r.message for r in answers]
        assert answers[0].start_time == answers[1].start_time == start_time
        stall_b = emulators['b']   # one robot loses a window: a resend, a late frame
        harness.spin_until(lambda: len(harness.ns['/robot_b']['cycles']) >= 3, 8.0,
                           "robot b's third gait cycle")
        stall_b.unplug()
        stall_b.wait_pulses(6)   # the cable out for 6 of the Stamp's pulses
        stall_b.replug()
        harness.spin_until(lambda: all(any(c.last for c in harness.ns[ns]['cycles'])
                                       for ns in ('/robot_a', '/robot_b')), 15.0,
                           "both robots' last gait cycles")
        cycles = {ns: {c.step: c for c in harness.ns[ns]['cycles'] if not c.skipped}
                  for ns in ('/robot_a', '/robot_b')}
        first = [cycles[ns][0].header.stamp for ns in ('/robot_a', '/robot_b')]
        t = [s.sec + s.nanosec * 1e-9 for s in first]
        sched = start_time.sec + start_time.nanosec * 1e-9
        assert [cycles[ns][0].scheduled for ns in ('/robot_a', '/robot_b')] == [start_time] * 2
        # a bridge behind its schedule may start a robot's first cycle a few pulses late
        # (commands.py's ALIGN_TOLERANCE_PULSES), never early; the offset is reported, and
        # matches the stamp
        tol = (ALIGN_TOLERANCE_PULSES + 1) * P
        assert abs(t[0] - t[1]) <= tol, 'the first gait cycle within the align tolerance'
        for ns, ti in zip(('/robot_a', '/robot_b'), t):
            assert -P < ti - sched <= tol
            assert abs(ti - sched - cycles[ns][0].offset_pulses * P) < P
        # after robot b's stall, its bridge re-aligns each cycle within the tolerance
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
            stop_process(proc)
        for log in logs:
            log.close()
        harness.close()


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
    harness = Harness('bridge_test_dry_run')

    def finished():
        """The dry run's own diagnostics (its port is its emulator's pty: other bridges may be
        up) in mode 'idle': its command, set before the node spins, is over (58 frames sent)."""
        return any(status.hardware_id.startswith('/dev/pts/') and any(
            kv.key == 'command_mode' and kv.value == 'idle' for kv in status.values)
            for msg in harness.diagnostics for status in msg.status)
    try:
        harness.spin_until(lambda: proc.poll() is not None or finished(), 60.0,
                           'the dry run to finish its gait command')
        proc.send_signal(signal.SIGINT)
        _, err = proc.communicate(timeout=10)
    finally:
        harness.close()
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert proc.returncode == 0, err
    assert 'dry run: emulated Stamp on /dev/pts/' in err
    executed = int(err.split('the emulated Stamp executed ')[1].split()[0])
    assert executed >= 58


def test_run_flag_runs_an_armed_team_as_a_trial(stamp, tmp_path, table):
    """--run: the explicit act on the command line; still a bounded trial."""
    pair = team(chromosome([(16, 31)], ident=30), chromosome([(1, 1)], robot=Chromosome.ROBOT_B))
    with solo(stamp, tmp_path, 'bridge_test_run', pair, '--robot', 'a', '--run',
              '--max-steps', '2') as (emulator, harness, _, _):
        # the run may start before this harness matched the bridge's frame topic, so the
        # frames are checked frame for frame by the StartRun tests; here the bounded trial
        harness.spin_until(lambda: (harness.diagnostic('last_finish', emulator.link)
                                    or '').startswith('run 1 finished: 2 gait cycles'), 15.0,
                           "the bridge's report of run 1's end")
        frames_after(emulator, time.monotonic(), 10, harness)   # and standing after it
        executed = [f.servos for f in emulator.frames]
        walked = [s for s in executed if s != table.stand_still]
        assert walked and set(walked) <= set(table.cycle(16))
        # the cycles it ran, less the held frames it dropped, as it reports them
        finish = re.match(r'run 1 finished: 2 gait cycles \((\d+) skipped, (\d+) pulses',
                          harness.diagnostic('last_finish', emulator.link))
        skipped, dropped = map(int, finish.groups())
        per_cycle = sum(s != table.stand_still for s in table.cycle(16))
        assert (2 - skipped) * per_cycle - dropped <= len(walked) <= (2 - skipped) * per_cycle
        assert set(executed[-10:]) == {table.stand_still}


def test_a_stamp_running_another_robots_firmware_is_refused_naming_both(stamp, tmp_path):
    """Issue 19: a swapped cable. robot a's bridge on robot b's Stamp never drives it; robot
    b's bridge on it does; an old firmware without the id is driven, with a warning."""
    swapped, old = stamp('stamp_b', robot='b'), stamp('stamp_old')
    harness = Harness('bridge_test_swapped')
    logs = {name: tmp_path / f'{name}.log' for name in ('a', 'b', 'old')}
    files = {name: open(path, 'w') for name, path in logs.items()}
    procs = [start_bridge(swapped.link, files['a'], '--robot', 'a')]
    try:
        harness.spin_until(lambda: harness.diagnostic('link_state', swapped.link)
                           == 'wrong_robot', 30.0, "robot a's bridge to refuse robot b's Stamp")
        text = logs['a'].read_text()
        assert (f"the Stamp on {swapped.link} runs robot b's firmware, but this bridge drives "
                'robot a: swapped cables?') in text, text
        assert swapped.frames == [], 'not a single frame to the wrong robot'
        assert procs[0].poll() is None
        stop_process(procs.pop())
        procs.append(start_bridge(swapped.link, files['b'], '--robot', 'b'))
        procs.append(start_bridge(old.link, files['old'], '--robot', 'a'))
        harness.spin_until(lambda: harness.diagnostic('link_state', swapped.link) == 'up'
                           and harness.diagnostic('link_state', old.link) == 'up', 30.0,
                           'both bridges up')
        assert swapped.wait_frames(10, 10.0) and old.wait_frames(10, 10.0)
        assert 'robot id' not in logs['b'].read_text()
        assert (f'the Stamp on {old.link} reports no robot id (firmware older than the id): '
                'not checked that it is robot a') in logs['old'].read_text()
    finally:
        for proc in procs:
            stop_process(proc)
        for file in files.values():
            file.close()

"""stamp_bridge as a process, driven over ROS, against the Stamp emulator on a pty."""
import math
import os
import signal
import subprocess
import sys
import time

from diagnostic_msgs.msg import DiagnosticArray
import pytest
import rclpy
from rclpy.executors import SingleThreadedExecutor
from rclpy.parameter import Parameter
from rclpy.parameter_client import AsyncParameterClient
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from std_msgs.msg import Bool

from servobot_bridge.emulator import StampEmulator
from servobot_bridge.frames import load_gait_table
from servobot_msgs.msg import ActivationFrame, Chromosome, GaitCommand, Gene, Team
from servobot_sim import genes

pytestmark = pytest.mark.slow   # processes, DDS discovery, seconds of frames

BRIDGE = [sys.executable, '-m', 'servobot_bridge.bridge_node']
TIMEOUT = 1.0   # the shared bridge's command_timeout, s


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


def expected(table, approach, push=((16, 1),), cycles=5, contact_after=None):
    pad = [(0, 0)] * genes.GENES_PER_CYCLE
    controller = genes.CycleController(genes.genes_from_cycles((list(approach) + pad)[:9],
                                                               (list(push) + pad)[:9]))
    out = []
    for k in range(cycles):
        if k == contact_after:
            controller.touch_box()
        out.extend(table.cycle(controller.next_gait()))
    return out


class Harness:
    """The test's side of the ROS graph: command publishers, frame and diagnostics subscribers."""

    def __init__(self, name='bridge_test'):
        self.context = rclpy.Context()
        rclpy.init(context=self.context)
        self.node = rclpy.create_node(name, context=self.context)
        self.executor = SingleThreadedExecutor(context=self.context)
        self.executor.add_node(self.node)
        latched = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE,
                             durability=DurabilityPolicy.TRANSIENT_LOCAL)
        self.gait = self.node.create_publisher(GaitCommand, 'gait_command', 10)
        self.chromosome = self.node.create_publisher(Chromosome, 'chromosome', 10)
        self.team = self.node.create_publisher(Team, 'team', latched)
        self.box = self.node.create_publisher(Bool, 'box_contact', 10)
        self.frames = []
        self.diagnostics = []
        self.node.create_subscription(ActivationFrame, 'activation_frame',
                                      self.frames.append, 200)
        self.node.create_subscription(DiagnosticArray, '/diagnostics',
                                      self.diagnostics.append, 10)

    def spin_until(self, predicate, timeout):
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            if predicate():
                return True
            self.executor.spin_once(timeout_sec=0.05)
        return predicate()

    def spin_for(self, seconds, renew=False):
        """Spin; with renew, keep a chromosome's lease alive with box_contact False."""
        end = time.monotonic() + seconds
        next_renew = 0.0
        while time.monotonic() < end:
            if renew and time.monotonic() >= next_renew:
                self.box.publish(Bool(data=False))
                next_renew = time.monotonic() + TIMEOUT / 4
            self.executor.spin_once(timeout_sec=0.02)

    def connected(self, timeout=10.0):
        pubs = (self.gait, self.chromosome, self.team, self.box)
        return self.spin_until(lambda: all(p.get_subscription_count() > 0 for p in pubs)
                               and self.frames, timeout)

    def diagnostic(self, key):
        for msg in reversed(self.diagnostics):
            for status in msg.status:
                for kv in status.values:
                    if kv.key == key:
                        return kv.value
        return None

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


@pytest.fixture(scope='module')
def rig(tmp_path_factory, table):
    """One emulator, one stamp_bridge process (robot a, command_timeout 1 s), one harness."""
    tmp = tmp_path_factory.mktemp('bridge')
    emulator = StampEmulator(link=str(tmp / 'stamp'), stand_still=table.stand_still).start()
    log_path = tmp / 'bridge.log'
    log = open(log_path, 'w')
    proc = start_bridge(emulator.link, log, '--robot', 'a', '--command-timeout', str(TIMEOUT))
    harness = Harness()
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
    assert harness.spin_until(lambda: len(emulator.frames) > 5 and {
        f.servos for f in emulator.frames[-5:]} == {table.stand_still}, 5.0)
    return len(emulator.frames)


def run_from(emulator, start, table):
    """Executed servos from `start`, and where the first non-stand-still frame is."""
    servos = [f.servos for f in emulator.frames[start:]]
    first = next(i for i, s in enumerate(servos) if s != table.stand_still)
    return servos, first


def test_five_gene_chromosome_frame_for_frame(rig, table):
    emulator, proc, harness, _ = rig
    approach = [(16, 1), (20, 1), (5, 1), (31, 1), (1, 1)]
    want = expected(table, approach, cycles=6)
    start = standing(harness, emulator, table)
    published_before = len(harness.frames)
    t0 = time.monotonic()
    harness.chromosome.publish(chromosome_msg(approach))
    assert harness.spin_until(lambda: any(f.gait == 20 for f in harness.frames), 5.0)
    end = time.monotonic() + 15.0   # until all six cycles ran and were published
    while time.monotonic() < end and (len(emulator.frames) < start + 29 * 6 + 40
                                      or len(harness.frames) < published_before + 29 * 6 + 40):
        harness.spin_for(0.25, renew=True)
    servos, first = run_from(emulator, start, table)
    assert all(s == table.stand_still for s in servos[:first])
    assert emulator.frames[start + first].t_sync > t0
    assert servos[first:first + 29 * 6] == want, 'the Stamp ran the chromosome frame for frame'
    # ...and every frame sent was published, with its gait and pulse
    published = [(f.servos, f.gait, f.pulse) for f in harness.frames]
    gaits = [16, 20, 5, 31, 1, 16]
    run = [(s, gaits[i // 29], i % 29) for i, s in enumerate(want)]
    text = ' '.join(map(str, published))
    assert ' '.join(map(str, run)) in text
    assert {f.robot for f in harness.frames} == {Chromosome.ROBOT_A}
    harness.gait.publish(GaitCommand(turn=16, repetitions=0))   # cancel
    assert proc.poll() is None


def test_team_runs_approach_then_push_after_box_contact(rig, table):
    emulator, _, harness, _ = rig
    a = chromosome_msg([(16, 31)], push=[(31, 31)], robot=Chromosome.ROBOT_A)
    b = chromosome_msg([(1, 31)], push=[(2, 31)], robot=Chromosome.ROBOT_B)
    start = standing(harness, emulator, table)
    harness.team.publish(team_msg(a, b))
    harness.spin_for(1.2, renew=True)
    contact_at = len(emulator.frames)
    harness.box.publish(Bool(data=True))
    harness.spin_for(3.0, renew=True)
    harness.gait.publish(GaitCommand(turn=16, repetitions=0))
    harness.spin_for(0.2)
    servos, first = run_from(emulator, start, table)
    servos = servos[first:]
    approach, push = list(table.cycle(16)), list(table.cycle(31))
    k = 0
    while servos[29 * k:29 * (k + 1)] == approach:
        k += 1
    assert servos[29 * k:29 * (k + 2)] == push * 2, f'push cycle after {k} approach cycles'
    contact_pulse = contact_at - start - first   # frames run when the contact was published
    assert contact_pulse <= 29 * k <= contact_pulse + 29 + 8, \
        'the push cycle starts with the gait cycle after the contact'


def test_command_timeout_leads_to_stand_still(rig, table):
    emulator, _, harness, _ = rig
    start = standing(harness, emulator, table)
    harness.chromosome.publish(chromosome_msg([(24, 31)], ident=8))
    t_last = time.monotonic()                  # no renewal from here on
    harness.spin_for(TIMEOUT + 1.5)
    frames = emulator.frames[start:]
    walking = [f for f in frames if f.servos != table.stand_still]
    assert walking, 'it walked first'
    assert walking[-1].t_sync > t_last + TIMEOUT - 0.2, 'the lease was kept'
    after = [f for f in frames if f.t_sync > t_last + TIMEOUT + 0.6]
    assert len(after) > 10 and {f.servos for f in after} == {table.stand_still}
    assert harness.spin_until(lambda: 'command timeout' in (harness.diagnostic('last_stop')
                                                             or ''), 3.0)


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
    client = AsyncParameterClient(harness.node, 'stamp_bridge')
    assert client.wait_for_services(5.0)
    results = []
    for value in (math.nan, -1.0, math.inf):
        future = client.set_parameters([Parameter('command_timeout', value=value)])
        assert harness.spin_until(future.done, 5.0)
        results.append(future.result().results[0])
    future = client.set_parameters([Parameter('robot', value='c')])
    assert harness.spin_until(future.done, 5.0)
    results.append(future.result().results[0])
    assert not any(r.successful for r in results)
    assert all(r.reason for r in results)
    assert harness.spin_until(
        lambda: int(harness.diagnostic('rejected_inputs')) >= rejected_before + 7, 5.0)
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


def test_latched_team_then_ctrl_c_stands_still(tmp_path, table):
    """A late-started bridge gets the elite team (transient local); Ctrl-C leaves it standing."""
    emulator = StampEmulator(link=str(tmp_path / 'stamp'), stand_still=table.stand_still).start()
    harness = Harness('bridge_test_latched')
    log = open(tmp_path / 'bridge.log', 'w')
    proc = None
    try:
        a = chromosome_msg([(26, 31)], robot=Chromosome.ROBOT_A)
        b = chromosome_msg([(16, 31)], robot=Chromosome.ROBOT_B)
        harness.team.publish(team_msg(a, b))     # before the bridge exists
        proc = start_bridge(emulator.link, log, '--robot', 'b', '--command-timeout', '30')
        cycle_b = ' %s ' % ' '.join(map(str, table.cycle(16)))  # robot a's gait 26 never has it

        def ran_b():
            return cycle_b in ' %s ' % ' '.join(str(f.servos) for f in emulator.frames)
        assert harness.spin_until(ran_b, 15.0), 'robot b runs its chromosome from the team'
        swing = table.cycle(16)[2]    # pulses 2..11: far from the cycle's rest pose
        assert harness.spin_until(lambda: emulator.frames[-1].servos == swing, 5.0)
        proc.send_signal(signal.SIGINT)
        assert proc.wait(10) == 0
        assert emulator.frames[-1].servos == table.stand_still
        assert emulator.frames[-2].servos in set(table.cycle(16)) - {table.stand_still}
        assert 'sent a stand-still frame' in (tmp_path / 'bridge.log').read_text()
    finally:
        if proc is not None:
            stop(proc)
        log.close()
        harness.close()
        emulator.stop()


def run(args, timeout=30):
    return subprocess.run(BRIDGE + args, capture_output=True, text=True, timeout=timeout)


def test_help_needs_no_ros_graph():
    out = run(['--help'])
    assert out.returncode == 0
    for option in ('--port', '--baud', '--robot', '--command-timeout', '--dry-run'):
        assert option in out.stdout
    exe = os.path.join(os.environ.get('COLCON_PREFIX_PATH', '').split(os.pathsep)[0],
                       'servobot_bridge', 'lib', 'servobot_bridge', 'stamp_bridge')
    if os.path.exists(exe):
        assert subprocess.run([exe, '--help'], capture_output=True, timeout=30).returncode == 0


@pytest.mark.parametrize('args, message', [
    (['--robot', 'c'], "invalid choice: 'c'"),
    (['--command-timeout', 'nan'], '--command-timeout = nan is out of range 0.1..3600 s'),
    (['--command-timeout', '-1'], '--command-timeout = -1.0 is out of range'),
    (['--baud', '2400'], 'baud must be one of 4800, 9600'),
    (['--gait', '40'], '--gait = 40 is out of range 0..31'),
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


def test_dry_run_one_command():
    proc = subprocess.Popen(BRIDGE + ['--dry-run', '--gait', '16', '--repetitions', '2'],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        time.sleep(3.0)
        proc.send_signal(signal.SIGINT)
        _, err = proc.communicate(timeout=10)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.communicate()
    assert proc.returncode == 0, err
    assert 'dry run: emulated Stamp on /dev/pts/' in err
    executed = int(err.split('the emulated Stamp executed ')[1].split()[0])
    assert executed >= 58

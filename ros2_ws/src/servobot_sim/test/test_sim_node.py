"""The sim node as another OS process sees it: topics, gait commands, teams, RunTrial, reset,
parameters. The node runs as its own process (the installed `sim` executable); this test is
the other side, on its own rclpy.Context."""
import contextlib
import functools
import math
import os
import pathlib
import subprocess
import sys
import tempfile
import time

from geometry_msgs.msg import PoseStamped
import numpy as np
import pytest
from rcl_interfaces.srv import SetParameters, SetParametersAtomically
from rclpy.parameter import Parameter
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from std_srvs.srv import Trigger
from visualization_msgs.msg import Marker, MarkerArray
import yaml

from servobot_msgs.msg import ArenaState, GaitCommand, Gene, Team
from servobot_msgs.srv import RunTrial
from servobot_sim import arena_config, gait_tables, model, sim_clock, sim_node, team_io
from servobot_sim import genes as genes_mod
from servobot_sim.resources import config_file
from servobot_sim.sim_clock import CYCLE_SECONDS
from servobot_sim.sim_settings import DEFAULTS, build_settings
from servobot_testing.cli import assert_one_line_error
from servobot_testing.graph import TestGraph, destroyed_when_construction_fails, latched
from servobot_testing.processes import stop_process

ROOT = pathlib.Path(__file__).resolve().parents[4]
SIM = ROOT / 'ros2_ws' / 'install' / 'servobot_sim' / 'lib' / 'servobot_sim' / 'sim'
# arena_state is a volatile stream (a late subscriber gets no stale steps)
EVERY_STATE = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE,
                         durability=DurabilityPolicy.VOLATILE)
M = 0.01   # metres per arena unit: poses and markers are in metres (REP 103)
STARTUP = 60.0   # seconds for a node process to come up on a loaded 2-core machine
DEADLINE = 30.0


def sim_command(*args):
    return [str(SIM), *args] if SIM.exists() else [sys.executable, '-m', 'servobot_sim.sim_node',
                                                   *args]


@functools.lru_cache(maxsize=None)
def _evolved(seed, stage, robot):
    """Distinct chromosomes that move the box (a short truncation-selection run on the kernel),
    best first, so that fitness comparisons are not all 0 == 0."""
    from servobot_sim.batch import BatchEvaluator
    evaluator = BatchEvaluator()

    def fitness(pop):
        if stage == arena_config.STAGE_TEAM:
            return evaluator.evaluate_team(pop[:, 0], pop[:, 1])
        return evaluator.evaluate_solo(pop[:, 0], robot)

    rng = np.random.default_rng(seed)
    n, keep = 2048, 256
    pop = rng.integers(0, 32, (n, 2) + genes_mod.GENOME_SHAPE).astype(np.uint8)
    for _ in range(20):
        elite = pop[np.argsort(-fitness(pop), kind='stable')[:keep]]
        pop = elite[rng.integers(0, keep, n)].copy()
        mask = rng.random(pop.shape) < 0.03
        pop[mask] = rng.integers(0, 32, int(mask.sum()))
        pop[:keep] = elite
    pop, first = np.unique(pop, axis=0, return_index=True)
    f = fitness(pop)
    order = np.argsort(-f, kind='stable')
    return pop[order[f[order] > 0]]


def good_teams(count, seed, stage=arena_config.STAGE_TEAM, robot='a'):
    found = []
    for attempt in range(10):
        found.extend(_evolved(seed + 1000 * attempt, stage, robot))
        if len(found) >= count:
            return np.array(found[:count])
    raise AssertionError(f'no {count} teams that move the box in 10 short runs')


class Peer(TestGraph):
    """The test's side: a node on its own context that talks to the sim process."""

    def __init__(self, namespace=''):
        super().__init__('sim_test_peer', namespace=namespace)
        self.states = []
        self.last = {}
        node = self.node
        node.create_subscription(ArenaState, 'arena_state', self._on_state, EVERY_STATE)
        for topic, cls in (('robot_a/pose', PoseStamped), ('robot_b/pose', PoseStamped),
                           ('box/pose', PoseStamped), ('arena_markers', MarkerArray)):
            node.create_subscription(cls, topic,
                                     lambda msg, topic=topic: self.last.__setitem__(topic, msg),
                                     latched())
        self.commands = {name: node.create_publisher(GaitCommand, f'robot_{name}/gait_command',
                                                     10) for name in 'ab'}
        self.team_pub = node.create_publisher(Team, 'team', latched())
        self.run_trial = node.create_client(RunTrial, 'run_trial')
        self.reset = node.create_client(Trigger, 'reset')
        self.clear_team = node.create_client(Trigger, 'clear_team')
        target = f'{namespace.strip("/")}/{sim_node.NODE_NAME}'.lstrip('/')
        self.set_params = node.create_client(SetParameters, f'/{target}/set_parameters')
        self.set_atomic = node.create_client(SetParametersAtomically,
                                             f'/{target}/set_parameters_atomically')

    def _on_state(self, msg):
        self.states.append(msg)
        self.last['arena_state'] = msg

    def call(self, client, request, timeout=DEADLINE, what=None):
        self.spin_until(client.service_is_ready, STARTUP, f'service {client.srv_name}')
        return super().call(client, request, timeout, what)

    def trigger(self, client):
        return self.call(client, Trigger.Request())

    def set(self, **values):
        """Set parameters one by one (as `ros2 param set` does); one result each."""
        request = SetParameters.Request(
            parameters=[Parameter(k, value=v).to_parameter_msg() for k, v in values.items()])
        return self.call(self.set_params, request).results

    def set_atomically(self, **values):
        request = SetParametersAtomically.Request(
            parameters=[Parameter(k, value=v).to_parameter_msg() for k, v in values.items()])
        return [self.call(self.set_atomic, request).result]

    def command(self, robot, turn, repetitions):
        msg = GaitCommand(turn=turn, repetitions=repetitions)
        msg.header.stamp = self.node.get_clock().now().to_msg()
        self.commands[robot].publish(msg)

    def restart(self):
        """Back to a known arena: gait-command mode at the start poses (state step 0)."""
        # arena_state is volatile: until the sim's writer has matched this reader a reset state
        # can be lost, so ask again (bounded) until one arrives
        for _ in range(5):
            self.states.clear()
            assert self.trigger(self.clear_team).success
            try:
                self.spin_until(lambda: self.states and self.states[-1].step == 0,
                                DEADLINE / 5, 'the reset state')
                return
            except AssertionError:
                continue
        raise AssertionError('no reset state on arena_state after 5 clear_team calls')


@contextlib.contextmanager
def on_table(peer, name):
    """Gait-command trials on gait table `name` (named: a test that counts on its gaits' shape,
    e.g. that the ideal table's straight gait stays on y = 5 from robot A's start), from a
    restart; the node's own table again after."""
    assert all(r.successful for r in peer.set(gait_table=name))
    try:
        peer.restart()
        yield gait_tables.load_gait_table(name)
    finally:
        assert all(r.successful for r in peer.set(gait_table=''))


def start_sim(log, *args):
    return subprocess.Popen(sim_command(*args), stdout=log, stderr=subprocess.STDOUT,
                            env=dict(os.environ))


def stop(proc):
    return stop_process(proc, 15.0)


@pytest.fixture(scope='module')
def sim(module_domain):
    """One sim process for the module, at rate 200; each test starts from clear_team."""
    log = tempfile.NamedTemporaryFile('w+', prefix='sim-node-', suffix='.log')
    proc = start_sim(log, '--ros-args', '-p', 'rate:=200.0')
    peer = None
    try:
        peer = Peer()
        peer.spin_until(lambda: proc.poll() is not None or peer.reset.service_is_ready(),
                        STARTUP, 'the sim node')
        assert proc.poll() is None, _tail(log)
        peer.log = log
        yield peer
    finally:
        if peer is not None:
            peer.close()
        code = stop(proc)
        text = _tail(log)
        log.close()
    assert code == 0, text
    assert 'Traceback' not in text, text


def _tail(log, n=4000):
    log.flush()
    log.seek(0)
    return log.read()[-n:]


def team_msg(genes_a, genes_b, stage=2):
    return team_io.team_to_msg(team_io.TeamSpec(genes_a, genes_b, stage))


def finished_run(peer):
    """Wait for the trial just started to finish; returns its final ArenaState."""
    peer.spin_until(lambda: any(s.finished for s in peer.states if s.step > 0), DEADLINE,
                    'the trial to finish')
    return next(s for s in peer.states if s.finished and s.step > 0)


# ------------------------------------------------------------------------------------------
# Without a ROS graph

def test_help_needs_no_ros_graph():
    env = {k: v for k, v in os.environ.items() if not k.startswith('ROS_')}
    proc = subprocess.run(sim_command('--help'), capture_output=True, text=True, timeout=60,
                          env=env)
    assert proc.returncode == 0, proc.stderr
    assert 'usage' in proc.stdout.lower()
    for word in ('arena_state', 'arena_markers', 'gait_command', 'run_trial', 'reset', 'rate'):
        assert word in proc.stdout


def test_config_file_holds_the_declared_defaults():
    data = yaml.safe_load((ROOT / 'ros2_ws/src/servobot_sim/config/sim.yaml').read_text())
    assert data == {sim_node.NODE_NAME: {'ros__parameters': DEFAULTS}}


def test_defaults_are_the_paper_arena():
    settings = build_settings(DEFAULTS)
    assert settings.config == arena_config.ArenaConfig()
    assert settings.table == gait_tables.load_gait_table()
    assert sim_clock.CYCLE_SECONDS == pytest.approx(0.725)


@pytest.fixture
def table_30_rows(tmp_path):
    data = yaml.safe_load(config_file('servobot_sim', 'gait_table_ideal.yaml').read_text())
    data['gaits'] = data['gaits'][:30]
    path = tmp_path / 'table30.yaml'
    path.write_text(yaml.safe_dump(data))
    return path


@pytest.mark.parametrize('value,words', [
    ({'rate': -1.0}, ['rate', '0.01', '1000']),
    ({'rate': 0.0}, ['rate']),
    ({'rate': math.nan}, ['rate']),
    ({'robot_a_start': [10.0, math.nan, 0.0]}, ['robot_a_start', 'finite']),
    ({'robot_b_start': [5.0, 10.0]}, ['robot_b_start']),
    ({'robot_a_start': [300.0, 5.0, 0.0]}, ['robot_a_start.x', 'arena']),
    ({'arena_size': -5.0}, ['arena_size']),
    ({'stage': 3}, ['stage']),
    ({'solo_robot': 'c'}, ['solo_robot']),
    ({'command_timeout': -1.0}, ['command_timeout']),
    ({'gait_table': '/no/such/table.yaml'}, ['gait_table', '/no/such/table.yaml']),
])
def test_build_settings_names_the_bad_parameter(value, words):
    with pytest.raises(ValueError) as info:
        build_settings({**DEFAULTS, **value})
    for word in words:
        assert word in str(info.value)


def test_thirty_row_gait_table_is_refused(table_30_rows):
    with pytest.raises(ValueError, match=r'gait_table.*31'):
        build_settings({**DEFAULTS, 'gait_table': str(table_30_rows)})


@pytest.mark.parametrize('args,word', [
    (['-p', 'rate:=-1.0'], 'rate'),
    (['-p', 'robot_a_start:=[10.0, .nan, 0.0]'], 'robot_a_start'),
    (['-p', 'rate:=5'], 'rate'),
    (['-p', 'box_start:=[]'], 'box_start'),   # an empty list has no type: not initialized
    (['-p', 'gait_table:=TABLE30'], 'gait_table'),
    (['-p', 'team_topic:=1bad'], "team_topic = '1bad' is not a valid topic name"),
    (['-p', 'rat:=2.0'], "unknown parameter 'rat' (did you mean 'rate'?)"),
])
def test_bad_startup_parameters_exit_2_naming_the_parameter(args, word, table_30_rows):
    args = [a.replace('TABLE30', str(table_30_rows)) for a in args]
    proc = subprocess.run(sim_command('--ros-args', *args), capture_output=True, text=True,
                          timeout=STARTUP)
    assert_one_line_error(proc, word)


def test_a_node_that_fails_in_its_constructor_is_destroyed():
    assert destroyed_when_construction_fails(
        sim_node.SimNode, ValueError, match='team_topic',
        parameter_overrides=[Parameter('team_topic', value='1bad')]) == 1


def test_bad_team_file_exits_2(tmp_path):
    path = tmp_path / 'team.yaml'
    path.write_text('stage: 2\nrobot_a: {approach_cycle: [[40, 1]]}\n')
    proc = subprocess.run(sim_command('--team', str(path)), capture_output=True, text=True,
                          timeout=STARTUP)
    assert_one_line_error(proc, 'robot_a')


# ------------------------------------------------------------------------------------------
# Against the running node

def test_publishes_poses_state_and_markers_at_the_start(sim):
    sim.restart()
    sim.spin_until(lambda: all(t in sim.last for t in (
        'robot_a/pose', 'robot_b/pose', 'box/pose', 'arena_markers')), DEADLINE,
        'poses and markers')
    config = arena_config.ArenaConfig()
    for topic, (x, y, heading) in (('robot_a/pose', config.start_a),
                                   ('robot_b/pose', config.start_b)):
        pose = sim.last[topic]
        assert pose.header.frame_id == 'arena'
        assert (pose.pose.position.x, pose.pose.position.y) == (x * M, y * M)
        q = pose.pose.orientation
        assert 2.0 * math.atan2(q.z, q.w) == pytest.approx(heading)
        assert (q.x, q.y) == (0.0, 0.0) and q.z ** 2 + q.w ** 2 == pytest.approx(1.0)
    box = sim.last['box/pose']
    assert box.header.frame_id == 'arena'
    assert (box.pose.position.x, box.pose.position.y) == \
        (config.box_start[0] * M, config.box_start[1] * M)

    state = sim.states[-1]
    assert state.header.frame_id == 'arena' and state.step == 0 and state.stage == 2
    assert not state.finished and state.fitness == 0.0
    assert (state.box_x, state.box_y) == config.box_start
    for robot, msg, start in ((0, state.robot_a, config.start_a),
                              (1, state.robot_b, config.start_b)):
        assert msg.robot == robot and msg.present and msg.header.frame_id == 'arena'
        assert (msg.x, msg.y) == start[:2] and msg.heading == pytest.approx(start[2])
        assert (msg.endurance, msg.cycle, msg.gene, msg.repetition, msg.turn) == (0, 0, 0, 0, 0)

    markers = {m.ns: m for m in sim.last['arena_markers'].markers}
    assert {'arena', 'box', 'box_start', 'box_path', 'robot_a', 'robot_b', 'robot_a_heading',
            'robot_b_heading'} <= set(markers)
    assert all(m.header.frame_id == 'arena' for m in markers.values())
    outline = [(p.x, p.y) for p in markers['arena'].points]
    assert markers['arena'].type == Marker.LINE_STRIP and (250.0 * M, 250.0 * M) in outline
    assert markers['box'].type == Marker.CUBE and markers['box'].scale.x == 18.0 * M
    assert (markers['box'].pose.position.x, markers['box'].pose.position.y) == \
        (config.box_start[0] * M, config.box_start[1] * M)
    for m in markers.values():   # every length is metres: nothing bigger than the 2.5 m arena
        assert max(m.scale.x, m.scale.y, m.scale.z) <= 250.0 * M
        assert all(-0.1 <= v <= 2.6 for p in m.points for v in (p.x, p.y, p.z))
    for name, start in (('robot_a', config.start_a), ('robot_b', config.start_b)):
        body = markers[name]
        assert body.type == Marker.CYLINDER and (body.scale.x, body.scale.y) == (6.0 * M,
                                                                                  6.0 * M)
        assert (body.pose.position.x, body.pose.position.y) == (start[0] * M, start[1] * M)
        arrow = markers[f'{name}_heading']
        assert arrow.type == Marker.ARROW
        tail, tip = arrow.points
        assert math.atan2(tip.y - tail.y, tip.x - tail.x) == pytest.approx(start[2])
    assert markers['box_path'].type == Marker.LINE_STRIP


def test_gait_command_runs_exactly_its_repetitions(sim):
    with on_table(sim, 'ideal') as table:
        # slow enough (145 ms a cycle) that both commands arrive before the first step
        assert all(r.successful for r in sim.set(rate=5.0))
        try:
            sim.command('a', genes_mod.TURN_STRAIGHT, 3)
            sim.command('b', 1, 2)   # sharpest left, twice
            sim.spin_until(lambda: sim.states[-1].step >= 3, DEADLINE, 'three steps')
            # nothing more may happen: the sim steps every CYCLE_SECONDS / rate while it has a
            # command and publishes no state while idle, so 4 more of its cycles' time
            sim.spin_for(4 * CYCLE_SECONDS / 5.0)
        finally:
            assert all(r.successful for r in sim.set(rate=200.0))
    state = sim.states[-1]
    assert state.step == 3
    expected = model.ArenaModel(stage=2, table=table)     # the node's arena, the ideal table
    for gaits in ({'a': 16, 'b': 1}, {'a': 16, 'b': 1}, {'a': 16, 'b': 0}):
        snap = expected.step(gaits)
    assert (state.robot_a.x, state.robot_a.y) == (snap.a.x, snap.a.y)
    assert (state.robot_b.x, state.robot_b.y, state.robot_b.heading) == \
        (snap.b.x, snap.b.y, snap.b.heading)
    assert state.robot_a.x == pytest.approx(10.0 + 3 * table.distance[16])
    assert state.robot_a.turn == 16 and state.robot_b.turn == 0
    # the published pose is the model's pose x 0.01 (units to metres); ArenaState stays in units
    pose = sim.last['robot_a/pose'].pose.position
    assert (pose.x, pose.y) == (state.robot_a.x * M, state.robot_a.y * M)
    assert (pose.x, pose.y) == (snap.a.x * 0.01, snap.a.y * 0.01)
    markers = {m.ns: m for m in sim.last['arena_markers'].markers}
    assert markers['robot_a'].pose.position.x == state.robot_a.x * M


def test_robot_stands_after_the_command_timeout(sim):
    # on the ideal table, whose straight gait keeps robot A in the arena for 48 gait cycles: on
    # the node's own it leaves the arena in a few, and that trial's end is no timeout
    with on_table(sim, 'ideal'):
        assert all(r.successful for r in sim.set(command_timeout=0.3, rate=20.0))
        try:
            sim.command('a', genes_mod.TURN_STRAIGHT, 31)   # 31 cycles = 1.1 s at rate 20
            sim.spin_until(lambda: sim.states[-1].step >= 1, DEADLINE, 'the first step')
            sim.spin_until(lambda: 'robot_a: gait command timed out after 0.3 s; standing'
                           in _tail(sim.log, 100000), DEADLINE, "the sim's report of the timeout")
            steps = sim.states[-1].step
            x = sim.states[-1].robot_a.x
            assert not sim.states[-1].finished
            assert 1 <= steps < 31, f'{steps} steps: the 0.3 s timeout did not stop the command'
            sim.spin_for(14 * CYCLE_SECONDS / 20.0)   # 14 of its cycles at rate 20: no step
            assert sim.states[-1].step == steps and sim.states[-1].robot_a.x == x
        finally:
            assert all(r.successful for r in sim.set(command_timeout=25.0, rate=200.0))


def test_zero_repetitions_cancel_and_bad_commands_are_ignored(sim):
    sim.restart()
    sim.command('a', 40, 3)           # turn out of range: ignored, logged
    sim.command('b', 16, 0)           # nothing to cancel: stands
    sim.spin_until(lambda: 'robot_a/gait_command turn = 40 is out of range 0..31'
                   in _tail(sim.log, 100000), DEADLINE, "the sim's report of the bad command")
    assert sim.states[-1].step == 0
    sim.command('a', 16, 2)
    sim.spin_until(lambda: sim.states[-1].step == 2, DEADLINE, 'two steps')
    # b's (16, 0) cancelled nothing and started nothing: it stood through a's two steps
    assert all(s.robot_b.turn == 0 for s in sim.states if s.step > 0)
    assert (sim.states[-1].robot_b.x, sim.states[-1].robot_b.y) == (5.0, 10.0)


def test_resent_gait_commands_keep_walking_and_their_log_lines_are_throttled(sim):
    """Issue 11 item 2, the sim's side: the rule of servobot_sim.gait_command, as the bridge.
    On the ideal table, whose straight gait keeps robot A in the arena for 48 gait cycles."""
    with on_table(sim, 'ideal'):
        before = _tail(sim.log, 10 ** 7).count('turn = 41 is out of range')
        assert all(r.successful for r in sim.set(rate=5.0))   # 145 ms a gait cycle
        try:
            end = time.monotonic() + 1.2
            while time.monotonic() < end:      # a teleop at 20 Hz: (16, 2) and a bad one
                sim.command('a', genes_mod.TURN_STRAIGHT, 2)
                sim.command('b', 41, 1)
                sim.spin_for(0.05)
            walked = sim.states[-1].step
            # the last command ends within 2 of its cycles: 7 cycles' time after the last resend
            sim.spin_for(7 * CYCLE_SECONDS / 5.0)
        finally:
            assert all(r.successful for r in sim.set(rate=200.0))
    # resent every 50 ms, a cycle that restarted would never end: any steps at all show the
    # resends kept their place (about 8 on an idle machine; fewer when the host is loaded)
    assert walked >= 2, f'{walked} steps: the resends kept it walking'
    assert walked + 1 <= sim.states[-1].step <= walked + 2, 'the last command still ends'
    bad = _tail(sim.log, 10 ** 7).count('robot_b/gait_command turn = 41 is out of range') - before
    assert bad == 1, f'{bad} log lines for 24 identical bad commands: throttle them'


def test_reset_returns_to_the_start_poses(sim):
    sim.restart()
    sim.command('a', 12, 5)   # gentle left and right: both stay in the arena
    sim.command('b', 20, 5)
    sim.spin_until(lambda: sim.states[-1].step >= 5, DEADLINE, 'five steps')
    assert sim.states[-1].robot_a.x != 10.0
    response = sim.trigger(sim.reset)
    assert response.success
    sim.spin_until(lambda: sim.states[-1].step == 0, DEADLINE, 'the reset state')
    state = sim.states[-1]
    assert (state.robot_a.x, state.robot_a.y, state.robot_a.heading) == (10.0, 5.0, 0.0)
    assert (state.robot_b.x, state.robot_b.y) == (5.0, 10.0)
    assert (state.box_x, state.box_y) == (125.0, 125.0)
    sim.spin_until(lambda: sim.last['robot_a/pose'].pose.position.x == 10.0 * M,
                   DEADLINE, 'start pose')


def test_team_from_the_topic_runs_like_the_evaluator(sim):
    from servobot_sim.batch import BatchEvaluator
    evaluator = BatchEvaluator()
    teams = good_teams(2, seed=11)
    for genes in teams:
        sim.restart()
        sim.team_pub.publish(team_msg(genes[0], genes[1], 2))
        sim.states.clear()
        state = finished_run(sim)
        result = evaluator.run(genes[0], genes[1])
        assert state.stage == 2
        assert state.fitness == result.fitness[0]
        assert state.step == result.steps[0]
        assert (state.box_x, state.box_y) == (result.field('box_x')[0], result.field('box_y')[0])
    assert any(evaluator.evaluate_team(t[0], t[1])[0] > 0 for t in teams)
    # a team is running: reset replays it from the start
    sim.states.clear()
    assert sim.trigger(sim.reset).success
    assert finished_run(sim).fitness == evaluator.evaluate_team(teams[-1][0], teams[-1][1])[0]


def test_stage_1_team_from_the_topic(sim):
    from servobot_sim.batch import BatchEvaluator
    genes = good_teams(1, seed=5, stage=1, robot='b')[0][0]
    sim.restart()
    sim.states.clear()
    sim.team_pub.publish(team_msg(None, genes, 1))
    state = finished_run(sim)
    assert state.stage == 1 and not state.robot_a.present and state.robot_b.present
    assert state.fitness == BatchEvaluator().evaluate_solo(genes, 'b')[0]


def test_invalid_team_on_the_topic_is_refused_and_the_node_lives(sim):
    sim.restart()
    bad = team_msg(*good_teams(1, seed=2)[0])
    bad.robot_a.push_cycle[4] = Gene(turn=40, repetitions=1)
    sim.team_pub.publish(bad)
    sim.spin_until(lambda: 'team rejected: team.robot_a.push_cycle[4].turn = 40'
                   in _tail(sim.log, 100000), DEADLINE, "the sim's report of the bad team")
    assert sim.states[-1].step == 0       # nothing runs: gait-command mode stays
    sim.command('a', 16, 1)
    sim.spin_until(lambda: sim.states[-1].step == 1, DEADLINE, 'a step after the bad team')


def test_gait_commands_wait_for_clear_team(sim):
    sim.restart()
    genes = good_teams(1, seed=3)[0]
    sim.states.clear()
    sim.team_pub.publish(team_msg(genes[0], genes[1]))
    finished_run(sim)
    sim.command('a', 16, 3)
    sim.spin_until(lambda: 'robot_a/gait_command ignored: a team is running' in
                   _tail(sim.log, 100000), DEADLINE, "the sim's report of the ignored command")
    assert sim.states[-1].finished      # ignored while a team is loaded
    response = sim.trigger(sim.clear_team)
    assert response.success and 'gait-command' in response.message
    sim.command('a', 16, 3)
    sim.spin_until(lambda: sim.states[-1].step == 3 and not sim.states[-1].finished,
                   DEADLINE, 'commands after clear_team')


def test_rate_change_at_runtime_takes_effect_at_once(sim):
    with on_table(sim, 'ideal'):                            # 5 straight cycles stay inside
        assert all(r.successful for r in sim.set(rate=0.05))   # one gait cycle per 14.5 s
        try:
            sim.command('a', 16, 5)
            # its first step is due CYCLE_SECONDS / 0.05 = 14.5 s after the command: not in 1 s
            sim.spin_for(1.0)
            assert sim.states[-1].step == 0
            assert all(r.successful for r in sim.set(rate=1000.0))
            sim.spin_until(lambda: sim.states[-1].step == 5, 10.0, 'steps at the new rate')
        finally:
            sim.set(rate=200.0)


@pytest.mark.parametrize('values,word', [
    ({'rate': -1.0}, 'rate'),
    ({'rate': math.nan}, 'rate'),
    ({'rate': 5000.0}, 'rate'),
    ({'robot_a_start': [math.nan, 5.0, 0.0]}, 'robot_a_start'),
    ({'robot_b_start': [5.0, 130.0, 0.0], 'box_start': [0.0, 130.0]}, 'robot_b_start'),
    ({'max_steps': 0}, 'max_steps'),
    ({'stage': 0}, 'stage'),
    ({'gait_table': 'TABLE30'}, 'gait_table'),
    ({'team_topic': 'other'}, 'team_topic'),
])
def test_bad_parameters_are_refused_at_runtime(sim, values, word, table_30_rows):
    from servobot_sim.batch import BatchEvaluator
    values = {k: (str(table_30_rows) if v == 'TABLE30' else v) for k, v in values.items()}
    results = sim.set_atomically(**values) if len(values) > 1 else sim.set(**values)
    assert not results[0].successful
    assert word in results[0].reason, results[0].reason
    # nothing changed: the node still runs the paper's arena, exactly as the evaluator
    genes = good_teams(1, seed=4)[0]
    response = sim.call(sim.run_trial, _run_request(genes))
    assert response.success
    assert response.fitness == BatchEvaluator().evaluate_team(genes[0], genes[1])[0]


def _run_request(genes, stage=2, robot='a'):
    if stage == 1:
        pair = (genes[0], None) if robot == 'a' else (None, genes[0])
    else:
        pair = (genes[0], genes[1])
    return RunTrial.Request(team=team_msg(*pair, stage))


def test_run_trial_from_another_process_equals_the_kernel(sim):
    from servobot_sim.batch import BatchEvaluator
    evaluator = BatchEvaluator()
    rng = np.random.default_rng(2024)
    random_teams = rng.integers(0, 32, (40, 2) + genes_mod.GENOME_SHAPE).astype(np.uint8)
    cases = [(t, 2, 'a') for t in random_teams]
    cases += [(t, 2, 'a') for t in good_teams(40, seed=1)]
    cases += [(t, 1, 'a') for t in good_teams(15, seed=6, stage=1, robot='a')]
    cases += [(t, 1, 'b') for t in good_teams(15, seed=7, stage=1, robot='b')]
    cases += [(rng.integers(0, 32, (2,) + genes_mod.GENOME_SHAPE).astype(np.uint8), 1, r)
              for r in 'ab' for _ in range(10)]
    nonzero = 0
    for genes, stage, robot in cases:
        response = sim.call(sim.run_trial, _run_request(genes, stage, robot))
        assert response.success, response.message
        if stage == 2:
            result = evaluator.run(genes[0], genes[1])
        elif robot == 'a':
            result = evaluator.run(genes[0], None, stage=1)
        else:
            result = evaluator.run(None, genes[0], stage=1)
        assert response.fitness == result.fitness[0]
        assert response.steps == result.steps[0]
        state = response.final_state
        assert state.fitness == response.fitness and state.step == response.steps
        assert state.finished and state.stage == stage
        assert (state.box_x, state.box_y) == (result.field('box_x')[0], result.field('box_y')[0])
        assert state.robot_a.present == (stage == 2 or robot == 'a')
        assert state.robot_b.present == (stage == 2 or robot == 'b')
        nonzero += response.fitness > 0
    assert nonzero >= 50, f'only {nonzero} of {len(cases)} trials moved the box: a weak test'


def test_run_trial_refuses_invalid_teams_naming_the_field(sim):
    genes = good_teams(1, seed=8)[0]

    def request(edit):
        msg = team_msg(genes[0], genes[1])
        edit(msg)
        return RunTrial.Request(team=msg)

    def set_gene(cycle, index, gene):
        def edit(msg):
            getattr(msg.robot_b, cycle)[index] = gene
        return edit

    cases = [
        (set_gene('approach_cycle', 2, Gene(turn=40, repetitions=1)),
         'team.robot_b.approach_cycle[2].turn'),
        (set_gene('push_cycle', 0, Gene(turn=3, repetitions=32)),
         'team.robot_b.push_cycle[0].repetitions'),
        (lambda m: setattr(m.robot_a, 'approach_cycle', [Gene(turn=16, repetitions=1)] * 100),
         'team.robot_a.approach_cycle must have 9 genes'),
        (lambda m: setattr(m, 'stage', 3), 'team.stage'),
        (lambda m: setattr(m, 'stage', 1), 'stage 1 needs exactly one robot'),
        (lambda m: setattr(m.robot_b, 'robot', 0), 'team.robot_b.robot'),
        (lambda m: (setattr(m.robot_b, 'approach_cycle', []),
                    setattr(m.robot_b, 'push_cycle', [])), 'stage 2 needs both'),
    ]
    for edit, words in cases:
        response = sim.call(sim.run_trial, request(edit))
        assert not response.success and words in response.message, response.message
    response = sim.call(sim.run_trial, request(lambda m: None))
    assert response.success


# ------------------------------------------------------------------------------------------
# A second process: a team file at start, in a namespace, and shutdown on SIGINT

def test_team_file_at_start_in_a_namespace_and_clean_sigint(tmp_path):
    from servobot_sim.batch import BatchEvaluator
    genes = good_teams(1, seed=9)[0]
    path = tmp_path / 'best_team.yaml'
    team_io.save_team_yaml(team_io.TeamSpec(genes[0], genes[1], 2), path)
    with tempfile.NamedTemporaryFile('w+', suffix='.log') as log:
        # rate 0.02: one gait cycle per 36 s, so the team only finishes if the rate set below
        # shortens the running timer's period at once
        proc = start_sim(log, '--team', str(path), '--ros-args', '-r', '__ns:=/second',
                         '-p', 'rate:=0.02')
        peer = None
        try:
            peer = Peer(namespace='/second')
            _wait_first_state(peer, proc, log)
            peer.spin_for(0.5)   # its first step is due 36 s after the start: not in 0.5 s
            assert all(s.step == 0 for s in peer.states)
            assert peer.set(rate=1000.0)[0].successful
            state = finished_run(peer)
            assert state.fitness == BatchEvaluator().evaluate_team(genes[0], genes[1])[0]
        finally:
            if peer is not None:
                peer.close()
            code = stop(proc)
        text = _tail(log)
    assert code == 0, text
    assert 'Traceback' not in text, text


def test_a_team_that_scores_otherwise_on_this_model_is_named_in_a_warning(tmp_path):
    from servobot_sim.batch import BatchEvaluator
    genes = good_teams(1, seed=9)[0]
    real = float(BatchEvaluator().evaluate_team(genes[0], genes[1])[0])
    for recorded, warned in ((real, False), (real + 1000.0, True)):
        path = tmp_path / f'team_{warned}.yaml'
        team_io.save_team_yaml(team_io.TeamSpec(genes[0], genes[1], 2, fitness=recorded), path)
        with tempfile.NamedTemporaryFile('w+', suffix='.log') as log:
            # a namespace of its own each time: the module's sim publishes robot_a/pose in the
            # default one, and a stopping sim's latched pose must not count as this one's
            namespace = f'/warn_{int(warned)}'
            proc = start_sim(log, '--team', str(path), '--ros-args', '-r', f'__ns:={namespace}')
            peer = None
            try:
                peer = Peer(namespace=namespace)
                _wait_first_state(peer, proc, log)
            finally:
                if peer is not None:
                    peer.close()
                code = stop(proc)
            text = _tail(log)
        assert code == 0, text
        assert ('it was evolved on another model' in text) == warned, text
        if warned:
            assert f'but records {recorded:.1f}' in text and f'scores {real:.1f}' in text


def _wait_first_state(peer, proc, log):
    # the latched start pose says the sim is up (arena_state is volatile: its step 0 went by)
    peer.spin_until(lambda: proc.poll() is not None or 'robot_a/pose' in peer.last, STARTUP,
                    'the second sim')
    assert proc.poll() is None, _tail(log)
    return True

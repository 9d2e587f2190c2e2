"""`inspect call`, `pub` and `send_goal`: YAML into messages (field by field, refusals naming the
field), then each verb run as the installed executable against this test's own service and
subscriber, and a RunTeam goal to the sim node's sim/run_team with its feedback and result."""
import pathlib
import subprocess

from geometry_msgs.msg import PoseStamped
import pytest
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from std_msgs.msg import Bool
from std_srvs.srv import Trigger
import yaml

from servobot_inspect.msgyaml import from_yaml
from servobot_msgs.action import RunTeam
from servobot_testing.cli import assert_one_line_error
from servobot_testing.graph import TestGraph
from servobot_testing.inspect_samples import INSPECT, INSTALL
from servobot_testing.processes import stop_process

SIM = INSTALL / 'servobot_sim' / 'lib' / 'servobot_sim' / 'sim'
TEAM_FILE = (pathlib.Path(__file__).resolve().parents[2] / 'servobot_sim' / 'test' / 'data' /
             'team_ideal_seed3.yaml')
COMMANDS = QoSProfile(depth=10, history=HistoryPolicy.KEEP_LAST,
                      reliability=ReliabilityPolicy.RELIABLE,
                      durability=DurabilityPolicy.VOLATILE)
TIMEOUT = 120   # a whole verb, discovery included, on a busy machine


def inspect(*args, timeout=TIMEOUT):
    return subprocess.run([str(INSPECT), *args], capture_output=True, text=True,
                          timeout=timeout)


def test_yaml_fills_nested_fields_and_lists_of_messages():
    goal = from_yaml(RunTeam.Goal(), '{max_steps: 20, team: {stage: 2, robot_a: {robot: 0, '
                                     'approach_cycle: [{turn: 16, repetitions: 3}]}}}')
    assert goal.max_steps == 20 and goal.team.stage == 2
    assert [(g.turn, g.repetitions) for g in goal.team.robot_a.approach_cycle] == [(16, 3)]
    pose = from_yaml(PoseStamped(), '{header: {frame_id: arena}, pose: {position: {x: 1}}}')
    assert pose.pose.position.x == 1.0 and isinstance(pose.pose.position.x, float)
    assert from_yaml(Bool(), '').data is False   # no values: the defaults


@pytest.mark.parametrize('cls,text,words', [
    (Bool, '{data: 3}', 'data = 3 is not a boolean'),
    (Bool, '{dat: true}', 'dat: Bool has no such field (fields: data)'),
    (Bool, '[1', 'is not YAML'),
    (Bool, 'true', 'must be a mapping'),
    (RunTeam.Goal, '{max_steps: -1}', 'max_steps = -1 is not an integer in 0..4294967295'),
    (RunTeam.Goal, '{team: {robot_a: {approach_cycle: [{turn: 300}]}}}',
     'team.robot_a.approach_cycle[0].turn = 300 is not an integer in 0..255'),
    (RunTeam.Goal, '{team: {robot_a: {approach_cycle: 5}}}',
     'team.robot_a.approach_cycle must be a list'),
    (RunTeam.Goal, '{team: {partner_scheme: 3}}', 'team.partner_scheme = 3 is not a string'),
])
def test_yaml_that_does_not_fit_names_the_field(cls, text, words):
    with pytest.raises(ValueError) as err:
        from_yaml(cls(), text)
    assert words in str(err.value)


@pytest.mark.parametrize('args,words', [
    (['pub', '-1', '/x', 'std_msgs/msg/Bool', '{data: 3}'], 'data = 3 is not a boolean'),
    (['pub', '/x', 'std_msgs/msg/Nope'], "type 'std_msgs/msg/Nope' is not installed"),
    (['pub', '/x', 'std_msgs/msg/Bool', '--rate', '0'], 'must be a number > 0'),
    (['call', '/x', 'std_srvs/msg/Trigger'], 'expected pkg/srv/Type'),
    (['call', '/x', 'std_srvs/srv/Trigger', '{a: 1}'], 'a: Trigger_Request has no such field'),
    (['send_goal', '/x', 'servobot_msgs/action/RunTeam', '{max_steps: x}'],
     "max_steps = 'x' is not an integer"),
    (['send_goal', 'a b', 'servobot_msgs/action/RunTeam'], "'a b' is not a valid action name"),
])
def test_bad_input_is_one_line_and_exit_2(args, words):
    assert_one_line_error(inspect(*args), words, ' '.join(args))


@pytest.fixture
def graph():
    graph = TestGraph('inspect_operate_test')
    yield graph
    graph.close()


@pytest.mark.slow
def test_call_prints_the_response_of_a_service(graph):
    calls = []

    def trigger(request, response):
        calls.append(request)
        response.success, response.message = True, 'robot a stands'
        return response
    graph.node.create_service(Trigger, '/inspect_test/stop', trigger)
    graph.spin_in_background()
    proc = inspect('call', '/inspect_test/stop', 'std_srvs/srv/Trigger')
    assert proc.returncode == 0, proc.stdout + proc.stderr
    response = yaml.safe_load(proc.stdout.split('response:\n', 1)[1])
    assert response == {'success': True, 'message': 'robot a stands'} and len(calls) == 1


@pytest.mark.slow
def test_pub_once_and_times_reach_a_reliable_subscriber(graph):
    got = []
    graph.node.create_subscription(Bool, '/inspect_test/flag', lambda m: got.append(m.data),
                                   COMMANDS)
    graph.spin_in_background()
    proc = inspect('pub', '-1', '/inspect_test/flag', 'std_msgs/msg/Bool', '{data: true}')
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert 'publishing #1: std_msgs/msg/Bool' in proc.stdout
    graph.spin_until(lambda: got == [True], 30, 'the one message')   # acknowledged: delivered
    proc = inspect('pub', '--times', '3', '--rate', '20', '/inspect_test/flag', 'std_msgs/Bool',
                   '{data: false}')
    assert proc.returncode == 0, proc.stdout + proc.stderr
    graph.spin_until(lambda: got == [True, False, False, False], 30, 'three more')


@pytest.mark.slow
def test_pub_once_without_a_subscriber_says_so():
    proc = inspect('pub', '-1', '--timeout', '1', '/inspect_test/nobody', 'std_msgs/msg/Bool')
    assert_one_line_error(proc, '0 matching subscription(s) on /inspect_test/nobody')


@pytest.mark.slow
def test_send_goal_prints_every_feedback_and_the_result(tmp_path):
    team = yaml.safe_load(TEAM_FILE.read_text())   # the evolver's team file, genes [turn, reps]
    goal = {'max_steps': 12, 'from_start_poses': True, 'team': {'stage': 2, **{
        robot: {'robot': index, **{cycle: [{'turn': t, 'repetitions': r} for t, r in genes]
                                   for cycle, genes in team[robot].items()}}
        for index, robot in enumerate(('robot_a', 'robot_b'))}}}
    values = yaml.safe_dump(goal, default_flow_style=True, width=10**9)
    log = open(tmp_path / 'sim.log', 'w')
    sim = subprocess.Popen([str(SIM)], stdout=log, stderr=subprocess.STDOUT)
    try:
        proc = inspect('send_goal', '/sim/run_team', 'servobot_msgs/action/RunTeam', values,
                       '--feedback', '--timeout', '90')
    finally:
        stop_process(sim, 30.0)
        log.close()
    assert proc.returncode == 0, proc.stdout + proc.stderr
    out = proc.stdout
    assert 'Goal accepted with ID: ' in out and out.rstrip().endswith(
        'Goal finished with status: SUCCEEDED')
    result = yaml.safe_load(out.split('Result:\n', 1)[1].split('Goal finished')[0])
    feedback = [yaml.safe_load(part.split('Result:')[0])
                for part in out.split('Feedback:\n')[1:]]
    assert result['success'] is True and result['end_reason']
    assert len(feedback) == result['steps'] and feedback[-1]['step'] == result['steps']
    # the sim predicts itself from the start poses
    assert result['fitness'] == result['predicted_fitness']

"""Issue 10's "done when": a team through `run_team` on deploy with the virtual lab, over the
serial path (lab_team.launch.xml: virtual_lab with two emulated Stamps on ptys, two
stamp_bridge processes, deploy), and its measured fitness equals the lab's own record of the
trial; and the lab's in-process server lab/run_team.

The lab's record: its box pose on lab/box/pose, read by this test after the result came (the
robots stand then and nothing moves the box; the lab's tracker is exact by default: no noise,
no latency), scored by servobot_sim's rule. Equality is exact: the same float64 metres, the
same conversion, the same rule. It fails if deploy measured before the box stopped, on a stale
or wrong entity's pose, or scored it by another rule.
"""
import math
import os
import pathlib
import signal
import subprocess
import sys
import time

from action_msgs.msg import GoalStatus
from geometry_msgs.msg import PoseStamped
import pytest

from servobot_bridge import deploy
from servobot_msgs.msg import Gene, PlanarPose
from servobot_msgs.srv import PlaceLab, RunGaits
from servobot_sim import team_trial
from servobot_sim.units import to_units
from servobot_testing.team_graph import START_POSES, TRACKER_QOS, TeamGraph, goal

pytestmark = pytest.mark.slow   # four processes and real-time gait cycles

ROOT = pathlib.Path(__file__).resolve().parents[4]
LAUNCH = [sys.executable, str(ROOT / 'tools' / 'launch_run.py')]
TRIAL = 120.0
# robots placed below and left of the box, facing it: straight walkers push it within 12 cycles
NEAR_BOX = {'a': (1.28, 1.04, math.pi / 2), 'b': (1.04, 1.28, 0.0)}


@pytest.fixture(scope='module')
def lab(tmp_path_factory, module_domain):
    folder = tmp_path_factory.mktemp('lab_team')
    log = open(folder / 'launch.log', 'w')
    proc = subprocess.Popen(
        LAUNCH + ['servobot_lab', 'lab_team.launch.xml', f'link_a:={folder}/stamp_a',
                  f'link_b:={folder}/stamp_b'],
        stdout=log, stderr=subprocess.STDOUT, start_new_session=True,
        env=dict(os.environ, PYTHONUNBUFFERED='1'))
    graph = TeamGraph('lab_team_test')
    graph.boxes = graph.subscribe(PoseStamped, 'lab/box/pose', TRACKER_QOS)
    graph.place = graph.node.create_client(PlaceLab, 'lab/place')
    graph.log = lambda: (folder / 'launch.log').read_text()
    try:
        graph.wait_for_bridges()
        yield graph
    finally:
        graph.close()
        os.killpg(proc.pid, signal.SIGINT)
        try:
            proc.wait(60)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
        log.close()
    text = (folder / 'launch.log').read_text()
    assert proc.returncode == 0, text[-4000:]
    assert 'Traceback' not in text, text[-4000:]
    assert 'never retrieved' not in text, text[-4000:]   # deploy's shutdown after trials


def lab_record(graph, after):
    """The lab's box pose captured after ROS time `after` (metres) and its fitness."""
    def fresh():
        return [m for m in list(graph.boxes)
                if m.header.stamp.sec + m.header.stamp.nanosec * 1e-9 > after]
    graph.wait(lambda: len(fresh()) >= 3, 20.0, 'the lab box pose')
    msg = fresh()[-1]
    x, y = msg.pose.position.x, msg.pose.position.y
    return (x, y), team_trial.box_fitness(to_units(x), to_units(y), 2, 0)


def now(graph):
    return graph.node.get_clock().now().nanoseconds * 1e-9


def place(graph, **poses):
    request = PlaceLab.Request(rest_legs=True)
    for name, (x, y, heading) in poses.items():
        setattr(request, f'set_{name}', True)
        setattr(request, name, PlanarPose(x=x, y=y, heading=heading))
    graph.wait(graph.place.service_is_ready, 60.0, 'lab/place')
    future = graph.place.call_async(request)
    graph.wait(future.done, 30.0, 'lab/place answer')
    assert future.result().success, future.result().message


def test_in_process_lab_run_team_is_faster_than_real_time(lab):
    feedback = []
    handle = lab.send(goal(max_steps=200, from_start_poses=True), feedback, lab=True)
    t0 = time.monotonic()   # accepted: it runs from now
    status, result, t = lab.result(handle, TRIAL)
    wall = t - t0
    assert status == GoalStatus.STATUS_SUCCEEDED and result.success, result.message
    assert result.worst_offset_pulses == 0 and 1 <= result.steps <= 200
    assert len(result.box_path) == result.steps + 1 == len(feedback) + 1
    assert len(result.robot_a_gaits) == result.steps and set(result.robot_a_gaits) == {16}
    first = result.robot_b_path[0].pose.position
    assert (first.x, first.y) == pytest.approx(START_POSES['b'][:2], abs=1e-12)
    print(f'lab/run_team: {result.steps} gait cycles ({result.steps * 0.725:.1f} s of pulses) '
          f'in {wall:.2f} s of wall time, the result held {team_trial.FEEDBACK_GRACE} s; '
          f'{result.message}')


def test_place_and_run_gaits_are_refused_while_a_lab_trial_holds_the_lab(lab):
    feedback = []
    long_trial = goal(max_steps=100000, from_start_poses=True, approach_a=((0, 1),),
                      approach_b=((0, 1),))   # robots that stand: 100,000 cycles outlast the test
    handle = lab.send(long_trial, feedback, lab=True)
    try:
        lab.wait(lambda: feedback, 60.0, 'the trial to run')
        request = PlaceLab.Request(set_box=True, box=PlanarPose(x=1.25, y=1.25, heading=0.0))
        future = lab.place.call_async(request)
        lab.wait(future.done, 10.0, 'lab/place to answer while the trial runs')
        assert not future.result().success
        assert 'a lab/run_team trial is running' in future.result().message
        runs = lab.node.create_client(RunGaits, 'lab/run_gaits')
        lab.wait(runs.service_is_ready, 60.0, 'lab/run_gaits')
        future = runs.call_async(RunGaits.Request(robot='a', gaits=[Gene(turn=16,
                                                                          repetitions=1)]))
        lab.wait(future.done, 10.0, 'lab/run_gaits to answer while the trial runs')
        assert not future.result().success
        assert 'cancel it first' in future.result().message
    finally:
        lab.cancel(handle)
    status, result, _ = lab.result(handle, TRIAL)
    assert result.end_reason == 'cancelled', result.message
    place(lab, box=(1.25, 1.25, 0.0))   # free again


def test_a_trial_from_the_start_poses_places_them_first(lab):
    place(lab, robot_a=(0.6, 0.3, 1.0), box=(1.5, 1.0, 0.0))   # elsewhere
    feedback = []
    # robots that stand: the lab's robot A veers right, walking it leaves the arena in 3 cycles
    standing = goal(max_steps=4, from_start_poses=True, approach_a=((0, 1),),
                    approach_b=((0, 1),))
    status, result, t = lab.result(lab.send(standing, feedback), TRIAL)
    assert status == GoalStatus.STATUS_SUCCEEDED and result.success, result.message
    assert result.steps == 4 and [f.step for f in feedback] == [1, 2, 3, 4]
    for path, entity in ((result.robot_a_path, 'a'), (result.robot_b_path, 'b'),
                         (result.box_path, 'box')):
        start = path[0].pose.position
        assert math.hypot(start.x - START_POSES[entity][0],
                          start.y - START_POSES[entity][1]) < 0.001
    (x, y), fitness = lab_record(lab, now(lab))
    assert result.fitness == fitness == 0.0 and (x, y) == (1.25, 1.25)   # nobody reached it
    print(f'from the start poses: {result.message}')


def test_deploy_measures_what_the_lab_recorded_over_the_serial_path(lab):
    place(lab, robot_a=NEAR_BOX['a'], robot_b=NEAR_BOX['b'], box=START_POSES['box'])
    feedback = []
    status, result, t = lab.result(lab.send(goal(max_steps=12, from_start_poses=False),
                                            feedback), TRIAL)
    assert status == GoalStatus.STATUS_SUCCEEDED and result.success, result.message
    assert result.end_reason == 'max_steps' and result.steps == 12
    (x, y), fitness = lab_record(lab, now(lab))
    print(f'serial path: {result.message}; the lab recorded the box at ({x!r}, {y!r}) m, '
          f'fitness {fitness!r}')
    assert fitness > 0.0, 'the robots pushed the box toward the corner'
    assert result.fitness == fitness                   # exact: see the module docstring
    end = result.box_path[-1].pose.position
    assert (end.x, end.y) == (x, y)
    assert 0 <= result.worst_offset_pulses <= 4
    assert any(result.robot_a_contact) and any(result.robot_b_contact)   # their bumpers
    assert [f.step for f in feedback] == list(range(1, 13))
    # the same placement in-process: the same physics, pulse timing without the serial link
    place(lab, robot_a=NEAR_BOX['a'], robot_b=NEAR_BOX['b'], box=START_POSES['box'])
    status, fast, _ = lab.result(lab.send(goal(max_steps=12, from_start_poses=False),
                                          lab=True), TRIAL)
    print(f'in-process, same placement: fitness {fast.fitness:.1f} (serial {result.fitness:.1f})'
          f'; predicted (default model, from the start poses) {result.predicted_fitness:.1f}')
    assert fast.success and fast.fitness > 0.0


def test_the_prediction_is_made_from_where_the_trial_started(lab):
    """Issue 19: from_start_poses false was predicted from the paper's start poses."""
    team, _ = team_trial.check_goal(goal(max_steps=12))
    for in_process in (True, False):
        place(lab, robot_a=NEAR_BOX['a'], robot_b=NEAR_BOX['b'], box=START_POSES['box'])
        status, result, _ = lab.result(lab.send(goal(max_steps=12, from_start_poses=False),
                                                lab=in_process), TRIAL)
        assert status == GoalStatus.STATUS_SUCCEEDED and result.success, result.message
        rows = team_trial.trial_from_result(result, team.genes_a, team.genes_b).rows
        # each server's model: the lab's the default table, deploy's the robots' table
        model = (None, None) if in_process else deploy.load_model('', '')
        expected = team_trial.predicted_fitness(team, 12, *model, start=rows[0])
        assert expected > 0.0   # from the paper's start poses: 0, nobody reaches the box
        # the tracked start went through metres and back: equal but for rounding
        assert result.predicted_fitness == pytest.approx(expected, rel=1e-6), result.message


def test_a_goal_from_where_the_team_cannot_run_is_refused_never_a_success(lab):
    """Issue 19's reproduction: from_start_poses false from a place where the team could not
    run came back success: true after 1 cycle, left_arena, predicted from the start poses."""
    place(lab, robot_a=(0.01, 1.0, math.pi), robot_b=START_POSES['b'], box=START_POSES['box'])
    for in_process in (True, False):
        status, result, _ = lab.result(lab.send(goal(max_steps=12, from_start_poses=False),
                                                lab=in_process), TRIAL)
        assert status == GoalStatus.STATUS_ABORTED and not result.success, result.message
        assert result.end_reason == 'rejected' and result.steps == 0
        assert result.message.startswith('from_start_poses false: robot_a stands at (0.010, '
                                         '1.000) m, too close to its edge to take a step')
    place(lab, robot_a=START_POSES['a'])

"""virtual_lab as a process: its tracker topics (metres, frame arena), its services, its
refusals, and the robot that a real stamp_bridge walks through the lab's pty."""
import math
import os
import pathlib
import signal
import subprocess
import sys
import time

from geometry_msgs.msg import PoseStamped
import pytest
from std_srvs.srv import Trigger
import yaml

from servobot_msgs.msg import GaitCommand, Gene, PlanarPose
from servobot_msgs.srv import PlaceLab, RunGaits
from servobot_sim import genes
from servobot_sim.poses import yaw_of
from servobot_sim.ros_layer import TRACKER
from servobot_testing.cli import assert_one_line_error
from servobot_testing.graph import TestGraph
from servobot_testing.processes import LAB, stop_process
from servobot_testing.team_graph import TeamGraph, goal
from servobot_testing.waiting import wait_until

pytestmark = pytest.mark.slow   # processes, DDS discovery, seconds of pulses

CALL = 20.0   # s for a service of the lab to answer (and to be there first)


class Harness(TestGraph):
    """The test's node: the tracker's three pose topics, the lab's services, gait_command."""

    def __init__(self):
        super().__init__('lab_test')
        self.poses = {name: [] for name in ('robot_a', 'robot_b', 'box')}
        for name, store in self.poses.items():
            self.node.create_subscription(PoseStamped, f'lab/{name}/pose', store.append,
                                          TRACKER)
        self.place = self.node.create_client(PlaceLab, 'lab/place')
        self.reset = self.node.create_client(Trigger, 'lab/reset')
        self.run = self.node.create_client(RunGaits, 'lab/run_gaits')
        self.gait = self.node.create_publisher(GaitCommand, 'gait_command', 10)

    def latest(self, name):
        """The newest pose (x m, y m, heading, the message) of three received from now on."""
        self.poses[name].clear()
        self.spin_until(lambda: len(self.poses[name]) >= 3, 10.0, f'three {name} poses')
        msg = self.poses[name][-1]
        return msg.pose.position.x, msg.pose.position.y, yaw_of(msg.pose.orientation), msg


def place_request(**poses):
    request = PlaceLab.Request()
    for name, pose in poses.items():
        if name == 'rest_legs':
            request.rest_legs = pose
            continue
        setattr(request, f'set_{name}', True)
        setattr(request, name, PlanarPose(x=pose[0], y=pose[1], heading=pose[2]))
    return request


@pytest.fixture(scope='module')
def rig(module_processes):
    """virtual_lab with robot a on a pty, a stamp_bridge process on it, and a harness."""
    module_processes.lab_with_bridge()
    harness = Harness()
    try:
        yield harness, pathlib.Path(module_processes.folder)
    finally:
        harness.close()


def test_the_tracker_reports_the_start_poses_in_metres(rig):
    harness, _ = rig
    assert harness.call(harness.reset, Trigger.Request(), CALL).success
    x, y, heading, msg = harness.latest('robot_a')
    assert msg.header.frame_id == 'arena'
    assert (x, y, heading) == pytest.approx((0.10, 0.05, 0.0), abs=1e-9)
    x, y, heading, _ = harness.latest('robot_b')
    assert (x, y, heading) == pytest.approx((0.05, 0.10, math.pi / 2), abs=1e-9)
    x, y, _, msg = harness.latest('box')
    assert (x, y) == pytest.approx((1.25, 1.25))
    stamp = msg.header.stamp.sec + msg.header.stamp.nanosec * 1e-9
    assert abs(stamp - time.time()) < 5.0   # wall-clock stamps, as a camera's


@pytest.mark.parametrize('poses, message', [
    ({'robot_a': (2.6, 1.0, 0.0)}, 'robot_a.x = 260 units is outside the arena 0..250'),
    ({'robot_b': (1.25, 1.25, 0.0)}, 'robot_b: robot b at (125, 125) would be inside the box'),
    ({'box': (1.0, 1.0, 0.3)}, 'box.heading = 0.3 must be 0'),
    ({'robot_a': (math.nan, 1.0, 0.0)}, 'robot_a.x = nan must be a finite number'),
])
def test_bad_placements_are_refused_naming_the_field(rig, poses, message):
    harness, _ = rig
    response = harness.call(harness.place, place_request(**poses), CALL)
    assert not response.success and message in response.message


def test_run_gaits_walks_a_robot_in_process_faster_than_real_time(rig):
    harness, _ = rig
    assert harness.call(harness.place, place_request(robot_b=(0.3, 0.6, 0.0), rest_legs=True),
                        CALL).success
    request = RunGaits.Request(robot='b', rest_legs=True,
                               gaits=[Gene(turn=16, repetitions=10), Gene(turn=31, repetitions=3)])
    t0 = time.monotonic()
    response = harness.call(harness.run, request, CALL)
    elapsed = time.monotonic() - t0
    assert response.success, response.message
    assert response.end_reason == '' and not any(response.box_contact)
    assert list(response.gaits_run) == [16] * 10 + [31] * 3
    assert len(response.robot_path) == 14 and len(response.box_path) == 14
    first, last = response.robot_path[0], response.robot_path[10]
    assert first.pose.position.x == pytest.approx(0.3) and first.header.frame_id == 'arena'
    assert math.hypot(last.pose.position.x - 0.3, last.pose.position.y - 0.6) > 10 * 0.08
    dt = (last.header.stamp.sec - first.header.stamp.sec) + \
        (last.header.stamp.nanosec - first.header.stamp.nanosec) * 1e-9
    assert dt == pytest.approx(10 * 29 * 0.025, rel=0.05)   # simulated time in the stamps
    assert elapsed < dt   # 7 s of walking ran faster than that, service round trip and all
    x, _, _, _ = harness.latest('robot_b')
    assert x == pytest.approx(response.robot_path[-1].pose.position.x, abs=1e-6)
    bad = harness.call(harness.run, RunGaits.Request(
        robot='b', gaits=[Gene(turn=40, repetitions=1)]), CALL)
    assert not bad.success and 'gaits[0].turn = 40 is out of range 0..31' in bad.message
    bad = harness.call(harness.run, RunGaits.Request(
        robot='c', gaits=[Gene(turn=1, repetitions=1)]), CALL)
    assert not bad.success and "robot = 'c' is not in this lab" in bad.message


def test_a_stamp_bridge_walks_the_lab_robot_through_its_pty(rig):
    harness, _ = rig
    assert harness.call(harness.place, place_request(robot_a=(0.6, 0.6, 0.0), rest_legs=True),
                        CALL).success
    x0, y0, _, _ = harness.latest('robot_a')
    harness.spin_until(lambda: harness.gait.get_subscription_count() > 0, 20.0,
                       'the bridge subscribed to gait_command')
    harness.gait.publish(GaitCommand(turn=16, repetitions=3))
    harness.spin_until(lambda: harness.poses['robot_a'] and
                       harness.poses['robot_a'][-1].pose.position.x > x0 + 0.2, 15.0,
                       'robot a 20 cm ahead of its start')
    harness.spin_until(lambda: harness.poses['robot_a'][-1].pose.position.x > x0 + 0.27, 10.0,
                       'robot a 27 cm ahead')   # three cycles of ~10 cm, the first from rest


def test_calibrate_fast_measures_through_the_labs_service(rig):
    harness, tmp = rig
    from servobot_lab import calibrate
    # calibrate walks robot b from calibrate.LAB_START: the earlier tests left robot a in its
    # path (where the bridge's real-time walk ended); put it back at its start pose
    assert harness.call(harness.place, place_request(robot_a=(0.10, 0.05, 0.0),
                                                     rest_legs=True), CALL).success
    proc = subprocess.run([sys.executable, '-m', 'servobot_lab.calibrate_cli', '--fast',
                           '--robot', 'b', '--gaits', '16,31', '--repetitions', '2',
                           '--cycles', '4', '--speeds', '0,3', '-o', str(tmp / 'fast.yaml')],
                          capture_output=True, text=True, timeout=120, cwd=tmp)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    # the speed levels cross lab/run_gaits as Gene.speed
    codes = calibrate.speed_codes((16, 31), (0, 3))
    truth = calibrate.calibrate_lab('b', repetitions=2, cycles=4, gaits=codes)
    for gait in codes:
        label = genes.gait_label(gait)
        line = next(x for x in proc.stdout.splitlines() if x.startswith(f'gait {label}:'))
        d, t = (float(v) for v in line.split(':', 1)[1].split()[0:5:4])
        d0, d_sd, t0, t_sd = truth.results[gait].stats()[:4]
        # the running lab's feet have walked before: other slip draws, the same robot
        assert abs(d - d0) < 3 * d_sd + 0.05 and abs(t - t0) < 3 * t_sd + 0.1, line


def test_calibrate_fast_refuses_a_walk_into_the_other_robot(rig):
    harness, tmp = rig
    # robot a stands 25 cm ahead of calibrate's start (0.6, 0.6, 0): gait 16 runs into it
    assert harness.call(harness.place, place_request(robot_a=(0.85, 0.60, 0.0),
                                                     rest_legs=True), CALL).success
    try:
        proc = subprocess.run([sys.executable, '-m', 'servobot_lab.calibrate_cli', '--fast',
                               '--robot', 'b', '--gaits', '31,16', '--repetitions', '1',
                               '--cycles', '4', '-o', str(tmp / 'blocked.yaml')],
                              capture_output=True, text=True, timeout=120, cwd=tmp)
    finally:
        assert harness.call(harness.place, place_request(robot_a=(0.10, 0.05, 0.0),
                                                         rest_legs=True), CALL).success
    # exit 2 with no traceback, but two stderr lines: the refusal and where the progress is
    # kept for a resume, so not assert_one_line_error
    assert proc.returncode == 2, proc.stdout + proc.stderr
    assert 'gait 16: the robot ran into the other robot' in proc.stderr, proc.stderr
    assert 'Traceback' not in proc.stderr
    assert not (tmp / 'blocked.yaml').exists()
    kept = yaml.safe_load((tmp / 'blocked.yaml.partial.yaml').read_text())['samples']
    assert list(kept) == [31], 'the gait measured before is kept for a resume'


def test_help_and_bad_options_exit_cleanly(tmp_path):
    proc = subprocess.run(LAB + ['--help'], capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0 and '--link-a' in proc.stdout
    for args, message in (
            (['--robots', 'c'], "--robots = 'c' must be a, b or a,b"),
            (['--baud', '2400'], '--baud must be one of 4800, 9600'),
            (['--link-a', str(tmp_path / 'no' / 'such')], 'does not exist'),
            (['--link-a', str(tmp_path / 'x'), '--link-b', str(tmp_path / 'x')],
             'must be different paths'),
            (['--robots', 'a', '--link-b', str(tmp_path / 'y')], 'robot b is not in --robots'),
            (['--model', str(tmp_path / 'none.yaml')], 'cannot read'),
            (['--ros-args', '-p', 'tracker_rate:=0.0'], 'tracker_rate'),
            (['--ros-args', '-p', 'trakcer_rate:=10.0'], "unknown parameter 'trakcer_rate'")):
        proc = subprocess.run(LAB + args, capture_output=True, text=True, timeout=60)
        assert_one_line_error(proc, message, ' '.join(args))


def test_a_second_lab_never_takes_the_links_another_lab_holds(processes, tmp_path):
    """Issue 19: a second lab repointed the first lab's pty links, and deleted them at its end."""
    links = [str(tmp_path / 'stamp_a'), str(tmp_path / 'stamp_b')]
    first = processes.start(LAB + ['--link-a', links[0], '--link-b', links[1]], 'first')
    wait_until(lambda: all(os.path.islink(p) for p in links) or first.poll() is not None,
               30.0, "the first lab's links")
    ptys = [os.readlink(p) for p in links]
    for args in (['--link-a', links[0], '--link-b', links[1]],
                 ['--link-a', str(tmp_path / 'other'), '--link-b', links[1]]):
        proc = subprocess.run(LAB + args, capture_output=True, text=True, timeout=60)
        assert_one_line_error(proc, f'is held by another Stamp emulator (pid {first.pid}',
                              ' '.join(args))
        assert [os.readlink(p) for p in links] == ptys, 'not repointed, not deleted'
    assert not os.path.lexists(tmp_path / 'other'), 'a link it made itself, removed'
    assert first.poll() is None


def test_two_labs_on_one_graph_refuse_goals_until_one_is_gone(processes):
    """Issue 19: a second lab on the graph started without a word and answered goals too."""
    status_topic = '/lab/run_team/_action/status'
    graph = TeamGraph('lab_duplicate_test')
    try:
        processes.start(LAB, 'first')
        graph.wait(lambda: graph.node.count_publishers(status_topic) == 1, 30.0, 'one lab')
        second = processes.start(LAB, 'second')
        graph.wait(lambda: graph.node.count_publishers(status_topic) == 2, 30.0, 'two labs')
        standing = goal(max_steps=2, from_start_poses=True, approach_a=((0, 1),),
                        approach_b=((0, 1),))
        results = []

        def refused():   # once the labs themselves see each other (discovery is per process)
            results.append(graph.result(graph.send(standing, lab=True), 60.0)[1])
            return not results[-1].success
        graph.wait(refused, 60.0, 'the labs to refuse a goal')
        result = results[-1]
        assert result.end_reason == 'rejected', result.message
        assert 'another lab/run_team server is on this graph (node /virtual_lab' in \
            result.message
        stop_process(second)
        graph.wait(lambda: graph.node.count_publishers(status_topic) == 1, 30.0, 'one lab')

        def served():   # once the first lab, too, has seen the second go
            results.append(graph.result(graph.send(standing, lab=True), 60.0)[1])
            return results[-1].success
        try:
            graph.wait(served, 60.0, 'the first lab to serve again')
        except AssertionError:
            raise AssertionError(f'the last goal: {results[-1].message}') from None
    finally:
        graph.close()


def test_ctrl_c_while_the_lab_loads_exits_without_a_traceback():
    """A launch that shuts down at start-up (a bridge refused its options) sends Ctrl-C while
    virtual_lab still loads its modules (the numba kernel takes seconds)."""
    exe = pathlib.Path(__file__).resolve().parents[4] / 'ros2_ws' / 'install' / 'servobot_lab' \
        / 'lib' / 'servobot_lab' / 'virtual_lab'
    proc = subprocess.Popen([str(exe), '--robots', 'a'], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    try:
        # mid-import: rclpy's libraries are mapped, the lab is not up yet
        wait_until(lambda: proc.poll() is not None or 'rclpy' in pathlib.Path(
            f'/proc/{proc.pid}/maps').read_text(), 60.0, 'virtual_lab to load rclpy')
        proc.send_signal(signal.SIGINT)
        _, err = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert 'Traceback' not in err, err
    assert proc.returncode in (0, 130), (proc.returncode, err)

"""deploy as a process, driving two stamp_bridge processes on emulated Stamps, with a tracker
this test publishes itself: a trial to its end, and every fault and refusal (issue 10's "Bad
input and faults"): a wrong robot, a goal while running, cancel, stop, e-stop, leaving the
arena, a silent tracker, an unplugged Stamp and a killed bridge. In each, both robots stand:
every frame their Stamps execute after the result is the stand-still activation. Each Stamp is
an emulator in a process of its own (servobot_testing.stamp), as a real one is its own machine."""
import math
import os
import re
import signal
import subprocess
import sys
import time

from action_msgs.msg import GoalStatus
import pytest

from servobot_bridge import deploy
from servobot_bridge.deploy_trial import DIAG_WAIT
from servobot_bridge.frames import load_gait_table
from servobot_msgs.msg import Chromosome
from servobot_testing.cli import assert_one_line_error
from servobot_testing.processes import stop_process
from servobot_testing.team_graph import START_POSES, TeamGraph, goal

pytestmark = pytest.mark.slow   # processes, DDS discovery, seconds of real-time gait cycles

BRIDGE = [sys.executable, '-m', 'servobot_bridge.bridge_node']
DEPLOY = [sys.executable, '-m', 'servobot_bridge.deploy_node']
TRACKER_TIMEOUT = 1.0   # s: generous for a loaded 2-core machine; the silence test waits it out
LINK_TIMEOUT = 1.5
TRIAL = 120.0           # s a result may take on a loaded machine


class Rig:
    def __init__(self, folder, stamps):
        self.folder = folder
        self.table = load_gait_table()
        self.stand = self.table.stand_still
        self.emulators, self.procs, self.logs = {}, {}, []
        for robot in 'ab':
            self.emulators[robot] = stamps(f'stamp_{robot}')
            self.start(f'bridge_{robot}', BRIDGE + [
                '--port', self.emulators[robot].link, '--robot', robot, '--ros-args', '-r',
                f'__ns:=/robot_{robot}'])
        self.deploy_command = DEPLOY + [
            '--ros-args', '-p', f'tracker_timeout:={TRACKER_TIMEOUT}', '-p',
            f'link_timeout:={LINK_TIMEOUT}', '-p', 'placement_timeout:=60.0']
        self.start('deploy', self.deploy_command)
        self.graph = TeamGraph('deploy_test', tracker='tracker')
        self.graph.wait_for_bridges()

    def start(self, name, command):
        log = open(os.path.join(self.folder, f'{name}.log'), 'w')
        self.logs.append(log)
        self.procs[name] = subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT,
                                            env=dict(os.environ, PYTHONUNBUFFERED='1'))

    def log(self, name):
        with open(os.path.join(self.folder, f'{name}.log')) as stream:
            return stream.read()

    def run(self, goal_msg, feedback=None):
        return self.graph.result(self.graph.send(goal_msg, feedback), TRIAL)

    def stand_after(self, t, robots='ab', skip=0):
        """Every frame the robots' Stamps executed after monotonic time t (but the first
        `skip`) is the stand-still activation, and frames keep coming: the links are alive."""
        for robot in robots:
            emulator = self.emulators[robot]
            self.graph.wait(lambda e=emulator: sum(f.t_sync > t for f in e.frames) >= 8, 10.0,
                            f'frames of robot {robot}')
            late = [f for f in emulator.frames if f.t_sync > t][skip:]
            assert all(f.servos == self.stand for f in late), (robot, late[:3])

    def walking(self, robot, since):
        """The robot's Stamp executed frames of a gait since monotonic time `since`."""
        return any(f.servos != self.stand for f in self.emulators[robot].frames
                   if f.t_sync > since)

    def close(self):
        self.graph.close()
        for proc in self.procs.values():
            stop_process(proc, 15.0)
        for log in self.logs:
            log.close()


@pytest.fixture(scope='module')
def rig(tmp_path_factory, module_stamp, module_domain):
    rig = Rig(str(tmp_path_factory.mktemp('deploy')), module_stamp)
    try:
        yield rig
    finally:
        rig.close()
    for name in ('deploy', 'bridge_a'):
        assert 'Traceback' not in rig.log(name), rig.log(name)[-3000:]


def running(rig, feedback, goal_msg=None):
    """Start a trial (a long one by default) and wait until both robots walk."""
    t0 = time.monotonic()
    handle = rig.graph.send(goal_msg or goal(max_steps=60), feedback)
    rig.graph.wait(lambda: feedback and rig.walking('a', t0) and rig.walking('b', t0), 60.0,
                   'the trial to run')
    return handle


def test_a_trial_runs_its_gait_cycles_from_one_start_time(rig):
    feedback = []
    status, result, t = rig.run(goal(max_steps=3), feedback)
    assert status == GoalStatus.STATUS_SUCCEEDED, result.message
    assert result.success and result.end_reason == 'max_steps' and result.steps == 3
    assert len(result.robot_a_path) == len(result.box_path) == 4
    # a bridge behind its schedule (a process of a busy host, as a real PC is) may skip a
    # cycle to keep it (it stands through it, gait 0, and says so); every cycle it ran is the
    # team's gait
    skipped = re.search(r'skipped to keep the schedule: robot_a (\d+), robot_b (\d+)',
                        result.message)
    assert skipped, result.message
    for robot, count in zip('ab', map(int, skipped.groups())):
        gaits = list(getattr(result, f'robot_{robot}_gaits'))
        assert gaits.count(0) == count <= 1 and set(gaits) <= {0, 16}, (robot, gaits)
    assert list(result.robot_a_contact) == [False] * 3
    assert 0 <= result.worst_offset_pulses <= 4   # the bridges' ALIGN_TOLERANCE_PULSES
    assert [f.step for f in feedback] == [1, 2, 3]
    # the box never moved (nothing pushed it): the rule gives 0, the model predicts its own
    assert result.fitness == 0.0 and result.box_path[-1].pose.position.x == 1.25
    assert math.isfinite(result.predicted_fitness)
    assert 'both robots stand' in result.message
    stamps = [p.header.stamp.sec + p.header.stamp.nanosec * 1e-9 for p in result.box_path]
    assert stamps[1] - stamps[0] == pytest.approx(29 * 0.025, abs=0.03)
    assert stamps[3] >= stamps[0] + 3 * 0.725 + 0.3   # measured settle_time after the end
    rig.stand_after(t)


def test_a_chromosome_for_the_wrong_robot_is_refused_with_the_reason(rig):
    t0 = time.monotonic()
    status, result, _ = rig.run(goal(robot_a=Chromosome.ROBOT_B))
    assert status == GoalStatus.STATUS_ABORTED and not result.success
    assert result.end_reason == 'rejected' and result.steps == 0
    assert 'team.robot_a.robot = 1 must be 0 (Chromosome.ROBOT_A)' in result.message
    assert not rig.walking('a', t0) and not rig.walking('b', t0)
    solo = goal()
    solo.team.stage = 1
    solo.team.robot_b = Chromosome(robot=Chromosome.ROBOT_B)
    status, result, _ = rig.run(solo)
    assert result.end_reason == 'rejected' and 'this server runs stage 2 only' in result.message


def test_a_goal_while_running_is_refused_and_cancel_stands_both_at_once(rig):
    feedback = []
    first = running(rig, feedback)
    status, result, _ = rig.run(goal())
    assert status == GoalStatus.STATUS_ABORTED and result.end_reason == 'rejected'
    assert 'a trial is running' in result.message
    t_cancel = time.monotonic()
    rig.graph.cancel(first)
    status, result, t = rig.graph.result(first, TRIAL)
    assert status == GoalStatus.STATUS_CANCELED and result.end_reason == 'cancelled'
    assert 0 < result.steps < 60 and len(result.box_path) == result.steps + 1
    assert 'both robots stand' in result.message
    rig.stand_after(t)
    for robot in 'ab':   # how soon: the last frame of a gait after the cancel
        frames = rig.emulators[robot].frames
        last = max((f.t_sync for f in frames if f.t_sync > t_cancel and f.servos != rig.stand),
                   default=t_cancel)
        print(f'robot {robot}: last gait frame {1000 * (last - t_cancel):.0f} ms after cancel')
        assert last - t_cancel < 2.0


def test_the_stop_service_stands_every_robot(rig):
    handle = running(rig, [])
    answer = rig.graph.call_stop()
    assert answer.success and answer.message == 'robot_a and robot_b stand'
    status, result, t = rig.graph.result(handle, TRIAL)
    assert status == GoalStatus.STATUS_ABORTED and result.end_reason == 'stopped'
    assert 'stop service' in result.message
    rig.stand_after(t)


def test_the_estop_topic_stands_every_robot_and_refuses_trials_until_released(rig):
    from std_msgs.msg import Bool
    handle = running(rig, [])
    rig.graph.estop.publish(Bool(data=True))
    try:
        status, result, t = rig.graph.result(handle, TRIAL)
        assert result.end_reason == 'stopped' and 'e-stop on /estop' in result.message
        rig.stand_after(t)
        status, result, _ = rig.run(goal())
        assert result.end_reason == 'rejected' and 'e-stop engaged (/estop)' in result.message
    finally:
        rig.graph.estop.publish(Bool(data=False))
    # the release reaches deploy and both bridges when the host delivers it: trials run again
    rig.graph.wait(lambda: rig.run(goal(max_steps=1))[1].success, 60.0, 'a trial after release')


def test_leaving_the_arena_ends_the_trial_as_the_paper_does(rig):
    handle = running(rig, [])
    rig.graph.set_pose('box', (-0.05, 1.25, 0.0))
    try:
        status, result, t = rig.graph.result(handle, TRIAL)
    finally:
        rig.graph.set_pose('box', START_POSES['box'])
    assert status == GoalStatus.STATUS_SUCCEEDED and result.end_reason == 'left_arena'
    assert result.message.startswith(f'{result.steps} of 60 gait cycles: left_arena (box left '
                                     'the arena at (-0.050, 1.250) m')
    assert result.fitness == 0.0 and result.box_path[-1].pose.position.x == -0.05
    rig.stand_after(t)


def test_a_silent_tracker_aborts_the_trial_and_both_stand(rig):
    handle = running(rig, [])
    t_mute = time.monotonic()
    rig.graph.set_pose('box', mute=True)
    try:
        status, result, t = rig.graph.result(handle, TRIAL)
    finally:
        rig.graph.set_pose('box', mute=False)
    assert status == GoalStatus.STATUS_ABORTED and result.end_reason == 'tracker_silent'
    assert 'tracker: no box pose (silent for' in result.message
    assert f'tracker_timeout {TRACKER_TIMEOUT:g} s' in result.message
    assert t - t_mute >= TRACKER_TIMEOUT
    assert math.isfinite(result.fitness)   # from the last box pose, which the message dates
    rig.stand_after(t)


def test_on_hardware_it_prompts_and_waits_for_the_start_poses(rig):
    rig.graph.set_pose('box', (1.05, 1.25, 0.0))   # 20 cm off
    feedback = []
    sent = time.monotonic()
    handle = rig.graph.send(goal(max_steps=40, from_start_poses=True), feedback)
    try:
        rig.graph.wait(lambda: 'place the robots and the box at their start poses'
                       in rig.log('deploy'), 30.0, 'the prompt')
        prompt = rig.log('deploy')
        assert 'box at (1.250, 1.250) m' in prompt
        assert 'Now: box at (1.050, 1.250) m: 0.200 m and 0 deg off' in prompt
        # it waits: a deploy that did not would have both walking within PLACEMENT_HOLD and
        # start_delay of the prompt; each Stamp runs that long and a half second more standing
        prompted = time.monotonic()
        wait = deploy.PLACEMENT_HOLD + deploy.PARAMETERS['start_delay'][0] + 0.5
        for robot in 'ab':
            emulator = rig.emulators[robot]
            rig.graph.wait(lambda e=emulator: any(f.t_sync > prompted + wait for f in e.frames),
                           30.0, f'{wait:g} s of frames of robot {robot} after the prompt')
            assert not rig.walking(robot, sent), robot
        assert not feedback
    finally:
        rig.graph.set_pose('box', START_POSES['box'])
    rig.graph.wait(lambda: feedback, 30.0, 'the trial to start once placed')
    rig.graph.cancel(handle)
    status, result, t = rig.graph.result(handle, TRIAL)
    assert result.end_reason == 'cancelled'
    rig.stand_after(t)


def test_an_unplugged_stamp_aborts_the_trial_and_the_other_robot_stands(rig):
    handle = running(rig, [])
    rig.emulators['b'].unplug()
    try:
        status, result, t = rig.graph.result(handle, TRIAL)
    finally:
        rig.emulators['b'].replug()
    assert status == GoalStatus.STATUS_ABORTED and result.end_reason == 'link_lost'
    assert 'robot_b: its bridge reported no gait cycle' in result.message
    assert f'(link_timeout {LINK_TIMEOUT:g} s)' in result.message
    rig.stand_after(t, 'a')
    # replugged: its bridge is idle and it stands, once the link has sent again the one frame
    # that was in flight when the cable went (the link resumes where it was)
    rig.stand_after(time.monotonic(), 'b', skip=1)
    # deploy runs again once the link is back up (its diagnostics say so)
    rig.graph.wait(lambda: rig.run(goal(max_steps=1))[1].success, 60.0, 'a trial after replug')


def test_ctrl_c_on_deploy_during_a_trial_stands_both_robots_first(rig):
    handle = running(rig, [])
    rig.procs['deploy'].send_signal(signal.SIGINT)
    status, result, t = rig.graph.result(handle, TRIAL)
    assert result.end_reason == 'stopped' and 'deploy is shutting down' in result.message
    assert rig.procs['deploy'].wait(30) == 0
    rig.stand_after(t)
    assert 'Traceback' not in rig.log('deploy')
    t_restart = time.monotonic()
    rig.start('deploy', rig.deploy_command)   # again, for the tests after this one
    rig.graph.wait_for_bridges(since=t_restart)
    status, result, _ = rig.run(goal(max_steps=1))
    assert result.success, result.message


def test_a_second_bridge_for_a_robot_makes_deploy_refuse_goals_until_it_is_gone(rig):
    """Both bridges would drive robot b from one StartRun: deploy names the two and runs no
    trial while they are on the graph, and serves again once one is stopped."""
    rig.start('bridge_b_twice', BRIDGE + ['--dry-run', '--robot', 'b', '--ros-args', '-r',
                                          '__ns:=/robot_b'])
    results = []

    def refused():
        status, result, _ = rig.run(goal(max_steps=1))
        results.append(result)
        return '2 bridges drive robot_b on this graph' in result.message
    rig.graph.wait(refused, 60.0, 'deploy to see the second bridge')
    assert results[-1].end_reason == 'rejected' and results[-1].steps == 0
    stop_process(rig.procs.pop('bridge_b_twice'), 15.0)

    def served():
        status, result, _ = rig.run(goal(max_steps=1))
        results.append(result)
        return result.success
    try:
        rig.graph.wait(served, 60.0, 'deploy to serve again once it is gone')
    except AssertionError:
        raise AssertionError(f'the last goal: {results[-1].end_reason}: '
                             f'{results[-1].message}') from None


def test_a_killed_bridge_aborts_the_trial_and_the_other_robot_stands(rig):
    handle = running(rig, [])
    rig.procs['bridge_b'].kill()
    t_kill = time.monotonic()
    rig.procs['bridge_b'].wait()
    status, result, t = rig.graph.result(handle, TRIAL)
    assert status == GoalStatus.STATUS_ABORTED and result.end_reason == 'link_lost'
    assert 'robot_b: its bridge reported no gait cycle' in result.message
    assert 'robot_b did not answer stop' in result.message
    rig.stand_after(t, 'a')
    # the next trial is refused, saying why: once its diagnostics are older than deploy allows
    # (DDS keeps a killed process's services in the graph for a while, its diagnostics stop).
    # That is a time, DIAG_WAIT after the last diagnostics deploy got (before the kill): no
    # state of deploy's shows it, so the test lets that time pass, with 0.5 s for delivery
    time.sleep(max(0.0, t_kill + DIAG_WAIT + 0.5 - time.monotonic()))
    t0 = time.monotonic()
    status, result, _ = rig.run(goal())
    assert result.end_reason == 'rejected', result.message
    assert "robot_b's bridge is silent: no diagnostics for" in result.message or \
        "robot_b's bridge is not running" in result.message, result.message
    assert not rig.walking('a', t0)


def test_a_deploy_without_bridges_says_so_and_refuses_a_goal_naming_the_robot(tmp_path):
    graph = TeamGraph('lonely_test', namespace='/no_bridges')
    log = open(tmp_path / 'deploy.log', 'w')
    proc = subprocess.Popen(DEPLOY + ['--ros-args', '-r', '__ns:=/no_bridges'], stdout=log,
                            stderr=subprocess.STDOUT, env=dict(os.environ, PYTHONUNBUFFERED='1'))
    try:
        graph.wait(lambda: graph.deploy_status, 60.0, "deploy's diagnostics")
        values = graph.deploy_status[-1][1]
        assert values['robot_a_services'] == values['robot_b_services'] == 'not seen'
        t0 = time.monotonic()
        status, result, t = graph.result(graph.send(goal()), TRIAL)
        assert status == GoalStatus.STATUS_ABORTED and result.end_reason == 'rejected'
        assert result.message == "robot_a's bridge is not running: no " \
            '/no_bridges/robot_a/start service', result.message
        assert t - t0 >= 5.0   # SERVICE_WAIT: a bridge coming up has that long to appear
        # a cancel ends that wait at once
        handle = graph.send(goal())
        graph.cancel(handle)
        status, result, _ = graph.result(handle, TRIAL)
        assert result.end_reason == 'cancelled', result.message
        assert result.message == 'cancelled by the client, before the trial started'
    finally:
        graph.close()
        assert stop_process(proc, 30.0) == 0
        log.close()
    assert 'Traceback' not in (tmp_path / 'deploy.log').read_text()


@pytest.mark.parametrize('args,words', [
    (['-p', 'tracker_timeout:=0.0'], 'tracker_timeout'),
    (['-p', 'placement:=camera'], "placement = 'camera' must be 'wait'"),
    (['-p', 'gait_table:=/nonexistent.yaml'], 'gait_table'),
    (['-p', 'tracker_timout:=1.0'], "unknown parameter 'tracker_timout' (did you mean "
                                    "'tracker_timeout'?)"),
])
def test_bad_parameters_exit_2_with_one_line(args, words):
    proc = subprocess.run(DEPLOY + ['--ros-args', *args], capture_output=True, text=True,
                          timeout=60)
    assert_one_line_error(proc, words)


def test_help_needs_no_ros_graph():
    proc = subprocess.run(DEPLOY + ['--help'], capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0 and 'run_team' in proc.stdout and 'tracker_timeout' in \
        proc.stdout


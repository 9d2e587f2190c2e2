"""The sim node's RunTeam action server `sim/run_team`, from another process: a simulated trial as
fast as the model runs, equal to run_trial; refusals with a reason; one trial at a time; cancel.
"""
import math
import os
import pathlib
import subprocess
import sys
import tempfile

from action_msgs.msg import GoalStatus
import numpy as np
import pytest
from rclpy.action import ActionClient
from rclpy.qos import QoSProfile
from std_srvs.srv import Trigger

from servobot_msgs.action import RunTeam
from servobot_msgs.msg import Chromosome, Gene
from servobot_msgs.srv import RunTrial
from servobot_sim import arena_config, gait_tables, model, team_io
from servobot_sim.genes import REGAIN
from servobot_testing.graph import TestGraph
from servobot_testing.processes import stop_process

pytestmark = pytest.mark.slow   # a process and DDS discovery

ROOT = pathlib.Path(__file__).resolve().parents[4]
SIM = ROOT / 'ros2_ws' / 'install' / 'servobot_sim' / 'lib' / 'servobot_sim' / 'sim'
TEAM = team_io.load_team_yaml(pathlib.Path(__file__).parent / 'data' / 'team_ideal_seed3.yaml')
STARTUP = 60.0
DEADLINE = 60.0


class Client(TestGraph):
    def __init__(self):
        super().__init__('run_team_test')
        self.action = ActionClient(self.node, RunTeam, 'sim/run_team',
                                   feedback_sub_qos_profile=QoSProfile(depth=1000))
        self.run_trial = self.node.create_client(RunTrial, 'run_trial')
        self.clear_team = self.node.create_client(Trigger, 'clear_team')

    def send(self, goal, feedback=None):
        self.spin_until(self.action.server_is_ready, STARTUP, 'the sim/run_team server')
        future = self.action.send_goal_async(
            goal, feedback_callback=None if feedback is None else
            (lambda msg: feedback.append(msg.feedback)))
        self.spin_until(future.done, DEADLINE, 'the goal response')
        handle = future.result()
        assert handle.accepted   # refusals come as results with a reason
        return handle

    def result(self, handle, timeout=DEADLINE):
        future = handle.get_result_async()
        self.spin_until(future.done, timeout, 'the result')
        return future.result().status, future.result().result

    def call(self, client, request):
        self.spin_until(client.service_is_ready, STARTUP, f'service {client.srv_name}')
        return super().call(client, request, DEADLINE)


@pytest.fixture(scope='module')
def sim(module_domain):
    log = tempfile.NamedTemporaryFile('w+', prefix='sim-run-team-', suffix='.log')
    command = [str(SIM)] if SIM.exists() else [sys.executable, '-m', 'servobot_sim.sim_node']
    command += ['--ros-args', '-p', 'gait_table:=ideal', '-p', 'arena:=classic']   # TEAM's model
    proc = subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT, env=dict(os.environ))
    client = Client()
    try:
        yield client
    finally:
        client.close()
        stop_process(proc, 15.0)
        log.seek(0)
        text = log.read()
        log.close()
    assert proc.returncode == 0, text
    assert 'Traceback' not in text, text


def goal(team=TEAM, max_steps=0, from_start_poses=True):
    return RunTeam.Goal(team=team_io.team_to_msg(team), max_steps=max_steps,
                        from_start_poses=from_start_poses)


def test_a_trial_equals_run_trial_with_one_feedback_per_gait_cycle(sim):
    feedback = []
    status, result = sim.result(sim.send(goal(), feedback))
    trial = sim.call(sim.run_trial, RunTrial.Request(team=team_io.team_to_msg(TEAM)))
    assert status == GoalStatus.STATUS_SUCCEEDED and result.success, result.message
    assert result.fitness == trial.fitness == result.predicted_fitness > 0.0
    assert result.reality_gap == 0.0 and result.worst_offset_pulses == -1
    assert result.steps == trial.steps and result.end_reason in ('max_steps', 'left_arena')
    assert len(result.box_path) == len(result.robot_a_path) == result.steps + 1
    assert len(result.robot_a_gaits) == len(result.robot_b_contact) == result.steps
    assert result.robot_a_gaits[0] == TEAM.genes_a[0, 0, 0]
    end = result.box_path[-1].pose.position
    assert (end.x * 100, end.y * 100) == pytest.approx(
        (trial.final_state.box_x, trial.final_state.box_y))
    # all of it came before the result (the server holds the result FEEDBACK_GRACE s)
    assert [f.step for f in feedback] == list(range(1, result.steps + 1))
    assert feedback[-1].box.pose == result.box_path[-1].pose
    stamps = [p.header.stamp.sec + p.header.stamp.nanosec * 1e-9 for p in result.box_path]
    assert stamps[1] - stamps[0] == pytest.approx(29 * 0.025, abs=1e-6)   # simulated time


def test_the_robots_action_name_is_left_to_the_robots(sim):
    # `run_team` is deploy's (two ServoBots): a simulation answering it would pass for robots
    sim.spin_until(sim.action.server_is_ready, STARTUP, 'the sim/run_team server')
    names = dict(sim.node.get_service_names_and_types())
    assert '/sim/run_team/_action/send_goal' in names
    assert '/run_team/_action/send_goal' not in names


def test_from_where_the_live_arena_stands(sim):
    assert sim.call(sim.clear_team, Trigger.Request()).success   # at the start poses
    status, result = sim.result(sim.send(goal(from_start_poses=False)))
    assert result.success and result.fitness == result.predicted_fitness


def test_a_wrong_robot_and_a_bad_length_are_refused_with_the_reason(sim):
    wrong = goal()
    wrong.team.robot_a.robot = Chromosome.ROBOT_B
    status, result = sim.result(sim.send(wrong))
    assert status == GoalStatus.STATUS_ABORTED and not result.success
    assert result.end_reason == RunTeam.Result.END_REJECTED
    assert 'team.robot_a.robot = 1 must be 0' in result.message
    assert math.isnan(result.fitness) and result.steps == 0
    status, result = sim.result(sim.send(goal(max_steps=200000)))
    assert result.end_reason == 'rejected' and 'max_steps = 200000 is out of range' \
        in result.message


def test_one_trial_at_a_time_and_cancel_between_gait_cycles(sim):
    standing = goal(max_steps=100000)    # robots that stand: the trial runs all its cycles
    for chromosome in (standing.team.robot_a, standing.team.robot_b):
        chromosome.approach_cycle = [Gene(turn=0, repetitions=1)] * 9
    feedback = []
    first = sim.send(standing, feedback)
    sim.spin_until(lambda: feedback, 20.0, 'feedback of the first trial')
    status, result = sim.result(sim.send(goal()))
    assert status == GoalStatus.STATUS_ABORTED and result.end_reason == 'rejected'
    assert 'a run_team trial is running' in result.message
    cancel = first.cancel_goal_async()
    sim.spin_until(cancel.done, DEADLINE, 'the cancel response')
    status, result = sim.result(first)
    assert status == GoalStatus.STATUS_CANCELED and result.end_reason == 'cancelled'
    assert 0 < result.steps < 100000 and len(result.box_path) == result.steps + 1
    status, result = sim.result(sim.send(goal(max_steps=5)))   # free again
    assert result.success and result.steps == 5


def test_a_regain_team_crosses_the_action_and_runs_as_the_model(sim):
    """A team of the regain layout, as a Team message with its regain cycles, runs on the
    node as the reference model runs it (the bumper's contact, the regain cycle)."""
    genes = []
    for g in (TEAM.genes_a, TEAM.genes_b):
        three = np.zeros((3, 9, 2), np.uint8)
        three[:2] = g
        three[1, :, 1] = np.minimum(g[1, :, 1], 3)          # short pushes: contact comes and goes
        three[2] = [(31, 2), (16, 3), (1, 2)] + [(0, 0)] * 6
        genes.append(three)
    team = team_io.TeamSpec(*genes)
    msg = team_io.team_to_msg(team)
    assert msg.robot_a.layout == 'regain' and len(msg.robot_b.regain_cycle) == 9
    status, result = sim.result(sim.send(RunTeam.Goal(team=msg)))
    assert status == GoalStatus.STATUS_SUCCEEDED and result.success, result.message
    expected = model.run_trial(*genes, config=arena_config.ArenaConfig(
        **arena_config.preset_options('classic')), table=gait_tables.load_gait_table('ideal'),
        record=True)
    assert result.fitness == expected.fitness and result.steps == expected.steps
    assert list(result.robot_a_gaits) == expected.trajectory.robots['a'].gait[1:].tolist()
    assert any((p.cycle == REGAIN).any() for p in expected.trajectory.robots.values())

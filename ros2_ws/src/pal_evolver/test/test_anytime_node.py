"""`evolve --anytime lab` through the RunTeam action: against virtual_lab's lab/run_team, with
no server (the run pauses, exit 75, and resumes), and with a server whose trial is aborted for
a lost link (pauses, resumes without repeating a robot trial)."""
import math
import pathlib
import subprocess

import pytest
import rclpy
from rclpy.action import ActionClient, ActionServer
import yaml

from pal_evolver import anytime, config
from servobot_lab import lab_robots
from servobot_msgs.action import RunTeam
from servobot_sim import team_io, team_trial
from servobot_testing.cli import assert_one_line_error
from servobot_testing.graph import TestGraph
from servobot_testing.processes import stop_process

ROOT = pathlib.Path(__file__).resolve().parents[4]
INSTALL = ROOT / 'ros2_ws' / 'install'
EVOLVE = INSTALL / 'pal_evolver' / 'lib' / 'pal_evolver' / 'evolve'
VIRTUAL_LAB = INSTALL / 'servobot_lab' / 'lib' / 'servobot_lab' / 'virtual_lab'
TINY = {'population_size': 8, 'stage1.generations': 4, 'stage2.generations': 8,
        'pal.period': 2, 'anytime.every': 2, 'anytime.stage1_every': 2,
        'anytime.extra_teams': 0, 'anytime.server_timeout': 30.0}
TESTS = 5          # stage 1 at 0, 2, 4; stage 2 at 4, 8


def write_config(path, **values):
    path.write_text(yaml.safe_dump(config.nest({**TINY, **values})))
    return str(path)


def evolve(*args, timeout=240):
    return subprocess.run([str(EVOLVE), '--quiet', *args], capture_output=True, text=True,
                          timeout=timeout)


class VirtualLab:
    def __init__(self, tmp_path):
        self.proc = subprocess.Popen([str(VIRTUAL_LAB)], stdout=subprocess.DEVNULL,
                                     stderr=open(tmp_path / 'lab.log', 'w'))

    def stop(self):
        stop_process(self.proc, 20.0)


@pytest.fixture
def lab(tmp_path):
    server = VirtualLab(tmp_path)
    yield server
    server.stop()


def resume_with_lab(tmp_path, out):
    """Resume once lab/run_team answers, with a longer server_timeout than the run paused
    with."""
    server = VirtualLab(tmp_path)
    graph = TestGraph('resume_waits_for_the_lab')
    try:
        client = ActionClient(graph.node, RunTeam, 'lab/run_team')
        graph.spin_until(client.server_is_ready, 60.0, 'the lab/run_team action server')
        # the paused run's 1 s wait is too short for a new process to discover a server on
        # a busy machine: the resume waits longer (it changes when a run pauses, not results)
        return evolve('--resume', str(out), '--set', 'anytime.server_timeout=60')
    finally:
        graph.close()
        server.stop()


def log_entries(folder):
    return anytime.TestLog(folder / anytime.LOG).load().entries


def test_anytime_lab_runs_its_robot_tests_through_lab_run_team(tmp_path, lab):
    out = tmp_path / 'run'
    done = evolve('--anytime', 'lab', '--config', write_config(tmp_path / 'c.yaml'),
                  '--output', str(out))
    assert done.returncode == 0, done.stderr
    entries = log_entries(out)
    assert len(entries) == TESTS
    for entry in entries.values():
        trial = entry['trial']
        assert entry['action'] == 'lab/run_team'
        assert trial['end_reason'] in team_trial.SUCCEEDED
        assert len(trial['gaits']['a']) == trial['steps'] == len(trial['paths']['a']) - 1
        assert math.isfinite(trial['server_predicted'])   # lab/run_team's own prediction
    assert 'robot test 5' in done.stderr
    assert (out / 'models' / 'gait_table_a-v005.yaml').exists()


def test_no_server_pauses_with_a_clear_message_and_the_run_resumes(tmp_path):
    out = tmp_path / 'run'
    paused = evolve('--anytime', 'lab', '--config',
                    write_config(tmp_path / 'c.yaml', **{'anytime.server_timeout': 1.0}),
                    '--output', str(out))
    assert paused.returncode == 75, paused.stderr
    assert 'paused at stage 1 generation 0' in paused.stderr
    assert 'no RunTeam server answers on lab/run_team' in paused.stderr
    assert f'--resume {out}' in paused.stderr
    assert (out / 'checkpoint.npz').exists() and not log_entries(out)
    resumed = resume_with_lab(tmp_path, out)
    assert resumed.returncode == 0, resumed.stderr
    assert len(log_entries(out)) == TESTS


class FlakyServer(TestGraph):
    """A RunTeam server in this process: runs the in-process lab, and aborts the goals from
    `fail_from` on with link_lost, as deploy does when a bridge's link goes down. Its executor
    spins in a thread of its own while evolve, another process, sends it goals."""

    def __init__(self, fail_from):
        super().__init__('flaky_lab')
        self.robots = lab_robots.LabRobots((1, 2))
        self.goals, self.fail_from = 0, fail_from

        def execute(handle):
            self.goals += 1
            team = team_io.team_from_msg(handle.request.team)
            if self.goals > self.fail_from:
                record = team_trial.TeamTrial(team_trial.END_LINK_LOST,
                                              'robot_b: serial link lost')
                return team_trial.finish_goal(handle, record, RunTeam.Result)
            trial = self.robots.run_team(team.genes_a, team.genes_b, 200, (0, self.goals, 0))
            return team_trial.finish_goal(handle, trial, RunTeam.Result)
        self.server = ActionServer(self.node, RunTeam, 'lab/run_team', execute)
        self.spin_in_background()

    def close(self):
        rclpy.try_shutdown(context=self.context)   # the spin thread ends
        self.thread.join(5.0)
        self.server.destroy()   # a node does not destroy its action servers
        super().close()


def test_an_aborted_trial_pauses_and_resume_never_repeats_a_robot_trial(tmp_path):
    out = tmp_path / 'run'
    flaky = FlakyServer(fail_from=2)
    try:
        paused = evolve('--anytime', 'lab', '--config', write_config(tmp_path / 'c.yaml'),
                        '--output', str(out))
    finally:
        flaky.close()
    assert paused.returncode == 75, paused.stderr
    assert 'ended link_lost: robot_b: serial link lost' in paused.stderr
    kept = log_entries(out)
    assert sorted(kept) == [(1, 0, 0), (1, 2, 0)]
    kept_lines = (out / anytime.LOG).read_text()
    resumed = resume_with_lab(tmp_path, out)
    assert resumed.returncode == 0, resumed.stderr
    assert len(log_entries(out)) == TESTS
    assert (out / anytime.LOG).read_text().startswith(kept_lines)   # the two were reused


def test_anytime_needs_ros_and_refuses_no_ros(tmp_path):
    done = evolve('--no-ros', '--anytime', 'lab', '--config',
                  write_config(tmp_path / 'c.yaml'), '--output', str(tmp_path / 'run'))
    assert_one_line_error(done, ['needs ROS', 'lab/run_team'])
    assert not (tmp_path / 'run').exists()
    bad = evolve('--anytime', 'lab', '--set', 'anytime.action=not a name', '--output',
                 str(tmp_path / 'bad'))
    assert_one_line_error(bad, 'anytime.action')

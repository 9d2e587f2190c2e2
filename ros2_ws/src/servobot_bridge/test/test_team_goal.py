"""`team_goal TEAM_FILE`: a RunTeam goal from a team file, run as the installed executable
against the sim node's sim/run_team: a line per gait cycle, the result, the exit status; bad
input refused in one line."""
import pathlib
import subprocess

import pytest

from servobot_testing.cli import assert_one_line_error
from servobot_testing.processes import stop_process

ROOT = pathlib.Path(__file__).resolve().parents[4]
INSTALL = ROOT / 'ros2_ws' / 'install'
TEAM_GOAL = INSTALL / 'servobot_bridge' / 'lib' / 'servobot_bridge' / 'team_goal'
SIM = INSTALL / 'servobot_sim' / 'lib' / 'servobot_sim' / 'sim'
TEAM_FILE = ROOT / 'ros2_ws' / 'src' / 'servobot_sim' / 'test' / 'data' / 'team_ideal_seed3.yaml'


def team_goal(*args, timeout=120):
    return subprocess.run([str(TEAM_GOAL), *args], capture_output=True, text=True,
                          timeout=timeout)


@pytest.mark.parametrize('args, words', [
    ([str(TEAM_FILE), '--max-steps', '-1'], '--max-steps = -1 is out of range 0..100000'),
    (['/nonexistent/team.yaml'], 'cannot read team file'),
    ([str(TEAM_FILE), '--timeout', '0'], '--timeout = 0.0 must be a number of seconds'),
])
def test_bad_input_is_one_line_and_exit_2(args, words):
    assert_one_line_error(team_goal(*args), words, ' '.join(args))


@pytest.mark.slow
def test_a_team_file_runs_on_the_sim_with_its_feedback_and_result(tmp_path):
    log = open(tmp_path / 'sim.log', 'w')
    sim = subprocess.Popen([str(SIM), '--ros-args', '-p', 'gait_table:=ideal',
                            '-p', 'arena:=classic'], stdout=log, stderr=subprocess.STDOUT)
    try:
        proc = team_goal(str(TEAM_FILE), '--action', 'sim/run_team', '--max-steps', '30',
                         '--timeout', '90')
    finally:
        stop_process(sim, 30.0)
        log.close()
    assert proc.returncode == 0, proc.stdout + proc.stderr
    lines = proc.stdout.splitlines()
    cycles = [line for line in lines if line.startswith('gait cycle ')]
    result = dict(line.split(': ', 1) for line in lines if not line.startswith('gait cycle '))
    assert result['success'] == 'true' and int(result['steps']) == len(cycles) == 30
    assert result['end_reason'] == 'max_steps'
    assert cycles == [c for k in range(1, 31) for c in cycles if c.startswith(f'gait cycle {k}:')]
    # the sim predicts itself from the start poses
    assert result['fitness'] == result['predicted_fitness']


def test_no_server_exits_1_naming_the_action():
    proc = team_goal(str(TEAM_FILE), '--action', 'nobody/run_team', '--timeout', '1')
    assert proc.returncode == 1
    assert 'no RunTeam server on /nobody/run_team within 1 s' in proc.stderr

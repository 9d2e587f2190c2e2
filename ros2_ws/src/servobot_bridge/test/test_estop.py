"""`estop on|off|status`: each bridge's state read from its diagnostics (no ROS), then the
installed executable against two dry-run bridges: on stands both and they report it, off
releases them, status prints both; no bridge on the graph exits 1 naming the domain; bad input
exits 2 with one line. And a bridge names its robot on every line, without a namespace too, to
its last after Ctrl-C."""
import pathlib
import subprocess

from builtin_interfaces.msg import Time
from diagnostic_msgs.msg import DiagnosticArray
import pytest

from servobot_bridge import bridge_diagnostics, estop
from servobot_testing.cli import assert_one_line_error
from servobot_testing.processes import BRIDGE

ROOT = pathlib.Path(__file__).resolve().parents[4]
ESTOP = ROOT / 'ros2_ws' / 'install' / 'servobot_bridge' / 'lib' / 'servobot_bridge' / 'estop'
TIMEOUT = '60'   # s: the command's own deadline, discovery included, on a busy machine


def run_estop(*args):
    return subprocess.run([str(ESTOP), *args], capture_output=True, text=True, timeout=180)


def status(robot, engaged, mode='idle'):
    return bridge_diagnostics.diagnostics_msg(
        'warn' if engaged else 'ok', bridge_diagnostics.status_name(robot), f'/dev/pts/{robot}',
        'e-stop engaged (/estop); up' if engaged else 'up',
        {'link_state': 'up', 'command_estop': engaged, 'command_mode': mode}, Time()).status[0]


def test_a_bridge_state_is_read_from_its_diagnostics():
    state = estop.bridge_state(status('a', True))
    assert (state.robot, state.estop, state.link, state.mode) == ('a', True, 'up', 'idle')
    assert 'robot a (/dev/pts/a): e-stop ENGAGED; link up; command idle' in state.line()
    other = status('a', True)
    other.name = 'deploy: trial'
    assert estop.bridge_state(other) is None


def test_done_when_every_bridge_on_the_graph_reports_the_wanted_state():
    tally = estop.Tally('on')
    assert not tally.done(0)   # no bridge at all is never done
    tally.on_diagnostics(DiagnosticArray(status=[status('a', False)]))
    assert not tally.done(1)
    tally.on_diagnostics(DiagnosticArray(status=[status('a', True)]))
    assert tally.done(1) and not tally.done(2)   # the second bridge has not reported
    tally.on_diagnostics(DiagnosticArray(status=[status('b', False)]))
    assert not tally.done(2)
    assert 'robot b did not report the e-stop engaged' in tally.failure('on', 5, 2, '7')
    assert 'in ROS_DOMAIN_ID=7' in estop.Tally('off').failure('off', 5, 0, '7')


@pytest.mark.parametrize('args,words', [
    (['maybe'], "argument ACTION: invalid choice: 'maybe'"),
    ([], 'the following arguments are required: ACTION'),
    (['on', '--timeout', '0'], 'argument --timeout: must be a number of seconds in (0, 600]'),
    (['on', '--bridges', '3'], 'argument --bridges: must be 1 or 2'),
])
def test_bad_input_is_one_line_and_exit_2(args, words):
    assert_one_line_error(run_estop(*args), words)


@pytest.mark.slow
def test_no_bridge_on_the_graph_exits_1_naming_the_domain():
    proc = run_estop('on', '--timeout', '2')
    assert proc.returncode == 1 and 'Traceback' not in proc.stderr, proc.stderr
    assert 'no bridge reported on /diagnostics within 2 s in ROS_DOMAIN_ID=' in proc.stderr


@pytest.mark.slow
def test_on_off_and_status_against_two_bridges(processes):
    for robot in 'ab':
        processes.start(BRIDGE + ['--dry-run', '--robot', robot, '--ros-args', '-r',
                                  f'__ns:=/robot_{robot}'], f'bridge_{robot}')
    proc = run_estop('on', '--timeout', TIMEOUT, '--bridges', '2')
    assert proc.returncode == 0, proc.stdout + proc.stderr
    lines = proc.stdout.splitlines()
    assert [line.split(' (')[0] for line in lines] == ['robot a', 'robot b']
    assert all('e-stop ENGAGED' in line for line in lines), proc.stdout
    for robot in 'ab':   # each bridge heard it itself
        assert 'e-stop engaged (/estop)' in processes.log(f'bridge_{robot}')
    proc = run_estop('status', '--timeout', TIMEOUT, '--bridges', '2')
    assert proc.returncode == 0 and proc.stdout.count('e-stop ENGAGED') == 2, proc.stdout
    proc = run_estop('off', '--timeout', TIMEOUT, '--bridges', '2')
    assert proc.returncode == 0 and proc.stdout.count('e-stop released') == 2, \
        proc.stdout + proc.stderr


@pytest.mark.slow
def test_a_bridge_names_its_robot_to_its_last_line(processes):
    """Ctrl-C: the lines after rclpy's shutdown carry the node's logger name and the robot."""
    bridge = processes.start(BRIDGE + ['--dry-run', '--robot', 'b', '--ros-args', '-r',
                                       '__ns:=/robot_b'], 'bridge_b')
    assert run_estop('status', '--timeout', TIMEOUT).returncode == 0   # up and reporting
    processes.stop_all()
    assert bridge.returncode == 0
    tail = [line for line in processes.log('bridge_b').splitlines()
            if line.startswith('[') and 'dry run' not in line]
    late = [line for line in tail if 'port closed' in line or 'link stopped' in line]
    assert late, tail
    for line in late:
        assert '[robot_b.stamp_bridge]' in line and 'robot b' in line, line


@pytest.mark.slow
def test_a_bridge_without_a_namespace_names_its_robot_on_every_line(processes):
    bridge = processes.start(BRIDGE + ['--dry-run', '--robot', 'b', '--gait', '16',
                                       '--repetitions', '1'], 'bridge')
    assert run_estop('on', '--timeout', TIMEOUT).returncode == 0   # a line of its run, too
    processes.stop_all()
    assert bridge.returncode == 0
    lines = [line for line in processes.log('bridge').splitlines() if line.strip()]
    assert any('e-stop engaged' in line for line in lines), lines
    for line in lines:
        assert 'robot_b' in line or 'robot b' in line, line


def test_help_says_how_long_it_waits_for_more_bridges():
    proc = run_estop('--help')
    text = ' '.join(proc.stdout.split())
    assert proc.returncode == 0
    assert f"waits {estop.SETTLE:g} s after the first bridge's report for the others" in text
    assert f'within {estop.SETTLE:g} s of the first report' in text   # --bridges' default

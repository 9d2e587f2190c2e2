"""The launch files on the pip path: tools/check_launch.py (the checker) and ./launch (the
runner), on the installed files and on files with a fault planted, which both must name.

The same files under the real launch package: ros2_ws/src/servobot_sim/test/test_launch_sim.py
(launch_testing), skipped where there is no launch package, as here.
"""
import os
import pathlib
import signal
import subprocess
import sys
import time
import xml.etree.ElementTree as ET

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
CHECK = [sys.executable, str(ROOT / 'tools' / 'check_launch.py')]
LAUNCH = ROOT / 'launch'
FILES = sorted((ROOT / 'ros2_ws' / 'install').glob('*/share/*/launch/*.launch.xml'))


def run(command, timeout=300, **kwargs):
    return subprocess.run(command, capture_output=True, text=True, timeout=timeout, **kwargs)


def planted(tmp_path, text, package='servobot_sim', name='bad.launch.xml'):
    """A launch file in <package>/launch/ (the checker reads the package from the path)."""
    path = tmp_path / package / 'launch' / name
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(f'<?xml version="1.0"?>\n<launch>\n{text}\n</launch>\n')
    return path


SIM = '<node pkg="servobot_sim" exec="sim" name="servobot_sim"{attrs}>{body}</node>'


def sim_node(body='', attrs=''):
    return SIM.format(attrs=attrs, body=body)


def test_the_three_launch_files_are_installed():
    names = {(p.parents[1].name, p.name) for p in FILES}
    assert {('servobot_sim', 'sim.launch.xml'), ('pal_evolver', 'evolve_watch.launch.xml'),
            ('servobot_bridge', 'robot.launch.xml')} <= names


def test_the_installed_files_pass_the_static_checks():
    proc = run(CHECK + ['--static'])
    assert proc.returncode == 0, proc.stderr
    assert 'rviz2 rviz2 is not installed here' in proc.stdout   # said, not hidden


@pytest.mark.slow
def test_the_installed_files_pass_the_graph_checks():
    """Starts the nodes of every file and reads the real graph (remaps, params, RViz)."""
    proc = run(CHECK, timeout=600)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert f'{len(FILES)} launch files OK' in proc.stdout


@pytest.mark.parametrize('text,words', [
    (sim_node('<remap from="team" to="$(var team_topc)"/>'),
     ['bad.launch.xml:3', '$(var team_topc) has no <arg']),
    ('<include file="x.launch.xml"/>', ['bad.launch.xml:3', '<include> is not supported']),
    ('<node pkg="servobot_sim" exec="no_such_exe" name="x"/>',
     ["no executable 'no_such_exe' in package 'servobot_sim'"]),
    (sim_node(attrs=' namespace="robot-a"'), ["namespace '/robot-a'"]),
    ('<node pkg="servobot_sim" exec="sim" name="9sim"/>', ["name='9sim'"]),
    ('<node pkg="servobot_sim" exec="sim"/>', ['needs name="..."']),
    (sim_node('<param from="$(find-pkg-share servobot_sim)/config/nope.yaml"/>'),
     ['config/nope.yaml does not exist']),
    (sim_node('<remap from="team" to="best team"/>'), ["remap 'team' -> 'best team'"]),
    (sim_node(attrs=' respawn="true"'), ["<node> has no attribute 'respawn'"]),
    ('<node pkg="no_such_pkg" exec="x" name="x"/>',
     ["package 'no_such_pkg' is neither installed nor an exec_depend"]),
])
def test_the_static_checks_name_a_planted_fault(tmp_path, text, words):
    proc = run(CHECK + ['--static', str(planted(tmp_path, text))])
    assert proc.returncode == 1, proc.stdout + proc.stderr
    for word in words:
        assert word in proc.stderr, proc.stderr
    assert 'Traceback' not in proc.stderr


def test_a_package_that_does_not_declare_what_its_launch_file_needs(tmp_path):
    path = planted(tmp_path, sim_node(), package='servobot_inspect')
    proc = run(CHECK + ['--static', str(path)])
    assert proc.returncode == 1
    for key in ('launch_ros', 'launch_xml', 'servobot_sim'):
        assert f'servobot_inspect/package.xml: add <exec_depend>{key}</exec_depend>' \
            in proc.stderr, proc.stderr


@pytest.mark.slow
def test_the_graph_checks_name_a_bad_remap_a_dangling_topic_and_a_bad_param(tmp_path):
    body = ('<param name="rat" value="2.0"/>'
            '<remap from="tem" to="/best_team"/>'
            '<remap from="robot_a/pose" to="/nobody_listens"/>')
    dead = '<node pkg="servobot_sim" exec="sim" name="dead"><param name="rate" value="4"/></node>'
    proc = run(CHECK + [str(planted(tmp_path, sim_node(body) + dead))], timeout=600)
    assert proc.returncode == 1, proc.stdout + proc.stderr
    err = proc.stderr
    assert "remap 'tem' -> '/best_team' changed no topic of /servobot_sim" in err, err
    assert 'did you mean from="/team"?' in err
    assert '/servobot_sim publishes /nobody_listens' in err and 'no node of the checked ' \
        'files subscribes to it' in err
    assert '<param name="rat">: /servobot_sim has no such parameter (did you mean ' \
        "'rate'?)" in err
    # a node that cannot start with the file's parameters is named with its own message
    assert 'node /dead exited with status 2 at start' in err and 'rate' in err


# ------------------------------------------------------------------------------------------
# ./launch

def launch(*args, **kwargs):
    return run([str(LAUNCH), *args], **kwargs)


def test_print_shows_the_command_lines_launch_ros_would_use():
    proc = launch('servobot_bridge', 'robot.launch.xml', 'robot:=b', 'port:=/dev/null',
                  '--print')
    assert proc.returncode == 0, proc.stderr
    (line,) = proc.stdout.strip().splitlines()
    assert line.split()[0].endswith('lib/servobot_bridge/stamp_bridge')
    assert '-r __ns:=/robot_b' in line and '-r __node:=stamp_bridge' in line
    assert 'share/servobot_bridge/config/bridge.yaml' in line
    assert '-r team:=/best_team' in line
    proc = launch('servobot_sim', 'sim.launch.xml', '--print')
    assert len(proc.stdout.strip().splitlines()) == 1   # rviz:=false leaves RViz out
    proc = launch('servobot_sim', 'sim.launch.xml', 'rviz:=true', '--print')
    assert proc.returncode == 2 and "no executable 'rviz2' in package 'rviz2'" in proc.stderr


@pytest.mark.parametrize('args,words', [
    (['servobot_sim', 'sim.launch.xml', 'rat:=2.0'],
     ["unknown launch argument 'rat' (did you mean 'rate'?)", 'its arguments: rate']),
    (['servobot_sim', 'sim.launch.xml', 'rate=2.0'], ["'rate=2.0' must be NAME:=VALUE"]),
    (['servobot_sim', 'nope.launch.xml'], ["no launch file 'nope.launch.xml'",
                                           'it has: sim.launch.xml']),
    (['no_such_pkg', 'x.launch.xml'], ["no package 'no_such_pkg'"]),
    (['servobot_sim', 'sim.launch.xml', 'rviz:=maybe'], ["if='maybe' must be true, false"]),
])
def test_bad_arguments_exit_2_naming_them(args, words):
    proc = launch(*args)
    assert proc.returncode == 2, proc.stderr
    for word in words:
        assert word in proc.stderr
    assert 'Traceback' not in proc.stderr


def test_a_required_argument_and_an_unsupported_element_are_named(tmp_path):
    path = planted(tmp_path, '<arg name="robot"/>' + sim_node())
    proc = launch(str(path), '--print')
    assert proc.returncode == 2 and "launch argument 'robot' of bad.launch.xml is required" \
        in proc.stderr
    path = planted(tmp_path, '<executable cmd="ls"/>', name='other.launch.xml')
    proc = launch(str(path))
    assert proc.returncode == 2 and 'other.launch.xml:3: <executable> is not supported' \
        in proc.stderr


def start(*args):
    return subprocess.Popen([str(LAUNCH), *args], stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True, start_new_session=True)


def wait_for(proc, text, timeout=120):
    lines = []
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        line = proc.stdout.readline()
        if not line:
            break
        lines.append(line)
        if text in line:
            return lines
    raise AssertionError(f'{text!r} not seen: {"".join(lines)[-3000:]}')


@pytest.mark.parametrize('signum', [signal.SIGINT, signal.SIGTERM])
def test_a_signal_stops_every_node_cleanly_and_exits_0(signum):
    proc = start('servobot_sim', 'sim.launch.xml', 'rate:=2.0')
    try:
        wait_for(proc, '[servobot_sim] ')   # the node's own output, prefixed with its name
        os.killpg(proc.pid, signum) if signum == signal.SIGINT else proc.send_signal(signum)
        out, _ = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
    assert proc.returncode == 0, out
    assert 'process has finished cleanly' in out and 'Traceback' not in out


def test_a_node_that_dies_gives_its_exit_code(tmp_path):
    path = planted(tmp_path, sim_node('<param name="rate" value="5"/>', ' on_exit="shutdown"')
                   + '<node pkg="servobot_sim" exec="sim" name="other" namespace="two"/>')
    proc = launch(str(path), timeout=180)
    assert proc.returncode == 2, proc.stdout + proc.stderr
    assert 'process has died' in proc.stderr and 'exit code 2' in proc.stderr
    # on_exit="shutdown": the second node was stopped, not left running
    assert 'has on_exit="shutdown": stopping the others' in proc.stderr
    assert "[servobot_sim] sim: Trying to set parameter 'rate'" in proc.stdout, proc.stdout


def test_every_node_a_graph_needs_shuts_its_launch_down_when_it_exits():
    # on_exit="shutdown", as `ros2 launch` reads it: a graph runs whole or not at all
    for path in FILES:
        for node in ET.parse(path).getroot().iter('node'):
            if node.get('exec') != 'rviz2':   # a viewer the graph does without
                assert node.get('on_exit') == 'shutdown', (path.name, node.get('exec'))


@pytest.mark.slow
def test_a_node_that_fails_at_start_shuts_the_lab_graph_down_naming_its_error(tmp_path):
    # the case: bridges and lab exited 2, and deploy kept running, "run_team ready"
    proc = launch('servobot_lab', 'lab_team.launch.xml', 'baud:=2400',
                  f'link_a:={tmp_path}/stamp_a', f'link_b:={tmp_path}/stamp_b', timeout=300)
    assert proc.returncode == 2, proc.stdout + proc.stderr
    died = [line for line in proc.stderr.splitlines() if 'process has died' in line]
    assert died and 'exit code 2]: robot_' in died[0], proc.stderr
    assert '/stamp_bridge: stamp_bridge: ' in died[0] and 'baud' in died[0], died[0]
    assert 'exited and has on_exit="shutdown": stopping the others' in proc.stderr
    ended = [line for line in proc.stderr.splitlines() if line.startswith('[launch] process h')]
    assert len(ended) == 4 and any(line.endswith(': deploy') for line in ended), proc.stderr

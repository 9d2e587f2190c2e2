"""The team-trial graphs as launch files and compose services (read with tools/launchfile.py,
the parser ./launch runs): the compose profile `robot` starts exactly the nodes of
robots.launch.xml, with the same names, namespaces, parameters and remaps, so topic names line
up with no manual remapping; the lab graph wires each bridge to its robot's pty and deploy to
the lab's tracker and lab/place. The checker (tools/check_launch.py, tests/test_launch.py)
starts every installed file's nodes and checks the remaps against the real graph."""
import pathlib
import re

import launchfile  # tools/launchfile.py (tools/ is on pytest's pythonpath)
import yaml

from servobot_bridge import deploy_node

ROOT = pathlib.Path(__file__).resolve().parents[1]
LAUNCH = ROOT / 'ros2_ws' / 'src' / 'servobot_bridge' / 'launch'
LAB_LAUNCH = ROOT / 'ros2_ws' / 'src' / 'servobot_lab' / 'launch'


def signature(spec):
    params = []
    for kind, value in spec.params:
        params.append((kind, pathlib.Path(value).name if kind == 'file' else
                       tuple(sorted((k, str(v)) for k, v in value.items()))))
    return (spec.pkg, spec.exec, spec.name, spec.namespace, tuple(spec.remaps), tuple(params))


def compose_nodes(profile):
    """The nodes the compose profile's `ros2 launch` commands start (${VAR:-default}: the
    default), as signatures."""
    services = yaml.safe_load((ROOT / 'docker' / 'compose.yaml').read_text())['services']
    nodes = []
    for service in services.values():
        if profile not in service['profiles']:
            continue
        command = [re.sub(r'\$\{[A-Z_]+:-([^}]*)\}', r'\1', part)
                   for part in service['command']]
        assert command[:2] == ['ros2', 'launch'], command
        args = dict(a.split(':=', 1) for a in command[4:])
        launch = launchfile.load(LAUNCH.parent.parent / command[2] / 'launch' / command[3],
                                 args, lenient=True)
        nodes += [signature(spec) for spec in launch.nodes]
    return nodes


def test_the_compose_robot_profile_is_the_graph_of_robots_launch():
    launch = launchfile.load(LAUNCH / 'robots.launch.xml', lenient=True)
    expected = sorted(signature(spec) for spec in launch.nodes)
    assert sorted(compose_nodes('robot')) == expected
    names = {(s[2], s[3]) for s in expected}
    assert names == {('stamp_bridge', '/robot_a'), ('stamp_bridge', '/robot_b'),
                     ('deploy', '/')}


def test_deploy_reads_the_tracker_where_the_real_robot_files_say():
    launch = launchfile.load(LAUNCH / 'robots.launch.xml', lenient=True)
    (deploy,) = [s for s in launch.nodes if s.exec == 'deploy']
    assert dict(deploy.remaps) == {topic: f'/{topic}'
                                   for topic in deploy_node.TRACKER_TOPICS.values()}
    camera = launchfile.load(LAUNCH / 'robots.launch.xml',
                             {'robot_a_pose': '/camera/tag_1/pose'}, lenient=True)
    (deploy,) = [s for s in camera.nodes if s.exec == 'deploy']
    assert dict(deploy.remaps)['tracker/robot_a/pose'] == '/camera/tag_1/pose'
    bridges = {s.namespace: s for s in launch.nodes if s.exec == 'stamp_bridge'}
    ports = {ns: s.params[-1][1]['port'] for ns, s in bridges.items()}
    assert ports == {'/robot_a': '/dev/serial/by-id/servobot-a',
                     '/robot_b': '/dev/serial/by-id/servobot-b'}


def test_the_lab_graph_wires_bridges_to_the_labs_ptys_and_deploy_to_its_tracker():
    launch = launchfile.load(LAB_LAUNCH / 'lab_team.launch.xml',
                             {'link_a': '/tmp/x-a', 'link_b': '/tmp/x-b'}, lenient=True)
    by_exec = {}
    for spec in launch.nodes:
        by_exec.setdefault(spec.exec, []).append(spec)
    (lab,) = by_exec['virtual_lab']
    assert lab.args[:4] == ['--link-a', '/tmp/x-a', '--link-b', '/tmp/x-b']
    ports = {s.namespace: s.params[-1][1]['port'] for s in by_exec['stamp_bridge']}
    assert ports == {'/robot_a': '/tmp/x-a', '/robot_b': '/tmp/x-b'}
    (deploy,) = by_exec['deploy']
    assert dict(deploy.remaps) == {'tracker/robot_a/pose': 'lab/robot_a/pose',
                                   'tracker/robot_b/pose': 'lab/robot_b/pose',
                                   'tracker/box/pose': 'lab/box/pose'}
    assert deploy.params[-1][1]['placement'] == 'lab'
    default = launchfile.load(LAB_LAUNCH / 'lab_team.launch.xml', lenient=True)
    assert default.args['link_a'][0].startswith('/tmp/servobot-lab-')   # one pair per domain

#!/usr/bin/env python3
"""Check the workspace's XML launch files without the launch package.

    tools/with_env.sh python tools/check_launch.py            every installed *.launch.xml
    tools/with_env.sh python tools/check_launch.py FILE...    these files
    ... --static                                              without starting any node

For each file (read by tools/launchfile.py, the parser `./launch` uses, with the default
arguments):
- it stays in the subset both paths run (elements, attributes, substitutions);
- every $(var NAME) has an <arg> or <let> of that name;
- every <node pkg exec> exists in the install space (lib/PKG/EXE in the ament prefixes); a
  node of a package outside the workspace (rviz2) that is not installed here must at least be
  an exec_depend of the file's package, and is reported as not checked;
- every path that $(find-pkg-share PKG) starts exists;
- every <node> has a name; names pass rclpy's node name validator, namespaces its namespace
  validator, remap names its topic name validator;
- the file's package declares launch_ros, launch_xml and the package of every node it starts;
then, unless --static, it starts the file's nodes (as `./launch` would, briefly, on this
machine's private domain) and reads the ROS graph:
- every <remap from to> changed a topic of its node (the target is among its topics);
- every remapped topic connects: a publisher meets a subscriber of the same type, in this file
  or in another of the checked files (the workspace graph);
- every <param name> is a parameter the node declares;
- every topic of an RViz config passed with -d is published, with the type RViz expects.
Exit 0 when clean, 1 with one line per problem, 2 for bad usage. Nothing outside loopback.
"""
import argparse
import difflib
import os
import pathlib
import signal
import subprocess
import sys
import tempfile
import time
import xml.etree.ElementTree as ET

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import launchfile  # noqa: E402
from launchfile import LaunchError  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]
INSTALL = ROOT / 'ros2_ws' / 'install'
STARTUP = 90.0     # s for the nodes of one file to appear on a loaded 2-core machine
LIST_RETRY = 5.0   # s before list_parameters is asked again
SETTLE = 1.5       # s the graph of a node must stay unchanged to be read
IGNORED_TOPICS = {'/rosout', '/parameter_events'}
RVIZ_TYPES = {
    'rviz_default_plugins/MarkerArray': 'visualization_msgs/msg/MarkerArray',
    'rviz_default_plugins/Marker': 'visualization_msgs/msg/Marker',
    'rviz_default_plugins/Pose': 'geometry_msgs/msg/PoseStamped',
}


def installed_launch_files():
    return sorted(INSTALL.glob('*/share/*/launch/*.launch.xml'))


def owner_of(path):
    """The package a launch file belongs to: share/<pkg>/launch/ or src/<pkg>/launch/."""
    path = pathlib.Path(path).resolve()
    if path.parent.name == 'launch':
        return path.parent.parent.name
    return None


def package_xml_of(package):
    for candidate in (ROOT / 'ros2_ws' / 'src' / package / 'package.xml',
                      (launchfile.find_package_share(package) or pathlib.Path('/nonexistent'))
                      / 'package.xml'):
        if candidate.is_file():
            return candidate
    return None


def exec_depends(package):
    xml = package_xml_of(package)
    if xml is None:
        return None
    root = ET.parse(xml).getroot()
    return {(e.text or '').strip() for tag in ('exec_depend', 'depend') for e in root.findall(tag)}


def _validators():
    from rclpy.exceptions import (
        InvalidNamespaceException,
        InvalidNodeNameException,
        InvalidTopicNameException,
    )
    from rclpy.validate_namespace import validate_namespace
    from rclpy.validate_node_name import validate_node_name
    from rclpy.validate_topic_name import validate_topic_name

    def check(kind, value):
        try:
            {'node': validate_node_name, 'namespace': validate_namespace,
             'topic': validate_topic_name}[kind](value)
        except (InvalidNodeNameException, InvalidNamespaceException,
                InvalidTopicNameException) as err:
            return str(err).strip().splitlines()[0].rstrip(':')
        return None
    return check


def static_check(path):
    """(problems, launch or None) of one file, without starting anything."""
    problems = []
    try:
        launch = launchfile.load(path, lenient=True)
    except LaunchError as err:
        return [str(err)], None
    where = lambda line: f'{path}:{line}'  # noqa: E731

    def scan(element):
        for attr, value in element.attrs.items():
            for name in launchfile.variables_used(value):
                if name not in launch.variables:
                    problems.append(f'{where(element.line)}: {attr}: $(var {name}) has no '
                                    f'<arg name="{name}"> (declared: '
                                    f'{", ".join(sorted(launch.variables)) or "none"})')
        for child in element.children:
            scan(child)
    scan(launch.root)
    for package, line in launch.missing_packages:
        problems.append(f'{where(line)}: $(find-pkg-share {package}): no package {package!r} '
                        'in the ament index')
    for line, attr, token in launch.share_paths:
        if not pathlib.Path(token).exists():
            problems.append(f'{where(line)}: {attr}: {token} does not exist (install it with '
                            "setup.py's data_files)")
    check = _validators()
    owner = owner_of(path)
    declared = exec_depends(owner) if owner else None
    if declared is not None:
        for needed in ('launch_ros', 'launch_xml'):
            if needed not in declared:
                problems.append(f'{owner}/package.xml: add <exec_depend>{needed}</exec_depend>: '
                                f'{pathlib.Path(path).name} needs it under ros2 launch')
    launch.unchecked = []
    for spec in launch.all_nodes:
        if not spec.name:
            problems.append(f'{where(spec.line)}: <node exec="{spec.exec}"> needs name="...": '
                            'the graph check and the other files rely on fixed names')
        elif check('node', spec.name):
            problems.append(f'{where(spec.line)}: name={spec.name!r}: {check("node", spec.name)}')
        if check('namespace', spec.namespace):
            problems.append(f'{where(spec.line)}: namespace {spec.namespace!r}: '
                            f'{check("namespace", spec.namespace)}')
        for source, target in spec.remaps:
            for value in (source, target):
                reason = check('topic', value)
                if reason:
                    problems.append(f'{where(spec.line)}: remap {source!r} -> {target!r}: '
                                    f'{value!r}: {reason}')
        if declared is not None and spec.pkg != owner and spec.pkg not in declared:
            problems.append(f'{owner}/package.xml: add <exec_depend>{spec.pkg}</exec_depend>: '
                            f'{pathlib.Path(path).name}:{spec.line} starts {spec.pkg} {spec.exec}')
        if launchfile.find_executable(spec.pkg, spec.exec) is None:
            in_workspace = (ROOT / 'ros2_ws' / 'src' / spec.pkg).is_dir()
            if launchfile.find_package_share(spec.pkg) is not None or in_workspace:
                problems.append(f'{where(spec.line)}: no executable {spec.exec!r} in package '
                                f'{spec.pkg!r} (lib/{spec.pkg}/{spec.exec} is not in the '
                                'install space)')
            elif declared is not None and spec.pkg in declared:
                launch.unchecked.append(f'{where(spec.line)}: {spec.pkg} {spec.exec} is not '
                                        'installed here (an exec_depend of '
                                        f'{owner}): not checked')
            else:
                problems.append(f'{where(spec.line)}: package {spec.pkg!r} is neither '
                                "installed nor an exec_depend of the file's package")
    return problems, launch


# ------------------------------------------------------------------------------------------
# The graph: start a file's nodes, read what they really publish, subscribe and declare

def resolve(name, namespace, node_name):
    from rclpy.expand_topic_name import expand_topic_name
    return expand_topic_name(name, node_name, namespace)


class Graph:
    """A hidden rclpy node that reads the graph of this process's domain."""
    made = 0

    def __init__(self):
        import rclpy
        from rclpy.executors import SingleThreadedExecutor
        self.rclpy = rclpy
        self.context = rclpy.Context()
        rclpy.init(args=[], context=self.context)
        Graph.made += 1
        self.node = rclpy.create_node(f'_check_launch_{os.getpid()}_{Graph.made}',
                                      context=self.context,
                                      enable_rosout=False, start_parameter_services=False)
        self.executor = SingleThreadedExecutor(context=self.context)
        self.executor.add_node(self.node)

    def close(self):
        self.executor.shutdown()
        self.node.destroy_node()
        self.rclpy.try_shutdown(context=self.context)

    def spin(self, seconds):
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            self.executor.spin_once(timeout_sec=0.05)

    def endpoints(self, name, namespace):
        """({topic: types} published, {topic: types} subscribed) of one node, or None."""
        from rclpy.node import NodeNameNonExistentError
        try:
            pubs = self.node.get_publisher_names_and_types_by_node(name, namespace)
            subs = self.node.get_subscriber_names_and_types_by_node(name, namespace)
        except NodeNameNonExistentError:
            return None
        keep = lambda items: {t: tuple(types) for t, types in items  # noqa: E731
                              if t not in IGNORED_TOPICS}
        return keep(pubs), keep(subs)

    def parameters(self, fqn, timeout=60.0):   # a loaded machine is slow to answer
        """The names of a node's parameters, or None if it does not answer in `timeout`."""
        deadline = time.monotonic() + timeout
        names = self._list_parameters(fqn, min(deadline, time.monotonic() + LIST_RETRY))
        while names is None and time.monotonic() < deadline:
            # Seen on Fast DDS when a node of the file died at start: this participant's new
            # endpoints never matched the node's, while a new participant's did at once.
            fresh = Graph()
            try:
                names = fresh._list_parameters(fqn, min(deadline, time.monotonic() + LIST_RETRY))
            finally:
                fresh.close()
        return names

    def _list_parameters(self, fqn, deadline):
        from rcl_interfaces.srv import ListParameters
        client = self.node.create_client(ListParameters, f'{fqn}/list_parameters')
        try:
            while not client.service_is_ready() and time.monotonic() < deadline:
                self.executor.spin_once(timeout_sec=0.05)
            if not client.service_is_ready():
                return None
            future = client.call_async(ListParameters.Request())
            while not future.done() and time.monotonic() < deadline:
                self.executor.spin_once(timeout_sec=0.05)
            return set(future.result().result.names) if future.done() else None
        finally:
            self.node.destroy_client(client)


def fqn_of(spec):
    return (spec.namespace.rstrip('/') + '/' + spec.name) if spec.name else None


def start_nodes(launch, params_dir, workdir):
    procs = []
    for spec in launch.nodes:
        if launchfile.find_executable(spec.pkg, spec.exec) is None or not spec.name:
            continue
        log = tempfile.TemporaryFile('w+')
        command = launchfile.node_command(spec, params_dir)
        procs.append((spec, subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT,
                                             stdin=subprocess.DEVNULL, cwd=workdir,
                                             start_new_session=True), log))
    return procs


def stop_nodes(procs):
    for _, proc, _ in procs:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGINT)
    deadline = time.monotonic() + 20.0
    for _, proc, log in procs:
        try:
            proc.wait(timeout=max(0.1, deadline - time.monotonic()))
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
        log.close()


def tail(log, lines=3):
    log.flush()
    log.seek(0)
    return ' | '.join(log.read().strip().splitlines()[-lines:])


def read_file_graph(graph, launch):
    """{fqn: (spec, pubs, subs, params)} of the file's nodes; problems of nodes that failed."""
    problems, found = [], {}
    with tempfile.TemporaryDirectory(prefix='check-launch-') as workdir:
        procs = start_nodes(launch, workdir, workdir)
        try:
            waiting = {fqn_of(spec): (spec, proc, log) for spec, proc, log in procs}
            last, stable_since = {}, {}
            deadline = time.monotonic() + STARTUP
            while waiting and time.monotonic() < deadline:
                graph.spin(0.25)
                for fqn, (spec, proc, log) in list(waiting.items()):
                    if proc.poll() is not None:
                        problems.append(f'{spec.launch_file}:{spec.line}: node {fqn} exited '
                                        f'with status {proc.returncode} at start: {tail(log)}')
                        del waiting[fqn]
                        continue
                    seen = graph.endpoints(spec.name, spec.namespace)
                    if seen is None or not (seen[0] or seen[1]):
                        continue
                    if seen != last.get(fqn):
                        last[fqn], stable_since[fqn] = seen, time.monotonic()
                    elif time.monotonic() - stable_since[fqn] >= SETTLE:
                        found[fqn] = (spec, *seen, graph.parameters(fqn))
                        del waiting[fqn]
            for fqn, (spec, _proc, log) in waiting.items():
                problems.append(f'{spec.launch_file}:{spec.line}: node {fqn} did not appear in '
                                f'the graph within {STARTUP:g} s: {tail(log)}')
        finally:
            stop_nodes(procs)
    return found, problems


def graph_check(launch, nodes, workspace_graph):
    """Remaps, connections, parameters and RViz topics of one file against the graph."""
    problems = []
    publishers, subscribers = {}, {}
    for graph_nodes in workspace_graph:
        for fqn, (_spec, pubs, subs, _) in graph_nodes.items():
            for topic, types in pubs.items():
                publishers.setdefault(topic, []).append((fqn, types))
            for topic, types in subs.items():
                subscribers.setdefault(topic, []).append((fqn, types))
    for fqn, (spec, pubs, subs, params) in nodes.items():
        where = f'{spec.launch_file}:{spec.line}'
        topics = set(pubs) | set(subs)
        for source, target in spec.remaps:
            resolved = resolve(target, spec.namespace, spec.name)
            if resolved == resolve(source, spec.namespace, spec.name):
                continue   # a no-op with the default arguments (e.g. team_topic:=team)
            if resolved not in topics:
                close = difflib.get_close_matches(resolve(source, spec.namespace, spec.name),
                                                  sorted(topics), n=1)
                hint = f'; did you mean from="{close[0]}"?' if close else ''
                problems.append(f'{where}: remap {source!r} -> {target!r} changed no topic of '
                                f'{fqn}: it has {", ".join(sorted(topics))}{hint}')
                continue
            for side, mine, others, other_side in (
                    ('subscribes', subs, publishers, 'publishes'),
                    ('publishes', pubs, subscribers, 'subscribes to')):
                if resolved not in mine:
                    continue
                peers = [(other, types) for other, types in others.get(resolved, [])
                         if other != fqn]
                if not peers:
                    near = difflib.get_close_matches(resolved, sorted(others), n=2)
                    problems.append(f'{where}: {fqn} {side} {resolved} (remapped from '
                                    f'{source!r}) but no node of the checked files {other_side} '
                                    f'it{"; near: " + ", ".join(near) if near else ""}')
                elif not any(set(types) & set(mine[resolved]) for _, types in peers):
                    problems.append(f'{where}: {resolved}: {fqn} uses {mine[resolved]}, '
                                    f'{peers[0][0]} uses {peers[0][1]}')
        if params is None:
            problems.append(f'{where}: could not list the parameters of {fqn}')
            continue
        for kind, values in spec.params:
            if kind != 'values':
                continue
            for name in values:
                if name not in params:
                    close = difflib.get_close_matches(name, sorted(params), n=1)
                    hint = f' (did you mean {close[0]!r}?)' if close else ''
                    problems.append(f'{where}: <param name="{name}">: {fqn} has no such '
                                    f'parameter{hint}')
    for spec in launch.all_nodes:
        if spec.pkg == 'rviz2' and '-d' in spec.args[:-1]:
            config = spec.args[spec.args.index('-d') + 1]
            problems += rviz_check(spec, config, publishers)
    return problems


def rviz_topics(config):
    """[(display class, topic)] of an RViz config."""
    import yaml
    data = yaml.safe_load(pathlib.Path(config).read_text())
    out = []

    def walk(displays):
        for display in displays or []:
            topic = display.get('Topic')
            if isinstance(topic, dict) and topic.get('Value'):
                out.append((display.get('Class', ''), topic['Value']))
            walk(display.get('Displays'))
    walk((data.get('Visualization Manager') or {}).get('Displays'))
    return data, out


def rviz_check(spec, config, publishers):
    where = f'{spec.launch_file}:{spec.line}'
    if not pathlib.Path(config).is_file():
        return []   # the share-path check names it
    data, topics = rviz_topics(config)
    problems = []
    frame = ((data.get('Visualization Manager') or {}).get('Global Options') or {}) \
        .get('Fixed Frame')
    if not frame:
        problems.append(f'{where}: {config}: no Global Options / Fixed Frame')
    for cls, topic in topics:
        if topic not in publishers:
            problems.append(f'{where}: {config}: display {cls} shows {topic}, which no node of '
                            'the checked files publishes')
        elif cls in RVIZ_TYPES and not any(RVIZ_TYPES[cls] in types
                                           for _, types in publishers[topic]):
            problems.append(f'{where}: {config}: {topic} is not {RVIZ_TYPES[cls]}')
    return problems


def main(argv=None):
    parser = argparse.ArgumentParser(prog='check_launch', description=__doc__.split('\n')[0])
    parser.add_argument('files', nargs='*', type=pathlib.Path,
                        help='launch files (default: every installed *.launch.xml)')
    parser.add_argument('--static', action='store_true', help='do not start any node')
    args = parser.parse_args(argv)
    files = args.files or installed_launch_files()
    if not files:
        print('check_launch: no launch files found (is the workspace built?)', file=sys.stderr)
        return 2
    problems, launches = [], []
    for path in files:
        found, launch = static_check(path)
        problems += found
        if launch is not None:
            launches.append(launch)
            for note in launch.unchecked:
                print(f'check_launch: note: {note}')
    if not args.static:
        graph = Graph()
        try:
            graphs = []
            for launch in launches:
                nodes, failed = read_file_graph(graph, launch)
                problems += failed
                graphs.append((launch, nodes))
            workspace_graph = [nodes for _, nodes in graphs]
            for launch, nodes in graphs:
                problems += graph_check(launch, nodes, workspace_graph)
        finally:
            graph.close()
    for line in problems:
        print(f'check_launch: {line}', file=sys.stderr)
    if problems:
        print(f'check_launch: {len(problems)} problem{"s" * (len(problems) != 1)} in '
              f'{len(files)} file{"s" * (len(files) != 1)}', file=sys.stderr)
        return 1
    print(f'check_launch: {len(files)} launch file{"s" * (len(files) != 1)} OK'
          f'{" (static)" if args.static else ""}')
    return 0


if __name__ == '__main__':
    sys.exit(main())

"""`inspect serve` against the real evolver, seen by a WebSocket client speaking the Foxglove
protocol (subprotocol foxglove.sdk.v1; against a test publisher, each name the protocol goes
by: foxglove.sdk.v1 and foxglove.websocket.v1): advertised channels with ros2msg schemas,
subscription, binary message frames decoded with Foxglove's own ros2msg decoder (mcap_ros2)
from the advertised schema only, and the latched best team for a client that comes late.
The server binds 127.0.0.1 (its default) on a free port; nothing leaves loopback.
"""
import json
import math
import os
import pathlib
import re
import struct
import subprocess
import sys
import threading
import time

from geometry_msgs.msg import PoseStamped
from mcap_ros2._dynamic import generate_dynamic
import pytest
from websockets.sync.client import connect
import yaml

from servobot_testing.graph import TestGraph
from servobot_testing.processes import stop_process

ROOT = pathlib.Path(__file__).resolve().parents[4]
INSTALL = ROOT / 'ros2_ws' / 'install'
INSPECT = INSTALL / 'servobot_inspect' / 'lib' / 'servobot_inspect' / 'inspect'
EVOLVE = INSTALL / 'pal_evolver' / 'lib' / 'pal_evolver' / 'evolve'
SUBPROTOCOL = 'foxglove.sdk.v1'   # the SDK's name for the Foxglove WebSocket protocol
pytestmark = pytest.mark.slow


class Lines:
    """A process whose stderr lines are collected in a thread."""

    def __init__(self, command, cwd=None):
        self.popen = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                                      text=True, cwd=cwd, env=dict(os.environ))
        self.lines = []
        threading.Thread(target=self._read, daemon=True).start()

    def _read(self):
        for line in self.popen.stderr:
            self.lines.append(line.rstrip('\n'))

    def wait_for(self, pattern, timeout=120):
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            for line in list(self.lines):
                match = re.search(pattern, line)
                if match:
                    return match
            assert self.popen.poll() is None, '\n'.join(self.lines[-20:])
            time.sleep(0.05)
        raise AssertionError(f'{pattern!r} not seen: ' + '\n'.join(self.lines[-20:]))

    def stop(self):
        return stop_process(self.popen, 60.0)


class Client:
    """The Foxglove WebSocket protocol, client side, just what the test needs."""

    def __init__(self, uri, subprotocol=SUBPROTOCOL):
        self._connection = connect(uri, subprotocols=[subprotocol], open_timeout=30)
        self.ws = self._connection.__enter__()
        assert self.ws.subprotocol == subprotocol
        self.channels = {}   # topic -> advertised channel
        self.decoders = {}
        self.subscriptions = {}
        self.messages = {}   # topic -> [(log time ns, decoded)]
        self.info = None

    def read(self, until, timeout=60):
        deadline = time.monotonic() + timeout
        while not until():
            left = deadline - time.monotonic()
            assert left > 0, f'timed out; channels {sorted(self.channels)}'
            try:
                frame = self.ws.recv(timeout=min(left, 1.0))
            except TimeoutError:
                continue
            if isinstance(frame, str):
                self._text(json.loads(frame))
            else:
                self._binary(frame)

    def _text(self, msg):
        if msg['op'] == 'serverInfo':
            self.info = msg
        elif msg['op'] == 'advertise':
            for channel in msg['channels']:
                self.channels[channel['topic']] = channel

    def _binary(self, frame):
        assert frame[0] == 0x01, f'opcode {frame[0]}'   # message data
        sub_id, log_time = struct.unpack_from('<IQ', frame, 1)
        topic = self.subscriptions[sub_id]
        channel = self.channels[topic]
        decode = self.decoders.setdefault(topic, generate_dynamic(
            channel['schemaName'], channel['schema'])[channel['schemaName'].replace('/msg/', '/')])
        self.messages.setdefault(topic, []).append((log_time, decode(frame[13:])))

    def subscribe(self, topic):
        self.read(lambda: topic in self.channels)
        sub_id = len(self.subscriptions) + 1
        self.subscriptions[sub_id] = topic
        self.ws.send(json.dumps({'op': 'subscribe', 'subscriptions': [
            {'id': sub_id, 'channelId': self.channels[topic]['id']}]}))

    def close(self):
        self._connection.__exit__(None, None, None)


def test_serve_bridges_generation_stats_and_the_latched_best_team(tmp_path):
    config = tmp_path / 'cfg.yaml'
    config.write_text(yaml.safe_dump({'population_size': 16, 'stage1': {'generations': 3},
                                      'stage2': {'generations': 10_000_000}}))  # until stopped
    server = Lines([str(INSPECT), 'serve', '--port', '0'])
    evolver = None
    try:
        match = server.wait_for(r'Foxglove WebSocket server on ws://(127\.0\.0\.1):(\d+)')
        uri = f'ws://{match.group(1)}:{match.group(2)}'
        evolver = Lines([str(EVOLVE), '--config', str(config), '--output',
                         str(tmp_path / 'run'), '--quiet'], cwd=str(tmp_path))
        client = Client(uri)
        try:
            client.read(lambda: client.info is not None)
            # the SDK advertises a channel a moment before it takes subscriptions to it (a
            # subscribe in between is "unknown channel"): wait until the bridge is done
            server.wait_for(r'serving /generation_stats ')
            client.subscribe('/generation_stats')
            channel = client.channels['/generation_stats']
            assert channel['encoding'] == 'cdr' and channel['schemaEncoding'] == 'ros2msg'
            assert channel['schemaName'] == 'servobot_msgs/msg/GenerationStats'
            assert 'float64 elite_team_fitness' in channel['schema']
            try:
                client.read(lambda: len(client.messages.get('/generation_stats', [])) >= 5, 180)
            except AssertionError as error:   # say whether the evolver died, and why
                raise AssertionError(
                    f'{error}; got {len(client.messages.get("/generation_stats", []))}; '
                    f'evolver exit {evolver.popen.poll()}: ' + '\n'.join(evolver.lines[-20:])
                    + '\nserver: ' + '\n'.join(server.lines[-30:])) from None
            stats = [m for _, m in client.messages['/generation_stats']]
            keys = [(m.stage, m.generation) for m in stats]
            assert keys == sorted(keys) and len(set(keys)) == len(keys)
            for m in stats:
                assert math.isfinite(m.elite_team_fitness)
                assert m.best_so_far_team_fitness >= m.elite_team_fitness - 1e-9
                assert m.trials > 0
        finally:
            client.close()
        # a client that connects later still gets the latched best team at once, even once
        # the evolver has stopped: the server kept it
        server.wait_for(r'serving /best_team \[servobot_msgs/msg/Team\] \(latched\)')
        assert evolver.stop() in (0, 130), '\n'.join(evolver.lines[-10:])
        late = Client(uri)
        try:
            late.subscribe('/best_team')
            late.read(lambda: late.messages.get('/best_team'), 30)
            team = late.messages['/best_team'][-1][1]
            assert team.robot_a.robot == 0 and team.robot_b.robot == 1
            assert len(team.robot_a.approach_cycle) == 9 and math.isfinite(team.fitness)
        finally:
            late.close()
    finally:
        if evolver is not None:
            evolver.stop()
        code = server.stop()
    assert code == 0, '\n'.join(server.lines[-20:])
    assert not any('Traceback' in line for line in server.lines)


@pytest.mark.parametrize('subprotocol', ['foxglove.sdk.v1', 'foxglove.websocket.v1'])
def test_each_name_of_the_protocol_connects_and_gets_messages(subprotocol):
    graph = TestGraph('serve_subprotocol_test')
    publisher = graph.node.create_publisher(PoseStamped, '/serve_test/pose', 10)
    pose = PoseStamped()
    pose.header.frame_id = 'arena'
    pose.pose.position.x = 1.25
    graph.node.create_timer(0.1, lambda: publisher.publish(pose))
    graph.spin_in_background()
    server = Lines([str(INSPECT), 'serve', '/serve_test/pose', '--port', '0'])
    try:
        match = server.wait_for(r'Foxglove WebSocket server on ws://(127\.0\.0\.1):(\d+)')
        server.wait_for(r'serving /serve_test/pose ')
        client = Client(f'ws://{match.group(1)}:{match.group(2)}', subprotocol)
        try:
            client.subscribe('/serve_test/pose')
            client.read(lambda: client.messages.get('/serve_test/pose'), 60)
            got = client.messages['/serve_test/pose'][0][1]
            assert got.header.frame_id == 'arena' and got.pose.position.x == 1.25
        finally:
            client.close()
    finally:
        code = server.stop()
        graph.close()
    assert code == 0 and not any('Traceback' in line for line in server.lines), server.lines


@pytest.mark.parametrize('args,words', [
    (['--host', 'example'], "--host 'example' is not an IP address"),
    (['--port', '70000'], 'must be a port number in 0..65535'),
    (['/a', '--all'], 'give topics or --all, not both'),
])
def test_bad_serve_arguments_exit_2(args, words):
    proc = subprocess.run([str(INSPECT), 'serve', *args], capture_output=True, text=True,
                          timeout=120)
    assert proc.returncode == 2 and words in proc.stderr, proc.stderr
    assert 'Traceback' not in proc.stderr


def test_the_default_address_is_loopback():
    from servobot_inspect import cli
    args = cli.build_parser().parse_args(['serve'])
    assert args.host == '127.0.0.1'
    sys.modules.pop('servobot_inspect.serve', None)
    from servobot_inspect.serve import check_host, is_loopback
    assert is_loopback(check_host('localhost')) and not is_loopback(check_host('0.0.0.0'))


def test_the_foxglove_layout_shows_the_arena_and_plots_real_fields():
    layout = json.loads((ROOT / 'ros2_ws' / 'src' / 'servobot_inspect' / 'foxglove' /
                         'servobot.layout.json').read_text())
    panels = layout['configById']
    (three_d,) = [c for k, c in panels.items() if k.startswith('3D!')]
    assert three_d['followTf'] == 'arena' and '/arena_markers' in three_d['topics']
    # the sim's, the virtual lab's and a camera tracker's poses (servobot_sim.ros_names)
    for prefix in ('', '/lab', '/tracker'):
        for what in ('robot_a', 'robot_b', 'box'):
            assert three_d['topics'][f'{prefix}/{what}/pose']['visible'], (prefix, what)
    msg = (INSTALL / 'servobot_msgs' / 'share' / 'servobot_msgs' / 'msg' /
           'GenerationStats.msg').read_text()
    fields = {line.split()[1] for line in msg.splitlines()
              if line.strip() and not line.startswith('#') and len(line.split()) > 1}
    paths = [p['value'] for k, c in panels.items() if k.startswith('Plot!') for p in c['paths']]
    assert '/generation_stats.elite_team_fitness' in paths
    for path in paths:
        topic, field = path.split('.', 1)
        assert topic == '/generation_stats' and field in fields, path

"""Record the evolver's and the sim node's real topics, and compare the bag with what a plain
subscriber in this process received from them.

Runs once pal_evolver.evolve_node and servobot_sim.sim_node exist; until then it is skipped.
The evolver runs its default config (stopped after a few generations with Ctrl-C); the sim node
runs the evolver's best team (team_topic:=best_team) at 4x real time.
"""
import importlib.util
import json
import signal
import time

import pytest
from rclpy.serialization import deserialize_message
from rosbags.highlevel import AnyReader
from rosbags.rosbag2 import Reader

from servobot_inspect.graph import message_class, subscription_qos
from servobot_inspect.msgyaml import to_plain
from servobot_testing.graph import TestGraph
from servobot_testing.inspect_samples import INSPECT, INSTALL, Proc, same

MISSING = [m for m in ('pal_evolver.evolve_node', 'servobot_sim.sim_node')
           if importlib.util.find_spec(m) is None]
pytestmark = [
    pytest.mark.slow,
    pytest.mark.skipif(bool(MISSING), reason=f'not built yet: {", ".join(MISSING)} (the '
                       'evolver and sim node issues); this test records their topics'),
]
EVOLVE = INSTALL / 'pal_evolver' / 'lib' / 'pal_evolver' / 'evolve'
SIM = INSTALL / 'servobot_sim' / 'lib' / 'servobot_sim' / 'sim'
# the topics the two nodes publish (their READMEs); each must reach the bag
EXPECTED = {
    '/generation_stats': 'servobot_msgs/msg/GenerationStats',
    '/best_team': 'servobot_msgs/msg/Team',
    '/arena_state': 'servobot_msgs/msg/ArenaState',
    '/robot_a/pose': 'geometry_msgs/msg/PoseStamped',
    '/box/pose': 'geometry_msgs/msg/PoseStamped',
    '/arena_markers': 'visualization_msgs/msg/MarkerArray',
}


class Witness(TestGraph):
    """Subscribes (raw) to each expected topic once it has a publisher; keeps every message."""

    def __init__(self):
        super().__init__('inspect_integration_witness')
        self.got = {topic: [] for topic in EXPECTED}
        self.subscriptions = {}

    def discover(self):
        for topic in EXPECTED:
            if topic not in self.subscriptions:
                infos = self.node.get_publishers_info_by_topic(topic)
                if infos:
                    self.subscriptions[topic] = self.node.create_subscription(
                        message_class(infos[0].topic_type), topic,
                        lambda raw, t=topic: self.got[t].append(bytes(raw)),
                        subscription_qos(infos, depth=1000), raw=True)

    def spin(self, seconds):
        """Follow the topics for `seconds` (while the publishers run)."""
        deadline = time.monotonic() + seconds
        while time.monotonic() < deadline:
            self.discover()
            self.executor.spin_once(timeout_sec=0.05)


def newest_in_bag(bag):
    """{topic: raw bytes of its newest message} in the bag's closed files, as they stand now
    (metadata.yaml names only complete files: readable while it records)."""
    if not (bag / 'metadata.yaml').exists():
        return {}
    newest = {}
    with Reader(bag) as reader:
        for connection, _, raw in reader.messages():
            newest[connection.topic] = bytes(raw)
    return newest


def is_suffix(short, long):
    return len(short) <= len(long) and same(short, long[len(long) - len(short):])


def test_bag_of_evolver_and_sim_equals_what_they_published(tmp_path):
    bag = tmp_path / 'run'
    started = []
    witness = None
    try:
        witness = Witness()
        recorder = Proc([str(INSPECT), 'record', '-o', str(bag), '--all',
                         '--exclude', '^/(rosout|parameter_events)$'])
        started.append(recorder)
        recorder.wait_for(recorder.err, 'writing', 60)
        evolver = Proc([str(EVOLVE), '--output', str(tmp_path / 'evolve'), '--quiet'],
                       cwd=str(tmp_path))
        sim = Proc([str(SIM), '--ros-args', '-p', 'team_topic:=best_team', '-p', 'rate:=4.0'],
                   cwd=str(tmp_path))
        started += [evolver, sim]
        deadline = time.monotonic() + 180
        while time.monotonic() < deadline:
            witness.spin(0.5)
            if all(len(witness.got[t]) >= 3 for t in ('/generation_stats', '/arena_state')):
                break
            assert evolver.popen.poll() is None, f'evolve exited: {evolver.err[-5:]}'
            assert sim.popen.poll() is None, f'sim exited: {sim.err[-5:]}'
        witness.spin(3.0)
        for proc in (evolver, sim):
            proc.popen.send_signal(signal.SIGINT)
            proc.finish(60)
        # what was in flight arrives at both: until the bag (as flushed) and this subscriber
        # hold the same newest message on every topic
        witness.spin_until(lambda: (lambda newest: all(
            witness.got[t] and newest.get(t) == witness.got[t][-1] for t in EXPECTED))(
            newest_in_bag(bag)), 60.0, "the bag and the subscriber to end on the publishers' "
            'last message of every topic')
        recorder.popen.send_signal(signal.SIGINT)
        assert recorder.finish(120) == 0, recorder.err
    finally:
        for proc in started:
            proc.stop()
        if witness is not None:
            witness.close()

    in_bag = {}
    with AnyReader([bag]) as reader:  # embedded definitions only
        types = {c.topic: c.msgtype for c in reader.connections}
        for connection, _, raw in reader.messages():
            in_bag.setdefault(connection.topic, []).append(
                to_plain(reader.deserialize(raw, connection.msgtype)))
    for topic, msgtype in EXPECTED.items():
        assert types.get(topic) == msgtype, f'{topic} not recorded as {msgtype}: {types}'
        cls = message_class(msgtype)
        seen = [json.loads(json.dumps(to_plain(deserialize_message(r, cls))))
                for r in witness.got[topic]]
        recorded = json.loads(json.dumps(in_bag.get(topic, [])))
        assert recorded and seen, f'{topic}: {len(recorded)} in the bag, {len(seen)} seen'
        # both subscribed mid-stream at slightly different moments and stopped after the
        # publishers did: one sequence is the end of the other
        print(f'{topic}: {len(recorded)} in the bag, {len(seen)} seen by the subscriber')
        assert is_suffix(recorded, seen) or is_suffix(seen, recorded), (
            f'{topic}: bag ({len(recorded)}) and subscriber ({len(seen)}) disagree')
    generations = [(m['stage'], m['generation']) for m in in_bag['/generation_stats']]
    assert generations == sorted(generations) and len(set(generations)) == len(generations)

"""Every servobot_msgs type crosses between two OS processes over real DDS, field for field."""
import os
import subprocess

import pytest
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy

from servobot_testing.graph import TestGraph
from servobot_testing.interface_values import SERVED, differences, fill, message_classes
from servobot_testing.processes import helper_command, helper_env

SEED = 7


def test_isolated_environment():
    assert os.environ.get('ROS_AUTOMATIC_DISCOVERY_RANGE') == 'LOCALHOST'
    assert 0 <= int(os.environ['ROS_DOMAIN_ID']) <= 101


def test_fill_sets_every_field_to_a_non_default_value():
    for name, cls in message_classes():
        assert differences(cls(), fill(cls, SEED)), name


@pytest.fixture
def peer():
    proc = subprocess.Popen(helper_command('interface_peer', 60), env=helper_env(),
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    assert proc.stdout.readline().strip() == 'ready'
    yield proc
    if proc.poll() is None:
        proc.kill()
    proc.wait()


def test_every_type_round_trips_across_processes(peer):
    from servobot_msgs.srv import RunTrial
    qos = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE,
                     durability=DurabilityPolicy.TRANSIENT_LOCAL)
    graph = TestGraph('interface_roundtrip')
    try:
        publishers = []
        for name, cls in message_classes():
            if name in SERVED:
                continue
            publisher = graph.node.create_publisher(cls, f'roundtrip/{name}', qos)
            publisher.publish(fill(cls, SEED))
            publishers.append(publisher)
        client = graph.node.create_client(RunTrial, 'roundtrip/run_trial')
        response = graph.call(client, fill(RunTrial.Request, SEED), 30.0,
                              "the peer process's RunTrial service")
        assert differences(fill(RunTrial.Response, SEED), response) == []
        graph.spin_until(lambda: peer.poll() is not None, 30.0,
                         'the peer process to check every type and exit')
        out = peer.stdout.read()
        assert peer.wait(timeout=10) == 0, out
        for name, _ in message_classes():
            if name != 'RunTrial_Response':
                assert f'{name}: ok' in out, out
    finally:
        graph.close()

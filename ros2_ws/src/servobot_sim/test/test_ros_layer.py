"""The shared node main: a Ctrl-C that lands while a node starts ends it quietly."""
import os

import pytest
import rclpy
from rclpy.node import Node

from servobot_sim import ros_layer


# rclpy's Executor.__del__ trips over the half-built executor (an AttributeError it ignores)
@pytest.mark.filterwarnings('ignore::pytest.PytestUnraisableExceptionWarning')
def test_a_ctrl_c_between_the_node_and_its_executor_exits_quietly(capfd):
    """rclpy's signal handler shuts the context down; the executor then cannot be built.
    Seen on a loaded machine: a test stopped a sim that was still starting, and it printed a
    traceback and exited 1."""
    os.environ.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')
    cleaned = []

    def make_node():
        node = Node('starting')
        rclpy.try_shutdown()          # what the handler of a SIGINT does now
        return node
    for threads in (1, 2):
        code = ros_layer.run_node('test', make_node, ['test'], threads=threads,
                                  cleanup=cleaned.append)
        assert code == ros_layer.EXIT_OK
    assert len(cleaned) == 2
    assert 'Traceback' not in capfd.readouterr().err

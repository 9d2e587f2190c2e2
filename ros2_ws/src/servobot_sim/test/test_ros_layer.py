"""The shared node main: a Ctrl-C that lands while a node starts ends it quietly; a
multi-threaded node shuts down without an exception left unretrieved."""
import gc
import os
import threading

import pytest
import rclpy
from rclpy.callback_groups import MutuallyExclusiveCallbackGroup
from rclpy.node import Node

from servobot_sim import ros_layer
from servobot_testing.graph import TestGraph
from servobot_testing.waiting import wait_until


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


@pytest.mark.filterwarnings('ignore:MultiThreadedExecutor is used with a single thread')
def test_a_multi_threaded_executor_shuts_down_with_nothing_left_unretrieved(capfd):
    """A callback queued behind a running one when the executor shuts down (seen in deploy
    after a trial: "The following exception was never retrieved: cannot use Destroyable
    because destruction was requested")."""
    graph = TestGraph('shutdown_test')
    running, release = threading.Event(), threading.Event()

    def blocking():
        running.set()
        release.wait(60.0)
    graph.node.create_timer(0.01, blocking, callback_group=MutuallyExclusiveCallbackGroup())
    graph.node.create_timer(0.01, lambda: None, callback_group=MutuallyExclusiveCallbackGroup())
    executor = ros_layer.MultiThreadedExecutor(num_threads=1, context=graph.context)
    executor.add_node(graph.node)
    pool = executor._executor   # rclpy's thread pool: one thread, busy with `blocking`

    def queued():
        executor.spin_once(timeout_sec=0.02)
        return running.is_set() and pool._work_queue.qsize() > 0
    wait_until(queued, 30.0, 'a callback queued behind the running one')

    def releaser():   # the running callback ends once the shutdown has begun
        wait_until(lambda: pool._shutdown or executor._guard is None, 60.0, 'the shutdown')
        release.set()
    thread = threading.Thread(target=releaser)
    thread.start()
    executor.shutdown()
    thread.join()
    executor = pool = None   # its tasks go with it
    graph.close()
    gc.collect()
    err = capfd.readouterr().err
    assert 'never retrieved' not in err and 'never awaited' not in err, err

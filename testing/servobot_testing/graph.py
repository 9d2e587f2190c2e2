"""The test's side of a ROS graph: a node on an rclpy.Context of its own, one executor, and
ONE way to wait on it.

    graph = TestGraph('my_test')
    graph.node.create_subscription(...)
    graph.spin_until(lambda: messages, 10.0, 'a message on /topic')
    graph.close()

spin_until spins the executor until predicate() is true and returns its value, or fails with
a message that names what was awaited; a test never spins for a fixed time and then asserts.
After spin_in_background() the executor spins in a thread of its own (a timer of the test's
keeps publishing while the test waits) and spin_until only waits.

Also latched(), the QoS of a last-value topic, and destroyed_when_construction_fails(), for the
rule that a node whose constructor fails destroys what it half built.
"""
import threading
import time

import pytest
import rclpy
from rclpy.executors import SingleThreadedExecutor
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy

from .waiting import wait_until

SPIN = 0.02   # s: longest spin_once between two looks at the predicate


def latched(depth=1):
    """Reliable, transient-local: the QoS of a last-value topic (a team, a bumper state)."""
    return QoSProfile(depth=depth, reliability=ReliabilityPolicy.RELIABLE,
                      durability=DurabilityPolicy.TRANSIENT_LOCAL)


def destroyed_when_construction_fails(node_class, expected, *args, match=None, **kwargs):
    """Build node_class(*args, context=<a context of its own>, **kwargs), which must raise
    `expected` (matching `match`, as pytest.raises does); return how many times the half-built
    node called its destroy_node (a node that fails in its constructor destroys itself, once)."""
    calls = []

    class Recording(node_class):
        def destroy_node(self):
            calls.append(True)
            return super().destroy_node()
    context = rclpy.Context()
    rclpy.init(context=context)
    try:
        with pytest.raises(expected, match=match):
            Recording(*args, context=context, **kwargs)
    finally:
        rclpy.try_shutdown(context=context)
    return len(calls)


class TestGraph:
    """A node `name` (in `namespace`) on its own context, spun by a SingleThreadedExecutor."""

    __test__ = False   # not a test class, whatever pytest thinks of its name

    def __init__(self, name, namespace=None):
        self.context = rclpy.Context()
        rclpy.init(context=self.context)
        self.node = rclpy.create_node(name, namespace=namespace, context=self.context)
        self.executor = SingleThreadedExecutor(context=self.context)
        self.executor.add_node(self.node)
        self.thread = None

    def spin_in_background(self):
        """Spin the executor in a thread of its own from now on (create the node's entities
        first); spin_until then only waits."""
        self.thread = threading.Thread(target=self._spin, name=f'{self.node.get_name()}_spin',
                                       daemon=True)
        self.thread.start()

    def _spin(self):
        while self.context.ok():
            try:
                self.executor.spin_once(timeout_sec=0.05)
            except Exception:   # the context shut down under it
                if not self.context.ok():
                    return
                raise

    def spin_until(self, predicate, timeout, what):
        """Spin until predicate() is true; return its value. At the deadline: AssertionError
        'timed out after T s waiting for <what>'."""
        if self.thread is not None:
            return wait_until(predicate, timeout, what)
        deadline = time.monotonic() + timeout
        while True:
            value = predicate()
            if value:
                return value
            remaining = deadline - time.monotonic()
            if remaining <= 0:
                break
            self.executor.spin_once(timeout_sec=min(SPIN, remaining))
        value = predicate()
        if value:
            return value
        raise AssertionError(f'timed out after {timeout:g} s waiting for {what}')

    def spin_for(self, seconds, every=None, action=None):
        """Spin for `seconds`, calling action() every `every` s: for a test that must keep
        doing something for a while (streaming a command), never to wait for a state."""
        end = time.monotonic() + seconds
        next_at = time.monotonic()
        while time.monotonic() < end:
            if action is not None and time.monotonic() >= next_at:
                action()
                next_at = time.monotonic() + every
            if self.thread is None:
                self.executor.spin_once(timeout_sec=0.01)
            else:
                time.sleep(0.01)

    def call(self, client, request, timeout, what=None):
        """Call a service (waiting for it first); its response."""
        what = what or client.srv_name
        self.spin_until(client.service_is_ready, timeout, f'service {what}')
        future = client.call_async(request)
        self.spin_until(future.done, timeout, f'the response of {what}')
        return future.result()

    def close(self):
        if self.thread is not None:
            rclpy.try_shutdown(context=self.context)
            self.thread.join(5.0)
        self.executor.shutdown()
        self.node.destroy_node()
        rclpy.try_shutdown(context=self.context)

"""Waiting in tests: for a state, with a deadline, never for a fixed time.

wait_until(predicate, timeout, what) polls `predicate` until it is true and returns its value;
at the deadline it fails with a message that names what was awaited. A test that spins an
rclpy executor uses graph.TestGraph.spin_until instead (the same contract, spinning between
looks); this one is for states that others (a thread, another process, a file) bring about.
"""
import time

POLL = 0.01   # s between looks: short against the 25 ms pulse that most waits here count in


def wait_until(predicate, timeout, what, poll=POLL):
    """Return predicate()'s first true value within `timeout` s; else AssertionError naming
    `what` (and the last value, when it says more than False)."""
    deadline = time.monotonic() + timeout
    while True:
        value = predicate()
        if value:
            return value
        if time.monotonic() >= deadline:
            break
        time.sleep(min(poll, max(0.0, deadline - time.monotonic())))
    value = predicate()   # once more: the deadline may have come while this thread waited
    if value:
        return value
    raise AssertionError(f'timed out after {timeout:g} s waiting for {what}')

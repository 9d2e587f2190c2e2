"""The far side of the interface round trip: run as its own OS process by tests/test_interfaces.py
(python -m servobot_testing.interface_peer SECONDS, with processes.helper_env()).

Subscribes to one topic per servobot_msgs message type and serves RunTrial; compares what
arrives, field by field, with the values both sides derive from the same seed. Prints one line
per type and exits 0 once every type matched, 1 on a mismatch, 3 on timeout.
"""
import sys
import time

import rclpy
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy

from servobot_testing.interface_values import SERVED, differences, fill, message_classes

SEED = 7
QOS = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE,
                 durability=DurabilityPolicy.TRANSIENT_LOCAL)


def main():
    from servobot_msgs.srv import RunTrial
    rclpy.init()
    node = rclpy.create_node('interface_peer')
    pending = {name for name, _ in message_classes()}
    failed = []

    def check(name, expected, received):
        diff = differences(expected, received)
        print(f'{name}: {"ok" if not diff else "MISMATCH " + "; ".join(diff[:5])}', flush=True)
        (failed if diff else []).append(name)
        pending.discard(name)

    subs = []
    for name, cls in message_classes():
        if name in SERVED:
            continue
        subs.append(node.create_subscription(
            cls, f'roundtrip/{name}',
            lambda msg, name=name, cls=cls: check(name, fill(cls, SEED), msg), QOS))

    def serve(request, response):
        check('RunTrial_Request', fill(RunTrial.Request, SEED), request)
        pending.discard('RunTrial_Response')  # checked by the caller
        return fill(RunTrial.Response, SEED)

    node.create_service(RunTrial, 'roundtrip/run_trial', serve)
    print('ready', flush=True)
    deadline = time.monotonic() + float(sys.argv[1] if len(sys.argv) > 1 else 60)
    while pending and time.monotonic() < deadline:
        rclpy.spin_once(node, timeout_sec=0.1)
    # stay a moment so the caller receives the service response
    end = time.monotonic() + 1.0
    while time.monotonic() < end:
        rclpy.spin_once(node, timeout_sec=0.05)
    node.destroy_node()
    rclpy.try_shutdown()
    if pending:
        print(f'timeout waiting for: {sorted(pending)}', flush=True)
        return 3
    return 1 if failed else 0


if __name__ == '__main__':
    sys.exit(main())

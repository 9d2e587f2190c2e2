"""Test publisher process: publishes inspect_samples' messages and logs each one on stdout.

    python -m servobot_testing.inspect_publisher [--ticks N] [--period S] [--wait-subscribers]
        [--kinds a,b] [--linger S]       (with processes.helper_env(): testing/ on PYTHONPATH)

Each publication prints `PUB <kind> <index> <CLOCK_MONOTONIC seconds>` after publish()
returned; `READY` once the publishers exist (and, with --wait-subscribers, are matched);
`DONE` after the last tick.
"""
import argparse
import time

import rclpy
from rclpy.executors import ExternalShutdownException
from rclpy.node import Node

from servobot_testing.inspect_samples import KINDS, make


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument('--ticks', type=int, default=0, help='0: until killed')
    parser.add_argument('--period', type=float, default=0.05)
    parser.add_argument('--wait-subscribers', action='store_true')
    parser.add_argument('--kinds', default=','.join(KINDS))
    parser.add_argument('--linger', type=float, default=1.0)
    args = parser.parse_args()
    kinds = args.kinds.split(',')
    rclpy.init()
    node = Node('inspect_test_publisher')
    try:
        publishers = {k: node.create_publisher(KINDS[k][2], KINDS[k][0], KINDS[k][3])
                      for k in kinds}
        if args.wait_subscribers:
            while not all(p.get_subscription_count() for p in publishers.values()):
                rclpy.spin_once(node, timeout_sec=0.05)
            time.sleep(0.3)  # let every subscriber's other endpoints settle as well
        print('READY', flush=True)
        counters = {k: 0 for k in kinds}
        start = time.monotonic()
        tick = 0
        while args.ticks == 0 or tick < args.ticks:
            for kind in kinds:
                if tick % KINDS[kind][4] == 0:
                    i = counters[kind]
                    publishers[kind].publish(make(kind, i))
                    print(f'PUB {kind} {i} {time.monotonic():.6f}', flush=True)
                    counters[kind] += 1
            tick += 1
            time.sleep(max(0.0, start + tick * args.period - time.monotonic()))
        print('DONE', flush=True)
        deadline = time.monotonic() + args.linger
        while time.monotonic() < deadline:
            rclpy.spin_once(node, timeout_sec=0.05)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    except Exception:
        if rclpy.ok():
            raise  # a publish after Ctrl-C shut the context down is the normal way out
    finally:
        node.destroy_node()
        rclpy.try_shutdown()


if __name__ == '__main__':
    main()

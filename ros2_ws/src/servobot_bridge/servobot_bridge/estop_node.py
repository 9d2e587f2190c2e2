"""estop: press or release every robot's e-stop from the command line, or print each bridge's
e-stop and command state. A thin rclpy layer over estop.py.

    ros2 run servobot_bridge estop on        ./run servobot_bridge estop on
    ros2 run servobot_bridge estop off       ./run servobot_bridge estop off
    ros2 run servobot_bridge estop status    ./run servobot_bridge estop status
"""
import os
import sys
import time

from diagnostic_msgs.msg import DiagnosticArray
from rclpy.duration import Duration
from std_msgs.msg import Bool

from servobot_sim import ros_layer, ros_names

from . import estop


def _bridges_on_graph(node):
    return sum(1 for name, _ in node.get_node_names_and_namespaces()
               if name == estop.BRIDGE_NODE)


def press(node, executor, args):
    """Publish the e-stop (on/off; a new subscriber gets it too) or only listen (status) until
    every bridge confirmed or the timeout; the exit status."""
    tally = estop.Tally(args.action)
    node.create_subscription(DiagnosticArray, ros_names.DIAGNOSTICS_TOPIC,
                             tally.on_diagnostics, 50)
    publisher = None
    if tally.wanted is not None:
        publisher = node.create_publisher(Bool, ros_names.ESTOP_TOPIC, ros_layer.COMMANDS)
    heard = 0   # subscribers the e-stop was published to
    start = time.monotonic()
    deadline, first = start + args.timeout, None

    def expected():
        if args.bridges:
            return args.bridges
        settled = first is not None and time.monotonic() - first >= estop.SETTLE
        return _bridges_on_graph(node) if settled else len(tally.states) + 1

    while time.monotonic() < deadline:
        if publisher is not None and publisher.get_subscription_count() > heard:
            heard = publisher.get_subscription_count()
            publisher.publish(Bool(data=tally.wanted))
        if first is None and tally.states:
            first = time.monotonic()
        if tally.done(expected()):
            break
        executor.spin_once(timeout_sec=0.1)
    if publisher is not None:
        publisher.wait_for_all_acked(Duration(seconds=1.0))
    for line in tally.lines():
        print(line, flush=True)
    bridges = args.bridges or _bridges_on_graph(node)
    if not tally.done(bridges):
        print(f'estop {args.action}: ' + tally.failure(
            args.action, args.timeout, bridges, os.environ.get('ROS_DOMAIN_ID')),
            file=sys.stderr)
        return estop.EXIT_UNHEARD
    return estop.EXIT_OK


def main(args=None):
    argv, own = ros_layer.ros_argv(args)
    options = estop.build_parser().parse_args(own)
    return ros_layer.run_client('estop', lambda node, executor: press(node, executor, options),
                                argv)


if __name__ == '__main__':
    sys.exit(main())

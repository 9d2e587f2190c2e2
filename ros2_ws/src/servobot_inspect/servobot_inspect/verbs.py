"""The `list` and `echo` verbs: thin rclpy loops over graph.py and msgyaml.py."""
import sys
import time

from rclpy.executors import ExternalShutdownException

from servobot_inspect.graph import (
    message_class,
    resolve_topic,
    ros_session,
    spin_until,
    subscription_qos,
    wait_for_publishers,
)
from servobot_inspect.msgyaml import to_yaml


def run_list(args, ros_args):
    with ros_session('list', ros_args) as (node, executor):
        try:
            deadline = time.monotonic() + args.wait
            spin_until(executor, lambda: time.monotonic() >= deadline, None)
            own = node.get_fully_qualified_name()
            for name, types in sorted(node.get_topic_names_and_types()):
                line = f'{name} [{", ".join(types)}]'
                if args.verbose:
                    pubs = [i for i in node.get_publishers_info_by_topic(name)
                            if f'{i.node_namespace.rstrip("/")}/{i.node_name}' != own]
                    subs = node.get_subscriptions_info_by_topic(name)
                    line += (f'  {len(pubs)} publisher{"s" * (len(pubs) != 1)}, '
                             f'{len(subs)} subscriber{"s" * (len(subs) != 1)}')
                print(line, flush=True)
        except (KeyboardInterrupt, ExternalShutdownException):
            pass
    return 0


def run_echo(args, ros_args):
    limit = 1 if args.once else args.count
    with ros_session('echo', ros_args) as (node, executor):
        topic = resolve_topic(node, args.topic)
        try:
            msgtype, publishers = wait_for_publishers(node, executor, topic,
                                                      args.timeout or None)
            printed = [0]

            def show(msg):
                if limit is not None and printed[0] >= limit:
                    return
                sys.stdout.write(to_yaml(msg) + '---\n')
                sys.stdout.flush()
                printed[0] += 1

            node.create_subscription(message_class(msgtype), topic, show,
                                     subscription_qos(publishers))
            spin_until(executor, lambda: limit is not None and printed[0] >= limit, None)
        except (KeyboardInterrupt, ExternalShutdownException):
            pass
    return 0

"""The `call`, `pub` and `send_goal` verbs: `ros2 service call`, `ros2 topic pub` and `ros2
action send_goal` without ros2cli. Thin rclpy loops over graph.py and msgyaml.py."""
import sys
import time

from rclpy.action import ActionClient
from rclpy.duration import Duration
from rclpy.executors import ExternalShutdownException
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

from servobot_inspect.errors import InspectError
from servobot_inspect.graph import message_class, resolve_topic, ros_session, spin_until
from servobot_inspect.msgyaml import from_yaml, to_plain, to_yaml

# a goal's feedback can come in a burst (a server faster than real time): keep all of it
FEEDBACK_DEPTH = 1000
GOAL_STATUS = {0: 'UNKNOWN', 1: 'ACCEPTED', 2: 'EXECUTING', 3: 'CANCELING', 4: 'SUCCEEDED',
               5: 'CANCELED', 6: 'ABORTED'}
STATUS_SUCCEEDED = 4


def _out(text=''):
    sys.stdout.write(text + '\n')
    sys.stdout.flush()


def _filled(cls, values):
    try:
        return from_yaml(cls(), values)
    except ValueError as err:
        raise InspectError(str(err)) from None


def _timeout(seconds):
    return seconds or None   # 0: wait forever


def _wait_for_server(executor, ready, name, timeout, what):
    if not spin_until(executor, ready, _timeout(timeout)):
        raise InspectError(f'no {what} server on {name} after {timeout:g} s (is it running, '
                           'in this ROS_DOMAIN_ID?)')


def run_call(args, ros_args):
    srv = message_class(args.type, 'srv')
    request = _filled(srv.Request, args.values)
    with ros_session('call', ros_args) as (node, executor):
        name = resolve_topic(node, args.service, 'service')
        client = node.create_client(srv, name)
        try:
            _out('waiting for service to become available...')
            _wait_for_server(executor, client.service_is_ready, name, args.timeout, 'service')
            _out(f'requester: making request:\n{to_yaml(request)}')
            future = client.call_async(request)
            if not spin_until(executor, future.done, _timeout(args.timeout)):
                raise InspectError(f'{name} did not answer within {args.timeout:g} s')
            _out(f'response:\n{to_yaml(future.result())}')
        except (KeyboardInterrupt, ExternalShutdownException):
            return 130
    return 0


def _pub_qos(args):
    return QoSProfile(
        history=HistoryPolicy.KEEP_LAST, depth=args.qos_depth,
        reliability=(ReliabilityPolicy.BEST_EFFORT if args.qos_reliability == 'best_effort'
                     else ReliabilityPolicy.RELIABLE),
        durability=(DurabilityPolicy.TRANSIENT_LOCAL if args.qos_durability == 'transient_local'
                    else DurabilityPolicy.VOLATILE))


def run_pub(args, ros_args):
    msg_class = message_class(args.type, 'msg')
    msg = _filled(msg_class, args.values)
    times = 1 if args.once else args.times
    # as ros2 topic pub: a bounded run first waits for a subscriber, so it is not lost
    wait = args.wait_matching_subscriptions
    if wait is None:
        wait = 1 if times else 0
    qos = _pub_qos(args)
    with ros_session('pub', ros_args) as (node, executor):
        topic = resolve_topic(node, args.topic)
        publisher = node.create_publisher(msg_class, topic, qos)
        try:
            if wait and not spin_until(executor, lambda: publisher.get_subscription_count() >=
                                       wait, _timeout(args.timeout)):
                raise InspectError(
                    f'{publisher.get_subscription_count()} matching subscription(s) on {topic} '
                    f'after {args.timeout:g} s, waiting for {wait} (is the subscriber running, '
                    'in this ROS_DOMAIN_ID, with a compatible QoS?)')
            _out('publisher: beginning loop')
            flow = to_plain(msg)
            count, period = 0, 1.0 / args.rate
            due = time.monotonic()
            while times is None or count < times:
                if count:
                    due += period
                    spin_until(executor, lambda due=due: time.monotonic() >= due, None)
                publisher.publish(msg)
                count += 1
                _out(f'publishing #{count}: {args.type} {flow}')
            if qos.reliability == ReliabilityPolicy.RELIABLE and not publisher.wait_for_all_acked(
                    _duration(args.timeout)):
                raise InspectError(f'not every subscriber of {topic} acknowledged the message '
                                   f'within {args.timeout:g} s')
        except (KeyboardInterrupt, ExternalShutdownException):
            return 130
    return 0


def _duration(seconds):
    return Duration(seconds=seconds) if seconds else Duration(seconds=-1)


def run_send_goal(args, ros_args):
    action_class = message_class(args.type, 'action')
    goal = _filled(action_class.Goal, args.values)
    # own signals: Ctrl-C cancels the goal while the context is still up
    with ros_session('send_goal', ros_args, own_signals=True) as (node, executor):
        name = resolve_topic(node, args.action, 'action')
        client = ActionClient(node, action_class, name,
                              feedback_sub_qos_profile=QoSProfile(depth=FEEDBACK_DEPTH))
        handle = None
        try:
            _out('Waiting for an action server to become available...')
            _wait_for_server(executor, client.server_is_ready, name, args.timeout, 'action')
            _out(f'Sending goal:\n{to_yaml(goal)}')

            def feedback(message):
                _out(f'Feedback:\n{to_yaml(message.feedback)}')
            sent = client.send_goal_async(goal, feedback_callback=feedback if args.feedback
                                          else None)
            if not spin_until(executor, sent.done, _timeout(args.timeout)):
                raise InspectError(f'{name} did not answer the goal within {args.timeout:g} s')
            handle = sent.result()
            if not handle.accepted:
                _out('Goal was rejected.')
                return 1
            _out(f'Goal accepted with ID: {bytes(handle.goal_id.uuid).hex()}\n')
            result = handle.get_result_async()
            spin_until(executor, result.done, None)
        except KeyboardInterrupt:
            if handle is None or not handle.accepted:
                return 130
            _out('Canceling goal...')
            cancel = handle.cancel_goal_async()
            spin_until(executor, cancel.done, 10.0)
            result = handle.get_result_async()
            if not spin_until(executor, result.done, 10.0):
                return 130
        finally:
            client.destroy()
        wrapped = result.result()
        _out(f'Result:\n{to_yaml(wrapped.result)}')
        status = GOAL_STATUS.get(wrapped.status, str(wrapped.status))
        _out(f'Goal finished with status: {status}')
    return 0 if wrapped.status == STATUS_SUCCEEDED else 1

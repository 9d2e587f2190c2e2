"""`inspect`: list, echo, record, play and serve topics, call services, publish and send action
goals on a machine without ros2cli or rosbag2.

    inspect list                          topics and their types
    inspect echo /generation_stats        each message as YAML, like `ros2 topic echo`
    inspect record -o run1 --all          a rosbag2 bag (MCAP) that survives Ctrl-C and kill -9
    inspect play run1                     the bag published back with its original timing
    inspect serve                         a Foxglove WebSocket server on 127.0.0.1:8765
    inspect call /robot_a/stop std_srvs/srv/Trigger           like `ros2 service call`
    inspect pub -1 /estop std_msgs/msg/Bool "{data: true}"    like `ros2 topic pub`
    inspect send_goal /run_team servobot_msgs/action/RunTeam "{...}" --feedback

Bad input prints one line on stderr and exits with code 2.
"""
import argparse
import math
import os
import sys

from servobot_inspect.errors import InspectError

EXIT_USAGE = 2


class _Parser(argparse.ArgumentParser):
    """argparse, but a usage error is one line on stderr (exit 2), not usage plus error."""

    def error(self, message):
        self.exit(EXIT_USAGE, f'{self.prog}: error: {message} (see --help)\n')


def _number(text, low, low_inclusive, what):
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f'{what}, got {text!r}') from None
    ok = math.isfinite(value) and (value >= low if low_inclusive else value > low)
    if not ok:
        raise argparse.ArgumentTypeError(f'{what}, got {text!r}')
    return value


def positive(text):
    return _number(text, 0.0, False, 'must be a number > 0')


def non_negative(text):
    return _number(text, 0.0, True, 'must be a number >= 0')


def positive_int(text):
    try:
        value = int(text)
    except ValueError:
        value = 0
    if value < 1:
        raise argparse.ArgumentTypeError(f'must be an integer >= 1, got {text!r}')
    return value


def non_negative_int(text):
    try:
        value = int(text)
    except ValueError:
        value = -1
    if value < 0:
        raise argparse.ArgumentTypeError(f'must be an integer >= 0, got {text!r}')
    return value


def port_number(text):
    try:
        value = int(text)
    except ValueError:
        value = -1
    if not 0 <= value <= 65535:
        raise argparse.ArgumentTypeError(f'must be a port number in 0..65535, got {text!r}')
    return value


def flush_interval(text):
    value = _number(text, 0.0, False, 'must be a number of seconds in (0, 10]')
    if value > 10:
        raise argparse.ArgumentTypeError(f'must be a number of seconds in (0, 10], got {text!r}')
    return value


def build_parser():
    parser = _Parser(
        prog='inspect',
        description='List, echo, record (rosbag2 MCAP), play and serve ROS 2 topics; call '
                    'services, publish, send action goals: without ros2cli.',
        epilog='Each verb has its own --help. Bad input: one line on stderr, exit code 2.')
    verbs = parser.add_subparsers(dest='verb', required=True, metavar='VERB',
                                  parser_class=_Parser)

    p = verbs.add_parser('list', help='topics and their types',
                         description='Print each topic of the graph with its type(s).')
    p.add_argument('--wait', type=non_negative, default=3.0, metavar='SECONDS',
                   help='discovery time before listing; Fast DDS on loopback can take up to '
                        'about 3 s to see a participant (default: %(default)s)')
    p.add_argument('-v', '--verbose', action='store_true',
                   help='also print the number of publishers and subscribers')

    p = verbs.add_parser(
        'echo', help='print each message of a topic as YAML',
        description='Print each message of TOPIC as YAML, separated by ---, like '
                    '`ros2 topic echo`. The type comes from the graph; the QoS matches the '
                    'publishers (transient-local ones deliver their latched last value).')
    p.add_argument('topic', metavar='TOPIC')
    p.add_argument('--once', action='store_true', help='print one message, then exit')
    p.add_argument('--count', type=positive_int, metavar='N',
                   help='print N messages, then exit')
    p.add_argument('--timeout', type=non_negative, default=10.0, metavar='SECONDS',
                   help='how long to wait for a publisher of TOPIC; 0 waits forever '
                        '(default: %(default)s)')

    p = verbs.add_parser(
        'record', help='record topics to a rosbag2 bag (MCAP)',
        description='Record topics into a new rosbag2 bag directory in MCAP storage, with '
                    'the complete message definitions embedded. The bag is readable at every '
                    'instant: Ctrl-C closes it cleanly, and kill -9 loses at most the last '
                    'flush interval.')
    p.add_argument('topics', nargs='*', metavar='TOPIC',
                   help='topics to record (each is subscribed once it has a publisher)')
    p.add_argument('-o', '--output', required=True, metavar='DIR',
                   help='bag directory to create (must not exist)')
    p.add_argument('-a', '--all', action='store_true',
                   help='record every topic, including ones that appear later')
    p.add_argument('--exclude', metavar='REGEX',
                   help='with --all: skip topics whose name matches REGEX')
    p.add_argument('--include-hidden', action='store_true',
                   help='with --all: also record hidden topics (a name part starting with _)')
    p.add_argument('--flush', type=flush_interval, default=0.5, metavar='SECONDS',
                   help='write received messages to disk this often; a kill -9 loses at most '
                        'this much (default: %(default)s)')
    p.add_argument('--segment', type=non_negative, default=300.0, metavar='SECONDS',
                   help='merge the flushed files into one MCAP file per this many seconds; 0: '
                        'one file for the whole recording (default: %(default)s)')
    p.add_argument('--duration', type=positive, metavar='SECONDS',
                   help='stop after this many seconds (default: until Ctrl-C)')

    p = verbs.add_parser(
        'play', help='publish a bag back with its original timing',
        description='Publish the messages of a rosbag2 bag (directory, or one .mcap file) '
                    'with their recorded timing and QoS. Types must be installed.')
    p.add_argument('bag', metavar='BAG')
    p.add_argument('--rate', type=positive, default=1.0, metavar='FACTOR',
                   help='speed factor: 2 plays twice as fast (default: %(default)s)')
    p.add_argument('--delay', type=non_negative, default=1.0, metavar='SECONDS',
                   help='wait after creating the publishers, for subscribers to match '
                        '(default: %(default)s)')
    p.add_argument('--wait-for', nargs='+', default=[], metavar='TOPIC',
                   help='before the first message, wait until each of these (output) topics '
                        'has a subscriber (e.g. the team topic of the sim node); --delay follows')
    p.add_argument('--topics', nargs='+', metavar='TOPIC', help='play only these topics')
    p.add_argument('--remap', action='append', default=[], metavar='FROM:=TO',
                   help='publish topic FROM as TO (repeatable)')

    p = verbs.add_parser(
        'serve', help='a Foxglove WebSocket server for the live graph',
        description="Serve the live topics of this machine's ROS graph to the Foxglove app "
                    '(open connection: Foxglove WebSocket, ws://127.0.0.1:8765): each topic '
                    'with its ros2msg schema, its CDR messages, and the last values of '
                    'latched topics for clients that connect later. Binds 127.0.0.1 unless '
                    '--host names another address.')
    p.add_argument('topics', nargs='*', metavar='TOPIC',
                   help='topics to serve (default: every topic, as with --all)')
    p.add_argument('-a', '--all', action='store_true',
                   help='serve every topic, including ones that appear later (the default)')
    p.add_argument('--exclude', metavar='REGEX', help='skip topics whose name matches REGEX')
    p.add_argument('--include-hidden', action='store_true',
                   help='also serve hidden topics (a name part starting with _)')
    p.add_argument('--host', default='127.0.0.1', metavar='ADDRESS',
                   help='address to bind (default: %(default)s, this machine only); another '
                        'address, e.g. 0.0.0.0, exposes every served topic to the network')
    p.add_argument('--port', type=port_number, default=8765,
                   help='TCP port (default: %(default)s; 0 picks a free one)')

    p = verbs.add_parser(
        'call', help='call a service once and print the response',
        description='Call SERVICE (type TYPE, e.g. std_srvs/srv/Trigger) once with the request '
                    'VALUES (YAML, e.g. "{start_time: {sec: 5}}"; default: the request\'s '
                    'defaults) and print the response as YAML, like `ros2 service call`.')
    p.add_argument('service', metavar='SERVICE')
    p.add_argument('type', metavar='TYPE')
    p.add_argument('values', nargs='?', default='', metavar='VALUES')
    p.add_argument('--timeout', type=non_negative, default=10.0, metavar='SECONDS',
                   help='how long to wait for the server, and then for its answer; 0 waits '
                        'forever (default: %(default)s)')

    p = verbs.add_parser(
        'pub', help='publish a message to a topic',
        description='Publish the message VALUES (YAML, e.g. "{data: true}") of type TYPE on '
                    'TOPIC, like `ros2 topic pub`: at --rate until Ctrl-C, or --once / --times '
                    'N, which first wait for a matching subscriber and, when reliable, for '
                    'every subscriber to acknowledge the message.')
    p.add_argument('topic', metavar='TOPIC')
    p.add_argument('type', metavar='TYPE')
    p.add_argument('values', nargs='?', default='', metavar='VALUES')
    p.add_argument('-1', '--once', action='store_true', help='publish one message, then exit')
    p.add_argument('-t', '--times', type=positive_int, metavar='N',
                   help='publish N messages, then exit')
    p.add_argument('-r', '--rate', type=positive, default=1.0, metavar='HZ',
                   help='messages per second (default: %(default)s)')
    p.add_argument('-w', '--wait-matching-subscriptions', type=non_negative_int, metavar='N',
                   help='first wait until N subscriptions match (default: 1 with --once or '
                        '--times, else 0)')
    p.add_argument('--timeout', type=non_negative, default=10.0, metavar='SECONDS',
                   help='how long to wait for the subscriptions and the acknowledgements; 0 '
                        'waits forever (default: %(default)s)')
    p.add_argument('--qos-reliability', choices=('reliable', 'best_effort'),
                   default='reliable', help='(default: %(default)s)')
    p.add_argument('--qos-durability', choices=('volatile', 'transient_local'),
                   default='volatile', help='(default: %(default)s)')
    p.add_argument('--qos-depth', type=positive_int, default=10, metavar='N',
                   help='(default: %(default)s)')

    p = verbs.add_parser(
        'send_goal', help='send an action goal, print its feedback and result',
        description='Send the goal VALUES (YAML) to ACTION (type TYPE, e.g. '
                    'servobot_msgs/action/RunTeam), print the feedback (with --feedback) and '
                    'the result, like `ros2 action send_goal`. Ctrl-C cancels the goal. Exit 0 '
                    'if the goal succeeded, 1 if it was rejected, aborted or canceled.')
    p.add_argument('action', metavar='ACTION')
    p.add_argument('type', metavar='TYPE')
    p.add_argument('values', nargs='?', default='', metavar='VALUES')
    p.add_argument('-f', '--feedback', action='store_true', help='print each feedback message')
    p.add_argument('--timeout', type=non_negative, default=10.0, metavar='SECONDS',
                   help='how long to wait for the server and for it to accept the goal (the '
                        'goal itself runs as long as it takes); 0 waits forever '
                        '(default: %(default)s)')
    return parser


# Each verb's module is imported when the verb runs: they load rclpy (and rosbags, the
# Foxglove SDK), which --help and the other verbs need not.

def _run_list(args, ros_args):
    from servobot_inspect.verbs import run_list
    return run_list(args, ros_args)


def _run_echo(args, ros_args):
    from servobot_inspect.verbs import run_echo
    return run_echo(args, ros_args)


def _run_record(args, ros_args):
    from servobot_inspect.record import run_record
    return run_record(args, ros_args)


def _run_play(args, ros_args):
    from servobot_inspect.play import run_play
    return run_play(args, ros_args)


def _run_serve(args, ros_args):
    from servobot_inspect.serve import run_serve
    return run_serve(args, ros_args)


def _run_operate(args, ros_args):
    from servobot_inspect import operate
    return getattr(operate, f'run_{args.verb}')(args, ros_args)


VERBS = {'list': _run_list, 'echo': _run_echo, 'record': _run_record, 'play': _run_play,
         'serve': _run_serve, 'call': _run_operate, 'pub': _run_operate,
         'send_goal': _run_operate}


def main(argv=None):
    argv = list(sys.argv if argv is None else argv)
    # rclpy is imported only after parsing, so --help needs no ROS graph
    from rclpy.utilities import remove_ros_args
    args = build_parser().parse_args(remove_ros_args(args=argv)[1:])
    try:
        return VERBS[args.verb](args, argv)
    except InspectError as err:  # with DefinitionError and BagError
        print(f'inspect {args.verb}: {err}', file=sys.stderr)
        return EXIT_USAGE
    except ModuleNotFoundError as err:
        if (err.name or '').split('.')[0] != 'rosbags':
            raise
        print(f'inspect {args.verb}: the rosbags library is not installed: pip install '
              f'rosbags (the version pinned in requirements.txt)', file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        # a second Ctrl-C while a bag is being closed: every file metadata.yaml lists is whole
        print(f'inspect {args.verb}: interrupted', file=sys.stderr)
        return 130
    except BrokenPipeError:
        # `inspect echo ... | head`: the reader left; that is not an error
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return 0


if __name__ == '__main__':
    sys.exit(main())

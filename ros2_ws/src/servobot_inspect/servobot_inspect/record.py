"""The `record` verb: raw subscriptions feeding bag.BagWriter, topics found as they appear."""
import re
import sys
import time

from rclpy.executors import ExternalShutdownException

from servobot_inspect.bag import BagError, BagWriter, Topic
from servobot_inspect.graph import (
    InspectError,
    TopicFollower,
    message_class,
    resolve_topic,
    ros_session,
    single_type,
    subscription_qos,
    to_bag_qos,
)
from servobot_inspect.msgdefs import DefinitionStore

DISCOVERY_PERIOD = 0.25  # seconds between graph scans for new topics
SUBSCRIPTION_DEPTH = 1000  # a slow disk must not drop messages in the middle layer


def _say(text):
    print(f'inspect record: {text}', file=sys.stderr, flush=True)


class Recorder(TopicFollower):
    """Subscribes (raw CDR) to the wanted topics as their publishers appear."""

    verb = 'record'

    def __init__(self, node, writer, definitions, topics=None, exclude=None,
                 include_hidden=False):
        super().__init__(node, definitions, _say, topics, exclude, include_hidden)
        self.writer = writer
        self.discover()
        node.create_timer(DISCOVERY_PERIOD, self.discover)

    def _attach(self, name, publishers):
        msgtype = single_type(publishers)
        definition = self.definitions.get(msgtype)
        graph_hash = str(publishers[0].topic_type_hash)
        if graph_hash.startswith('RIHS01_') and graph_hash != definition.rihs01:
            _say(f'warning: {name}: the type hash of the embedded definition '
                 f'({definition.rihs01}) differs from that of the publisher ({graph_hash})')
        msg_class = message_class(msgtype)
        self.writer.add_topic(Topic(name, definition, [to_bag_qos(p.qos_profile)
                                                       for p in publishers]))
        write = self.writer.write

        def received(data, name=name):
            write(name, time.time_ns(), data)

        qos = subscription_qos(publishers, depth=SUBSCRIPTION_DEPTH)
        self._subscriptions[name] = self.node.create_subscription(
            msg_class, name, received, qos, raw=True)
        _say(f'recording {name} [{msgtype}]')


def run_record(args, ros_args):
    if args.all and args.topics:
        raise InspectError('give topics or --all, not both')
    if not args.all and not args.topics:
        raise InspectError('nothing to record: give topics or --all')
    if not args.all and (args.exclude or args.include_hidden):
        raise InspectError('--exclude and --include-hidden go with --all')
    exclude = None
    if args.exclude:
        try:
            exclude = re.compile(args.exclude)
        except re.error as err:
            raise InspectError(f'--exclude {args.exclude!r} is not a regular expression: '
                               f'{err}') from None
    definitions = DefinitionStore()
    with ros_session('record', ros_args) as (node, executor):
        topics = None if args.all else sorted({resolve_topic(node, t) for t in args.topics})
        writer = BagWriter(args.output, flush_interval=args.flush,
                           segment_seconds=args.segment)
        fatal = failure = None
        try:
            recorder = Recorder(node, writer, definitions, topics, exclude, args.include_hidden)
            _say(f'writing {writer.path} ({"all topics" if topics is None else " ".join(topics)}'
                 '); Ctrl-C stops')
            deadline = None if args.duration is None else time.monotonic() + args.duration
            while deadline is None or time.monotonic() < deadline:
                executor.spin_once(timeout_sec=0.1)
                if recorder.fatal or writer.error:
                    fatal = recorder.fatal
                    failure = None if fatal else f'writing failed: {writer.error}'
                    break
        except (KeyboardInterrupt, ExternalShutdownException):
            pass
        finally:
            try:
                writer.close()
            except BagError as err:
                failure = failure or str(err)
        kept = f'what was recorded until then is in {writer.path}'
        if fatal:
            raise InspectError(f'{fatal} ({kept})')
        if failure:
            _say(f'{failure} ({kept})')
            return 1
        files = writer.files
        count, topics = writer.message_count, len(writer.topics)
        _say(f'wrote {writer.path}: {count} message{"s" * (count != 1)} on {topics} '
             f'topic{"s" * (topics != 1)} in {len(files)} file{"s" * (len(files) != 1)}')
    return 0

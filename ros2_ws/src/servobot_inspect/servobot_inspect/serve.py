"""The `serve` verb: a Foxglove WebSocket server bridging the live ROS graph of this machine.

Every topic (or the ones asked for) that has a publisher becomes a Foxglove channel: message
encoding `cdr` (the raw bytes rclpy receives, passed on untouched), schema encoding `ros2msg`
with the complete definition that `inspect record` embeds in bags (msgdefs.py), so the Foxglove
app decodes the messages without any ROS package. Topics whose publishers are all
transient-local (the latched last values: /best_team, the poses, /arena_markers) are
subscribed transient-local too, and their last messages are kept: a client that subscribes
later gets them at once.

Binds 127.0.0.1 unless --host names another address; no ROS message goes anywhere else.
Clients may speak the protocol as foxglove.sdk.v1 or foxglove.websocket.v1 (subprotocols.py).
"""
import ipaddress
import re
import signal
import sys
import threading
import time

from rclpy.executors import ExternalShutdownException
from rclpy.qos import DurabilityPolicy

from servobot_inspect.graph import (
    InspectError,
    TopicFollower,
    message_class,
    resolve_topic,
    ros_session,
    single_type,
    subscription_qos,
)
from servobot_inspect.msgdefs import DefinitionStore
from servobot_inspect.subprotocols import SUBPROTOCOLS, Front

DISCOVERY_PERIOD = 0.5   # seconds between graph scans for new topics
SUBSCRIPTION_DEPTH = 100
LATCHED_KEEP_MAX = 100   # last messages kept per latched topic (the publishers' depth, capped)


def _say(text):
    print(f'inspect serve: {text}', file=sys.stderr, flush=True)


def check_host(host):
    """The address to bind; InspectError unless it is an IP address of this machine's kind."""
    if host == 'localhost':
        return '127.0.0.1'
    try:
        ipaddress.ip_address(host)
    except ValueError:
        raise InspectError(f'--host {host!r} is not an IP address (e.g. 127.0.0.1, or 0.0.0.0 '
                           'for every interface)') from None
    return host


def is_loopback(host):
    return ipaddress.ip_address(host).is_loopback


class Bridge(TopicFollower):
    """ROS topics -> Foxglove channels; latched last values replayed to late subscribers."""

    verb = 'serve'

    def __init__(self, node, foxglove, definitions, topics=None, exclude=None,
                 include_hidden=False):
        super().__init__(node, definitions, _say, topics, exclude, include_hidden)
        self.foxglove = foxglove
        self.channels = {}     # topic -> foxglove Channel
        self.latched = {}      # topic -> list of (log_time, bytes), newest last
        self.keep = {}         # topic -> how many latched messages to keep
        self.by_id = {}        # channel id -> topic
        self._lock = threading.Lock()

    def _publishers(self, name):
        return [p for p in self.node.get_publishers_info_by_topic(name)
                if p.node_name != self.node.get_name()]

    def _attach(self, name, publishers):
        msgtype = single_type(publishers)
        definition = self.definitions.get(msgtype)
        msg_class = message_class(msgtype)
        fox = self.foxglove
        schema = fox.Schema(name=definition.msgtype, encoding=definition.encoding,
                            data=definition.text.encode())
        channel = fox.Channel(name, schema=schema, message_encoding='cdr')
        qos = subscription_qos(publishers, depth=SUBSCRIPTION_DEPTH)
        latched = qos.durability == DurabilityPolicy.TRANSIENT_LOCAL
        with self._lock:
            self.channels[name] = channel
            self.by_id[channel.id()] = name
            if latched:
                self.latched[name] = []
                self.keep[name] = max(1, min(LATCHED_KEEP_MAX, max(
                    p.qos_profile.depth for p in publishers)))

        def received(data, name=name, channel=channel, latched=latched):
            now = time.time_ns()
            data = bytes(data)
            if latched:
                with self._lock:
                    kept = self.latched[name]
                    kept.append((now, data))
                    del kept[:-self.keep[name]]
            channel.log(data, log_time=now)

        self._subscriptions[name] = self.node.create_subscription(
            msg_class, name, received, qos, raw=True)
        _say(f'serving {name} [{msgtype}]{" (latched)" if latched else ""}')

    # --- foxglove.ServerListener
    def on_subscribe(self, client, channel):
        # the SDK sends a channel's messages to all its subscribers: a late client gets the
        # latched values, and a client already subscribed gets them once more
        with self._lock:
            topic = self.by_id.get(channel.id)
            kept = list(self.latched.get(topic, ()))
            fox_channel = self.channels.get(topic)
        for log_time, data in kept:
            fox_channel.log(data, log_time=log_time)

    def on_unsubscribe(self, client, channel):
        return None


def run_serve(args, ros_args):
    try:
        import foxglove
    except ImportError:
        raise InspectError('the foxglove SDK is not installed: pip install foxglove-sdk (the '
                           'version pinned in requirements.txt)') from None
    host = check_host(args.host)
    if not args.all and not args.topics:
        args.all = True
    if args.topics and args.all:
        raise InspectError('give topics or --all, not both')
    exclude = None
    if args.exclude:
        try:
            exclude = re.compile(args.exclude)
        except re.error as err:
            raise InspectError(f'--exclude {args.exclude!r} is not a regular expression: '
                               f'{err}') from None
    definitions = DefinitionStore()
    stop = threading.Event()
    previous = signal.signal(signal.SIGTERM, lambda *_: stop.set())
    try:
        with ros_session('serve', ros_args) as (node, executor):
            topics = None if args.all else sorted({resolve_topic(node, t) for t in args.topics})
            bridge = Bridge(node, foxglove, definitions, topics, exclude, args.include_hidden)
            try:
                # the SDK's server on a loopback port of its own, behind the front (both
                # names of the protocol, subprotocols.py) on the port asked for
                server = foxglove.start_server(name='servobot inspect serve', host='127.0.0.1',
                                               port=0, server_listener=bridge)
            except Exception as err:  # the SDK raises its own error
                raise InspectError(f'cannot start the Foxglove server: {err}') from None
            try:
                front = Front(host, args.port, server.port, _say).start()
            except OSError as err:
                server.stop()
                raise InspectError(f'cannot serve on {host}:{args.port}: {err}') from None
            try:
                where = f'ws://{host}:{front.port}'
                _say(f'Foxglove WebSocket server on {where} (open connection: Foxglove '
                     f'WebSocket, {where}; subprotocol {" or ".join(SUBPROTOCOLS)}); Ctrl-C '
                     'stops')
                if not is_loopback(host):
                    _say(f'warning: {host} is not loopback: every machine that reaches '
                         f'{host}:{front.port} sees every served topic')
                bridge.discover()
                node.create_timer(DISCOVERY_PERIOD, bridge.discover)
                while not stop.is_set():
                    executor.spin_once(timeout_sec=0.1)
                    if bridge.fatal:
                        raise InspectError(bridge.fatal)
            except (KeyboardInterrupt, ExternalShutdownException):
                pass
            finally:
                front.stop()
                server.stop()
    finally:
        signal.signal(signal.SIGTERM, previous)
    _say('stopped')
    return 0

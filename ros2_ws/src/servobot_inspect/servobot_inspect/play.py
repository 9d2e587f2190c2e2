"""The `play` verb: a bag's raw CDR published back with its recorded timing and QoS.

A topic whose recorded definition is not the installed one (a bag from before a field was
added) is read by the definition stored in the bag and published as the installed type: each
field the two share is copied, a field the bag lacks keeps its default (`Upgrade`).
"""
import importlib
import pathlib
import sys
import time

import rclpy
from rclpy.duration import Duration
from rclpy.executors import ExternalShutdownException
from rclpy.qos import ReliabilityPolicy
from rosbags.rosbag2 import Reader
from rosbags.rosbag2.errors import ReaderError
from rosbags.typesys import Stores, get_types_from_idl, get_types_from_msg, get_typestore

from servobot_inspect import msgdefs
from servobot_inspect.bag import METADATA
from servobot_inspect.graph import (
    InspectError,
    message_class,
    playback_qos,
    resolve_topic,
    ros_session,
    spin_until,
)


def _say(text):
    print(f'inspect play: {text}', file=sys.stderr, flush=True)


def open_bag(path):
    """An open rosbags Reader on a bag directory or one .mcap file; InspectError otherwise."""
    path = pathlib.Path(path)
    if not path.exists():
        raise InspectError(f'no bag at {path}')
    if path.is_dir() and not (path / METADATA).is_file():
        raise InspectError(f'{path} is not a rosbag2 bag (it has no {METADATA})')
    try:
        reader = Reader(path)
        reader.open()
    except (ReaderError, OSError, KeyError, ValueError) as err:
        raise InspectError(f'cannot read the bag {path}: {err}') from None
    return reader


def parse_remaps(remaps):
    out = {}
    for remap in remaps:
        source, sep, target = remap.partition(':=')
        if not sep or not source or not target:
            raise InspectError(f'--remap {remap!r} is not FROM:=TO')
        out[source] = target
    return out


def run_play(args, ros_args):
    remaps = parse_remaps(args.remap)
    reader = open_bag(args.bag)
    try:
        by_topic = {}
        for connection in reader.connections:
            by_topic.setdefault(connection.topic, []).append(connection)
        if args.topics:
            unknown = sorted(set(args.topics) - set(by_topic))
            if unknown:
                raise InspectError(f'not in the bag: {", ".join(unknown)} (it has '
                                   f'{", ".join(sorted(by_topic)) or "no topics"})')
            by_topic = {t: c for t, c in by_topic.items() if t in args.topics}
        classes = {}
        for topic, connections in sorted(by_topic.items()):
            try:
                classes[topic] = message_class(connections[0].msgtype)
            except InspectError as err:
                _say(f'skipping {topic}: {err}')
        if not classes:
            raise InspectError(f'nothing to play in {args.bag}')
        upgrades = {}
        store = msgdefs.DefinitionStore()
        for topic, msg_class in list(classes.items()):
            connection = by_topic[topic][0]
            installed = store.installed_hash(connection.msgtype)
            if installed is None or connection.digest == installed:
                continue
            try:
                upgrades[topic] = Upgrade(connection, msg_class)
            except Exception as err:   # noqa: BLE001 - rosbags' parsers raise their own kinds
                _say(f'skipping {topic}: recorded as another {connection.msgtype} than the '
                     f'installed one, and its stored definition cannot be read ({err})')
                del classes[topic]
                continue
            _say(f'{topic}: recorded as an older {connection.msgtype}; its messages are '
                 'read by the definition in the bag and played as the installed type '
                 '(fields it lacks keep their defaults)')
        if not classes:
            raise InspectError(f'nothing to play in {args.bag}')
        with ros_session('play', ros_args) as (node, executor):
            publishers = {}
            for topic, msg_class in classes.items():
                offered = [q for c in by_topic[topic] for q in c.ext.offered_qos_profiles]
                target = resolve_topic(node, remaps.get(topic, topic))
                publishers[topic] = node.create_publisher(msg_class, target,
                                                          playback_qos(offered))
            outputs = {p.topic_name: p for p in publishers.values()}
            awaited = [resolve_topic(node, t) for t in args.wait_for]
            unknown = sorted(set(awaited) - set(outputs))
            if unknown:
                raise InspectError(f'--wait-for {", ".join(unknown)}: not played (playing '
                                   f'{", ".join(sorted(outputs))})')
            try:
                for topic in awaited:
                    _say(f'waiting for a subscriber on {topic}')
                    spin_until(executor, outputs[topic].get_subscription_count, None)
                return _play(args, reader, by_topic, publishers, executor, upgrades)
            except (KeyboardInterrupt, ExternalShutdownException):
                return 0
    finally:
        reader.close()


class Upgrade:
    """Bytes of a recorded definition -> a message of the installed class."""

    def __init__(self, connection, msg_class):
        self.typestore = get_typestore(Stores.EMPTY)
        data = connection.msgdef.data
        if str(connection.msgdef.format).endswith('IDL'):
            self.typestore.register(get_types_from_idl(data))
        else:
            self.typestore.register(get_types_from_msg(data, connection.msgtype))
        self.msgtype = connection.msgtype
        self.msg_class = msg_class

    def __call__(self, data):
        old = self.typestore.deserialize_cdr(data, self.msgtype)
        return _copy(old, self.msg_class())


def _copy(old, new):
    """`new` (an rclpy message) with every field it shares with `old` (a rosbags one)."""
    for name in new.get_fields_and_field_types():
        if not hasattr(old, name):
            continue
        value, target = getattr(old, name), getattr(new, name)
        if hasattr(target, 'get_fields_and_field_types'):
            setattr(new, name, _copy(value, type(target)()))
        elif isinstance(target, list) and len(value) and hasattr(value[0], '__dataclass_fields__'):
            setattr(new, name, [_copy(v, _element_class(new, name)()) for v in value])
        elif hasattr(value, 'tolist'):
            setattr(new, name, value.tolist() if not hasattr(target, 'dtype')
                    else value.astype(target.dtype))
        else:
            setattr(new, name, value)
    return new


def _element_class(msg, field):
    """The message class of a sequence field's elements."""
    kind = msg.get_fields_and_field_types()[field]
    inner = kind[kind.index('<') + 1:kind.rindex('>')] if '<' in kind else kind.rstrip('[]')
    inner = inner.split(',')[0]
    package, name = inner.split('/')
    return getattr(importlib.import_module(f'{package}.msg'), name)


def _play(args, reader, by_topic, publishers, executor, upgrades=None):
    upgrades = upgrades or {}
    executor.spin_once(timeout_sec=0)
    time.sleep(args.delay)  # discovery: let subscribers match before the first message
    connections = [c for topic in publishers for c in by_topic[topic]]
    first = start = None
    count = 0
    for connection, timestamp, data in reader.messages(connections=connections):
        if first is None:
            first, start = timestamp, time.monotonic()
        due = start + (timestamp - first) / 1e9 / args.rate
        while (left := due - time.monotonic()) > 0:
            time.sleep(min(left, 0.05))
            if not rclpy.ok():
                return 0
        upgrade = upgrades.get(connection.topic)
        publishers[connection.topic].publish(data if upgrade is None else upgrade(data))
        count += 1
    for publisher in publishers.values():
        if publisher.qos_profile.reliability == ReliabilityPolicy.RELIABLE:
            publisher.wait_for_all_acked(Duration(seconds=2))
    _say(f'published {count} message{"s" * (count != 1)} on {len(publishers)} '
         f'topic{"s" * (len(publishers) != 1)}'
         + (f' in {time.monotonic() - start:.2f} s' if start is not None else ''))
    return 0

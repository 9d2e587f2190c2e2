"""The thin rclpy layer shared by the verbs: graph queries, type import, QoS adaptation."""
import abc
import contextlib
import importlib
import os
import time

import rclpy
from rclpy.exceptions import NameValidationException
from rclpy.executors import SingleThreadedExecutor
from rclpy.expand_topic_name import expand_topic_name
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from rclpy.signals import SignalHandlerOptions
from rclpy.topic_or_service_is_hidden import topic_or_service_is_hidden
from rclpy.validate_full_topic_name import validate_full_topic_name

from servobot_inspect.errors import DefinitionError, InspectError
from servobot_inspect.names import normalize_type


def message_class(msgtype, kind=None):
    """The generated Python class of 'pkg/msg/Type' (importlib on `pkg.msg`); of a service
    ('pkg/srv/Type') or an action ('pkg/action/Type') with kind 'srv' or 'action'."""
    try:
        package, namespace, name = normalize_type(msgtype, kind).split('/')
    except ValueError as err:
        raise InspectError(str(err)) from None
    try:
        module = importlib.import_module(f'{package}.{namespace}')
        return getattr(module, name)
    except (ImportError, AttributeError):
        raise InspectError(
            f"type '{msgtype}' is not installed here (no Python module {package}.{namespace} "
            f'with {name}): build and source its package') from None


def spin_until(executor, done, timeout):
    """Spin until done() is true; False if `timeout` seconds (None: forever) passed first."""
    deadline = None if timeout is None else time.monotonic() + timeout
    while not done():
        if deadline is not None and time.monotonic() >= deadline:
            return False
        left = 0.1 if deadline is None else max(0.0, min(0.1, deadline - time.monotonic()))
        executor.spin_once(timeout_sec=left)
    return True


def wait_for_publishers(node, executor, topic, timeout):
    """(type, publisher infos) of `topic` once it has a publisher; InspectError on timeout."""
    found = []

    def done():
        infos = node.get_publishers_info_by_topic(topic)
        if infos:
            found[:] = infos
        return bool(infos)

    if not spin_until(executor, done, timeout):
        known = sorted(name for name, _ in node.get_topic_names_and_types())
        raise InspectError(f'no publisher on {topic} after {timeout:g} s '
                           f'(topics now: {", ".join(known) or "none"})')
    types = sorted({info.topic_type for info in found})
    if len(types) > 1:
        raise InspectError(f'{topic} is published with several types: {", ".join(types)}')
    return types[0], found


def subscription_qos(infos, depth=10):
    """A subscription QoS that matches every publisher in `infos` and keeps what they offer.

    Reliable only if every publisher is reliable; transient-local (latched last values arrive)
    only if every publisher is transient-local: a stricter request would not match the rest.
    """
    profiles = [info.qos_profile for info in infos]
    reliable = bool(profiles) and all(
        p.reliability == ReliabilityPolicy.RELIABLE for p in profiles)
    latched = bool(profiles) and all(
        p.durability == DurabilityPolicy.TRANSIENT_LOCAL for p in profiles)
    return QoSProfile(
        history=HistoryPolicy.KEEP_LAST, depth=depth,
        reliability=ReliabilityPolicy.RELIABLE if reliable else ReliabilityPolicy.BEST_EFFORT,
        durability=DurabilityPolicy.TRANSIENT_LOCAL if latched else DurabilityPolicy.VOLATILE)


# rosbags is imported only where a bag is involved: echo and list run without it

def _qos_time(duration):
    from rosbags.interfaces import QosTime
    nanoseconds = duration.nanoseconds
    return QosTime(nanoseconds // 10**9, nanoseconds % 10**9)


def to_bag_qos(profile):
    """rclpy QoSProfile (as the graph reports a publisher's) -> rosbags Qos for metadata."""
    from rosbags.interfaces import Qos, QosDurability, QosHistory, QosLiveliness, QosReliability
    # rclpy's and rosbags' enums both carry the rmw values
    return Qos(
        history=QosHistory(int(profile.history)),
        depth=int(profile.depth),
        reliability=QosReliability(int(profile.reliability)),
        durability=QosDurability(int(profile.durability)),
        deadline=_qos_time(profile.deadline),
        lifespan=_qos_time(profile.lifespan),
        liveliness=QosLiveliness(int(profile.liveliness)),
        liveliness_lease_duration=_qos_time(profile.liveliness_lease_duration),
        avoid_ros_namespace_conventions=bool(profile.avoid_ros_namespace_conventions))


def playback_qos(offered):
    """The publisher QoS to replay a topic with, from the bag's offered profiles (rosbags Qos).

    Reliability and durability are kept when every recorded publisher agreed on them
    (transient-local for last-value topics such as the elite team); the depth when known.
    """
    from rosbags.interfaces import QosDurability, QosHistory, QosReliability
    offered = list(offered)
    reliable = not offered or all(q.reliability == QosReliability.RELIABLE for q in offered)
    latched = bool(offered) and all(
        q.durability == QosDurability.TRANSIENT_LOCAL for q in offered)
    depths = [q.depth for q in offered if q.history == QosHistory.KEEP_LAST and q.depth > 0]
    depth = max(depths) if depths else (1 if latched else 10)
    return QoSProfile(
        history=HistoryPolicy.KEEP_LAST, depth=depth,
        reliability=ReliabilityPolicy.RELIABLE if reliable else ReliabilityPolicy.BEST_EFFORT,
        durability=DurabilityPolicy.TRANSIENT_LOCAL if latched else DurabilityPolicy.VOLATILE)


@contextlib.contextmanager
def ros_session(verb, ros_args, own_signals=False):
    """rclpy initialised with the command line's ROS arguments, a hidden node and an executor.
    own_signals: Ctrl-C raises KeyboardInterrupt and leaves the context up (a goal to cancel)."""
    options = {'signal_handler_options': SignalHandlerOptions.NO} if own_signals else {}
    rclpy.init(args=ros_args, **options)
    node = None
    try:
        # hidden name, no /rosout publisher: the tool stays out of what it inspects
        node = Node(f'_inspect_{verb}_{os.getpid()}', enable_rosout=False,
                    start_parameter_services=False)
        executor = SingleThreadedExecutor()
        executor.add_node(node)
        yield node, executor
    finally:
        if node is not None:
            node.destroy_node()
        rclpy.try_shutdown()


def resolve_topic(node, topic, what='topic'):
    """The fully qualified name of `topic` for `node` (a topic, service or action name);
    InspectError if it is not such a name."""
    try:
        name = expand_topic_name(topic, node.get_name(), node.get_namespace())
        validate_full_topic_name(name)   # expanding lets some through, e.g. '//x'
        return name
    except (ValueError, RuntimeError, NameValidationException) as err:
        reason = str(err).splitlines()[0].rstrip(':')
        raise InspectError(f"'{topic}' is not a valid {what} name: {reason}".split(', at /')[0]) \
            from None


class TopicFollower(abc.ABC):
    """Attaches to the wanted topics as their publishers appear (`record`, `serve`).

    A subclass names its `verb` and implements `_attach(name, publishers)`, which adds to
    `self._subscriptions` or raises InspectError / DefinitionError: a topic asked for by name
    then sets `fatal`; one of --all is skipped, and `say` tells it once."""

    verb = ''

    def __init__(self, node, definitions, say, topics=None, exclude=None,
                 include_hidden=False):
        self.node = node
        self.say = say
        self.definitions = definitions
        self.wanted = None if topics is None else set(topics)
        self.exclude = exclude
        self.include_hidden = include_hidden
        self.fatal = None      # an explicitly requested topic cannot be followed
        self._skipped = set()  # topics of --all that cannot be followed (said once)
        self._subscriptions = {}

    @abc.abstractmethod
    def _attach(self, name, publishers):
        """Subscribe to the topic `name` of these publishers."""

    def _publishers(self, name):
        return self.node.get_publishers_info_by_topic(name)

    def _wants(self, name):
        if name in self._subscriptions or name in self._skipped:
            return False
        if self.wanted is not None:
            return name in self.wanted
        if not self.include_hidden and topic_or_service_is_hidden(name):
            return False
        return not (self.exclude and self.exclude.search(name))

    def discover(self):
        for name, _ in self.node.get_topic_names_and_types():
            if not self._wants(name):
                continue
            publishers = self._publishers(name)
            if not publishers:
                continue  # only subscribers so far: no type or QoS to match yet
            try:
                self._attach(name, publishers)
            except (InspectError, DefinitionError) as err:
                if self.wanted is not None:
                    self.fatal = f'cannot {self.verb} {name}: {err}'
                else:
                    self.say(f'skipping {name}: {err}')
                self._skipped.add(name)


def single_type(publishers):
    """The one type a topic's publishers share; InspectError if they disagree."""
    types = sorted({p.topic_type for p in publishers})
    if len(types) > 1:
        raise InspectError(f'published with several types ({", ".join(types)})')
    return types[0]

"""The ROS layer every node shares: the QoS profiles that several nodes must agree on (the
names they agree on are ros_names.py's), parameter ranges, the node main (start-up, spin,
Ctrl-C, shutdown, exit codes) and the RunTeam action server that the sim, the lab and deploy
all run. No node imports another node; each imports this. The rules behind a trial live in
team_trial.py, not here.
"""
import inspect
import os
import signal
import sys
import threading
import time
import traceback

from rcl_interfaces.msg import FloatingPointRange, IntegerRange
import rclpy
from rclpy.action import ActionServer, CancelResponse
from rclpy.callback_groups import ReentrantCallbackGroup
from rclpy.exceptions import (
    InvalidParameterTypeException,
    InvalidParameterValueException,
    ParameterException,
)
import rclpy.executors
from rclpy.executors import (
    ExternalShutdownException,
    SingleThreadedExecutor,
)
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from rclpy.signals import SignalHandlerOptions
from rclpy.utilities import remove_ros_args

from servobot_msgs.action import RunTeam
from servobot_sim import team_trial

try:   # rclpy's name check raises this; older rclpy has no such class
    from rclpy.exceptions import NameValidationException
except ImportError:   # pragma: no cover - Jazzy and Kilted both have it
    NameValidationException = ValueError

# ---------------------------------------------------------------------------- QoS
# A last value (the best team, a chromosome, a run's config): every late joiner gets it.
LATCHED = QoSProfile(depth=1, history=HistoryPolicy.KEEP_LAST,
                     reliability=ReliabilityPolicy.RELIABLE,
                     durability=DurabilityPolicy.TRANSIENT_LOCAL)
# Commands (gait commands, e-stop): none may be lost, none replayed to a late joiner.
COMMANDS = QoSProfile(depth=10, history=HistoryPolicy.KEEP_LAST,
                      reliability=ReliabilityPolicy.RELIABLE,
                      durability=DurabilityPolicy.VOLATILE)
# Cameras publish best-effort and volatile: a late or slow subscriber gets the next frame.
TRACKER = QoSProfile(depth=10, history=HistoryPolicy.KEEP_LAST,
                     reliability=ReliabilityPolicy.BEST_EFFORT,
                     durability=DurabilityPolicy.VOLATILE)
# A bridge's per-cycle reports and frames: a burst of a few seconds, none lost.
STREAM = QoSProfile(depth=100, history=HistoryPolicy.KEEP_LAST,
                    reliability=ReliabilityPolicy.RELIABLE,
                    durability=DurabilityPolicy.VOLATILE)
# RunTeam feedback comes once per gait cycle, as fast as a faster-than-real-time server runs:
# room for a whole paper trial's burst.
RUN_TEAM_FEEDBACK = QoSProfile(depth=team_trial.MAX_STEPS_PAPER + 1,
                               history=HistoryPolicy.KEEP_LAST,
                               reliability=ReliabilityPolicy.RELIABLE,
                               durability=DurabilityPolicy.VOLATILE)


# ---------------------------------------------------------------------------- parameters
def float_range(low, high):
    """A ParameterDescriptor's floating_point_range of low..high (any step)."""
    return [FloatingPointRange(from_value=float(low), to_value=float(high), step=0.0)]


def integer_range(low, high, step=1):
    """A ParameterDescriptor's integer_range of low..high (step 1 unless given)."""
    return [IntegerRange(from_value=int(low), to_value=int(high), step=int(step))]


# ---------------------------------------------------------------------------- the node main
# What a node's constructor raises for a bad parameter or argument: one line, exit 2.
START_ERRORS = (ValueError, ParameterException, InvalidParameterValueException,
                InvalidParameterTypeException, NameValidationException)
EXIT_OK, EXIT_USAGE = 0, 2


def ros_argv(args=None):
    """(the full argv for rclpy.init, the argv without ROS arguments, program name dropped)."""
    argv = list(sys.argv if args is None else args)
    return argv, remove_ros_args(args=argv)[1:]


_WAIT_FOR_THREADS = 'wait_for_threads' in inspect.signature(
    rclpy.executors.MultiThreadedExecutor.shutdown).parameters


class MultiThreadedExecutor(rclpy.executors.MultiThreadedExecutor):
    """rclpy's, with a clean shutdown. Its shutdown destroys the guard condition before its
    thread pool has run the callbacks already queued, and each of those then fails to trigger
    it: "The following exception was never retrieved: cannot use Destroyable because
    destruction was requested" at exit (seen in deploy after a trial). Here the queued ones are
    dropped and the running ones finish first."""

    def shutdown(self, timeout_sec=None, *, wait_for_threads=True):
        pool = getattr(self, '_executor', None)   # rclpy's thread pool (private)
        if pool is not None:
            pool.shutdown(wait=wait_for_threads, cancel_futures=True)
            for task in list(getattr(self, '_futures', ())):   # the tasks it was given
                if not task.done() and not task.executing():
                    task.cancel()   # closes a dropped callback's coroutine, never started
        if _WAIT_FOR_THREADS:
            return super().shutdown(timeout_sec, wait_for_threads=wait_for_threads)
        return super().shutdown(timeout_sec)   # Jazzy's takes no wait_for_threads


def run_client(name, function, argv):
    """A short-lived command on the graph (estop, team_goal): rclpy on `argv`, one node
    `name_<pid>` (no parameter services) and its executor for `function(node, executor)`;
    returns its exit status, 130 on Ctrl-C."""
    rclpy.init(args=argv)
    node = Node(f'{name}_{os.getpid()}', start_parameter_services=False)
    executor = SingleThreadedExecutor()
    executor.add_node(node)
    try:
        return function(node, executor)
    except (KeyboardInterrupt, ExternalShutdownException):
        return 130
    finally:
        executor.shutdown()
        node.destroy_node()
        rclpy.try_shutdown()


def run_node(prog, make_node, argv, threads=1, own_signals=False, cleanup=None):
    """Run one node to its end: the shared main of every node here. Returns the exit status.

    make_node(): builds the node after rclpy.init; a START_ERRORS exception is printed as one
    line `prog: message` and returns 2, a Ctrl-C before the node is up returns 0 quietly.
    threads: 1 spins a SingleThreadedExecutor, more a MultiThreadedExecutor (a node whose
    callbacks block, such as an action server with feedback and cancels flowing meanwhile).
    own_signals: Ctrl-C and SIGTERM only set a flag, and the node's shut_down(executor) runs
    while the executor still spins its services (deploy stands the robots that way); otherwise
    rclpy's handler ends the spin. node.exit_code, if set, is the status. cleanup(node): after
    the node is destroyed (an emulator to stop). Works on Jazzy and Kilted alike (no `with
    rclpy.init()`).
    """
    options = {'signal_handler_options': SignalHandlerOptions.NO} if own_signals else {}
    rclpy.init(args=argv, **options)
    try:
        node = make_node()
    except START_ERRORS as exc:
        print(f'{prog}: {" ".join(str(exc).split())}', file=sys.stderr)
        rclpy.try_shutdown()
        return EXIT_USAGE
    except KeyboardInterrupt:   # Ctrl-C before the node was up: as quiet as one after
        rclpy.try_shutdown()
        return EXIT_OK
    try:
        executor = SingleThreadedExecutor() if threads == 1 else MultiThreadedExecutor(threads)
        executor.add_node(node)
    except Exception as exc:   # noqa: BLE001 - re-raised unless the context is gone
        # a Ctrl-C between the node and its executor: rclpy's handler shut the context down,
        # so the executor cannot be built (an RCLError)
        if not isinstance(exc, (KeyboardInterrupt, ExternalShutdownException)) and rclpy.ok():
            raise
        node.destroy_node()
        if cleanup is not None:
            cleanup(node)
        rclpy.try_shutdown()
        return EXIT_OK
    try:
        if own_signals:
            stop = threading.Event()
            for signum in (signal.SIGINT, signal.SIGTERM):
                signal.signal(signum, lambda *_: stop.set())
            while not stop.is_set() and rclpy.ok():
                executor.spin_once(timeout_sec=0.1)
            shut_down = getattr(node, 'shut_down', None)
            if shut_down is not None:
                shut_down(executor)
        else:
            executor.spin()
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    except Exception:   # noqa: BLE001 - a Ctrl-C landing while a thread builds its wait set
        if rclpy.ok():
            raise
    finally:
        executor.shutdown()
        node.destroy_node()
        if cleanup is not None:
            cleanup(node)
        rclpy.try_shutdown()
    return int(getattr(node, 'exit_code', EXIT_OK) or EXIT_OK)


def quiet_after_shutdown(callback):
    """A timer callback that Ctrl-C may catch mid-publish: once rclpy's signal handler has
    shut the context down, its error would only print as "exception never retrieved"."""
    def run():
        try:
            callback()
        except Exception:   # noqa: BLE001 - re-raised unless the context is gone
            if rclpy.ok():
                raise
    return run


# ---------------------------------------------------------------------------- duplicates
def others_publishing(node, topic, own=1):
    """The other nodes ('/ns/name') that publish `topic`, besides this node's `own`
    publishers of it: ROS 2 allows two nodes of one name, so endpoints are counted, not names.
    A killed process's endpoints linger until its DDS lease ends (doc/team-trials.md)."""
    infos = node.get_publishers_info_by_topic(node.resolve_topic_name(topic))
    if len(infos) <= own:
        return []
    names = [f'{i.node_namespace.rstrip("/")}/{i.node_name}' for i in infos]
    mine = f'{node.get_namespace().rstrip("/")}/{node.get_name()}'
    for _ in range(own):
        if mine in names:
            names.remove(mine)
    return sorted(set(names)) or [mine]


def duplicate_problem(node, topic, what):
    """The reason to refuse a goal while another `what` publishes `topic`, or None."""
    others = others_publishing(node, topic)
    if not others:
        return None
    return (f'another {what} is on this graph (node {", ".join(others)}, ROS_DOMAIN_ID '
            f'{os.environ.get("ROS_DOMAIN_ID", "0")}): refusing goals until it is gone, '
            'since two would answer one goal')


# ---------------------------------------------------------------------------- RunTeam
class RunTeamServer:
    """The RunTeam action server of the sim, the lab and deploy: one trial at a time (a goal
    while one runs is refused at once), a fault inside a trial ends that trial with an
    internal-error record and never the node, a faster-than-real-time server holds its result
    FEEDBACK_GRACE after its last feedback (rclpy's client drops feedback that comes after the
    result), and the goal ends as its record says (team_trial.finish_goal).

    run_trial(goal_handle) -> team_trial.TeamTrial: the server's own trial (it validates the
    goal, publishes feedback, polls goal_handle.is_cancel_requested). on_error(exc) -> TeamTrial:
    the record of a trial that raised (default: refused, 'internal error: ...'); deploy stands
    its robots there. on_finish(record): after every goal, refused ones included.
    """

    def __init__(self, node, name, run_trial, busy_message, faster_than_real_time=True,
                 on_error=None, on_finish=None):
        self._result = RunTeam.Result
        self.node = node
        self.name = name
        self._run_trial = run_trial
        self._busy_message = busy_message
        self._grace = faster_than_real_time
        self._on_error = on_error
        self._on_finish = on_finish
        self._lock = threading.Lock()
        # its own group and a multi-threaded executor: feedback and cancels flow while it runs
        self.server = ActionServer(
            node, RunTeam, name, execute_callback=self._execute,
            cancel_callback=lambda _goal: CancelResponse.ACCEPT,
            callback_group=ReentrantCallbackGroup(), feedback_pub_qos_profile=RUN_TEAM_FEEDBACK)

    @property
    def busy(self):
        """True while a trial runs (the node's other callbacks refuse what would disturb it)."""
        return self._lock.locked()

    def _execute(self, goal_handle):
        log = self.node.get_logger()
        duplicate = duplicate_problem(self.node, f'{self.name}/_action/status',
                                      f'{self.name} server')
        if duplicate or not self._lock.acquire(blocking=False):
            record = team_trial.refused(duplicate or self._busy_message)
            log.warning(f'{self.name} refused: {record.message}')
            return self._finish(goal_handle, record)
        try:
            record = self._run_trial(goal_handle)
        except Exception as exc:   # a bad goal or a fault must never take the node down
            log.error(f'{self.name}: internal error {type(exc).__name__}: {exc}\n'
                      f'{traceback.format_exc()}')
            record = (self._on_error(exc) if self._on_error is not None else
                      team_trial.refused(f'internal error: {type(exc).__name__}: {exc}'))
        finally:
            self._lock.release()
        if self._grace and record.steps:
            time.sleep(team_trial.FEEDBACK_GRACE)   # let the last feedback reach the client
        if record.success:   # one call site per severity: rclpy requires it
            log.info(f'{self.name}: {record.message}')
        else:
            log.warning(f'{self.name}: {record.end_reason}: {record.message}')
        return self._finish(goal_handle, record)

    def _finish(self, goal_handle, record):
        if self._on_finish is not None:
            self._on_finish(record)
        return team_trial.finish_goal(goal_handle, record, self._result)

    def destroy(self):
        self.server.destroy()

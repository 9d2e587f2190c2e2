"""deploy: the RunTeam action `run_team` for two ServoBots behind stamp_bridges.

    ros2 run servobot_bridge deploy                          (./run servobot_bridge deploy)
    ros2 launch servobot_bridge lab_team.launch.xml          the virtual lab, two bridges, deploy
    ros2 launch servobot_bridge robots.launch.xml port_a:=/dev/serial/by-id/... port_b:=...

A thin rclpy layer over deploy.py. It drives the bridges in namespaces robot_a and robot_b
(services start and stop, topics gait_cycle and bumper, /diagnostics) and reads the tracker
(tracker/robot_a/pose, tracker/robot_b/pose, tracker/box/pose: geometry_msgs/PoseStamped in
metres, frame arena; remap them to a camera tracker's names). One trial at a time: place or
wait for the start poses, give both bridges one start time (StartRun), watch the gait cycles
they report and the tracker, end it, stand both robots, measure the fitness from the tracked
box. A `stop` service and the /estop topic stand every robot at once. The lab and hardware
differ only in the `placement` parameter and the tracker's topic names.
"""
import argparse
import collections
import math
import signal
import sys
import threading
import time

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from geometry_msgs.msg import PoseStamped
from rcl_interfaces.msg import FloatingPointRange, ParameterDescriptor
import rclpy
from rclpy.action import ActionServer, CancelResponse
from rclpy.callback_groups import ReentrantCallbackGroup
from rclpy.exceptions import (
    InvalidParameterTypeException,
    InvalidParameterValueException,
    ParameterException,
)
from rclpy.executors import ExternalShutdownException, MultiThreadedExecutor
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from rclpy.signals import SignalHandlerOptions
from rclpy.utilities import remove_ros_args
from std_msgs.msg import Bool
from std_srvs.srv import Trigger

from servobot_msgs.action import RunTeam
from servobot_msgs.msg import GaitCycle, PlanarPose
from servobot_msgs.srv import PlaceLab, StartRun
from servobot_sim import arena_config, gait_tables, team_trial
from servobot_sim.poses import yaw_of
from servobot_sim.ros_params import unknown_parameter_error
from servobot_sim.team_trial import seconds_of
from servobot_sim.units import to_metres, to_units

from . import deploy
from .bridge_node import ESTOP_TOPIC

TRACKER_TOPICS = {'a': 'tracker/robot_a/pose', 'b': 'tracker/robot_b/pose',
                  'box': 'tracker/box/pose'}
FRAME = team_trial.FRAME
STRINGS = {'placement': 'wait', 'gait_table': '', 'arena': ''}
DEFAULTS = {**{name: spec[0] for name, spec in deploy.PARAMETERS.items()}, **STRINGS}
POLL = 0.02          # s between two looks at a running trial
CALL_TIMEOUT = 2.0   # s for a bridge's or the lab's service to answer
SERVICE_WAIT = 5.0    # s a goal waits for a bridge's (or the lab's) services to appear: discovery
# of nodes started at the same time takes seconds on a loaded host
DIAG_WAIT = 3.0      # s to wait for a bridge's first diagnostics (they come at 1 Hz); older
# than this, the bridge is gone (a killed process keeps its services in the graph for a while)
START_MARGIN = 0.2   # s before the shared start time by which both bridges must have answered
TRACKER_QOS = QoSProfile(depth=10, history=HistoryPolicy.KEEP_LAST,
                         reliability=ReliabilityPolicy.BEST_EFFORT,
                         durability=DurabilityPolicy.VOLATILE)
COMMAND_QOS = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE,
                         durability=DurabilityPolicy.VOLATILE)
CYCLE_QOS = QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE,
                       durability=DurabilityPolicy.VOLATILE)
LATCHED = QoSProfile(depth=1, history=HistoryPolicy.KEEP_LAST,
                     reliability=ReliabilityPolicy.RELIABLE,
                     durability=DurabilityPolicy.TRANSIENT_LOCAL)
FEEDBACK_QOS = QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE,
                          durability=DurabilityPolicy.VOLATILE)


def load_model(gait_table, arena_spec):
    """(ArenaConfig, GaitTable) of the prediction model; ValueError naming the parameter."""
    config = arena_config.ArenaConfig(**arena_config.arena_options(arena_spec, 'arena'))
    try:
        table = gait_tables.load_gait_table(gait_tables.gait_table_path(gait_table, 'gait_table'))
    except OSError as exc:
        raise ValueError(f'gait_table = {gait_table!r}: cannot read: '
                         f'{exc.strerror or exc}') from None
    except ValueError as exc:
        message = str(exc)
        raise ValueError(message if message.startswith('gait_table') else
                         f'gait_table: {message}') from None
    return config, table


class Deploy(Node):

    def __init__(self):
        super().__init__('deploy')
        d = ParameterDescriptor
        for name, (default, low, high, unit, text) in deploy.PARAMETERS.items():
            self.declare_parameter(name, default, d(
                description=f'{text} ({unit})', read_only=True, floating_point_range=[
                    FloatingPointRange(from_value=float(low), to_value=float(high), step=0.0)]))
        self.declare_parameter('placement', STRINGS['placement'], d(
            description="from_start_poses: 'wait' (hardware: prompt in the log and wait until "
                        "the tracker sees the start poses) or 'lab' (place them by lab/place)",
            read_only=True))
        self.declare_parameter('gait_table', '', d(
            description="Gait table of the predicted fitness: a name (ideal, servobot) or a "
                        "YAML file; '' = the default table", read_only=True))
        self.declare_parameter('arena', '', d(
            description="Arena model options of the predicted fitness: a preset or a YAML "
                        "file; '' = the default arena", read_only=True))
        unknown = unknown_parameter_error(self, DEFAULTS)
        if unknown:
            raise ValueError(unknown)
        value = {name: self.get_parameter(name).value for name in DEFAULTS}
        self.settings = deploy.Settings(**{k: value[k] for k in deploy.PARAMETERS},
                                        placement=deploy.check_placement(value['placement']))
        self.config, self.table = load_model(value['gait_table'], value['arena'])

        self._lock = threading.Lock()
        self.view = deploy.TrackerView()
        self._cycles = {r: collections.deque(maxlen=2000) for r in deploy.ROBOTS}
        self._bumpers = {r: collections.deque(maxlen=20000) for r in deploy.ROBOTS}
        self._link_state = {}          # robot -> (link_state of its bridge's last diagnostics,
        #                                      when they came)
        self._wrong_frames = set()
        self._estop = False
        self._stop_request = None      # why the running trial must stop (stop service, e-stop)
        self._active = None            # the running goal
        self._monitor = None
        self._state = 'idle'
        self._last_result = ''
        self.trials = 0

        group = ReentrantCallbackGroup()
        for entity, topic in TRACKER_TOPICS.items():
            self.create_subscription(PoseStamped, topic,
                                     lambda msg, e=entity: self._on_pose(e, msg), TRACKER_QOS,
                                     callback_group=group)
        self.start_clients, self.stop_clients = {}, {}
        for robot in deploy.ROBOTS:
            ns = f'robot_{robot}'
            self.create_subscription(GaitCycle, f'{ns}/gait_cycle',
                                     lambda msg, r=robot: self._on_gait_cycle(r, msg), CYCLE_QOS,
                                     callback_group=group)
            self.create_subscription(Bool, f'{ns}/bumper',
                                     lambda msg, r=robot: self._on_bumper(r, msg), LATCHED,
                                     callback_group=group)
            self.start_clients[robot] = self.create_client(StartRun, f'{ns}/start',
                                                           callback_group=group)
            self.stop_clients[robot] = self.create_client(Trigger, f'{ns}/stop',
                                                          callback_group=group)
        self.place_client = self.create_client(PlaceLab, 'lab/place', callback_group=group)
        self.create_subscription(DiagnosticArray, '/diagnostics', self._on_diagnostics, 50,
                                 callback_group=group)
        self.create_subscription(Bool, ESTOP_TOPIC, self._on_estop, COMMAND_QOS,
                                 callback_group=group)
        self.create_service(Trigger, 'stop', self._on_stop, callback_group=group)
        self.diag_pub = self.create_publisher(DiagnosticArray, '/diagnostics', 10)
        self.create_timer(1.0, self._publish_diagnostics, callback_group=group)
        self.server = ActionServer(self, RunTeam, 'run_team', execute_callback=self._execute,
                                   cancel_callback=lambda _goal: CancelResponse.ACCEPT,
                                   callback_group=group, feedback_pub_qos_profile=FEEDBACK_QOS)
        s = self.settings
        self.get_logger().info(
            f'run_team ready: robots behind robot_a/ and robot_b/ bridges, tracker on '
            f'{", ".join(self.resolve_topic_name(t) for t in TRACKER_TOPICS.values())}; '
            f'placement {s.placement}; tracker_timeout {s.tracker_timeout:g} s, link_timeout '
            f'{s.link_timeout:g} s; predictions on gait table {self.table.source or "default"}')

    # --- inputs (executor threads)
    def _now(self):
        return self.get_clock().now().nanoseconds * 1e-9

    def _on_pose(self, entity, msg):
        now = self._now()
        if msg.header.frame_id != FRAME:
            if (entity, msg.header.frame_id) not in self._wrong_frames:
                self._wrong_frames.add((entity, msg.header.frame_id))
                self.get_logger().error(
                    f'{self.resolve_topic_name(TRACKER_TOPICS[entity])}: pose in frame '
                    f'{msg.header.frame_id!r} ignored; the tracker must publish in frame '
                    f'{FRAME!r} (metres, origin at the corner the robots start in)')
            return
        p = msg.pose.position
        heading = yaw_of(msg.pose.orientation) if entity != 'box' else 0.0
        if not all(math.isfinite(v) for v in (p.x, p.y, heading)):
            return
        with self._lock:
            self.view.add(entity, seconds_of(msg.header.stamp), now, to_units(p.x),
                          to_units(p.y), heading)

    def _on_gait_cycle(self, robot, msg):
        report = (msg.run, msg.step, msg.gait, msg.offset_pulses, msg.skipped, msg.last,
                  seconds_of(msg.header.stamp), self._now())
        with self._lock:
            self._cycles[robot].append(report)
            if self._monitor is not None:
                self._monitor.on_gait_cycle(robot, *report)

    def _on_bumper(self, robot, msg):
        event = (self._now(), bool(msg.data))
        with self._lock:
            self._bumpers[robot].append(event)
            if self._monitor is not None:
                self._monitor.on_bumper(robot, event[1], event[0])

    def _on_diagnostics(self, msg):
        for status in msg.status:
            for robot in deploy.ROBOTS:
                if status.name == f'stamp_bridge: Stamp link (robot {robot})':
                    values = {kv.key: kv.value for kv in status.values}
                    with self._lock:
                        self._link_state[robot] = (values.get('link_state', '?'), self._now())

    def _on_estop(self, msg):
        with self._lock:
            self._estop = bool(msg.data)
            if self._estop and self._active is not None:
                self._stop_request = f'e-stop on {ESTOP_TOPIC}'
        if msg.data:
            self.get_logger().error(f'e-stop engaged ({ESTOP_TOPIC}): every robot stands; '
                                    'trials refused until it is released')

    def _on_stop(self, request, response):
        with self._lock:
            if self._active is not None:
                self._stop_request = 'stop service'
        missing = self.stand_all()
        response.success = not missing
        response.message = ('robot_a and robot_b stand' if not missing else
                            f'no answer to stop from {", ".join(missing)}')
        self.get_logger().warning(f'stop service: {response.message}')
        return response

    # --- service calls (from the action's thread; answers come on the executor's)
    def _call(self, clients, requests, timeout):
        """Call services at once; {key: response or None (not available or no answer)}."""
        futures = {key: client.call_async(requests[key]) for key, client in clients.items()
                   if client.service_is_ready()}
        end = time.monotonic() + timeout
        while not all(f.done() for f in futures.values()) and time.monotonic() < end:
            time.sleep(POLL / 4)
        out = {}
        for key, client in clients.items():
            future = futures.get(key)
            out[key] = future.result() if future is not None and future.done() else None
            if future is not None and not future.done():
                client.remove_pending_request(future)
        return out

    def bridge_services_seen(self, robot):
        """Whether this node's graph holds the robot's bridge's start and stop services."""
        return all(c.service_is_ready() for c in (self.start_clients[robot],
                                                   self.stop_clients[robot]))

    def stand_all(self):
        """Call both bridges' stop at once; the robots that did not answer."""
        answers = self._call(self.stop_clients, {r: Trigger.Request() for r in deploy.ROBOTS},
                             CALL_TIMEOUT)
        return [f'robot_{r}' for r, answer in answers.items() if answer is None]

    # --- the action
    def _execute(self, goal_handle):
        with self._lock:
            busy = self._active is not None
            if not busy:
                self._active, self._stop_request, self._state = goal_handle, None, 'starting'
        if busy:
            record = team_trial.refused('a trial is running; one at a time (cancel it first)')
            self.get_logger().warning(f'run_team refused: {record.message}')
            return team_trial.finish_goal(goal_handle, record, RunTeam.Result)
        try:
            record = self._trial(goal_handle)
        except Exception as exc:   # a fault here must still stand the robots, never hang
            self.get_logger().error(f'run_team: internal error {type(exc).__name__}: {exc}; '
                                    'standing both robots')
            self.stand_all()
            record = team_trial.TeamTrial(team_trial.END_STOPPED,
                                            f'internal error: {type(exc).__name__}: {exc}')
        finally:
            with self._lock:
                self._active, self._monitor, self._state = None, None, 'idle'
        self.trials += 1
        self._last_result = f'{record.end_reason}: {record.message}'
        if record.success:   # one call site per severity: rclpy requires it
            self.get_logger().info(f'run_team: {self._last_result}')
        else:
            self.get_logger().warning(f'run_team: {self._last_result}')
        return team_trial.finish_goal(goal_handle, record, RunTeam.Result)

    def _interrupted(self, goal_handle):
        """(end_reason, message) if the client cancelled or a stop came, else None."""
        with self._lock:
            return self._interrupted_locked(goal_handle)

    def _interrupted_locked(self, goal_handle):
        if goal_handle.is_cancel_requested:
            return team_trial.END_CANCELLED, 'cancelled by the client'
        return (team_trial.END_STOPPED, self._stop_request) if self._stop_request else None

    def _wait(self, goal_handle, ready, timeout):
        """Poll ready() until it is true ('ok'), `timeout` s pass ('timeout'; None = no limit)
        or the goal is interrupted ((end_reason, message))."""
        end = None if timeout is None else time.monotonic() + timeout
        while True:
            if ready():
                return 'ok'
            interrupted = self._interrupted(goal_handle)
            if interrupted:
                return interrupted
            if end is not None and time.monotonic() > end:
                return 'timeout'
            time.sleep(POLL)

    def _bridges_problem(self, goal_handle):
        """Why the two bridges cannot run a trial now (a refusal's text, or the goal's
        (end_reason, message) if it was interrupted meanwhile), or None."""
        for robot in deploy.ROBOTS:
            for client in (self.start_clients[robot], self.stop_clients[robot]):
                outcome = self._wait(goal_handle, client.service_is_ready, SERVICE_WAIT)
                if outcome == 'timeout':
                    return (f"robot_{robot}'s bridge is not running: no "
                            f'{self.resolve_service_name(client.srv_name)} service')
                if outcome != 'ok':
                    return outcome
        end = time.monotonic() + DIAG_WAIT
        while True:
            with self._lock:
                states = dict(self._link_state)
            if len(states) == len(deploy.ROBOTS) or time.monotonic() > end:
                break
            time.sleep(POLL)
        now = self._now()
        for robot in deploy.ROBOTS:
            state, t = states.get(robot, (None, None))
            if state is None:
                return f"robot_{robot}'s bridge published no diagnostics within {DIAG_WAIT:g} s"
            if now - t > DIAG_WAIT:
                return (f"robot_{robot}'s bridge is silent: no diagnostics for {now - t:.1f} s "
                        '(is it running?)')
            if state != 'up':
                return (f"robot_{robot}'s serial link is {state!r} (its bridge's diagnostics): "
                        'check the Stamp, its cable and port')
        return None

    def _trial(self, goal_handle):
        request = goal_handle.request
        try:
            team, steps = team_trial.check_goal(request, stages=(arena_config.STAGE_TEAM,))
        except ValueError as exc:
            return team_trial.refused(str(exc))
        with self._lock:
            estop = self._estop
        if estop:
            return team_trial.refused(f'e-stop engaged ({ESTOP_TOPIC}): publish false on '
                                      f'{ESTOP_TOPIC} to release it')
        problem = self._bridges_problem(goal_handle)
        if isinstance(problem, tuple):   # cancelled or stopped while it waited
            reason, message = problem
            return team_trial.TeamTrial(reason, f'{message}, before the trial started')
        if problem:
            return team_trial.refused(problem)
        predicted = team_trial.predicted_fitness(team, steps, self.config, self.table)
        s = self.settings

        def tracker_live():
            with self._lock:
                return not self.view.silent(self._now(), s.tracker_timeout)
        outcome = self._wait(goal_handle, tracker_live, s.tracker_timeout + 2.0)
        if outcome != 'ok':
            return self._not_started(outcome, predicted, self._tracker_silence())
        if request.from_start_poses:
            record = self._place(goal_handle, predicted)
            if record is not None:
                return record
        return self._run(goal_handle, request, steps, predicted)

    def _tracker_silence(self):
        with self._lock:
            silent = self.view.silent(self._now(), self.settings.tracker_timeout)
        names = ', '.join(self.resolve_topic_name(TRACKER_TOPICS[e]) for e, _ in silent)
        return (f'no fresh tracker pose on {names} (tracker_timeout '
                f'{self.settings.tracker_timeout:g} s)')

    def _not_started(self, outcome, predicted, timeout_text, timeout_reason=None):
        if outcome == 'timeout':
            reason = timeout_reason or team_trial.END_TRACKER_SILENT
            return team_trial.TeamTrial(reason, timeout_text, predicted_fitness=predicted)
        reason, message = outcome
        self.stand_all()
        return team_trial.TeamTrial(reason, f'{message}, before the trial started',
                                      predicted_fitness=predicted)

    def _place(self, goal_handle, predicted):
        """Start poses: placed by lab/place (lab) or waited for (hardware); None when placed,
        else the record of why the trial did not start."""
        s = self.settings
        poses = deploy.start_poses(self.config)
        log = self.get_logger()
        with self._lock:
            self._state = 'placing'
        if s.placement == 'lab':
            def pose(entity):
                x, y, heading = poses[entity]
                return PlanarPose(x=to_metres(x), y=to_metres(y), heading=float(heading))
            place = PlaceLab.Request(set_robot_a=True, robot_a=pose('a'), set_robot_b=True,
                                     robot_b=pose('b'), set_box=True, box=pose('box'),
                                     rest_legs=True)
            name = self.resolve_service_name(self.place_client.srv_name)
            outcome = self._wait(goal_handle, self.place_client.service_is_ready, SERVICE_WAIT)
            if outcome == 'timeout':
                return team_trial.refused(f"placement 'lab': no {name} service (is virtual_lab "
                                          'running?)', predicted)
            if outcome != 'ok':
                return self._not_started(outcome, predicted, '')
            answer = self._call({'lab': self.place_client}, {'lab': place}, CALL_TIMEOUT)['lab']
            if answer is None:
                return team_trial.refused(f"placement 'lab': {name} did not answer (is "
                                          'virtual_lab running?)', predicted)
            if not answer.success:
                return team_trial.refused(f'lab/place refused the start poses: '
                                          f'{answer.message}', predicted)
            timeout = s.placement_timeout or 10.0
        else:
            timeout = s.placement_timeout or None
        state = {'since': None, 'prompted': -math.inf, 'off': []}

        def placed():
            now = self._now()
            with self._lock:
                ok, off = deploy.placement_offsets(self.view, self.config, s, now)
            state['off'] = off
            if not ok:
                state['since'] = None
                if s.placement == 'wait' and time.monotonic() - state['prompted'] \
                        >= deploy.PROMPT_EVERY:
                    state['prompted'] = time.monotonic()
                    log.warning(deploy.placement_prompt(self.config, s, off))
                return False
            if state['since'] is None:
                state['since'] = now
            return now - state['since'] >= deploy.PLACEMENT_HOLD
        outcome = self._wait(goal_handle, placed, timeout)
        if outcome == 'ok':
            return None
        wrong = '; '.join(f'{deploy.NAMES[e]} {text}' for e, text in state['off'])
        return self._not_started(outcome, predicted, f'the start poses were not reached within '
                                 f'{timeout:g} s: {wrong}', team_trial.END_REJECTED)

    def _run(self, goal_handle, request, steps, predicted):
        s = self.settings
        log = self.get_logger()
        start = self._now() + s.start_delay
        requests = {r: StartRun.Request(chromosome=getattr(request.team, f'robot_{r}'),
                                        start_time=team_trial.time_msg(start), max_steps=steps)
                    for r in deploy.ROBOTS}
        wait = max(s.start_delay - START_MARGIN, 0.1)
        answers = self._call(self.start_clients, requests, wait)
        problem = None
        for robot, answer in answers.items():
            if answer is None:
                problem = f'robot_{robot} did not answer start within {wait:g} s'
            elif not answer.accepted:
                problem = f'robot_{robot} refused the start: {answer.message}'
        if problem is None and abs(answers['a'].pulse_period - answers['b'].pulse_period) > 1e-9:
            problem = (f"the bridges' pulse periods differ ({answers['a'].pulse_period * 1e3:g} "
                       f"and {answers['b'].pulse_period * 1e3:g} ms): give both the same baud "
                       'and stop bits')
        if problem:
            self.stand_all()
            return team_trial.refused(problem, predicted)
        monitor = deploy.TrialMonitor(s, self.config, steps, start, answers['a'].pulse_period,
                                      {r: answers[r].run for r in deploy.ROBOTS})
        with self._lock:
            for robot in deploy.ROBOTS:
                for report in self._cycles[robot]:
                    monitor.on_gait_cycle(robot, *report)
                for t, closed in self._bumpers[robot]:
                    monitor.on_bumper(robot, closed, t)
            self._monitor, self._state = monitor, 'running'
        log.info(f'trial: {steps} gait cycles ({steps * monitor.cycle_s:.1f} s) from '
                 f'{start:.3f}, robot_a run {answers["a"].run}, robot_b run {answers["b"].run}; '
                 f'predicted fitness {predicted:.1f}')

        def feedback(rows):
            for k, poses, t, contact in rows:
                if k:
                    goal_handle.publish_feedback(team_trial.feedback_msg(
                        RunTeam.Feedback, k, poses, t, contact))
        verdict = None
        while verdict is None:
            now = self._now()
            with self._lock:
                rows = monitor.rows_ready(self.view, now)
                verdict = self._interrupted_locked(goal_handle) or monitor.check(
                    self.view, now, {r: v[0] for r, v in self._link_state.items()})
                natural = monitor.over(now) and monitor.finished_by_bridges()
            feedback(rows)
            if verdict is None and natural:
                verdict = (team_trial.END_MAX_STEPS, '')
            if verdict is None:
                time.sleep(POLL)
        reason, detail = verdict
        t_end = monitor.end_time if reason == team_trial.END_MAX_STEPS else now
        unanswered = []
        if reason != team_trial.END_MAX_STEPS:
            unanswered = self.stand_all()
        measured = self._measure(monitor, t_end, reason)
        with self._lock:
            feedback(monitor.rows_ready(self.view, self._now()))
        return monitor.record(reason, t_end, measured, predicted,
                              self._summary(monitor, reason, detail, measured, predicted,
                                            unanswered, t_end))

    def _measure(self, monitor, t_end, reason):
        """The fitness measurement: the first tracked poses `settle_time` after the end (the
        robots stand by then); the latest ones if the tracker is silent."""
        s = self.settings
        deadline = time.monotonic() + s.settle_time + s.tracker_timeout + 1.0
        while reason != team_trial.END_TRACKER_SILENT and time.monotonic() < deadline:
            with self._lock:
                measured = monitor.measure(self.view, t_end)
            if measured is not None:
                return measured
            time.sleep(POLL)
        with self._lock:
            return monitor.measure(self.view, t_end, final=True)

    def _summary(self, monitor, reason, detail, measured, predicted, unanswered, t_end):
        steps = monitor.max_steps if reason == team_trial.END_MAX_STEPS else monitor.begun(t_end)
        parts = [f'{steps} of {monitor.max_steps} gait cycles: {reason}'
                 + (f' ({detail})' if detail else '')]
        if measured is not None:
            fitness, poses, stamp = measured
            gap = team_trial.reality_gap(fitness, predicted)
            bx, by = (to_metres(v) for v in poses['box'])
            parts.append(f'measured fitness {fitness:.1f} (box at ({bx:.4f}, {by:.4f}) m, '
                         f'tracked {stamp - t_end:+.2f} s after the end), predicted '
                         f'{predicted:.1f}, reality gap '
                         + (f'{gap:+.3f}' if math.isfinite(gap) else 'undefined'))
        else:
            parts.append('no box pose to measure')
        skipped = monitor.skipped()
        gap_ms = monitor.worst_sent_gap() * 1e3
        parts.append(f'worst start offset between the robots {monitor.worst_offset()} pulses '
                     f'(first frames at most {gap_ms:.1f} ms apart; cycles skipped to keep the '
                     f'schedule: robot_a {skipped["a"]}, robot_b {skipped["b"]})')
        parts.append('both robots stand' if not unanswered else
                     f'{", ".join(unanswered)} did not answer stop (it stands on its own once its '
                     'Stamp hears nothing)')
        return '; '.join(parts)

    # --- status
    def _publish_diagnostics(self):
        now = self._now()
        with self._lock:
            ages = {e: self.view.age(e, now) for e in deploy.ENTITIES}
            links = {r: v[0] for r, v in self._link_state.items()}
            state, estop = self._state, self._estop
            monitor = self._monitor
        unseen = [f'robot_{r}' for r in deploy.ROBOTS if not self.bridge_services_seen(r)]
        silent = [deploy.NAMES[e] for e, a in ages.items() if a > self.settings.tracker_timeout]
        level = DiagnosticStatus.OK
        if estop:
            level, message = DiagnosticStatus.ERROR, f'e-stop engaged ({ESTOP_TOPIC})'
        elif silent or unseen or any(links.get(r) != 'up' for r in deploy.ROBOTS):
            level = DiagnosticStatus.WARN
            message = f'{state}: ' + ', '.join(
                [f'tracker silent: {", ".join(silent)}'] * bool(silent)
                + [f'no {self.resolve_service_name(f"{r}/start")} or '
                   f'{self.resolve_service_name(f"{r}/stop")} service' for r in unseen]
                + [f'robot_{r} link {links.get(r, "unknown")}' for r in deploy.ROBOTS
                   if links.get(r) != 'up'])
        else:
            message = state
        values = {'state': state, 'trials': self.trials, 'last_result': self._last_result,
                  'placement': self.settings.placement}
        for e, age in ages.items():
            values[f'tracker_{deploy.NAMES[e]}_age_s'] = 'never' if math.isinf(age) \
                else f'{age:.3f}'
        for r in deploy.ROBOTS:
            values[f'robot_{r}_link_state'] = links.get(r, 'unknown')
            values[f'robot_{r}_services'] = 'seen' if f'robot_{r}' not in unseen else 'not seen'
        if monitor is not None:
            values['step'] = monitor.begun(now)
            values['worst_offset_pulses'] = monitor.worst_offset()
        status = DiagnosticStatus(level=level, name='deploy: team trials',
                                  hardware_id=self.get_fully_qualified_name(),
                                  message=message)
        status.values = [KeyValue(key=k, value=str(v)) for k, v in values.items()]
        msg = DiagnosticArray(status=[status])
        msg.header.stamp = self.get_clock().now().to_msg()
        self.diag_pub.publish(msg)

    def shut_down(self, executor):
        """Ctrl-C: a running trial ends ('stopped', both robots stand) before the node goes."""
        with self._lock:
            active = self._active is not None
            if active:
                self._stop_request = 'deploy is shutting down'
        if not active:
            return
        end = time.monotonic() + CALL_TIMEOUT + self.settings.settle_time \
            + self.settings.tracker_timeout + 2.0
        while time.monotonic() < end:
            with self._lock:
                if self._active is None:
                    end = min(end, time.monotonic() + 0.5)   # the result still goes out
            executor.spin_once(timeout_sec=0.05)


def build_parser():
    return argparse.ArgumentParser(
        prog='deploy',
        description='Team trials on two ServoBots behind stamp_bridges (namespaces robot_a, '
                    'robot_b): the RunTeam action run_team, a stop service and the /estop '
                    'topic; the tracker on tracker/robot_a/pose, tracker/robot_b/pose, '
                    'tracker/box/pose (PoseStamped, metres, frame arena).',
        epilog='ROS parameters (--ros-args -p NAME:=VALUE): ' + ', '.join(DEFAULTS))


def main(args=None):
    argv = sys.argv if args is None else args
    build_parser().parse_args(remove_ros_args(args=argv)[1:])
    rclpy.init(args=argv, signal_handler_options=SignalHandlerOptions.NO)
    try:
        node = Deploy()
    except (ValueError, ParameterException, InvalidParameterValueException,
            InvalidParameterTypeException) as exc:
        print(f'deploy: {" ".join(str(exc).split())}', file=sys.stderr)
        rclpy.try_shutdown()
        return 2
    except KeyboardInterrupt:   # Ctrl-C before the node was up: as quiet as one after
        rclpy.try_shutdown()
        return 0
    stop = threading.Event()
    for signum in (signal.SIGINT, signal.SIGTERM):
        signal.signal(signum, lambda *_: stop.set())
    executor = MultiThreadedExecutor(num_threads=4)
    executor.add_node(node)
    try:
        while not stop.is_set():
            executor.spin_once(timeout_sec=0.1)
        node.shut_down(executor)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        executor.shutdown()
        node.destroy_node()
        rclpy.try_shutdown()
    return 0


if __name__ == '__main__':
    sys.exit(main())

"""The sim node: the paper's arena (model.ArenaModel) stepped in real time for people and RViz.

A thin rclpy layer: every rule of the arena lives in model.py; this file only schedules steps,
turns GaitCommand / Team messages into model inputs, and publishes what the model says.
`ros2 run servobot_sim sim` (`./run servobot_sim sim` on the pip path).
"""
import argparse
import dataclasses
import math
import sys
import threading
import time
import traceback

from geometry_msgs.msg import Point, PoseStamped
from rcl_interfaces.msg import (
    FloatingPointRange,
    IntegerRange,
    ParameterDescriptor,
    SetParametersResult,
)
import rclpy
from rclpy.action import ActionServer, CancelResponse
from rclpy.callback_groups import MutuallyExclusiveCallbackGroup, ReentrantCallbackGroup
from rclpy.event_handler import SubscriptionEventCallbacks
from rclpy.exceptions import (
    InvalidParameterTypeException,
    InvalidParameterValueException,
    NameValidationException,
    ParameterException,
)
from rclpy.executors import ExternalShutdownException, MultiThreadedExecutor
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from rclpy.utilities import remove_ros_args
from std_msgs.msg import ColorRGBA
from std_srvs.srv import Trigger
from visualization_msgs.msg import Marker, MarkerArray

from servobot_msgs.action import RunTeam
from servobot_msgs.msg import ArenaState, GaitCommand, RobotState, Team
from servobot_msgs.srv import RunTrial
from servobot_sim import (
    arena_config,
    gait_command,
    gait_tables,
    genes,
    model,
    poses,
    team_io,
    team_trial,
)
from servobot_sim.ros_params import unknown_parameter_error
from servobot_sim.units import to_metres

NODE_NAME = 'servobot_sim'
FRAME = 'arena'
CYCLE_SECONDS = genes.PULSES_PER_CYCLE * 0.025   # one gait cycle: 29 pulses of ~25 ms
MIN_TICK = 0.02         # fastest timer; higher rates run several steps per tick
MAX_STEPS_PER_TICK = 500  # beyond this the machine cannot keep up; the sim slows down instead
RATE_MIN, RATE_MAX = 0.01, 1000.0
ROBOT_IDS = {'a': 0, 'b': 1}

# last-value topics: a late subscriber (RViz, a dashboard) gets the arena as it stands
LATCHED = QoSProfile(depth=1, history=HistoryPolicy.KEEP_LAST,
                     reliability=ReliabilityPolicy.RELIABLE,
                     durability=DurabilityPolicy.TRANSIENT_LOCAL)
# every step's state, a stream rather than a last value: volatile, so a late subscriber or
# `ros2 bag record` gets no burst of stale steps; one tick's whole burst fits the history, so a
# reliable recorder loses no step even at rate 1000
STATES = QoSProfile(depth=MAX_STEPS_PER_TICK, history=HistoryPolicy.KEEP_LAST,
                    reliability=ReliabilityPolicy.RELIABLE,
                    durability=DurabilityPolicy.VOLATILE)
COMMANDS = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE,
                      durability=DurabilityPolicy.VOLATILE)
RUN_TEAM_ACTION = 'sim/run_team'
# run_team's feedback comes as fast as the model runs: room for a whole paper trial's burst
FEEDBACK = QoSProfile(depth=team_trial.MAX_STEPS_PAPER + 1, history=HistoryPolicy.KEEP_LAST,
                      reliability=ReliabilityPolicy.RELIABLE,
                      durability=DurabilityPolicy.VOLATILE)

_DEFAULT = arena_config.ArenaConfig()
DEFAULTS = {
    'rate': 1.0,
    'command_timeout': 25.0,
    'gait_table': '',
    'gait_table_b': '',
    'arena': '',
    'stage': 2,
    'solo_robot': 'a',
    'arena_size': _DEFAULT.arena_size,
    'box_size': _DEFAULT.box_size,
    'box_start': list(_DEFAULT.box_start),
    'robot_diameter': _DEFAULT.robot_diameter,
    'robot_a_start': [_DEFAULT.start_a[0], _DEFAULT.start_a[1],
                      math.degrees(_DEFAULT.start_a[2])],
    'robot_b_start': [_DEFAULT.start_b[0], _DEFAULT.start_b[1],
                      math.degrees(_DEFAULT.start_b[2])],
    'max_steps': _DEFAULT.max_steps,
    'team_topic': 'team',
}


# parameters rclpy declares on every node, which an override may name


def _float_range(low, high):
    return [FloatingPointRange(from_value=float(low), to_value=float(high), step=0.0)]


def _descriptors():
    d = ParameterDescriptor
    return {
        'rate': d(description='Speed as a multiple of real time (1 = one gait cycle per '
                              f'{CYCLE_SECONDS:.3f} s)',
                  floating_point_range=_float_range(RATE_MIN, RATE_MAX)),
        'command_timeout': d(description='Seconds (wall clock) after a GaitCommand arrives '
                                         'when its robot stands even if repetitions remain; '
                                         '0 = no timeout',
                             floating_point_range=_float_range(0.0, 3600.0)),
        'gait_table': d(description="Robot A's (and B's) gait table: a name (ideal, servobot) "
                                    'or a YAML file (31 gaits); empty = the default table'),
        'gait_table_b': d(description="Robot B's gait table: a name or a YAML file; empty = "
                                      'the same as gait_table'),
        'arena': d(description='Model options of the arena: a preset (classic, paper) or an arena '
                               'YAML file; empty = the default arena'),
        'stage': d(description='Gait-command trials: 2 = both robots present, team fitness; '
                               '1 = solo_robot alone, stage-1 fitness (teams carry their own)',
                   integer_range=[IntegerRange(from_value=1, to_value=2, step=1)]),
        'solo_robot': d(description="Gait-command trials in stage 1: the robot present, 'a' "
                                    "or 'b'"),
        'arena_size': d(description='Side of the square arena, units (~1 cm)',
                        floating_point_range=_float_range(1.0, 100000.0)),
        'box_size': d(description='Side of the square box, units',
                      floating_point_range=_float_range(0.001, 100000.0)),
        'box_start': d(description='Box centre at the start [x, y], units'),
        'robot_diameter': d(description='Robot diameter (robot-robot contact), units',
                            floating_point_range=_float_range(0.0, 100000.0)),
        'robot_a_start': d(description='Robot A start pose [x, y, heading_deg] (heading '
                                       'counter-clockwise from +x)'),
        'robot_b_start': d(description='Robot B start pose [x, y, heading_deg]'),
        'max_steps': d(description='Steps (gait cycles) after which a trial ends',
                       integer_range=[IntegerRange(
                           from_value=1, to_value=arena_config.MAX_STEPS_LIMIT, step=1)]),
        'team_topic': d(description='Topic of servobot_msgs/Team to run (transient local), '
                                    "e.g. the evolver's best_team", read_only=True),
    }


@dataclasses.dataclass(frozen=True)
class Settings:
    """Everything the parameters decide, validated as a whole."""

    rate: float
    command_timeout: float
    stage: int
    solo_robot: str
    config: arena_config.ArenaConfig
    table: gait_tables.GaitTable
    gait_table: str
    table_b: gait_tables.GaitTable = None
    gait_table_b: str = ''

    @property
    def tables(self):
        """(robot A's, robot B's) gait table."""
        return (self.table, self.table if self.table_b is None else self.table_b)


def _finite_list(values, name, labels):
    values = list(values)
    if len(values) != len(labels):
        raise ValueError(f'{name} must be [{", ".join(labels)}], got {len(values)} values')
    for value, label in zip(values, labels):
        if not math.isfinite(value):
            raise ValueError(f'{name}.{label} = {value} must be a finite number')
    return values


_CONFIG_FIELDS = (('start_a', 'robot_a_start'), ('start_b', 'robot_b_start'))


def build_settings(values: dict, table_cache=None) -> Settings:
    """Settings from parameter values; ValueError naming the parameter and the allowed range."""
    rate = float(values['rate'])
    if not (math.isfinite(rate) and RATE_MIN <= rate <= RATE_MAX):
        raise ValueError(f'rate = {rate} is out of range {RATE_MIN}..{RATE_MAX} '
                         f'(a multiple of real time, > 0)')
    timeout = float(values['command_timeout'])
    if not (math.isfinite(timeout) and 0.0 <= timeout <= 3600.0):
        raise ValueError(f'command_timeout = {timeout} is out of range 0..3600 seconds')
    stage = int(values['stage'])
    if stage not in (arena_config.STAGE_APPROACH, arena_config.STAGE_TEAM):
        raise ValueError(f'stage = {stage} is out of range 1..2')
    solo = str(values['solo_robot'])
    if solo not in ROBOT_IDS:
        raise ValueError(f"solo_robot = {solo!r} must be 'a' or 'b'")
    starts = {}
    for field, name in _CONFIG_FIELDS:
        x, y, heading = _finite_list(values[name], name, ('x', 'y', 'heading_deg'))
        starts[field] = (x, y, math.radians(heading))
    box_start = _finite_list(values['box_start'], 'box_start', ('x', 'y'))
    try:
        starts.update(arena_config.arena_options(str(values['arena']), 'arena'))
        config = arena_config.ArenaConfig(arena_size=float(values['arena_size']),
                                          box_size=float(values['box_size']),
                                          box_start=tuple(box_start),
                                          robot_diameter=float(values['robot_diameter']),
                                          max_steps=int(values['max_steps']), **starts)
    except ValueError as error:
        message = str(error)
        for field, name in _CONFIG_FIELDS:
            message = message.replace(field, name)
        raise ValueError(message) from None
    tables = []
    for name, cache in (('gait_table', table_cache and table_cache[:2]),
                        ('gait_table_b', table_cache and table_cache[2:])):
        path = str(values[name])
        if name == 'gait_table_b' and not path:     # the same table as robot A's
            tables.append((path, tables[0][1]))
            continue
        if cache and cache[0] == path:
            tables.append((path, cache[1]))
            continue
        try:
            tables.append((path, gait_tables.load_gait_table(
                gait_tables.gait_table_path(path, name))))
        except OSError as error:
            raise ValueError(f'{name} = {path!r}: cannot read: '
                             f'{error.strerror or error}') from None
        except ValueError as error:
            message = str(error)
            raise ValueError(message if message.startswith(name) else
                             f'{name}: {message}') from None
    (path, table), (path_b, table_b) = tables
    return Settings(rate, timeout, stage, solo, config, table, path, table_b, path_b)


@dataclasses.dataclass
class Command:
    """A robot's GaitCommand, by the rule it shares with stamp_bridge (gait_command.py)."""

    rule: gait_command.GaitCommandRule
    received: float  # time.monotonic() at the last arrival


def _colour(r, g, b, a=1.0):
    return ColorRGBA(r=float(r), g=float(g), b=float(b), a=float(a))


ROBOT_COLOURS = {'a': _colour(0.12, 0.37, 0.75), 'b': _colour(0.78, 0.22, 0.12)}
BOX_COLOUR = _colour(0.55, 0.43, 0.25, 0.9)


class SimNode(Node):
    """The arena in real time (or `rate` times faster), fed by GaitCommands or a Team."""

    def __init__(self, team=None, **kwargs):
        super().__init__(NODE_NAME, **kwargs)
        try:
            self._setup(team)
        except BaseException:
            self.destroy_node()   # main() reports the error; a half-built node must go
            raise

    def _setup(self, team):
        descriptors = _descriptors()
        for name, default in DEFAULTS.items():
            self.declare_parameter(name, default, descriptors[name])
        unknown = unknown_parameter_error(self, DEFAULTS)
        if unknown:
            raise ValueError(unknown)
        # Live state is shared by the live group and the parameter service's thread.
        self._lock = threading.RLock()
        values = {name: self.get_parameter(name).value for name in DEFAULTS}
        self._settings = build_settings(values)  # ValueError: main() reports it and exits 2
        self.add_on_set_parameters_callback(self._on_set_parameters)

        # Live arena: touched only by callbacks of this mutually exclusive group.
        self._live = MutuallyExclusiveCallbackGroup()
        self._team = None
        self._commands = {'a': None, 'b': None}
        self._warned = set()
        self._bad_commands = gait_command.ResendLog()
        self._pub_pose = {name: self.create_publisher(PoseStamped, f'robot_{name}/pose', LATCHED)
                          for name in arena_config.ROBOTS}
        self._pub_box = self.create_publisher(PoseStamped, 'box/pose', LATCHED)
        self._pub_state = self.create_publisher(ArenaState, 'arena_state', STATES)
        self._pub_markers = self.create_publisher(MarkerArray, 'arena_markers', LATCHED)
        for name in arena_config.ROBOTS:
            self.create_subscription(GaitCommand, f'robot_{name}/gait_command',
                                     lambda msg, name=name: self._on_gait_command(name, msg),
                                     COMMANDS, callback_group=self._live)
        team_topic = self.get_parameter('team_topic').value
        try:
            self.create_subscription(
                Team, team_topic, self._on_team, LATCHED, callback_group=self._live,
                event_callbacks=SubscriptionEventCallbacks(incompatible_qos=self._on_team_qos))
        except NameValidationException as error:
            reason = str(error).strip().splitlines()[0].rstrip(':')
            raise ValueError(f'team_topic = {team_topic!r} is not a valid topic name: '
                             f'{reason}') from None
        self.create_service(Trigger, 'reset', self._on_reset, callback_group=self._live)
        self.create_service(Trigger, 'clear_team', self._on_clear_team,
                            callback_group=self._live)
        # A whole trial at once: off the live group so the arena keeps stepping meanwhile.
        self.create_service(RunTrial, 'run_trial', self._on_run_trial,
                            callback_group=MutuallyExclusiveCallbackGroup())
        # A team trial as the RunTeam action: one at a time, cancellable between gait cycles.
        # Not `run_team`: that name is the robots' (deploy), and a client asking the robots must
        # never be answered by a simulation.
        self._run_team_busy = threading.Lock()
        self._run_team = ActionServer(
            self, RunTeam, RUN_TEAM_ACTION, execute_callback=self._on_run_team,
            cancel_callback=lambda _goal: CancelResponse.ACCEPT,
            callback_group=ReentrantCallbackGroup(), feedback_pub_qos_profile=FEEDBACK)
        self._timer = None
        if team is not None:   # before the first (latched) state: that says the node is up
            self._check_recorded_fitness(team)
        self._start_trial(team)
        self._timer = self.create_timer(self._tick_period(), self._tick,
                                        callback_group=self._live)
        s = self._settings
        self.get_logger().info(
            f'arena {s.config.arena_size:g} units, rate {s.rate:g}x real time, '
            f'{"team" if team else "gait commands"}; team topic {team_topic!r}')

    # ---------------------------------------------------------------- parameters

    def _on_set_parameters(self, params):
        with self._lock:
            values = {name: self.get_parameter(name).value for name in DEFAULTS}
            for param in params:
                if param.name in values:
                    values[param.name] = param.value
            current = self._settings
            try:
                settings = build_settings(values, (current.gait_table, current.table,
                                                   current.gait_table_b, current.table_b))
            except ValueError as error:
                return SetParametersResult(successful=False, reason=str(error))
            self._settings = settings
            if settings.rate != current.rate and self._timer is not None:
                # restart the step clock so the new rate counts from now
                self._clock_start(self._model.steps)
                self._timer.timer_period_ns = int(self._tick_period() * 1e9)
                self._timer.reset()
        return SetParametersResult(successful=True)

    def _tick_period(self):
        return max(CYCLE_SECONDS / self._settings.rate, MIN_TICK)

    # ---------------------------------------------------------------- the live trial

    def _start_trial(self, team):
        """A new live trial from the start poses, with the current settings."""
        s = self._settings
        self._team = team
        self._commands = {'a': None, 'b': None}
        self._warned = set()  # warn again about ignored commands in each new trial
        if team is not None:
            self._model = model.ArenaModel(s.config, s.tables, team.genes_a, team.genes_b,
                                       team.stage)
        else:
            team = s.stage == arena_config.STAGE_TEAM
            present = arena_config.ROBOTS if team else (s.solo_robot,)
            self._model = model.ArenaModel(s.config, s.tables, stage=s.stage, present=present)
        self._box_path = [(self._model.box_x, self._model.box_y)]
        self._finish_logged = False
        self._clock_start(0)
        snapshot = self._model.snapshot()
        self._publish_state(snapshot)
        self._publish_scene(snapshot)

    def _clock_start(self, steps):
        self._clock_t0 = time.monotonic()
        self._clock_base = steps

    def _tick(self):
        with self._lock:
            self._step_due()

    def _step_due(self):
        model = self._model
        if model.finished:
            return
        now = time.monotonic()
        if self._team is None and not self._any_command():
            self._clock_start(model.steps)  # an idle arena does not age
            return
        rate = self._settings.rate
        target = math.floor((now - self._clock_t0) * rate / CYCLE_SECONDS + 0.25)
        due = target - (model.steps - self._clock_base)
        if due <= 0:
            return
        if due > MAX_STEPS_PER_TICK:
            self._clock_start(model.steps + MAX_STEPS_PER_TICK)
            due = MAX_STEPS_PER_TICK
        snapshot = None
        for _ in range(due):
            gaits = None
            if self._team is None:
                if not self._any_command():
                    break
                gaits = self._next_gaits(now)
            snapshot = model.step(gaits)
            self._box_path.append((snapshot.box_x, snapshot.box_y))
            self._publish_state(snapshot)
            if snapshot.finished:
                self._log_finish(snapshot)
                break
        if snapshot is not None:
            self._publish_scene(snapshot)

    def _any_command(self):
        return any(c is not None for c in self._commands.values())

    def _next_gaits(self, now):
        """Gait per present robot for one gait cycle; ends commands done or timed out."""
        timeout = self._settings.command_timeout
        gaits = {}
        for name, robot in self._model.robots.items():
            if not robot.present:
                continue
            command = self._commands[name]
            if command is not None and timeout > 0.0 and now - command.received >= timeout:
                self.get_logger().info(f'robot_{name}: gait command timed out after '
                                       f'{timeout:g} s; standing')
                command = self._commands[name] = None
            turn = None if command is None else command.rule.next_cycle()
            gaits[name] = genes.TURN_STAND_STILL if turn is None else turn
            if command is not None and not command.rule.active:
                self._commands[name] = None
        return gaits

    def _log_finish(self, snapshot):
        if self._finish_logged:
            return
        self._finish_logged = True
        what = 'team' if self._team is not None else 'gait-command'
        self.get_logger().info(f'{what} trial finished after {snapshot.step} steps: '
                               f'fitness {snapshot.fitness:.4f}, box at '
                               f'({snapshot.box_x:.3f}, {snapshot.box_y:.3f})')

    # ---------------------------------------------------------------- inputs

    def _on_gait_command(self, name, msg):
        with self._lock:
            self._accept_gait_command(name, msg)

    def _accept_gait_command(self, name, msg):
        try:
            turn = genes.check_turn(msg.turn, f'robot_{name}/gait_command turn')
            repetitions = genes.check_repetitions(msg.repetitions,
                                              f'robot_{name}/gait_command repetitions')
        except ValueError as error:   # one line per distinct error, then every 5 s at most
            repeats = self._bad_commands.line((name, str(error)), time.monotonic())
            if repeats is not None:
                self.get_logger().warning(f'{error}; command ignored'
                                          f'{gait_command.resend_suffix(repeats)}')
            return
        reason = None
        if self._team is not None:
            reason = 'a team is running; call clear_team to drive the robots by gait commands'
        elif not self._model.robots[name].present:
            reason = f'robot {name} is absent in this stage-1 trial (solo_robot)'
        elif self._model.finished:
            reason = 'the trial has finished; call reset'
        if reason is not None:
            self._warn_once(f'cmd-{name}-{reason}', f'robot_{name}/gait_command ignored: {reason}')
            return
        command = self._commands[name]
        if command is None:
            command = Command(gait_command.GaitCommandRule(), 0.0)
        running = command.rule.turn if self._commands[name] is not None else None
        if command.rule.command(turn, repetitions, running) == gait_command.STOP:
            self._commands[name] = None  # cancels: the robot stands
            return
        if not self._any_command():
            self._clock_start(self._model.steps)
        command.received = time.monotonic()   # a re-sent command renews the timeout
        self._commands[name] = command

    def _warn_once(self, key, text):
        if key not in self._warned:
            self._warned.add(key)
            self.get_logger().warning(text)

    def _on_team(self, msg):
        try:
            team = team_io.team_from_msg(msg)
            with self._lock:
                self._start_trial(team)
        except ValueError as error:
            self.get_logger().error(f'team rejected: {error}')
            return
        self.get_logger().info(f'running team (stage {team.stage}, generation '
                               f'{team.generation}, scheme {team.partner_scheme or "-"})')
        self._check_recorded_fitness(team)

    def _check_recorded_fitness(self, team):
        """Warn when this node's model scores a team otherwise than its recorded fitness: it
        was evolved on another arena or gait table, and will not do here what it did there."""
        s = self._settings
        if team.fitness is None or not math.isfinite(team.fitness) or s.config.execution_noise:
            return   # with noise one trial is not the recorded mean over re-scoring trials
        fitness = model.run_trial(team.genes_a, team.genes_b, stage=team.stage,
                                  config=s.config, table=s.tables).fitness
        if not math.isclose(fitness, team.fitness, rel_tol=1e-6, abs_tol=5e-4):
            name = self.get_parameter('arena').value or arena_config.DEFAULT_ARENA
            self.get_logger().warning(
                f"this team scores {fitness:.1f} on this node's model (arena {name!r}, "
                f'gait_table {s.gait_table!r}) but records {team.fitness:.1f}: it was evolved '
                "on another model; set the arena and gait_table parameters to the run's")

    def _on_team_qos(self, event):
        self.get_logger().warning(
            f'a Team publisher on {self.get_parameter("team_topic").value!r} has incompatible '
            'QoS: publish it reliable and transient local (latched)')

    def _on_reset(self, request, response):
        with self._lock:
            self._start_trial(self._team)
        response.success = True
        response.message = ('team restarted from the start poses' if self._team is not None
                            else 'robots and box at the start poses')
        return response

    def _on_clear_team(self, request, response):
        had = self._team is not None
        with self._lock:
            self._start_trial(None)
        response.success = True
        response.message = ('team cleared; ' if had else '') + \
            'gait-command mode at the start poses'
        return response

    def _on_run_trial(self, request, response):
        try:
            team = team_io.team_from_msg(request.team)
            with self._lock:
                s = self._settings
            result = model.run_trial(team.genes_a, team.genes_b, stage=team.stage,
                                 config=s.config, table=s.tables)
        except ValueError as error:
            response.success = False
            response.message = str(error)
            return response
        except Exception as error:  # a bad request must never take the node down
            self.get_logger().error(f'run_trial failed: {traceback.format_exc()}')
            response.success = False
            response.message = f'internal error: {type(error).__name__}: {error}'
            return response
        response.success = True
        response.fitness = float(result.fitness)
        response.steps = int(result.steps)
        response.final_state = self._arena_state(result.final, self.get_clock().now().to_msg())
        return response

    def _on_run_team(self, goal_handle):
        """RunTeam: a simulated trial on this node's model, as fast as it runs; feedback per
        gait cycle stamped with the call's time plus the simulated time. The model is its own
        prediction: from the start poses the reality gap is 0."""
        if not self._run_team_busy.acquire(blocking=False):
            return team_trial.finish_goal(goal_handle, team_trial.refused(
                'a run_team trial is running on this node; one at a time'), RunTeam.Result)
        try:
            record = self._run_team_trial(goal_handle)
        except Exception as error:  # a bad request must never take the node down
            self.get_logger().error(f'run_team failed: {traceback.format_exc()}')
            record = team_trial.refused(f'internal error: {type(error).__name__}: {error}')
        finally:
            self._run_team_busy.release()
        if record.steps:
            time.sleep(team_trial.FEEDBACK_GRACE)   # let the last feedback reach the client
        if not record.success:
            self.get_logger().warning(f'run_team: {record.end_reason}: {record.message}')
        return team_trial.finish_goal(goal_handle, record, RunTeam.Result)

    def _run_team_trial(self, goal_handle):
        request = goal_handle.request
        try:
            team, steps = team_trial.check_goal(request)
        except ValueError as error:
            return team_trial.refused(str(error))
        with self._lock:
            s = self._settings
            start = None if request.from_start_poses else team_trial.model_poses(self._model)
        t0 = self.get_clock().now().nanoseconds * 1e-9

        def feedback(step, poses, contact, t):
            goal_handle.publish_feedback(team_trial.feedback_msg(RunTeam.Feedback, step, poses,
                                                                 t, contact))
        try:
            return team_trial.run_model_trial(
                team, steps, s.config, s.tables, start=start, t0=t0, on_cycle=feedback,
                should_stop=lambda: goal_handle.is_cancel_requested)
        except ValueError as error:
            return team_trial.refused(f'from_start_poses false: {error}')

    # ---------------------------------------------------------------- outputs

    def _arena_state(self, snapshot, stamp):
        msg = ArenaState()
        msg.header.frame_id = FRAME
        msg.header.stamp = stamp
        msg.step = snapshot.step
        msg.stage = snapshot.stage
        msg.robot_a = self._robot_state(snapshot, 'a', stamp)
        msg.robot_b = self._robot_state(snapshot, 'b', stamp)
        msg.box_x = float(snapshot.box_x)
        msg.box_y = float(snapshot.box_y)
        msg.finished = bool(snapshot.finished)
        msg.fitness = float(snapshot.fitness)
        return msg

    @staticmethod
    def _robot_state(snapshot, name, stamp):
        robot = snapshot.robots[name]
        msg = RobotState()
        msg.header.frame_id = FRAME
        msg.header.stamp = stamp
        msg.step = snapshot.step if robot.present else 0
        msg.robot = ROBOT_IDS[name]
        msg.present = bool(robot.present)
        msg.x, msg.y, msg.heading = float(robot.x), float(robot.y), float(robot.heading)
        msg.endurance = min(int(robot.endurance), 255)
        msg.cycle = int(robot.cycle)
        msg.gene = int(robot.gene)
        msg.repetition = int(robot.repetition)
        msg.turn = int(robot.gait)
        msg.box_contact = bool(robot.box_contact)
        return msg

    def _publish_state(self, snapshot):
        self._pub_state.publish(self._arena_state(snapshot, self.get_clock().now().to_msg()))

    def _publish_scene(self, snapshot):
        stamp = self.get_clock().now().to_msg()
        for name, robot in snapshot.robots.items():
            if robot.present:
                self._pub_pose[name].publish(self._pose(stamp, robot.x, robot.y, robot.heading))
        self._pub_box.publish(self._pose(stamp, snapshot.box_x, snapshot.box_y, 0.0))
        self._pub_markers.publish(self._markers(snapshot, stamp))

    @staticmethod
    def _pose(stamp, x, y, heading):
        """A pose in REP 103 units: x, y in arena units become metres."""
        msg = PoseStamped()
        msg.header.frame_id = FRAME
        msg.header.stamp = stamp
        msg.pose.position.x, msg.pose.position.y = float(to_metres(x)), float(to_metres(y))
        q = msg.pose.orientation
        q.x, q.y, q.z, q.w = poses.yaw_quaternion(heading)
        return msg

    def _markers(self, snapshot, stamp):
        """The arena as markers, in metres (REP 103): every length below is in units, converted
        once where it is written into a message."""
        config = self._model.config

        def point(x, y, z=0.0):
            return Point(x=float(to_metres(x)), y=float(to_metres(y)), z=float(to_metres(z)))

        size, box = config.arena_size, config.box_size
        markers = []

        def marker(ns, kind, colour, **scale):
            m = Marker()
            m.header.frame_id = FRAME
            m.header.stamp = stamp
            m.ns, m.id, m.type, m.action = ns, 0, kind, Marker.ADD
            m.pose.orientation.w = 1.0
            m.scale.x = float(to_metres(scale.get('x', 1.0)))
            m.scale.y = float(to_metres(scale.get('y', 1.0)))
            m.scale.z = float(to_metres(scale.get('z', 1.0)))
            m.color = colour
            markers.append(m)
            return m

        outline = marker('arena', Marker.LINE_STRIP, _colour(0.1, 0.1, 0.1), x=1.0)
        outline.points = [point(x, y) for x, y in
                          ((0, 0), (size, 0), (size, size), (0, size), (0, 0))]
        x0, y0 = config.box_start
        h = box / 2.0
        start = marker('box_start', Marker.LINE_STRIP, _colour(0.55, 0.43, 0.25, 0.6), x=0.5)
        start.points = [point(x, y) for x, y in
                        ((x0 - h, y0 - h), (x0 + h, y0 - h), (x0 + h, y0 + h),
                         (x0 - h, y0 + h), (x0 - h, y0 - h))]
        cube = marker('box', Marker.CUBE, BOX_COLOUR, x=box, y=box, z=box / 2.0)
        cube.pose.position = point(snapshot.box_x, snapshot.box_y, box / 4.0)
        path = marker('box_path', Marker.LINE_STRIP, _colour(0.55, 0.43, 0.25), x=0.8)
        points = self._box_path if len(self._box_path) > 1 else self._box_path * 2
        path.points = [point(x, y, 0.1) for x, y in points]
        diameter = config.robot_diameter
        for name, robot in snapshot.robots.items():
            colour = ROBOT_COLOURS[name]
            body = marker(f'robot_{name}', Marker.CYLINDER, colour, x=diameter, y=diameter,
                          z=diameter / 2.0)
            arrow = marker(f'robot_{name}_heading', Marker.ARROW, _colour(0.05, 0.05, 0.05),
                           x=0.6, y=1.2, z=1.2)
            if not robot.present:
                body.action = arrow.action = Marker.DELETE
                continue
            body.pose.position = point(robot.x, robot.y, diameter / 4.0)
            reach = 1.5 * diameter
            arrow.points = [
                point(robot.x, robot.y, diameter / 2.0),
                point(robot.x + reach * math.cos(robot.heading),
                      robot.y + reach * math.sin(robot.heading), diameter / 2.0)]
        return MarkerArray(markers=markers)


def build_parser():
    topics = ('publishes robot_a/pose, robot_b/pose, box/pose (geometry_msgs/PoseStamped, '
              'frame arena, metres), arena_state (servobot_msgs/ArenaState), arena_markers '
              '(visualization_msgs/MarkerArray, metres); subscribes robot_a/gait_command, '
              'robot_b/gait_command (servobot_msgs/GaitCommand) and team (servobot_msgs/Team, '
              'transient local); services run_trial (servobot_msgs/srv/RunTrial), reset and '
              'clear_team (std_srvs/Trigger); action sim/run_team (servobot_msgs/action/RunTeam, '
              'a simulated trial as fast as it runs)')
    params = ', '.join(DEFAULTS)
    return argparse.ArgumentParser(
        prog='sim',
        description="The paper's box-pushing arena in real time (or at a rate multiple): "
                    f'{topics}.',
        epilog=f'ROS parameters (--ros-args -p NAME:=VALUE): {params}. '
               'Example: sim --team best_team.yaml --ros-args -p rate:=10.0')


def main(args=None):
    argv = sys.argv if args is None else args
    parser = build_parser()
    parser.add_argument('--team', help='team YAML file to run at start (schema: README)')
    options = parser.parse_args(remove_ros_args(argv)[1:])
    team = None
    if options.team:
        try:
            team = team_io.load_team_yaml(options.team)
        except ValueError as error:
            print(f'sim: {error}', file=sys.stderr)
            return 2
    rclpy.init(args=argv)
    try:
        node = SimNode(team=team)
    except (InvalidParameterValueException, InvalidParameterTypeException,
            NameValidationException, ParameterException, ValueError) as error:
        print(f'sim: {" ".join(str(error).split())}', file=sys.stderr)
        rclpy.try_shutdown()
        return 2
    except KeyboardInterrupt:   # Ctrl-C before the node was up: as quiet as one after
        rclpy.try_shutdown()
        return 0
    try:
        executor = MultiThreadedExecutor(num_threads=2)
        executor.add_node(node)
        executor.spin()
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    except Exception:   # noqa: BLE001 - a Ctrl-C landing while a thread builds its wait set
        if rclpy.ok():
            raise
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
    return 0


if __name__ == '__main__':
    sys.exit(main())

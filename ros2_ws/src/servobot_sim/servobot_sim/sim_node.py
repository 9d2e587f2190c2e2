"""The sim node: the paper's arena (model.ArenaModel) stepped in real time for people and RViz.

The rclpy wiring only: the rules of the arena live in model.py, the parameters in
sim_settings.py, the live trial and its step clock in sim_live.py and sim_clock.py, the messages
in sim_markers.py, and the shared start-up, QoS and RunTeam server in ros_layer.py.
`ros2 run servobot_sim sim` (`./run servobot_sim sim` on the pip path).
"""
import argparse
import sys
import threading
import traceback

from geometry_msgs.msg import PoseStamped
from rcl_interfaces.msg import ParameterDescriptor, SetParametersResult
from rclpy.callback_groups import MutuallyExclusiveCallbackGroup
from rclpy.event_handler import SubscriptionEventCallbacks
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from std_srvs.srv import Trigger
from visualization_msgs.msg import MarkerArray

from servobot_msgs.action import RunTeam
from servobot_msgs.msg import ArenaState, GaitCommand, Team
from servobot_msgs.srv import RunTrial
from servobot_sim import (
    arena_config,
    model,
    ros_layer,
    ros_names,
    sim_clock,
    sim_live,
    sim_markers,
    team_io,
    team_trial,
)
from servobot_sim.ros_params import unknown_parameter_error
from servobot_sim.sim_settings import DEFAULTS, PARAMETERS, build_settings, settings_cache

NODE_NAME = 'servobot_sim'
POSE_TOPICS = {'a': 'robot_a/pose', 'b': 'robot_b/pose', 'box': 'box/pose'}
# Every step's state, a stream rather than a last value: volatile, so a late subscriber or
# `ros2 bag record` gets no burst of stale steps; one tick's whole burst fits the history, so a
# reliable recorder loses no step even at rate 1000.
STATES = QoSProfile(depth=sim_clock.MAX_STEPS_PER_TICK, history=HistoryPolicy.KEEP_LAST,
                    reliability=ReliabilityPolicy.RELIABLE,
                    durability=DurabilityPolicy.VOLATILE)


def descriptor(name):
    """The ParameterDescriptor of sim_settings.PARAMETERS[name]."""
    spec, ranges = PARAMETERS[name], {}
    if spec.low is not None and isinstance(DEFAULTS[name], int):
        ranges['integer_range'] = ros_layer.integer_range(spec.low, spec.high)
    elif spec.low is not None:
        ranges['floating_point_range'] = ros_layer.float_range(spec.low, spec.high)
    return ParameterDescriptor(description=spec.description, read_only=spec.read_only,
                               **ranges)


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
        for name, default in DEFAULTS.items():
            self.declare_parameter(name, default, descriptor(name))
        unknown = unknown_parameter_error(self, DEFAULTS)
        if unknown:
            raise ValueError(unknown)
        # Live state is shared by the live group and the parameter service's thread.
        self._lock = threading.RLock()
        self._settings = build_settings(self._values())  # ValueError: main() exits 2
        self.add_on_set_parameters_callback(self._on_set_parameters)

        # Live arena: touched only by callbacks of this mutually exclusive group.
        live = MutuallyExclusiveCallbackGroup()
        self._live = sim_live.LiveArena(self.get_logger(), self._publish_state,
                                        self._publish_scene)
        self._pub_pose = {name: self.create_publisher(PoseStamped, topic, ros_layer.LATCHED)
                          for name, topic in POSE_TOPICS.items()}
        self._pub_state = self.create_publisher(ArenaState, 'arena_state', STATES)
        self._pub_markers = self.create_publisher(MarkerArray, 'arena_markers',
                                                  ros_layer.LATCHED)
        # the bridges' topic: a teleop drives the sim as it drives a robot
        for name in arena_config.ROBOTS:
            self.create_subscription(
                GaitCommand, ros_names.bridge_name(name, ros_names.BRIDGE_GAIT_COMMAND),
                lambda msg, name=name: self._on_gait_command(name, msg), ros_layer.COMMANDS,
                callback_group=live)
        team_topic = self.get_parameter('team_topic').value
        try:
            self.create_subscription(
                Team, team_topic, self._on_team, ros_layer.LATCHED, callback_group=live,
                event_callbacks=SubscriptionEventCallbacks(incompatible_qos=self._on_team_qos))
        except ros_layer.NameValidationException as error:
            reason = str(error).strip().splitlines()[0].rstrip(':')
            raise ValueError(f'team_topic = {team_topic!r} is not a valid topic name: '
                             f'{reason}') from None
        self.create_service(Trigger, 'reset', self._on_reset, callback_group=live)
        self.create_service(Trigger, 'clear_team', self._on_clear_team, callback_group=live)
        # A whole trial at once: off the live group so the arena keeps stepping meanwhile.
        self.create_service(RunTrial, 'run_trial', self._on_run_trial,
                            callback_group=MutuallyExclusiveCallbackGroup())
        # A team trial as the RunTeam action: one at a time, cancellable between gait cycles.
        # Not `run_team`: that name is the robots' (deploy), and a client asking the robots must
        # never be answered by a simulation.
        self._run_team = ros_layer.RunTeamServer(
            self, ros_names.RUN_TEAM_ACTIONS['sim'], self._run_team_trial,
            'a run_team trial is running on this node; one at a time')
        self._timer = None
        if team is not None:   # before the first (latched) state: that says the node is up
            self._check_recorded_fitness(team)
        self._live.start(self._settings, team)
        self._timer = self.create_timer(sim_clock.tick_period(self._settings.rate),
                                        ros_layer.quiet_after_shutdown(self._tick),
                                        callback_group=live)
        s = self._settings
        self.get_logger().info(
            f'arena {s.config.arena_size:g} units, rate {s.rate:g}x real time, '
            f'{"team" if team else "gait commands"}; team topic {team_topic!r}')

    def _values(self):
        return {name: self.get_parameter(name).value for name in DEFAULTS}

    def _on_set_parameters(self, params):
        with self._lock:
            values = self._values()
            values.update((p.name, p.value) for p in params if p.name in values)
            current = self._settings
            try:
                settings = build_settings(values, settings_cache(current))
            except ValueError as error:
                return SetParametersResult(successful=False, reason=str(error))
            self._settings = settings
            if settings.rate != current.rate and self._timer is not None:
                self._live.restart_clock()   # the new rate counts from now
                self._timer.timer_period_ns = int(sim_clock.tick_period(settings.rate) * 1e9)
                self._timer.reset()
        return SetParametersResult(successful=True)

    def _tick(self):
        with self._lock:
            self._live.tick(self._settings)

    # ---------------------------------------------------------------- inputs

    def _on_gait_command(self, name, msg):
        with self._lock:
            self._live.command(name, msg.turn, msg.repetitions, msg.speed)

    def _on_team(self, msg):
        try:
            team = team_io.team_from_msg(msg)
            with self._lock:
                self._live.start(self._settings, team)
        except ValueError as error:
            self.get_logger().error(f'team rejected: {error}')
            return
        self.get_logger().info(f'running team (stage {team.stage}, generation '
                               f'{team.generation}, scheme {team.partner_scheme or "-"})')
        self._check_recorded_fitness(team)

    def _check_recorded_fitness(self, team):
        warning = sim_live.recorded_fitness_warning(team, self._settings,
                                                    self.get_parameter('arena').value)
        if warning is not None:
            self.get_logger().warning(warning)

    def _on_team_qos(self, event):
        self.get_logger().warning(
            f'a Team publisher on {self.get_parameter("team_topic").value!r} has incompatible '
            'QoS: publish it reliable and transient local (latched)')

    def _on_reset(self, request, response):
        with self._lock:
            self._live.start(self._settings, self._live.team)
        response.success = True
        response.message = ('team restarted from the start poses' if self._live.team is not None
                            else 'robots and box at the start poses')
        return response

    def _on_clear_team(self, request, response):
        had = self._live.team is not None
        with self._lock:
            self._live.start(self._settings, None)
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
        response.final_state = sim_markers.arena_state(result.final,
                                                       self.get_clock().now().to_msg())
        return response

    def _run_team_trial(self, goal_handle):
        """RunTeam: a simulated trial on this node's model, as fast as it runs; feedback per
        gait cycle stamped with the call's time plus the simulated time. The model is its own
        prediction: from the start poses the reality gap is 0."""
        request = goal_handle.request
        try:
            team, steps = team_trial.check_goal(request)
        except ValueError as error:
            return team_trial.refused(str(error))
        with self._lock:
            s = self._settings
            start = (None if request.from_start_poses else
                     team_trial.model_poses(self._live.model))
        t0 = self.get_clock().now().nanoseconds * 1e-9

        def feedback(step, poses, contact, t):
            goal_handle.publish_feedback(team_trial.feedback_msg(RunTeam.Feedback, step, poses,
                                                                 t, contact))
        try:
            if start is not None:
                team_trial.check_start(start, s.config)
            return team_trial.run_model_trial(
                team, steps, s.config, s.tables, start=start, t0=t0, on_cycle=feedback,
                should_stop=lambda: goal_handle.is_cancel_requested)
        except ValueError as error:
            return team_trial.refused(f'from_start_poses false: {error}')

    # ---------------------------------------------------------------- outputs

    def _publish_state(self, snapshot):
        self._pub_state.publish(sim_markers.arena_state(snapshot,
                                                        self.get_clock().now().to_msg()))

    def _publish_scene(self, snapshot):
        stamp = self.get_clock().now().to_msg()
        for name, msg in sim_markers.poses(snapshot, stamp).items():
            self._pub_pose[name].publish(msg)
        self._pub_markers.publish(sim_markers.markers(snapshot, self._live.model.config,
                                                      self._live.box_path, stamp))


def build_parser():
    topics = ('publishes robot_a/pose, robot_b/pose, box/pose (geometry_msgs/PoseStamped, '
              'frame arena, metres), arena_state (servobot_msgs/ArenaState), arena_markers '
              '(visualization_msgs/MarkerArray, metres); subscribes robot_a/gait_command, '
              'robot_b/gait_command (servobot_msgs/GaitCommand) and team (servobot_msgs/Team, '
              'transient local); services run_trial (servobot_msgs/srv/RunTrial), reset and '
              'clear_team (std_srvs/Trigger); action sim/run_team (servobot_msgs/action/RunTeam, '
              'a simulated trial as fast as it runs)')
    parser = argparse.ArgumentParser(
        prog='sim',
        description="The paper's box-pushing arena in real time (or at a rate multiple): "
                    f'{topics}.',
        epilog=f'ROS parameters (--ros-args -p NAME:=VALUE): {", ".join(DEFAULTS)}. '
               'Example: sim --team best_team.yaml --ros-args -p rate:=10.0')
    parser.add_argument('--team',
                        help='team YAML file to run at start (schema: doc/team-files.md)')
    return parser


def main(args=None):
    argv, rest = ros_layer.ros_argv(args)
    options = build_parser().parse_args(rest)
    team = None
    if options.team:
        try:
            team = team_io.load_team_yaml(options.team)
        except ValueError as error:
            print(f'sim: {error}', file=sys.stderr)
            return ros_layer.EXIT_USAGE
    # two threads: RunTeam and run_trial run whole trials while the live arena steps
    return ros_layer.run_node('sim', lambda: SimNode(team=team), argv, threads=2)


if __name__ == '__main__':
    sys.exit(main())

"""deploy: the RunTeam action `run_team` for two ServoBots behind stamp_bridges.

    ros2 run servobot_bridge deploy                          (./run servobot_bridge deploy)
    ros2 launch servobot_lab lab_team.launch.xml             the virtual lab, two bridges, deploy
    ros2 launch servobot_bridge robots.launch.xml port_a:=/dev/serial/by-id/... port_b:=...

The ROS side of deploy_trial.TrialRunner, which runs a trial on deploy.py's rules. It drives
the bridges in namespaces robot_a and robot_b (services start and stop, topics gait_cycle and
bumper, /diagnostics) and reads the tracker (tracker/robot_a/pose, tracker/robot_b/pose,
tracker/box/pose: geometry_msgs/PoseStamped in metres, frame arena; remap them to a camera
tracker's names). One trial at a time: place or wait for the start poses, give both bridges
one start time (StartRun), watch the gait cycles they report and the tracker, end it, stand
both robots, measure the fitness from the tracked box. A `stop` service and the /estop topic
stand every robot at once. The lab and hardware differ only in the `placement` parameter and
the tracker's topic names.
"""
import argparse
import sys
import time

from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import PoseStamped
from rcl_interfaces.msg import ParameterDescriptor
from rclpy.callback_groups import ReentrantCallbackGroup
from rclpy.node import Node
from std_msgs.msg import Bool
from std_srvs.srv import Trigger

from servobot_msgs.action import RunTeam
from servobot_msgs.msg import GaitCycle, PlanarPose
from servobot_msgs.srv import PlaceLab, StartRun
from servobot_sim import genes, ros_layer, ros_names, team_trial
from servobot_sim.poses import yaw_of
from servobot_sim.ros_params import unknown_parameter_error
from servobot_sim.team_trial import seconds_of
from servobot_sim.units import to_metres

from . import bridge_diagnostics, deploy, deploy_trial

ROBOTS = deploy_trial.ROBOTS
TRACKER_TOPICS = ros_names.TRACKER_POSE_TOPICS
STRINGS = {'placement': 'wait', 'gait_table': '', 'arena': ''}
DEFAULTS = {**{name: spec[0] for name, spec in deploy.PARAMETERS.items()}, **STRINGS}
SERVICE_NAMES = {'start': ros_names.BRIDGE_START, 'stop': ros_names.BRIDGE_STOP}


def call_all(clients, requests, timeout, clock):
    """Call services at once; {key: response or None (not available or no answer)}. The
    answers come on the executor's threads while this one waits."""
    futures = {key: client.call_async(requests[key]) for key, client in clients.items()
               if client.service_is_ready()}
    clock.wait(until=lambda: all(f.done() for f in futures.values()), timeout=timeout,
               poll=deploy_trial.POLL / 4)
    out = {}
    for key, client in clients.items():
        future = futures.get(key)
        out[key] = future.result() if future is not None and future.done() else None
        if future is not None and not future.done():
            client.remove_pending_request(future)
    return out


class Bridges:
    """The runner's bridges: robot_a's and robot_b's start and stop services."""

    def __init__(self, node, clock, group):
        self.node, self.clock = node, clock
        self.clients = {(r, s): node.create_client(
            StartRun if s == 'start' else Trigger, ros_names.bridge_name(r, name),
            callback_group=group) for r in ROBOTS for s, name in SERVICE_NAMES.items()}
        self.names = {key: node.resolve_service_name(client.srv_name)
                      for key, client in self.clients.items()}

    def ready(self, robot, service):
        return self.clients[robot, service].service_is_ready()

    def drivers(self, robot):
        """The nodes that publish the robot's gait cycles: its bridges ('/ns/name', one per
        endpoint, since ROS 2 allows two nodes of one name)."""
        topic = self.node.resolve_topic_name(ros_names.bridge_name(robot,
                                                                   ros_names.BRIDGE_GAIT_CYCLE))
        return sorted(f'{i.node_namespace.rstrip("/")}/{i.node_name}'
                      for i in self.node.get_publishers_info_by_topic(topic))

    def service_name(self, robot, service):
        return self.names[robot, service]

    def start(self, requests, timeout):
        msgs = {r: StartRun.Request(chromosome=chromosome, start_time=team_trial.time_msg(t),
                                    max_steps=steps)
                for r, (chromosome, t, steps) in requests.items()}
        return call_all({r: self.clients[r, 'start'] for r in msgs}, msgs, timeout, self.clock)

    def stop(self, timeout):
        answers = call_all({r: self.clients[r, 'stop'] for r in ROBOTS},
                           {r: Trigger.Request() for r in ROBOTS}, timeout, self.clock)
        return [r for r, answer in answers.items() if answer is None]


class LabPlacement:
    """The runner's placement: the lab's lab/place service."""

    def __init__(self, node, clock, group):
        self.clock = clock
        self.client = node.create_client(PlaceLab, ros_names.LAB_PLACE, callback_group=group)
        self.name = node.resolve_service_name(self.client.srv_name)

    def ready(self):
        return self.client.service_is_ready()

    def place(self, poses, timeout):
        def pose(entity):
            x, y, heading = poses[entity]
            return PlanarPose(x=to_metres(x), y=to_metres(y), heading=float(heading))
        request = PlaceLab.Request(set_robot_a=True, robot_a=pose('a'), set_robot_b=True,
                                   robot_b=pose('b'), set_box=True, box=pose('box'),
                                   rest_legs=True)
        return call_all({'lab': self.client}, {'lab': request}, timeout, self.clock)['lab']


class Deploy(Node):

    def __init__(self):
        super().__init__('deploy')
        d = ParameterDescriptor
        for name, (default, low, high, unit, text) in deploy.PARAMETERS.items():
            self.declare_parameter(name, default, d(
                description=f'{text} ({unit})', read_only=True,
                floating_point_range=ros_layer.float_range(low, high)))
        self.declare_parameter('placement', STRINGS['placement'], d(
            description="from_start_poses: 'wait' (hardware: prompt in the log and wait until "
                        "the tracker sees the start poses) or 'lab' (place them by lab/place)",
            read_only=True))
        self.declare_parameter('gait_table', '', d(
            description="Gait table of the predicted fitness: a name (ideal, servobot, "
                        "servobot_full) or a YAML file; '' = servobot_full, the table meant "
                        "for robots", read_only=True))
        self.declare_parameter('arena', '', d(
            description="Arena model options of the predicted fitness: a preset or a YAML "
                        "file; '' = the default arena", read_only=True))
        unknown = unknown_parameter_error(self, DEFAULTS)
        if unknown:
            raise ValueError(unknown)
        value = {name: self.get_parameter(name).value for name in DEFAULTS}
        self.settings = s = deploy.Settings(
            **{k: value[k] for k in deploy.PARAMETERS},
            placement=deploy.check_placement(value['placement']))
        self.config, self.table = deploy.load_model(value['gait_table'], value['arena'])

        group = ReentrantCallbackGroup()
        clock = deploy_trial.RealClock(lambda: self.get_clock().now().nanoseconds * 1e-9)
        tracker = {e: self.resolve_topic_name(t) for e, t in TRACKER_TOPICS.items()}
        self.runner = deploy_trial.TrialRunner(
            s, self.config, self.table, Bridges(self, clock, group),
            LabPlacement(self, clock, group), clock, self.get_logger(), tracker,
            ros_names.ESTOP_TOPIC)
        runner = self.runner
        for entity, topic in TRACKER_TOPICS.items():
            self.create_subscription(PoseStamped, topic,
                                     lambda msg, e=entity: self._on_pose(e, msg),
                                     ros_layer.TRACKER, callback_group=group)
        for robot in ROBOTS:
            self.create_subscription(
                GaitCycle, ros_names.bridge_name(robot, ros_names.BRIDGE_GAIT_CYCLE),
                lambda msg, r=robot: runner.on_gait_cycle(
                    r, msg.run, msg.step, genes.gait_code(msg.gait, msg.speed),
                    msg.offset_pulses, msg.skipped, msg.last,
                    seconds_of(msg.header.stamp)),
                ros_layer.STREAM, callback_group=group)
            self.create_subscription(
                Bool, ros_names.bridge_name(robot, ros_names.BRIDGE_BUMPER),
                lambda msg, r=robot: runner.on_bumper(r, msg.data), ros_layer.LATCHED,
                callback_group=group)
        self.create_subscription(DiagnosticArray, ros_names.DIAGNOSTICS_TOPIC,
                                 self._on_diagnostics, 50, callback_group=group)
        self.create_subscription(Bool, ros_names.ESTOP_TOPIC,
                                 lambda msg: runner.on_estop(msg.data), ros_layer.COMMANDS,
                                 callback_group=group)
        self.create_service(Trigger, 'stop', self._on_stop, callback_group=group)
        self.diag_pub = self.create_publisher(DiagnosticArray, ros_names.DIAGNOSTICS_TOPIC, 10)
        self.create_timer(1.0, self._publish_diagnostics, callback_group=group)
        self.server = ros_layer.RunTeamServer(
            self, ros_names.RUN_TEAM_ACTIONS['robots'], self._trial, deploy_trial.BUSY,
            faster_than_real_time=False, on_error=runner.fault)
        self.get_logger().info(
            f'run_team ready: robots behind robot_a/ and robot_b/ bridges, tracker on '
            f'{", ".join(tracker.values())}; placement {s.placement}; tracker_timeout '
            f'{s.tracker_timeout:g} s, link_timeout {s.link_timeout:g} s; predictions on gait '
            f'table {self.table.source or "default"}')

    # --- inputs (executor threads)
    def _on_pose(self, entity, msg):
        p = msg.pose.position
        self.runner.on_pose(entity, msg.header.frame_id, seconds_of(msg.header.stamp), p.x,
                            p.y, yaw_of(msg.pose.orientation) if entity != 'box' else 0.0)

    def _on_diagnostics(self, msg):
        for status in msg.status:
            robot = bridge_diagnostics.robot_of(status.name, ROBOTS)
            if robot is not None:
                values = {kv.key: kv.value for kv in status.values}
                self.runner.on_link_state(robot, values.get(bridge_diagnostics.LINK_STATE, '?'))

    def _on_stop(self, request, response):
        response.success, response.message = self.runner.stop_service()
        return response

    # --- the action (the RunTeam server's thread)
    def _trial(self, goal_handle):
        def feedback(step, poses, t, contact):
            goal_handle.publish_feedback(team_trial.feedback_msg(RunTeam.Feedback, step, poses,
                                                                 t, contact))
        return self.runner.run(goal_handle.request, lambda: goal_handle.is_cancel_requested,
                               feedback)

    # --- status
    def _publish_diagnostics(self):
        level, message, values = self.runner.status()
        self.diag_pub.publish(bridge_diagnostics.diagnostics_msg(
            level, deploy_trial.STATUS_NAME, self.get_fully_qualified_name(), message, values,
            self.get_clock().now().to_msg()))

    def shut_down(self, executor):
        """Ctrl-C or SIGTERM: a running trial ends ('stopped', both robots stand) while the
        executor still spins its service calls and its result; then the node goes."""
        if not self.runner.request_stop('deploy is shutting down'):
            return
        s = self.settings
        end = time.monotonic() + deploy_trial.CALL_TIMEOUT + s.settle_time \
            + s.tracker_timeout + 2.0
        while time.monotonic() < end:
            if not self.server.busy:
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
    argv, own = ros_layer.ros_argv(args)
    build_parser().parse_args(own)
    return ros_layer.run_node('deploy', Deploy, argv, threads=4, own_signals=True)


if __name__ == '__main__':
    sys.exit(main())

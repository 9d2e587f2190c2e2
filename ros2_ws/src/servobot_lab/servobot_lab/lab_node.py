"""virtual_lab: the colony space with virtual ServoBots behind emulated Stamps on ptys.

A thin rclpy layer over lab.Lab: each robot's StampEmulator (its own pty, `--link-a PATH`,
`--link-b PATH`) runs the shipped firmware's protocol, so `stamp_bridge --port PATH` drives it
exactly as hardware; every pulse the Stamp makes walks the robot through the leg model (paired
with the other robot's pulse of the same period, lab.stamp_pulse), and the robot's bumper is the
Stamp's contact switch. The bridges' robot_a/gait_cycle and robot_b/gait_cycle give each run's
schedule, on which the robots' endurance windows lie. The lab publishes what an overhead
tracker would see, serves reset / place, and runs gait sequences and team trials (the RunTeam
action lab/run_team) in-process, faster than real time.

    ./run servobot_lab virtual_lab --link-a /tmp/servobot-a
    ./run servobot_bridge stamp_bridge --port /tmp/servobot-a --robot a

Its plain parts (command line, parameters, placements, diagnostics) are in lab_api.py.
"""
import sys
import time

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from geometry_msgs.msg import PoseStamped
from rcl_interfaces.msg import ParameterDescriptor
from rclpy.duration import Duration
from rclpy.node import Node
from std_srvs.srv import Trigger

from servobot_bridge import frames
from servobot_bridge.emulator import StampEmulator
from servobot_msgs.action import RunTeam
from servobot_msgs.msg import GaitCycle
from servobot_msgs.srv import PlaceLab, RunGaits
from servobot_sim import genes, ros_layer, ros_names, team_trial
from servobot_sim.ros_params import unknown_parameter_error
from servobot_sim.team_trial import pose_msg, seconds_of
from servobot_sim.units import to_units

from . import lab as lab_core
from . import lab_api
from .lab_config import LabConfig
from .tracker import Tracker

MAX_HOLD_S = lab_core.HOLD_MAX_S   # s: a longer gap between two on_pulse calls is a stall
BUSY = 'a lab/run_team trial is running; one at a time'


class RobotLink:
    """One robot's emulated Stamp and the bookkeeping of its pulses."""

    def __init__(self, node, name, path, baud):
        self.node = node
        self.name = name
        self.path = path
        self.servos = None
        self.t = None
        self.frames_seen = 0
        self.took_frame = False
        self.emulator = StampEmulator(link=path, baud=baud,
                                      stand_still=node.lab.gait_table.stand_still,
                                      on_pulse=self.on_pulse,
                                      bumper=lambda: node.lab.bumper(name),
                                      robot=name)   # its firmware names its robot

    def on_pulse(self, pins, t):
        """The Stamp starts a servo pulse with `pins` at `t`: the lab walks every robot's held
        activation up to now, both robots at once (lab.stamp_pulse), then this one holds
        `pins`."""
        executed = self.emulator.frames
        count = len(executed)
        took = count != self.frames_seen
        self.frames_seen = count
        frame_t = executed[-1].t_sync if took else None
        self.node.lab.stamp_pulse(self.name, pins, t, frame=took, hold_max=MAX_HOLD_S,
                                  frame_t=frame_t)
        self.servos, self.t, self.took_frame = pins, t, took


class VirtualLab(Node):

    def __init__(self, options):
        super().__init__('virtual_lab')
        for name, (description, low, high) in lab_api.PARAMETERS.items():
            default = lab_api.DEFAULTS[name]
            ranges = ({'integer_range': ros_layer.integer_range(low, high)}
                      if isinstance(default, int) else
                      {'floating_point_range': ros_layer.float_range(low, high)})
            self.declare_parameter(name, default, ParameterDescriptor(
                description=description, read_only=True, **ranges))
        unknown = unknown_parameter_error(self, lab_api.DEFAULTS)
        if unknown:
            raise ValueError(unknown)
        value = lab_api.check_parameters({name: self.get_parameter(name).value
                                          for name in lab_api.DEFAULTS})
        self.tracker = Tracker(to_units(value['tracker_noise']), value['tracker_heading_noise'],
                               value['tracker_latency'], value['tracker_seed'])
        config = LabConfig(bumper_reach=to_units(value['bumper_reach']))
        self.lab = lab_core.Lab(config, robots=options.robots,
                                model_config=options.model_config)
        self.baud = options.baud
        self.pulse_s = lab_core.fast_pulse_s(options.baud)
        self.lab.pulse_period = self.pulse_s
        self.pose_pubs = {name: self.create_publisher(PoseStamped, ros_names.LAB_POSE_TOPICS[name],
                                                      ros_layer.TRACKER)
                          for name in (*self.lab.robots, 'box')}
        self.diag_pub = self.create_publisher(DiagnosticArray, ros_names.DIAGNOSTICS_TOPIC, 10)
        self.create_service(Trigger, ros_names.LAB_RESET, self._on_reset)
        self.create_service(PlaceLab, ros_names.LAB_PLACE, self._on_place)
        self.create_service(RunGaits, ros_names.LAB_RUN_GAITS, self._on_run_gaits)
        # while a trial runs (run_team.busy) it holds the lab: the timers skip, services refuse
        self.run_team = ros_layer.RunTeamServer(self, ros_names.RUN_TEAM_ACTIONS['lab'],
                                                self._run_team_trial, BUSY)
        self.links = {}
        for name, path in (('a', options.link_a), ('b', options.link_b)):
            if path:
                self.links[name] = RobotLink(self, name, path, options.baud)
        # the bridges' runs: endurance windows are their gait cycles (lab.set_schedule)
        self._schedule_runs = {}
        for name in self.links:
            self.create_subscription(GaitCycle,
                                     ros_names.bridge_name(name, ros_names.BRIDGE_GAIT_CYCLE),
                                     lambda msg, n=name: self._on_gait_cycle(n, msg),
                                     ros_layer.STREAM)
        self.create_timer(1.0 / value['tracker_rate'],
                          ros_layer.quiet_after_shutdown(self._publish_poses))
        self.create_timer(1.0, ros_layer.quiet_after_shutdown(self._publish_diagnostics))
        for link in self.links.values():
            link.emulator.start()
        log = self.get_logger()
        for name, robot in self.lab.robots.items():
            log.info(robot.legs.params.describe())
            link = self.links.get(name)
            log.info(f'robot {name}: ' + (f'Stamp on {link.emulator.slave_path} (link '
                                          f'{link.path}, {options.baud} baud)' if link else
                                          'no link: it moves only in lab/run_gaits'))
        self._ended_logged = ''

    # --- the tracker
    def _stamp(self, t_mono):
        return (self.get_clock().now() - Duration(seconds=max(0.0, time.monotonic() - t_mono))
                ).to_msg()

    def _publish_poses(self):
        if self.run_team.busy:
            # an in-process trial holds the lab (faster than real time, its poses come as its
            # feedback); waiting here would block the services that refuse meanwhile
            return
        now = time.monotonic()
        with self.lab.lock:
            captures = {}
            for name, robot in self.lab.robots.items():
                link = self.links.get(name)
                t = link.t if link is not None and link.t is not None else now
                captures[name] = (t, robot.pose)
            captures['box'] = (max((c[0] for c in captures.values()), default=now),
                               (self.lab.box_x, self.lab.box_y, 0.0))
            ended = self.lab.ended
        for name, (t, pose) in self.tracker.capture(now, captures).items():
            self.pose_pubs[name].publish(pose_msg(pose, self._stamp(t)))
        if ended and ended != self._ended_logged:
            self.get_logger().warning(f'trial ended: {ended} (a centre left the arena); nothing '
                                      'moves until lab/reset or lab/place')
        self._ended_logged = ended

    def _publish_diagnostics(self):
        if self.run_team.busy:   # the trial holds the lab: say so, do not wait
            return self._publish_status(DiagnosticStatus(
                level=DiagnosticStatus.OK, name='virtual_lab', hardware_id='lab',
                message='lab/run_team trial running'))
        snap = self.lab.snapshot()
        status = DiagnosticStatus(level=DiagnosticStatus.WARN if snap['ended']
                                  else DiagnosticStatus.OK, name='virtual_lab', hardware_id='lab')
        status.message = f'trial ended: {snap["ended"]}' if snap['ended'] else 'running'
        values = lab_api.diagnostic_values(
            snap, self.pulse_s, {name: link.emulator for name, link in self.links.items()},
            self._schedule_runs)
        status.values = [KeyValue(key=k, value=str(v)) for k, v in values.items()]
        self._publish_status(status)

    def _publish_status(self, status):
        msg = DiagnosticArray(status=[status])
        msg.header.stamp = self.get_clock().now().to_msg()
        self.diag_pub.publish(msg)

    def _on_gait_cycle(self, name, msg):
        """A gait cycle of robot `name`'s bridge: the first of a run gives that run's schedule
        (start_time + step * 29 * period, the bridge's `scheduled`) on this host's clock."""
        if self._schedule_runs.get(name) == msg.run:
            return
        if self.run_team.busy:   # the trial holds the lab: the run's next cycle retries
            return
        self._schedule_runs[name] = msg.run
        start_ros = seconds_of(msg.scheduled) - msg.step * frames.PULSES_PER_CYCLE * self.pulse_s
        start = time.monotonic() - (self.get_clock().now().nanoseconds * 1e-9 - start_ros)
        self.lab.set_schedule(name, start, self.pulse_s)

    # --- services
    def _on_reset(self, request, response):
        busy = self._trial_refusal()
        if busy:
            response.success, response.message = False, busy
            return response
        self.lab.reset()
        response.success = True
        response.message = 'robots at their start poses, legs at rest; box at its start'
        self.get_logger().info('lab reset')
        return response

    def _trial_refusal(self):
        """Why lab/place, lab/run_gaits and lab/reset cannot run now (a trial holds the lab),
        or None."""
        if self.run_team.busy:
            return ('a lab/run_team trial is running and holds the lab until it ends; cancel '
                    'it first')
        return None

    def _on_place(self, request, response):
        try:
            busy = self._trial_refusal()
            if busy:
                raise ValueError(busy)
            placement = lab_api.placement_from_request(request)
            self.lab.place(**placement, rest_legs=request.rest_legs)
        except ValueError as exc:
            response.success, response.message = False, str(exc)
            self.get_logger().warning(f'lab/place refused: {exc}')
            return response
        response.success = True
        response.message = 'placed ' + (', '.join(k for k, v in placement.items() if v is not None)
                                        or 'nothing')
        return response

    def _on_run_gaits(self, request, response):
        start = self.get_clock().now()
        try:
            busy = self._trial_refusal()
            if busy:
                raise ValueError(busy)
            if request.robot not in self.lab.robots:
                raise ValueError(f'robot = {request.robot!r} is not in this lab (robots: '
                                 f'{", ".join(self.lab.robots)})')
            run = lab_core.run_gaits(self.lab, request.robot, list(request.gaits),
                                     rest_legs=request.rest_legs, pulse_s=self.pulse_s)
        except ValueError as exc:
            response.success, response.message = False, str(exc)
            return response
        cycle_s = frames.PULSES_PER_CYCLE * run.pulse_s
        for k, (pose, box) in enumerate(zip(run.path, run.box)):
            stamp = (start + Duration(seconds=k * cycle_s)).to_msg()
            response.robot_path.append(pose_msg(pose, stamp))
            response.box_path.append(pose_msg((box[0], box[1], 0.0), stamp))
        response.gaits_run = [genes.gait_turn(g) for g in run.gaits]
        response.speeds_run = [genes.gait_speed(g) for g in run.gaits]
        response.box_contact = list(run.contact)
        response.robot_contact = list(run.robot_contact)
        response.end_reason = run.end_reason
        response.success = True
        response.message = (f'ran {run.cycles} gait cycles of robot {request.robot} in-process'
                            + (f'; ended: {run.end_reason}' if run.end_reason else ''))
        return response

    def _run_team_trial(self, goal_handle):
        """RunTeam in-process (lab.run_team): both robots in lockstep at the Stamp's pulse
        period, faster than real time, no serial link and no /clock. Stamps are the call's
        time plus the simulated time of each gait cycle. Robots on serial links stand meanwhile
        (the trial holds the lab)."""
        request = goal_handle.request
        try:
            team, steps = team_trial.check_goal(request)
            for name, chromosome in (('a', team.genes_a), ('b', team.genes_b)):
                if chromosome is not None and name not in self.lab.robots:
                    raise ValueError(f'team.robot_{name}: robot {name} is not in this lab '
                                     f'(--robots {",".join(self.lab.robots)})')
        except ValueError as exc:
            return team_trial.refused(str(exc))
        t0 = self.get_clock().now().nanoseconds * 1e-9
        cycle_s = frames.PULSES_PER_CYCLE * self.pulse_s

        def feedback(step, lab, contact):
            poses = lab.poses()
            poses['box'] = poses['box'][:2]
            goal_handle.publish_feedback(team_trial.feedback_msg(
                RunTeam.Feedback, step, poses, t0 + step * cycle_s, contact))
        try:
            trial = lab_core.run_team(self.lab, team.genes_a, team.genes_b, max_steps=steps,
                                      from_start_poses=request.from_start_poses,
                                      pulse_s=self.pulse_s, on_cycle=feedback,
                                      should_stop=lambda: goal_handle.is_cancel_requested)
        except ValueError as exc:
            return team_trial.refused(f'from_start_poses false: {exc}')
        # the prediction from where the trial really started (row 0)
        predicted, why = team_trial.prediction_from(
            team, steps, None if request.from_start_poses else trial.rows[0])
        trial.predicted_fitness = predicted
        trial.times = [t0 + k * cycle_s for k in range(trial.steps + 1)]
        where = 'from the start poses' if request.from_start_poses else 'from where they stood'
        trial.message = (f'{trial.steps} gait cycles in-process {where}: {trial.end_reason}; '
                         f'fitness {trial.fitness:.1f}, predicted {predicted:.1f}'
                         f'{" (" + why + ")" if why else ""}, '
                         f'{trial.joint_pushes} joint pushes')
        return trial

    def destroy_node(self):
        for link in getattr(self, 'links', {}).values():
            link.emulator.stop()
        super().destroy_node()


def make_node(options):
    """The node, for ros_layer.run_node: a pty or link that cannot be made (OSError) is a
    start-up error of one line too."""
    try:
        return VirtualLab(options)
    except OSError as exc:
        raise ValueError(str(exc)) from None


def main(args=None):
    argv, ours = ros_layer.ros_argv(args)
    options = lab_api.build_parser().parse_args(ours)
    try:
        lab_api.check_options(options)
    except ValueError as exc:
        print(f'virtual_lab: {exc}', file=sys.stderr)
        return ros_layer.EXIT_USAGE
    sys.setswitchinterval(0.0005)   # the Stamps' threads never wait long for the GIL
    # three threads: lab/run_team's feedback and cancels flow while its trial runs
    return ros_layer.run_node('virtual_lab', lambda: make_node(options), argv, threads=3)


if __name__ == '__main__':
    sys.exit(main())

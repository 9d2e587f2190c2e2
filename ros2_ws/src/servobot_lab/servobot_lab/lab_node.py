"""virtual_lab: the colony space with virtual ServoBots behind emulated Stamps on ptys.

A thin rclpy layer over lab.Lab: each robot's StampEmulator (its own pty, `--link-a PATH`,
`--link-b PATH`) runs the shipped firmware's protocol, so `stamp_bridge --port PATH` drives it
exactly as hardware; every pulse the Stamp makes walks the robot through the leg model (paired
with the other robot's pulse of the same period, lab.stamp_pulse), and the robot's bumper is the
Stamp's contact switch. The bridges' robot_a/gait_cycle and robot_b/gait_cycle give each run's
schedule, on which the robots' endurance windows lie. The lab publishes what an overhead
tracker would see, serves reset / place, and runs gait sequences and team trials (the RunTeam
action lab/run_team) in-process, faster than real time.

    ./run servobot_bridge virtual_lab --link-a /tmp/servobot-a
    ./run servobot_bridge stamp_bridge --port /tmp/servobot-a --robot a
"""
import argparse
import math
import os
import sys
import threading
import time

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from geometry_msgs.msg import PoseStamped
from rcl_interfaces.msg import FloatingPointRange, IntegerRange, ParameterDescriptor
import rclpy
from rclpy.action import ActionServer, CancelResponse
from rclpy.callback_groups import ReentrantCallbackGroup
from rclpy.duration import Duration
from rclpy.exceptions import (
    InvalidParameterTypeException,
    InvalidParameterValueException,
    ParameterException,
)
from rclpy.executors import ExternalShutdownException, MultiThreadedExecutor
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from rclpy.utilities import remove_ros_args
from std_srvs.srv import Trigger

from servobot_bridge import frames, protocol
from servobot_bridge.emulator import StampEmulator
from servobot_msgs.action import RunTeam
from servobot_msgs.msg import GaitCycle
from servobot_msgs.srv import PlaceLab, RunGaits
from servobot_sim import team_trial
from servobot_sim.ros_params import unknown_parameter_error
from servobot_sim.team_trial import pose_msg, seconds_of
from servobot_sim.units import to_metres, to_units

from . import lab as lab_core
from . import leg_model

FRAME = 'arena'
MAX_HOLD_S = lab_core.HOLD_MAX_S   # s: a longer gap between two on_pulse calls is a stall
# Cameras publish best-effort and volatile: a late or slow subscriber gets the next frame.
TRACKER_QOS = QoSProfile(depth=10, history=HistoryPolicy.KEEP_LAST,
                         reliability=ReliabilityPolicy.BEST_EFFORT,
                         durability=DurabilityPolicy.VOLATILE)
# lab/run_team's feedback comes as fast as the lab runs: room for a paper trial's burst
FEEDBACK_QOS = QoSProfile(depth=team_trial.MAX_STEPS_PAPER + 1, history=HistoryPolicy.KEEP_LAST,
                          reliability=ReliabilityPolicy.RELIABLE,
                          durability=DurabilityPolicy.VOLATILE)
DEFAULTS = {'tracker_rate': 40.0, 'tracker_noise': 0.0, 'tracker_heading_noise': 0.0,
            'tracker_latency': 0.0, 'tracker_seed': 0, 'bumper_reach': 0.005}


def _float_range(low, high):
    return [FloatingPointRange(from_value=float(low), to_value=float(high), step=0.0)]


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
                                      bumper=lambda: node.lab.bumper(name))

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
        d = ParameterDescriptor
        self.declare_parameter('tracker_rate', DEFAULTS['tracker_rate'], d(
            description='Tracker poses per second and entity, Hz', read_only=True,
            floating_point_range=_float_range(1.0, 200.0)))
        self.declare_parameter('tracker_noise', DEFAULTS['tracker_noise'], d(
            description='Tracker position noise, sd in metres (0 = exact)', read_only=True,
            floating_point_range=_float_range(0.0, 0.5)))
        self.declare_parameter('tracker_heading_noise', DEFAULTS['tracker_heading_noise'], d(
            description='Tracker heading noise, sd in radians (0 = exact)', read_only=True,
            floating_point_range=_float_range(0.0, 1.0)))
        self.declare_parameter('tracker_latency', DEFAULTS['tracker_latency'], d(
            description='Seconds from capture to publication (stamps stay the capture time)',
            read_only=True, floating_point_range=_float_range(0.0, 5.0)))
        self.declare_parameter('tracker_seed', DEFAULTS['tracker_seed'], d(
            description='Seed of the tracker noise', read_only=True,
            integer_range=[IntegerRange(from_value=0, to_value=2 ** 31 - 1, step=1)]))
        self.declare_parameter('bumper_reach', DEFAULTS['bumper_reach'], d(
            description='The bumper closes this far (m) from a face of the box', read_only=True,
            floating_point_range=_float_range(0.0, 0.05)))
        unknown = unknown_parameter_error(self, DEFAULTS)
        if unknown:
            raise ValueError(unknown)
        value = {name: self.get_parameter(name).value for name in DEFAULTS}
        rate = value['tracker_rate']
        if not (isinstance(rate, float) and 1.0 <= rate <= 200.0):
            raise ValueError(f'tracker_rate = {rate!r} is out of range 1..200 Hz')
        reach = value['bumper_reach']
        if not (isinstance(reach, float) and 0.0 <= reach <= 0.05):
            raise ValueError(f'bumper_reach = {reach!r} is out of range 0..0.05 m')
        self.tracker = lab_core.Tracker(to_units(value['tracker_noise']),
                                        value['tracker_heading_noise'],
                                        value['tracker_latency'], value['tracker_seed'])
        config = lab_core.LabConfig(bumper_reach=to_units(reach))
        self.lab = lab_core.Lab(config, robots=options.robots,
                                model_config=options.model_config)
        self.baud = options.baud
        self.pulse_s = lab_core.fast_pulse_s(options.baud)
        self.lab.pulse_period = self.pulse_s
        self.pose_pubs = {name: self.create_publisher(PoseStamped, f'lab/robot_{name}/pose',
                                                      TRACKER_QOS)
                          for name in self.lab.robots}
        self.pose_pubs['box'] = self.create_publisher(PoseStamped, 'lab/box/pose', TRACKER_QOS)
        self.diag_pub = self.create_publisher(DiagnosticArray, '/diagnostics', 10)
        self.create_service(Trigger, 'lab/reset', self._on_reset)
        self.create_service(PlaceLab, 'lab/place', self._on_place)
        self.create_service(RunGaits, 'lab/run_gaits', self._on_run_gaits)
        # its own group and a multi-threaded executor: feedback and cancels flow while it runs
        self._run_team_busy = threading.Lock()
        self._run_team = ActionServer(
            self, RunTeam, 'lab/run_team', execute_callback=self._on_run_team,
            cancel_callback=lambda _goal: CancelResponse.ACCEPT,
            callback_group=ReentrantCallbackGroup(), feedback_pub_qos_profile=FEEDBACK_QOS)
        self.links = {}
        self._t0 = time.monotonic()
        self._state_t = {}
        for name, path in (('a', options.link_a), ('b', options.link_b)):
            if path:
                self.links[name] = RobotLink(self, name, path, options.baud)
        # the bridges' runs: endurance windows are their gait cycles (lab.set_schedule)
        self._schedule_runs = {}
        for name in self.links:
            self.create_subscription(GaitCycle, f'robot_{name}/gait_cycle',
                                     lambda msg, n=name: self._on_gait_cycle(n, msg),
                                     QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE,
                                                durability=DurabilityPolicy.VOLATILE))
        self.create_timer(1.0 / rate, quiet_after_shutdown(self._publish_poses))
        self.create_timer(1.0, quiet_after_shutdown(self._publish_diagnostics))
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
        if self._run_team_busy.locked():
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
        if self._run_team_busy.locked():   # the trial holds the lab: say so, do not wait
            return self._publish_status(DiagnosticStatus(
                level=DiagnosticStatus.OK, name='virtual_lab', hardware_id='lab',
                message='lab/run_team trial running'))
        snap = self.lab.snapshot()
        status = DiagnosticStatus(level=DiagnosticStatus.WARN if snap['ended']
                                  else DiagnosticStatus.OK, name='virtual_lab', hardware_id='lab')
        status.message = f'trial ended: {snap["ended"]}' if snap['ended'] else 'running'
        values = {'box': f'{to_metres(snap["box"][0]):.4f} {to_metres(snap["box"][1]):.4f}',
                  'joint_pushes': snap['joint_pushes'], 'pulse_s': self.pulse_s}
        holds = snap['holds']   # the serial path's pairing of the two Stamps' pulses
        values.update(holds_paired=holds['paired'], holds_alone=holds['alone'],
                      worst_pair_gap_ms=f'{holds["worst_pair_gap"] * 1e3:.1f}',
                      longest_hold_ms=f'{holds["longest"] * 1e3:.1f}')
        for name, r in snap['robots'].items():
            x, y, h = r['pose']
            values[f'robot_{name}_pose'] = f'{to_metres(x):.4f} {to_metres(y):.4f} {h:.4f}'
            for key in ('endurance', 'cycles', 'bumper', 'pushes'):
                values[f'robot_{name}_{key}'] = r[key]
            link = self.links.get(name)
            if link is not None:
                # the bridge run whose gait cycles its endurance windows follow (0: none yet)
                values[f'robot_{name}_schedule_run'] = self._schedule_runs.get(name, 0)
                counts = link.emulator.counts
                values[f'robot_{name}_frames'] = len(link.emulator.frames)
                values[f'robot_{name}_stamp_pulses'] = counts.get('pulses', 0)
                values[f'robot_{name}_stamp_timeouts'] = counts.get('timeouts', 0)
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
        if self._run_team_busy.locked():   # the trial holds the lab: the run's next cycle retries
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
        if self._run_team_busy.locked():
            return ('a lab/run_team trial is running and holds the lab until it ends; cancel '
                    'it first')
        return None

    def _on_place(self, request, response):
        try:
            busy = self._trial_refusal()
            if busy:
                raise ValueError(busy)
            placement = placement_from_request(request)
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
        response.gaits_run = list(run.gaits)
        response.box_contact = list(run.contact)
        response.robot_contact = list(run.robot_contact)
        response.end_reason = run.end_reason
        response.success = True
        response.message = (f'ran {run.cycles} gait cycles of robot {request.robot} in-process'
                            + (f'; ended: {run.end_reason}' if run.end_reason else ''))
        return response

    def _on_run_team(self, goal_handle):
        """RunTeam in-process (lab.run_team): both robots in lockstep at the Stamp's pulse
        period, faster than real time, no serial link and no /clock. Stamps are the call's
        time plus the simulated time of each gait cycle. Robots on serial links stand meanwhile
        (the trial holds the lab)."""
        if not self._run_team_busy.acquire(blocking=False):
            return team_trial.finish_goal(goal_handle, team_trial.refused(
                'a lab/run_team trial is running; one at a time'), RunTeam.Result)
        log = self.get_logger()
        try:
            record = self._run_team_trial(goal_handle)
        except Exception as exc:   # a bad goal must never take the lab down
            log.error(f'lab/run_team failed: {type(exc).__name__}: {exc}')
            record = team_trial.refused(f'internal error: {type(exc).__name__}: {exc}')
        finally:
            self._run_team_busy.release()
        if record.steps:
            time.sleep(team_trial.FEEDBACK_GRACE)   # let the last feedback reach the client
        if record.success:
            log.info(f'lab/run_team: {record.message}')
        else:
            log.warning(f'lab/run_team: {record.end_reason}: {record.message}')
        return team_trial.finish_goal(goal_handle, record, RunTeam.Result)

    def _run_team_trial(self, goal_handle):
        request = goal_handle.request
        try:
            team, steps = team_trial.check_goal(request)
            for name, genes in (('a', team.genes_a), ('b', team.genes_b)):
                if genes is not None and name not in self.lab.robots:
                    raise ValueError(f'team.robot_{name}: robot {name} is not in this lab '
                                     f'(--robots {",".join(self.lab.robots)})')
        except ValueError as exc:
            return team_trial.refused(str(exc))
        predicted = team_trial.predicted_fitness(team, steps)
        t0 = self.get_clock().now().nanoseconds * 1e-9
        cycle_s = frames.PULSES_PER_CYCLE * self.pulse_s

        def feedback(step, lab, contact):
            poses = lab.poses()
            poses['box'] = poses['box'][:2]
            goal_handle.publish_feedback(team_trial.feedback_msg(
                RunTeam.Feedback, step, poses, t0 + step * cycle_s, contact))
        trial = lab_core.run_team(self.lab, team.genes_a, team.genes_b, max_steps=steps,
                                  from_start_poses=request.from_start_poses,
                                  pulse_s=self.pulse_s, on_cycle=feedback,
                                  should_stop=lambda: goal_handle.is_cancel_requested)
        trial.predicted_fitness = predicted
        trial.times = [t0 + k * cycle_s for k in range(trial.steps + 1)]
        where = 'from the start poses' if request.from_start_poses else 'from where they stood'
        trial.message = (f'{trial.steps} gait cycles in-process {where}: {trial.end_reason}; '
                         f'fitness {trial.fitness:.1f}, predicted {predicted:.1f}, '
                         f'{trial.joint_pushes} joint pushes')
        return trial

    def destroy_node(self):
        for link in getattr(self, 'links', {}).values():
            link.emulator.stop()
        super().destroy_node()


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


def placement_from_request(request):
    """Lab.place keywords (arena units) from a PlaceLab request (metres); ValueError names the
    request's field."""
    out = {'robot_a': None, 'robot_b': None, 'box': None}
    for flag, field in (('set_robot_a', 'robot_a'), ('set_robot_b', 'robot_b'),
                        ('set_box', 'box')):
        if not getattr(request, flag):
            continue
        pose = getattr(request, field)
        for key in ('x', 'y', 'heading'):
            value = getattr(pose, key)
            if not math.isfinite(value):
                raise ValueError(f'{field}.{key} = {value!r} must be a finite number')
        out[field] = (to_units(pose.x), to_units(pose.y), pose.heading)
    return out


def build_parser():
    parser = argparse.ArgumentParser(
        prog='virtual_lab',
        description='The virtual ServoBot lab: the 2.5 x 2.5 m arena, the box and one or two '
                    'leg-model ServoBots, each behind an emulated BASIC Stamp on its own pty. '
                    'Publishes lab/robot_a/pose, lab/robot_b/pose, lab/box/pose (tracker view, '
                    'metres); services lab/reset, lab/place, lab/run_gaits; action '
                    'lab/run_team (servobot_msgs/RunTeam, in-process).')
    parser.add_argument('--link-a', help="keep robot a's Stamp behind a symlink at this path "
                        '(give it to stamp_bridge --port)')
    parser.add_argument('--link-b', help='likewise for robot b')
    parser.add_argument('--robots', default='a,b',
                        help='robots in the lab: a, b or a,b (default a,b); a robot without a '
                             'link moves only in lab/run_gaits')
    parser.add_argument('--baud', type=int, default=protocol.DEFAULT_BAUD,
                        help=f"the Stamps' line rate, 4800 or 9600 (default "
                             f'{protocol.DEFAULT_BAUD}); give the bridges the same')
    parser.add_argument('--model', help='robot model YAML (default: the shipped '
                        f'config/{leg_model.CONFIG_FILE})')
    return parser


def check_options(options):
    robots = tuple(r.strip() for r in options.robots.split(',') if r.strip())
    if not robots or len(set(robots)) != len(robots) or any(r not in 'ab' or len(r) != 1
                                                            for r in robots):
        raise ValueError(f'--robots = {options.robots!r} must be a, b or a,b')
    options.robots = robots
    protocol.check_baud(options.baud, '--baud')
    for name in ('a', 'b'):
        path = getattr(options, f'link_{name}')
        if path is None:
            continue
        if name not in robots:
            raise ValueError(f'--link-{name}: robot {name} is not in --robots {options.robots}')
        folder = os.path.dirname(os.path.abspath(path)) or '.'
        if not os.path.isdir(folder):
            raise ValueError(f'--link-{name} = {path!r}: folder {folder} does not exist')
        if os.path.exists(path) and not os.path.islink(path):
            raise ValueError(f'--link-{name} = {path!r} exists and is not a symlink; refusing '
                             'to replace it')
    if options.link_a and options.link_b and \
            os.path.abspath(options.link_a) == os.path.abspath(options.link_b):
        raise ValueError('--link-a and --link-b must be different paths')
    options.model_config = leg_model.load_model_config(options.model)
    return options


def main(args=None):
    argv = sys.argv if args is None else args
    options = build_parser().parse_args(remove_ros_args(args=argv)[1:])
    try:
        check_options(options)
    except ValueError as exc:
        print(f'virtual_lab: {exc}', file=sys.stderr)
        return 2
    sys.setswitchinterval(0.0005)   # the Stamps' threads never wait long for the GIL
    rclpy.init(args=argv)
    try:
        node = VirtualLab(options)
    except (ValueError, OSError, ParameterException, InvalidParameterValueException,
            InvalidParameterTypeException) as exc:
        print(f'virtual_lab: {" ".join(str(exc).split())}', file=sys.stderr)
        rclpy.try_shutdown()
        return 2
    except KeyboardInterrupt:   # Ctrl-C before the node was up: as quiet as one after
        rclpy.try_shutdown()
        return 0
    executor = MultiThreadedExecutor(num_threads=3)
    executor.add_node(node)
    try:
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


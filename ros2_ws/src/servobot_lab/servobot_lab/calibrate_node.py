"""calibrate over ROS: a running stamp_bridge walks the robot, a tracker or a tape measure says
where it went, and calibrate.py's measurement logic turns that into a gait table.

- GaitCommand(turn, repetitions) on the bridge's gait_command topic runs each repetition; the
  bridge's activation_frame topic tells when each gait cycle began (its pulse-0 frames, stamped
  when they were sent), so the cycle boundaries are exact whatever the link's timing.
- The tracker (geometry_msgs/PoseStamped in metres, best-effort and volatile as cameras
  publish; the virtual lab's lab/robot_<r>/pose) gives the pose at each boundary, interpolated
  between the samples that bracket it.
- --manual: no tracker; the user types the pose (cm, degrees) at rest, after one cycle, and
  after a second run (calibrate.steady_from_endpoints).
- --lab puts the robot back through the virtual lab's lab/place before every run; --fast runs
  the gaits through lab/run_gaits instead of a bridge (in-process in the lab, faster).

The `calibrate` command (calibrate_cli.py) calls main here for every mode but --in-process.
"""
import bisect
import math
import sys
import time

from geometry_msgs.msg import PoseStamped
import rclpy
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

from servobot_msgs.msg import ActivationFrame, GaitCommand, Gene, PlanarPose
from servobot_msgs.srv import PlaceLab, RunGaits
from servobot_sim import ros_layer, ros_names
from servobot_sim.poses import wrap_angle, yaw_of
from servobot_sim.units import to_metres, to_units

from . import calibrate

SETTLE_S = 0.5         # rest before each run: every servo has arrived (0.32 s for 90 deg)
TRACKER_GAP_S = 0.25   # two tracker samples further apart than this cannot place a boundary
FRAMES = QoSProfile(depth=200, history=HistoryPolicy.KEEP_LAST,
                    reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.VOLATILE)


def _seconds(stamp):
    return stamp.sec + stamp.nanosec * 1e-9


def interpolate(samples, t, gap=TRACKER_GAP_S):
    """The pose (x, y, heading) at time t from samples [(t, x, y, heading)] sorted by t."""
    times = [s[0] for s in samples]
    i = bisect.bisect_left(times, t)
    if i < len(samples) and samples[i][0] == t:
        return samples[i][1:]
    if i == 0 or i == len(samples):
        raise RuntimeError(f'no tracker pose around t = {t:.3f} (samples from '
                           f'{times[0] if times else float("nan"):.3f} to '
                           f'{times[-1] if times else float("nan"):.3f})')
    (t0, x0, y0, h0), (t1, x1, y1, h1) = samples[i - 1], samples[i]
    if t1 - t0 > gap:
        raise RuntimeError(f'the tracker was silent for {t1 - t0:.2f} s around a gait cycle '
                           f'boundary (t = {t:.3f}); more than {gap} s cannot be bridged')
    f = (t - t0) / (t1 - t0)
    dh = wrap_angle(h1 - h0)
    return x0 + f * (x1 - x0), y0 + f * (y1 - y0), h0 + f * dh


class CalibrateNode(Node):

    def __init__(self, options, start):
        super().__init__('calibrate')
        self.options = options
        self.robot = options.robot
        self.start = start
        self.timeout = options.timeout
        self.executor_ = SingleThreadedExecutor(context=self.context)
        self.executor_.add_node(self)
        self.frames = []    # (stamp s, pulse, gait)
        self.poses = []     # (stamp s, x, y, heading) in units
        self.gait_pub = self.create_publisher(GaitCommand, options.gait_topic,
                                              ros_layer.COMMANDS)
        if not options.fast:
            self.create_subscription(ActivationFrame, options.frame_topic, self._on_frame,
                                     FRAMES)
        if not options.manual and not options.fast:
            topic = options.pose_topic or ros_names.LAB_POSE_TOPICS[self.robot]
            self.pose_topic = topic
            self.create_subscription(PoseStamped, topic, self._on_pose, ros_layer.TRACKER)
        self.place_client = self.create_client(PlaceLab, ros_names.LAB_PLACE)
        self.run_client = self.create_client(RunGaits, ros_names.LAB_RUN_GAITS)

    # --- plumbing
    def _on_frame(self, msg):
        self.frames.append((_seconds(msg.header.stamp), msg.pulse, msg.gait))
        del self.frames[:-5000]

    def _on_pose(self, msg):
        t = _seconds(msg.header.stamp)
        sample = (t, to_units(msg.pose.position.x), to_units(msg.pose.position.y),
                  yaw_of(msg.pose.orientation))
        if self.poses and t < self.poses[-1][0]:
            bisect.insort(self.poses, sample)
        else:
            self.poses.append(sample)
        del self.poses[:-20000]

    def now_s(self):
        return self.get_clock().now().nanoseconds * 1e-9

    def spin_until(self, predicate, timeout, what):
        end = time.monotonic() + timeout
        while not predicate():
            if time.monotonic() > end:
                raise RuntimeError(f'timed out after {timeout:g} s waiting for {what}')
            self.executor_.spin_once(timeout_sec=0.02)

    def spin_for(self, seconds):
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            self.executor_.spin_once(timeout_sec=0.02)

    def call(self, client, request, what):
        if not client.wait_for_service(timeout_sec=self.timeout):
            raise RuntimeError(f'no {client.srv_name} service within {self.timeout:g} s: is '
                               'virtual_lab running?')
        future = client.call_async(request)
        self.spin_until(future.done, self.timeout, what)
        return future.result()

    # --- the lab's services
    def place(self):
        request = PlaceLab.Request(rest_legs=True)
        setattr(request, f'set_robot_{self.robot}', True)
        x, y, heading = self.start
        setattr(request, f'robot_{self.robot}',
                PlanarPose(x=to_metres(x), y=to_metres(y), heading=heading))
        response = self.call(self.place_client, request, 'lab/place')
        if not response.success:
            raise RuntimeError(f'lab/place refused the start pose --start {to_metres(x):g},'
                               f'{to_metres(y):g},{math.degrees(heading):g} (metres, degrees): '
                               f'{response.message}')

    def run_in_lab(self, gait, cycles):
        request = RunGaits.Request(robot=self.robot, rest_legs=True,
                                   gaits=[Gene(turn=gait, repetitions=cycles)])
        response = self.call(self.run_client, request, 'lab/run_gaits')
        if not response.success:
            raise RuntimeError(f'lab/run_gaits refused: {response.message}')
        calibrate.check_lab_run(gait, response.end_reason, response.box_contact,
                                'give --start a pose', response.robot_contact)
        return [(to_units(p.pose.position.x), to_units(p.pose.position.y),
                 yaw_of(p.pose.orientation)) for p in response.robot_path]

    # --- the bridge
    def wait_idle(self):
        """The bridge is sending stand-still frames, and has been for SETTLE_S."""
        self.spin_until(lambda: self.frames, self.timeout,
                        f'activation frames on {self.options.frame_topic} (is stamp_bridge '
                        'running, and on this topic?)')

        def idle():
            recent = [f for f in self.frames if f[0] > self.now_s() - SETTLE_S]
            return self.frames[-1][2] == 0 and recent and all(f[2] == 0 for f in recent)
        self.spin_until(idle, self.timeout + 31 * 0.75, 'the bridge to stand still')

    def run_gait_command(self, gait, cycles):
        """Run `cycles` gait cycles of `gait` from rest; the stamps of its cycle boundaries."""
        self.wait_idle()
        t_cmd = self.now_s()
        msg = GaitCommand(turn=gait, repetitions=cycles)
        msg.header.stamp = self.get_clock().now().to_msg()
        self.gait_pub.publish(msg)

        def starts():
            after = [f for f in self.frames if f[0] >= t_cmd]
            first = next((i for i, f in enumerate(after) if f[1] == 0 and f[2] == gait), None)
            if first is None:
                return None
            bounds = [f[0] for f in after[first:] if f[1] == 0]
            if len(bounds) < cycles + 1:
                return None
            ran = [f for f in after[first:] if bounds[0] <= f[0] < bounds[cycles]]
            return bounds[:cycles + 1], ran
        result = []

        def done():
            got = starts()
            if got:
                result.append(got)
            return bool(got)
        self.spin_until(done, self.timeout + (cycles + 2) * 29 * 0.05,
                        f'{cycles} gait cycles of gait {gait} from the bridge')
        bounds, ran = result[0]
        wrong = [f for f in ran if f[2] != gait]
        if wrong or len(ran) != cycles * 29:
            raise RuntimeError(f'gait {gait}: the bridge ran {len(ran)} frames, '
                               f'{len(wrong)} of another gait, where {cycles} x 29 of gait '
                               f'{gait} were asked for (another command source on '
                               f'{self.options.gait_topic}?)')
        return bounds

    def poses_at(self, stamps):
        last = stamps[-1] + 0.1
        self.spin_until(lambda: self.poses and self.poses[-1][0] >= last, self.timeout,
                        f"tracker poses on {self.pose_topic} up to the run's end")
        return [interpolate(self.poses, t) for t in stamps]

    def prompt(self, text):
        print(text, flush=True)
        try:
            return input('> ')
        except EOFError:
            raise RuntimeError('no input (stdin is closed): answer the prompts at a terminal '
                               '(or let --lab place the robot in the virtual lab)') from None


class TrackerSource(calibrate.Source):
    """Through the bridge, poses from the tracker topic."""

    def __init__(self, node, lab):
        self.node = node
        self.lab = lab
        self.ready = False
        self.name = f'tracker {node.pose_topic} via stamp_bridge'
        if lab:
            self.name += ', placed by lab/place'

    def reposition(self, gait, repetition):
        if not self.ready:   # the bridge and the tracker are up before anyone is asked a thing
            self.node.wait_idle()
            self.node.spin_until(lambda: self.node.poses, self.node.timeout,
                                 f'tracker poses on {self.node.pose_topic}')
            self.ready = True
        if self.lab:
            self.node.place()
            self.node.spin_for(SETTLE_S)
        elif repetition == 0:
            self.node.prompt(f'gait {gait}: put robot {self.node.robot} back at its start mark '
                             '(with room ahead), then press Enter')

    def run(self, gait, cycles):
        stamps = self.node.run_gait_command(gait, cycles)
        return calibrate.steady_cycles(self.node.poses_at(stamps))


class FastSource(calibrate.Source):
    """The virtual lab's lab/run_gaits: no bridge, faster than real time."""

    name = 'virtual lab lab/run_gaits'

    def __init__(self, node):
        self.node = node

    def reposition(self, gait, repetition):
        self.node.place()

    def run(self, gait, cycles):
        return calibrate.steady_cycles(self.node.run_in_lab(gait, cycles))


def read_pose(node, what):
    """x, y (cm = arena units) and heading (degrees) typed by the user, as (x, y, rad)."""
    while True:
        text = node.prompt(f"{what}: type the robot's pose as x_cm, y_cm, heading_deg "
                           '(heading counter-clockwise from your +x mark)')
        try:
            x, y, heading = (float(v) for v in text.replace(' ', '').split(','))
            if not all(math.isfinite(v) for v in (x, y, heading)):
                raise ValueError
        except ValueError:
            print(f'  {text!r} is not three numbers x_cm, y_cm, heading_deg; again', flush=True)
            continue
        return x, y, math.radians(heading)


class ManualSource(calibrate.Source):
    """Through the bridge, poses typed at prompts (a tape measure and a protractor)."""

    name = 'tape measure via stamp_bridge'
    per_repetition = True

    def __init__(self, node):
        self.node = node

    def run(self, gait, cycles):
        self.node.wait_idle()   # the bridge is up, and the robot rests, before it is measured
        rest = read_pose(self.node, f'gait {gait}: the robot stands at rest')
        self.node.run_gait_command(gait, 1)
        first = read_pose(self.node, f'gait {gait}: after one cycle')
        self.node.run_gait_command(gait, cycles)
        after = read_pose(self.node, f'gait {gait}: after {cycles} more cycles')
        return [calibrate.steady_from_endpoints(rest, first, after, cycles)]


def main(options, gaits, start, ros_args=(), command=None):
    rclpy.init(args=['calibrate', *ros_args])
    node = None
    try:
        node = CalibrateNode(options, start)
        if options.fast:
            mode, factory = 'fast', lambda: (FastSource(node), {})
        elif options.manual:
            mode, factory = 'manual', lambda: (ManualSource(node), {})
        else:
            mode = 'tracker-lab' if options.lab else 'tracker'
            factory = lambda: (TrackerSource(node, options.lab), {})  # noqa: E731
        return calibrate.measure(options, gaits, start, mode, factory, command=command)
    except (KeyboardInterrupt, ExternalShutdownException):
        print('calibrate: interrupted; run the same command again to resume', file=sys.stderr)
        return 130
    finally:
        if node is not None:
            node.destroy_node()
        rclpy.try_shutdown()


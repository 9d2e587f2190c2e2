"""calibrate over ROS: a running stamp_bridge walks the robot, a tracker or a tape measure says
where it went, and calibrate.py's measurement logic turns that into a gait table.

- GaitCommand(turn, repetitions) on the bridge's gait_command topic runs each repetition (a
  sequence of gaits: each next command sent while the last cycle of the one before runs); the
  bridge's activation_frame topic tells when each gait cycle began (its pulse-0 frames, stamped
  when they were sent), so the cycle boundaries are exact whatever the link's timing.
- The tracker (geometry_msgs/PoseStamped in metres, best-effort and volatile as cameras
  publish; the virtual lab's lab/robot_<r>/pose) gives the pose at each boundary, interpolated
  between the samples that bracket it.
- --manual: no tracker; the user types the pose (cm, degrees) at rest, after one cycle, and
  after a second run (calibrate.steady_from_endpoints).
- --lab puts the robot back through the virtual lab's lab/place before every run; --fast runs
  the gaits through lab/run_gaits instead of a bridge (in-process in the lab, faster).

The sources that turn these into poses are calibrate_sources.py's. The `calibrate` command
(calibrate_cli.py) calls main here for every mode but --in-process.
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
from servobot_sim import genes, ros_layer, ros_names
from servobot_sim.poses import yaw_of
from servobot_sim.units import to_metres, to_units

from . import calibrate
from .calibrate_sources import SETTLE_S, FastSource, ManualSource, TrackerSource, interpolate

FRAMES = QoSProfile(depth=200, history=HistoryPolicy.KEEP_LAST,
                    reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.VOLATILE)


def _seconds(stamp):
    return stamp.sec + stamp.nanosec * 1e-9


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
        self.frames.append((_seconds(msg.header.stamp), msg.pulse,
                            genes.gait_code(msg.gait, msg.speed)))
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

    def run_in_lab(self, sequence):
        request = RunGaits.Request(robot=self.robot, rest_legs=True,
                                   gaits=[Gene(turn=genes.gait_turn(g), repetitions=r,
                                               speed=genes.gait_speed(g))
                                          for g, r in sequence])
        response = self.call(self.run_client, request, 'lab/run_gaits')
        if not response.success:
            raise RuntimeError(f'lab/run_gaits refused: {response.message}')
        calibrate.check_lab_run(calibrate.describe(sequence), response.end_reason,
                                response.box_contact, 'give --start a pose',
                                response.robot_contact)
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
        return self.run_gait_sequence([(gait, cycles)])

    def run_gait_sequence(self, sequence):
        """Run a sequence [(gait, repetitions)] from rest, gait after gait with no stand-still
        between them; the stamps of its cycle boundaries. Each next GaitCommand is sent while
        the previous command's last cycle runs, so it takes over at that cycle's end (the
        GaitCommand rule, servobot_sim.gait_command)."""
        self.wait_idle()
        t_cmd = self.now_s()
        expected = calibrate.expand(sequence)
        cycles = len(expected)
        ends = [sum(r for _, r in sequence[:i + 1]) for i in range(len(sequence))]

        def cycle_starts():
            after = [f for f in self.frames if f[0] >= t_cmd]
            first = next((i for i, f in enumerate(after) if f[1] == 0 and f[2] == expected[0]),
                         None)
            if first is None:
                return [], []
            return [f for f in after[first:] if f[1] == 0], after[first:]

        def publish(gait, repetitions):
            msg = GaitCommand(turn=genes.gait_turn(gait), repetitions=repetitions,
                              speed=genes.gait_speed(gait))
            msg.header.stamp = self.get_clock().now().to_msg()
            self.gait_pub.publish(msg)

        publish(*sequence[0])
        for i, (gait, repetitions) in enumerate(sequence[1:]):
            # the previous command's last cycle has started: the next one follows it
            self.spin_until(lambda i=i: len(cycle_starts()[0]) >= ends[i], self.timeout
                            + (ends[i] + 2) * 29 * 0.05, f'gait cycle {ends[i]} of the run '
                            f'{calibrate.describe(sequence)} from the bridge')
            publish(gait, repetitions)
        result = []

        def done():
            starts, frames = cycle_starts()
            if len(starts) < cycles + 1:
                return False
            result.append(([f[0] for f in starts[:cycles + 1]],
                           [f for f in frames if starts[0][0] <= f[0] < starts[cycles][0]]))
            return True
        self.spin_until(done, self.timeout + (cycles + 2) * 29 * 0.05,
                        f'{cycles} gait cycles of {calibrate.describe(sequence)} from the bridge')
        bounds, ran = result[0]
        want = [g for g in expected for _ in range(29)]
        if [f[2] for f in ran] != want:
            wrong = next(i for i, (f, g) in enumerate(zip(ran + [None] * len(want), want))
                         if f is None or f[2] != g)
            raise RuntimeError(f'gait {calibrate.describe(sequence)}: the bridge ran {len(ran)} '
                               f'frames where {len(want)} were asked for, frame {wrong} of '
                               f'another gait (a command that came too late, so the robot '
                               f'stood between gaits, or another command source on '
                               f'{self.options.gait_topic})')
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


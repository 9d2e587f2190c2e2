"""stamp_bridge: run gait commands and CGA chromosomes on a ServoBot through its BASIC Stamp II.

A thin rclpy layer: commands go to commands.Commander, frames come from frames.GaitTable, and
link.StampLink does the serial I/O and the 25 ms clock in its own thread.

    ros2 run servobot_bridge stamp_bridge --port /dev/ttyUSB0 --robot a
    ./run servobot_bridge stamp_bridge --dry-run --gait 16 --repetitions 3
"""
import argparse
import sys
import time

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from rcl_interfaces.msg import (
    FloatingPointRange,
    IntegerRange,
    ParameterDescriptor,
    SetParametersResult,
)
import rclpy
from rclpy.duration import Duration
from rclpy.exceptions import ParameterException
from rclpy.executors import ExternalShutdownException
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from rclpy.utilities import remove_ros_args
from std_msgs.msg import Bool

from servobot_msgs.msg import ActivationFrame, Chromosome, GaitCommand, Team
from servobot_sim import genes
from servobot_sim.ros_params import unknown_parameter_error

from . import protocol
from .commands import COMMAND_TIMEOUT_MAX, COMMAND_TIMEOUT_MIN, Commander, check_command_timeout
from .frames import load_gait_table
from .link import StampLink

ROBOTS = {'a': Chromosome.ROBOT_A, 'b': Chromosome.ROBOT_B}
DEFAULTS = {'port': '/dev/ttyUSB0', 'baud': 9600, 'robot': 'a', 'command_timeout': 2.0,
            'reconnect_backoff_max': 0.5, 'realtime_priority': 10}
READ_ONLY = ('port', 'baud', 'robot', 'reconnect_backoff_max', 'realtime_priority')
ERROR_RECENT = 5.0   # s: a serial error this recent makes the diagnostics WARN


def check_robot(robot, field='robot') -> str:
    if robot not in ROBOTS:
        raise ValueError(f'{field} = {robot!r} is an unknown robot (allowed: a, b)')
    return robot


def check_backoff(value, field='reconnect_backoff_max') -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) \
            or not 0.05 <= float(value) <= 2.0:
        raise ValueError(f'{field} = {value!r} is out of range 0.05..2 s')
    return float(value)


def check_priority(value, field='realtime_priority') -> int:
    if isinstance(value, bool) or not isinstance(value, int) or not 0 <= value <= 99:
        raise ValueError(f'{field} = {value!r} is out of range 0..99')
    return value


class StampBridge(Node):

    def __init__(self, options):
        overrides = [Parameter(name, value=getattr(options, name)) for name in DEFAULTS
                     if getattr(options, name, None) is not None]
        super().__init__('stamp_bridge', parameter_overrides=overrides)
        self.declare_parameter('port', DEFAULTS['port'], ParameterDescriptor(
            description='Serial device of the Stamp (e.g. /dev/serial/by-id/...); read-only',
            read_only=True))
        self.declare_parameter('baud', DEFAULTS['baud'], ParameterDescriptor(
            description='Line rate, 4800 or 9600 (the exchange must fit a 25 ms pulse)',
            integer_range=[IntegerRange(from_value=4800, to_value=9600, step=4800)],
            read_only=True))
        self.declare_parameter('robot', DEFAULTS['robot'], ParameterDescriptor(
            description="Which robot this bridge drives: 'a' or 'b' (Chromosome.ROBOT_A/B)",
            read_only=True))
        self.declare_parameter('command_timeout', DEFAULTS['command_timeout'],
                               ParameterDescriptor(
            description='Seconds a chromosome/team keeps running without a chromosome, team '
                        'or box_contact message; then stand still',
            floating_point_range=[FloatingPointRange(from_value=COMMAND_TIMEOUT_MIN,
                                                     to_value=COMMAND_TIMEOUT_MAX)]))
        self.declare_parameter('reconnect_backoff_max', DEFAULTS['reconnect_backoff_max'],
                               ParameterDescriptor(
            description='Longest wait between reopen attempts after a serial fault, s',
            floating_point_range=[FloatingPointRange(from_value=0.05, to_value=2.0)],
            read_only=True))
        self.declare_parameter('realtime_priority', DEFAULTS['realtime_priority'],
                               ParameterDescriptor(
            description='SCHED_FIFO priority of the serial thread, if the OS allows it '
                        '(0 = normal scheduling)',
            integer_range=[IntegerRange(from_value=0, to_value=99, step=1)], read_only=True))
        unknown = unknown_parameter_error(self, DEFAULTS)
        if unknown:
            raise ValueError(unknown)
        param = self.get_parameter
        self.port = param('port').value
        if not isinstance(self.port, str) or not self.port:
            raise ValueError(f'port = {self.port!r} must be a device path')
        self.baud = protocol.check_baud(param('baud').value)
        self.robot = check_robot(param('robot').value)
        self.robot_id = ROBOTS[self.robot]
        timeout = check_command_timeout(param('command_timeout').value)
        backoff = check_backoff(param('reconnect_backoff_max').value)
        priority = check_priority(param('realtime_priority').value)
        self.add_on_set_parameters_callback(self._on_set_parameters)

        self.gaits = load_gait_table()
        self.commander = Commander(self.gaits, timeout)
        self.rejected = 0
        self.last_rejection = ''
        self._stops_logged = 0

        command_qos = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE,
                                 durability=DurabilityPolicy.VOLATILE)
        # The evolver's elite team is a last-value topic: late joiners get the current one.
        team_qos = QoSProfile(depth=1, history=HistoryPolicy.KEEP_LAST,
                              reliability=ReliabilityPolicy.RELIABLE,
                              durability=DurabilityPolicy.TRANSIENT_LOCAL)
        self.create_subscription(GaitCommand, 'gait_command', self._on_gait_command,
                                 command_qos)
        self.create_subscription(Chromosome, 'chromosome', self._on_chromosome, command_qos)
        self.create_subscription(Team, 'team', self._on_team, team_qos)
        self.create_subscription(Bool, 'box_contact', self._on_box_contact, command_qos)
        self.frame_pub = self.create_publisher(ActivationFrame, 'activation_frame',
                                               QoSProfile(depth=100))
        self.diag_pub = self.create_publisher(DiagnosticArray, '/diagnostics', 10)
        self.create_timer(1.0, self._publish_diagnostics)   # few wakeups: the GIL stays free

        if getattr(options, 'gait', None) is not None:
            self.commander.run_gait(options.gait, options.repetitions, time.monotonic())
        log = self.get_logger()
        self.link = StampLink(self.port, self.baud, self.commander.next_frame,
                              self.gaits.stand_still, on_frame=self._on_frame_sent,
                              on_event=self._on_link_event, backoff_max=backoff,
                              realtime_priority=priority)
        self.link.start()
        log.info(f'robot {self.robot} on {self.port} at {self.baud} baud; one frame every '
                 f'{protocol.PULSE_PERIOD * 1000:g} ms; command_timeout {timeout:g} s')

    # --- commands (executor thread)
    def _reject(self, topic, exc):
        self.rejected += 1
        self.last_rejection = f'{topic}: {exc}'
        self.get_logger().warning(f'rejected {topic}, not sent: {exc}')

    def _on_gait_command(self, msg):
        try:
            self.commander.run_gait(msg.turn, msg.repetitions, time.monotonic())
        except ValueError as exc:
            self._reject('gait_command', exc)
            return
        self.get_logger().info(f'gait_command: gait {msg.turn} for {msg.repetitions} cycles')

    def _genes_of(self, chromosome, field):
        if chromosome.robot not in ROBOTS.values():
            raise ValueError(f'{field}.robot = {chromosome.robot} is an unknown robot '
                             f'(allowed: {Chromosome.ROBOT_A} = a, {Chromosome.ROBOT_B} = b)')
        if chromosome.robot != self.robot_id:
            other = 'ab'[chromosome.robot]
            raise ValueError(f'{field}.robot = {chromosome.robot} is robot {other}; this '
                             f'bridge drives robot {self.robot}')
        return genes.genes_from_cycles(chromosome.approach_cycle, chromosome.push_cycle, field)

    def _run_chromosome(self, chromosome, field):
        try:
            started = self.commander.run_chromosome(self._genes_of(chromosome, field),
                                                    time.monotonic())
        except ValueError as exc:
            self._reject(field.split('.')[0], exc)
            return
        if started:
            self.get_logger().info(f'{field}: running chromosome {chromosome.id} of robot '
                                   f'{self.robot} (approach cycle first)')

    def _on_chromosome(self, msg):
        self._run_chromosome(msg, 'chromosome')

    def _on_team(self, msg):
        self._run_chromosome(msg.robot_a if self.robot == 'a' else msg.robot_b,
                             f'team.robot_{self.robot}')

    def _on_box_contact(self, msg):
        self.commander.box_contact(bool(msg.data), time.monotonic())

    def _on_set_parameters(self, params):
        for p in params:
            if p.name in READ_ONLY:
                return SetParametersResult(successful=False,
                                           reason=f'{p.name} is read-only: restart the bridge')
            if p.name == 'command_timeout':
                try:
                    check_command_timeout(p.value)
                except ValueError as exc:
                    return SetParametersResult(successful=False, reason=str(exc))
        for p in params:
            if p.name == 'command_timeout':
                self.commander.set_command_timeout(p.value)
        return SetParametersResult(successful=True)

    def _log_stops(self):
        if self.commander.stops != self._stops_logged:
            self._stops_logged = self.commander.stops
            self.get_logger().warning(f'standing still: {self.commander.last_stop_reason}')

    # --- from the serial thread
    def _on_frame_sent(self, frame, t_sent):
        if not self.context.ok():
            return   # shutting down: the final stand-still frame is not published
        msg = ActivationFrame()
        msg.header.stamp = (self.get_clock().now()
                            - Duration(seconds=time.monotonic() - t_sent)).to_msg()
        msg.robot = self.robot_id
        msg.servos = frame.servos
        msg.pulse = frame.pulse
        msg.gait = frame.gait
        self.frame_pub.publish(msg)

    def _on_link_event(self, level, message):
        if not self.context.ok():   # after Ctrl-C rosout is gone; the console is not
            print(f'[{level.upper()}] [stamp_bridge]: {message}', file=sys.stderr)
            return
        if level == 'warn':   # one call site per severity: rclpy requires it
            self.get_logger().warning(message)
        else:
            self.get_logger().info(message)

    def _publish_diagnostics(self):
        self._log_stops()
        stats = self.link.stats()
        state = stats['link_state']
        recent = 0 <= stats['last_error_age'] < ERROR_RECENT
        if state == 'disconnected':
            level = DiagnosticStatus.ERROR
        elif state != 'up' or recent:
            level = DiagnosticStatus.WARN
        else:
            level = DiagnosticStatus.OK
        status = DiagnosticStatus(level=level, hardware_id=self.port,
                                  name=f'stamp_bridge: Stamp link (robot {self.robot})')
        status.message = state + (f': {stats["last_error"]}' if recent else '')
        values = dict(stats)
        values.update({f'command_{k}': v for k, v in self.commander.status().items()})
        values.update(rejected_inputs=self.rejected, last_rejection=self.last_rejection,
                      last_stop=self.commander.last_stop_reason, baud=self.baud)
        status.values = [KeyValue(key=k, value=str(v)) for k, v in values.items()]
        msg = DiagnosticArray(status=[status])
        msg.header.stamp = self.get_clock().now().to_msg()
        self.diag_pub.publish(msg)

    def destroy_node(self):
        """Ctrl-C: one stand-still frame to the Stamp, then close the port."""
        link = getattr(self, 'link', None)   # None if __init__ rejected the parameters
        if link is None:
            return super().destroy_node()
        link.stop()
        self.link = None
        if link.final_stand_still_sent:
            self._on_link_event('info', 'sent a stand-still frame; port closed')
        else:
            self._on_link_event('warn', 'could not send a stand-still frame (no Stamp); '
                                        'port closed')
        super().destroy_node()


def build_parser():
    parser = argparse.ArgumentParser(
        prog='stamp_bridge',
        description='Drive a ServoBot through its BASIC Stamp II: gait_command, chromosome and '
                    'team topics in, 12-bit activation frames out, one every 25 ms. Command-line '
                    'options set the ROS parameters of the same name.')
    parser.add_argument('--port', help=f'serial device (default {DEFAULTS["port"]}; prefer a '
                        '/dev/serial/by-id/ path, which survives a replug)')
    parser.add_argument('--baud', type=int, help='4800 or 9600 (default 9600)')
    parser.add_argument('--robot', choices=sorted(ROBOTS), help='robot to drive (default a)')
    parser.add_argument('--command-timeout', dest='command_timeout', type=float,
                        help='seconds a chromosome keeps running without a chromosome, team or '
                             'box_contact message (default 2)')
    parser.add_argument('--realtime-priority', dest='realtime_priority', type=int, metavar='P',
                        help='SCHED_FIFO priority of the serial thread when the OS allows it '
                             '(default 10; 0 = normal scheduling)')
    parser.add_argument('--dry-run', action='store_true',
                        help='start the Stamp emulator (stamp_emulator) in this process and '
                             'drive it instead of a serial port')
    parser.add_argument('--gait', type=int, metavar='TURN',
                        help='run this gait index (0..31, 16 = straight) at start')
    parser.add_argument('--repetitions', type=int, default=1, metavar='R',
                        help='gait cycles for --gait (0..31, default 1)')
    return parser


def check_options(options):
    if options.baud is not None:
        protocol.check_baud(options.baud)
    if options.command_timeout is not None:
        check_command_timeout(options.command_timeout, '--command-timeout')
    if options.realtime_priority is not None:
        check_priority(options.realtime_priority, '--realtime-priority')
    if options.dry_run and options.port:
        raise ValueError('--dry-run drives the built-in emulator: give --port or --dry-run')
    if options.gait is not None:
        genes.check_turn(options.gait, '--gait')
        genes.check_repetitions(options.repetitions, '--repetitions')
    options.reconnect_backoff_max = None


def main(args=None):
    argv = remove_ros_args(args=sys.argv if args is None else args)[1:]
    options = build_parser().parse_args(argv)
    try:
        check_options(options)
    except ValueError as exc:
        print(f'stamp_bridge: {exc}', file=sys.stderr)
        return 2
    sys.setswitchinterval(0.0005)   # the frame clock's thread never waits long for the GIL
    rclpy.init(args=args)
    emulator = node = None
    try:
        if options.dry_run:
            from .emulator import StampEmulator
            emulator = StampEmulator().start()
            options.port = emulator.slave_path
        node = StampBridge(options)
    except (ValueError, ParameterException) as exc:
        print(f'stamp_bridge: {exc}', file=sys.stderr)
        if emulator is not None:
            emulator.stop()
        rclpy.try_shutdown()
        return 2
    if emulator is not None:
        node.get_logger().info(f'dry run: emulated Stamp on {emulator.slave_path}')
    try:
        rclpy.spin(node)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        node.destroy_node()
        if emulator is not None:
            emulator.stop()
            print(f'stamp_bridge: dry run: the emulated Stamp executed {len(emulator.frames)} '
                  'frames', file=sys.stderr)
        rclpy.try_shutdown()
    return 0


if __name__ == '__main__':
    sys.exit(main())

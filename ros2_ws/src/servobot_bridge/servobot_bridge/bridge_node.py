"""stamp_bridge: run gait commands and CGA chromosomes on a ServoBot through its BASIC Stamp II.

A thin rclpy layer: commands go to commands.Commander, frames come from frames.GaitTable, and
link.StampLink does the serial I/O and the pulse clock in its own thread. A Team or Chromosome
on the topics only arms the bridge; the `start` service (or --run, or deploy) runs it. `stop`
and the /estop topic stand the robot at once. The bumper switch the firmware reports is
published on `bumper` and switches the CGA controller to its push cycle.

    ros2 run servobot_bridge stamp_bridge --port /dev/serial/by-id/usb-FTDI_...-port0 --robot a
    ./run servobot_bridge stamp_bridge --dry-run --gait 16 --repetitions 3
"""
import argparse
import sys
import time

from builtin_interfaces.msg import Time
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
from std_srvs.srv import Trigger

from servobot_msgs.msg import ActivationFrame, Chromosome, GaitCommand, GaitCycle, Team
from servobot_msgs.srv import StartRun
from servobot_sim import gait_command, genes
from servobot_sim.ros_params import unknown_parameter_error

from . import protocol
from .commands import (
    ALIGN_TOLERANCE_PULSES,
    COMMAND_TIMEOUT_MAX,
    COMMAND_TIMEOUT_MIN,
    DEBOUNCE_MAX,
    MAX_STEPS_DEFAULT,
    MAX_STEPS_LIMIT,
    Commander,
    check_command_timeout,
    check_debounce,
    check_max_steps,
)
from .frames import PULSES_PER_CYCLE, load_gait_table
from .link import StampLink, diagnostic_level
from .servo_config import load_servo_config

ROBOTS = {'a': Chromosome.ROBOT_A, 'b': Chromosome.ROBOT_B}
DEFAULTS = {'port': '/dev/ttyUSB0', 'baud': protocol.DEFAULT_BAUD,
            'stop_bits': protocol.DEFAULT_STOP_BITS, 'robot': 'a', 'command_timeout': 2.0,
            'max_steps': MAX_STEPS_DEFAULT, 'bumper_debounce': 2, 'servo_config': '',
            'run': False, 'reconnect_backoff_max': 0.5, 'realtime_priority': 10}
READ_ONLY = ('port', 'baud', 'stop_bits', 'robot', 'bumper_debounce', 'servo_config', 'run',
             'reconnect_backoff_max', 'realtime_priority')
ERROR_RECENT = 5.0   # s: a serial error this recent makes the diagnostics WARN
ESTOP_TOPIC = '/estop'
LEVELS = {'ok': DiagnosticStatus.OK, 'warn': DiagnosticStatus.WARN,
          'error': DiagnosticStatus.ERROR}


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
        d = ParameterDescriptor
        self.declare_parameter('port', DEFAULTS['port'], d(
            description='Serial device of the Stamp (e.g. /dev/serial/by-id/...)',
            read_only=True))
        self.declare_parameter('baud', DEFAULTS['baud'], d(
            description='Line rate, 4800 or 9600 (4800 keeps a 25.7 ms pulse, see README)',
            integer_range=[IntegerRange(from_value=4800, to_value=9600, step=4800)],
            read_only=True))
        self.declare_parameter('stop_bits', DEFAULTS['stop_bits'], d(
            description='Stop bits the PC sends, 1 or 2 (2: Parallax advice for a PC sender)',
            integer_range=[IntegerRange(from_value=1, to_value=2, step=1)], read_only=True))
        self.declare_parameter('robot', DEFAULTS['robot'], d(
            description="Which robot this bridge drives: 'a' or 'b' (Chromosome.ROBOT_A/B)",
            read_only=True))
        self.declare_parameter('command_timeout', DEFAULTS['command_timeout'], d(
            description='Seconds a streamed chromosome keeps running without a chromosome '
                        'message (its lease); then stand still. Trials have no lease',
            floating_point_range=[FloatingPointRange(from_value=COMMAND_TIMEOUT_MIN,
                                                     to_value=COMMAND_TIMEOUT_MAX)]))
        self.declare_parameter('max_steps', DEFAULTS['max_steps'], d(
            description='Gait cycles of a trial (a started Team) unless StartRun gives its own',
            integer_range=[IntegerRange(from_value=1, to_value=MAX_STEPS_LIMIT, step=1)]))
        self.declare_parameter('bumper_debounce', DEFAULTS['bumper_debounce'], d(
            description='Statuses in a row the bumper must read closed to count as a contact',
            integer_range=[IntegerRange(from_value=1, to_value=DEBOUNCE_MAX, step=1)],
            read_only=True))
        self.declare_parameter('servo_config', DEFAULTS['servo_config'], d(
            description="Servo config YAML of this robot (as its firmware was written with); "
                        "'' = the shipped servos_robot_<robot>.yaml", read_only=True))
        self.declare_parameter('run', DEFAULTS['run'], d(
            description='Start every controller armed from the topics at once (--run)',
            read_only=True))
        self.declare_parameter('reconnect_backoff_max', DEFAULTS['reconnect_backoff_max'], d(
            description='Longest wait between reopen attempts after a serial fault, s',
            floating_point_range=[FloatingPointRange(from_value=0.05, to_value=2.0)],
            read_only=True))
        self.declare_parameter('realtime_priority', DEFAULTS['realtime_priority'], d(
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
        self.stop_bits = protocol.check_stop_bits(param('stop_bits').value)
        self.robot = check_robot(param('robot').value)
        self.robot_id = ROBOTS[self.robot]
        timeout = check_command_timeout(param('command_timeout').value)
        max_steps = check_max_steps(param('max_steps').value)
        debounce = check_debounce(param('bumper_debounce').value)
        self.servo = load_servo_config(param('servo_config').value or None, self.robot)
        self.auto_run = bool(param('run').value)
        backoff = check_backoff(param('reconnect_backoff_max').value)
        priority = check_priority(param('realtime_priority').value)
        self.add_on_set_parameters_callback(self._on_set_parameters)

        self.period = protocol.pulse_period(self.baud, self.stop_bits,
                                            self.servo.forward_pulse_us)
        self.gaits = load_gait_table()
        self.commander = Commander(self.gaits, timeout, self.period, max_steps, debounce)
        self.rejected = 0
        self.last_rejection = ''
        self._stops_logged = 0
        self._finishes_logged = 0
        self._gait_log = gait_command.ResendLog()
        self._bumper_published = None
        self._run_starts = {}   # run -> its start time, ROS ns: the schedule deploy compares

        command_qos = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE,
                                 durability=DurabilityPolicy.VOLATILE)
        # last-value topics: a late joiner gets the current one (the elite team, the bumper)
        latched = QoSProfile(depth=1, history=HistoryPolicy.KEEP_LAST,
                             reliability=ReliabilityPolicy.RELIABLE,
                             durability=DurabilityPolicy.TRANSIENT_LOCAL)
        self.create_subscription(GaitCommand, 'gait_command', self._on_gait_command,
                                 command_qos)
        self.create_subscription(Chromosome, 'chromosome', self._on_chromosome, command_qos)
        self.create_subscription(Team, 'team', self._on_team, latched)
        self.create_subscription(Bool, 'box_contact', self._on_box_contact, command_qos)
        # a stop button: volatile and reliable, so any reliable publisher (latched or not)
        # matches; publish true to stand every robot, false to allow commands again
        self.create_subscription(Bool, ESTOP_TOPIC, self._on_estop, command_qos)
        self.frame_pub = self.create_publisher(ActivationFrame, 'activation_frame',
                                               QoSProfile(depth=100))
        self.cycle_pub = self.create_publisher(GaitCycle, 'gait_cycle', QoSProfile(
            depth=100, reliability=ReliabilityPolicy.RELIABLE,
            durability=DurabilityPolicy.VOLATILE))
        self.bumper_pub = self.create_publisher(Bool, 'bumper', latched)
        self.diag_pub = self.create_publisher(DiagnosticArray, '/diagnostics', 10)
        self.create_service(StartRun, 'start', self._on_start)
        self.create_service(Trigger, 'stop', self._on_stop)
        self.create_timer(1.0, self._publish_diagnostics)   # few wakeups: the GIL stays free

        if getattr(options, 'gait', None) is not None:
            self.commander.run_gait(options.gait, options.repetitions, time.monotonic())
        log = self.get_logger()
        self.link = StampLink(self.port, self.baud, self.commander.next_frame,
                              self.gaits.stand_still, on_frame=self._on_frame_sent,
                              on_event=self._on_link_event, backoff_max=backoff,
                              period=self.period, realtime_priority=priority,
                              stop_bits=self.stop_bits, on_status=self._on_status)
        self.link.start()
        runs = '--run starts them' if self.auto_run else 'the start service runs them'
        log.info(f'robot {self.robot} on {self.port} at {self.baud} baud 8N{self.stop_bits}; '
                 f'one pulse every {self.period * 1000:g} ms; servo config {self.servo.source}'
                 f' ({self.servo.describe()}: the Stamp must run firmware written from it); '
                 f'teams and chromosomes arm, {runs}')

    # --- time
    def _ros_now(self) -> float:
        return self.get_clock().now().nanoseconds / 1e9

    def _to_ros(self, t_mono: float) -> Time:
        t = self._ros_now() + (t_mono - time.monotonic())
        sec = int(t // 1)
        return Time(sec=sec, nanosec=min(int(round((t - sec) * 1e9)), 999999999))

    # --- commands (executor thread)
    def _reject(self, topic, exc):
        self.rejected += 1
        self.last_rejection = f'{topic}: {exc}'
        self.get_logger().warning(f'rejected {topic}, not sent: {exc}')

    def _on_gait_command(self, msg):
        now = time.monotonic()
        try:
            outcome = self.commander.run_gait(msg.turn, msg.repetitions, now)
        except ValueError as exc:
            self._reject('gait_command', exc)
            return
        repeats = self._gait_log.line((msg.turn, msg.repetitions, outcome), now)
        if repeats is not None:
            what = {gait_command.START: 'starts now', gait_command.KEEP: 'keeps its place',
                    gait_command.NEXT: 'follows the running gait cycle',
                    gait_command.STOP: 'stands now'}[outcome]
            self.get_logger().info(f'gait_command: gait {msg.turn} for {msg.repetitions} '
                                   f'cycles: {what}{gait_command.resend_suffix(repeats)}')

    def _genes_of(self, chromosome, field):
        if chromosome.robot not in ROBOTS.values():
            raise ValueError(f'{field}.robot = {chromosome.robot} is an unknown robot '
                             f'(allowed: {Chromosome.ROBOT_A} = a, {Chromosome.ROBOT_B} = b)')
        if chromosome.robot != self.robot_id:
            other = 'ab'[chromosome.robot]
            raise ValueError(f'{field}.robot = {chromosome.robot} is robot {other}; this '
                             f'bridge drives robot {self.robot}')
        return genes.genes_from_cycles(chromosome.approach_cycle, chromosome.push_cycle, field)

    def _arm(self, chromosome, field, kind):
        now = time.monotonic()
        try:
            outcome = self.commander.arm(self._genes_of(chromosome, field), kind, chromosome.id,
                                         field, now)
        except ValueError as exc:
            self._reject(field.split('.')[0], exc)
            return
        if outcome != 'armed':
            return
        what = 'a trial of max_steps gait cycles' if kind == 'trial' else \
            'a stream (while it keeps arriving)'
        if self.auto_run:
            try:
                info = self._start_run(now)
            except ValueError as exc:
                self.get_logger().warning(f'--run: {field} armed, not started: {exc}')
                return
            self._remember_start(info['run'], self._to_ros(info['start']))
            self._log_start(info, now)
        else:
            self.get_logger().info(f'{field}: armed chromosome {chromosome.id} of robot '
                                   f'{self.robot} as {what}; call the start service to run it')

    def _on_chromosome(self, msg):
        self._arm(msg, 'chromosome', 'stream')

    def _on_team(self, msg):
        self._arm(msg.robot_a if self.robot == 'a' else msg.robot_b, f'team.robot_{self.robot}',
                  'trial')

    def _on_box_contact(self, msg):
        self.commander.box_contact(bool(msg.data), time.monotonic())

    def _on_estop(self, msg):
        engaged = bool(msg.data)
        if self.commander.estop(engaged, f'e-stop on {ESTOP_TOPIC}'):
            if engaged:
                self.get_logger().error(f'e-stop engaged ({ESTOP_TOPIC}): standing; commands '
                                        'refused until it is released')
            else:
                self.get_logger().warning(f'e-stop released ({ESTOP_TOPIC}): commands accepted')

    def _on_stop(self, request, response):
        self.commander.stop('stop service')
        response.success = True
        response.message = f'robot {self.robot} stands'
        self.get_logger().warning('stop service: standing')
        return response

    def _start_run(self, now, start=None, max_steps=None, chromosome=None, ident=0):
        """Start a run on the link's pulse grid; returns the Commander's answer (ValueError)."""
        if start is None:
            start = self.link.grid_at_or_after(now + self.period)
        info = self.commander.start(now, start, max_steps, chromosome, ident)
        self.link.set_anchor(info['start'])
        return info

    def _remember_start(self, run, stamp):
        t = Time(sec=stamp.sec, nanosec=stamp.nanosec)
        self._run_starts = {run: t.sec * 10 ** 9 + t.nanosec}
        return t

    def _log_start(self, info, now):
        steps = f'{info["max_steps"]} gait cycles' if info['max_steps'] else 'under its lease'
        self.get_logger().info(f'run {info["run"]}: {info["kind"]} of chromosome {info["id"]} '
                               f'({info["source"]}), {steps}, first gait cycle in '
                               f'{info["start"] - now:.3f} s')

    def _on_start(self, request, response):
        now = time.monotonic()
        try:
            chromosome = None
            if len(request.chromosome.approach_cycle) or len(request.chromosome.push_cycle):
                chromosome = self._genes_of(request.chromosome, 'start.chromosome')
            start = None
            stamp = request.start_time
            if stamp.nanosec >= 10 ** 9:   # not a time: it would be echoed back as given
                raise ValueError(f'start_time.nanosec = {stamp.nanosec} is out of range '
                                 '0..999999999')
            if stamp.sec or stamp.nanosec:
                start = now + (stamp.sec + stamp.nanosec * 1e-9 - self._ros_now())
            info = self._start_run(now, start, request.max_steps or None, chromosome,
                                   request.chromosome.id)
        except ValueError as exc:
            response.accepted = False
            response.message = str(exc)
            self.rejected += 1
            self.last_rejection = f'start: {exc}'
            self.get_logger().warning(f'start refused: {exc}')
            return response
        response.accepted = True
        response.run = info['run']
        response.kind = info['kind']
        response.start_time = self._remember_start(
            info['run'], stamp if start is not None else self._to_ros(info['start']))
        self._log_start(info, now)
        response.max_steps = info['max_steps']
        response.pulse_period = self.period
        response.align_tolerance_pulses = ALIGN_TOLERANCE_PULSES
        response.message = (f'run {info["run"]}: {info["kind"]} of chromosome {info["id"]}'
                            f' ({info["source"]})')
        return response

    def _on_set_parameters(self, params):
        for p in params:
            if p.name in READ_ONLY:
                return SetParametersResult(successful=False,
                                           reason=f'{p.name} is read-only: restart the bridge')
            try:
                if p.name == 'command_timeout':
                    check_command_timeout(p.value)
                elif p.name == 'max_steps':
                    check_max_steps(p.value)
            except ValueError as exc:
                return SetParametersResult(successful=False, reason=str(exc))
        for p in params:
            if p.name == 'command_timeout':
                self.commander.set_command_timeout(p.value)
            elif p.name == 'max_steps':
                self.commander.set_max_steps(p.value)
        return SetParametersResult(successful=True)

    def _log_stops(self):
        if self.commander.stops != self._stops_logged:
            self._stops_logged = self.commander.stops
            self.get_logger().warning(f'standing still: {self.commander.last_stop_reason}')
        if self.commander.finished_runs != self._finishes_logged:
            self._finishes_logged = self.commander.finished_runs
            self.get_logger().info(self.commander.last_finish)

    # --- from the serial thread
    def _on_status(self, flags, t):
        closed = bool(flags & protocol.READY_BUMPER)
        changed = self.commander.bumper(closed, t)
        state = self.commander.bumper_closed
        if (changed or self._bumper_published is None) and self.context.ok():
            self._bumper_published = state
            self.bumper_pub.publish(Bool(data=state))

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
        for start in frame.cycle_starts:
            cycle = GaitCycle(robot=self.robot_id, run=start.run, step=start.step,
                              gait=start.gait, cycle=start.cycle,
                              scheduled=self._scheduled(start),
                              offset_pulses=start.offset_pulses,
                              dropped_pulses=min(start.dropped_pulses, 255),
                              skipped=start.skipped, last=start.last)
            cycle.header.stamp = msg.header.stamp
            self.cycle_pub.publish(cycle)

    def _scheduled(self, start) -> Time:
        """start_time + step * 29 * period, exactly: two bridges given one start agree."""
        base = self._run_starts.get(start.run)
        if base is None:
            return self._to_ros(start.scheduled)
        t = base + round(start.step * PULSES_PER_CYCLE * self.period * 1e9)
        return Time(sec=t // 10 ** 9, nanosec=t % 10 ** 9)

    def _on_link_event(self, level, message):
        if not self.context.ok():   # after Ctrl-C rosout is gone; the console is not
            print(f'[{level.upper()}] [stamp_bridge]: {message}', file=sys.stderr)
            return
        if level == 'error':   # one call site per severity: rclpy requires it
            self.get_logger().error(message)
        elif level == 'warn':
            self.get_logger().warning(message)
        else:
            self.get_logger().info(message)

    def _publish_diagnostics(self):
        self._log_stops()
        stats = self.link.stats()
        level, message = diagnostic_level(stats, self.link.alive, ERROR_RECENT)
        if self.commander.estopped:
            level = 'error' if level == 'error' else 'warn'
            message = f'e-stop engaged ({ESTOP_TOPIC}); {message}'
        status = DiagnosticStatus(level=LEVELS[level], hardware_id=self.port, message=message,
                                  name=f'stamp_bridge: Stamp link (robot {self.robot})')
        values = dict(stats)
        values.update({f'command_{k}': v for k, v in self.commander.status().items()})
        values.update(rejected_inputs=self.rejected, last_rejection=self.last_rejection,
                      last_stop=self.commander.last_stop_reason,
                      last_finish=self.commander.last_finish, baud=self.baud,
                      stop_bits=self.stop_bits, pulse_period_ms=round(self.period * 1000, 3),
                      align_tolerance_pulses=ALIGN_TOLERANCE_PULSES,
                      servo_config=f'{self.servo.source}: {self.servo.describe()}')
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
        description='Drive a ServoBot through its BASIC Stamp II: gait_command (runs at once), '
                    'team and chromosome (arm; the start service runs them), 12-bit activation '
                    'frames out, one per pulse. Command-line options set the ROS parameters of '
                    'the same name.')
    parser.add_argument('--port', help=f'serial device (default {DEFAULTS["port"]}; prefer a '
                        '/dev/serial/by-id/ path, which survives a replug)')
    parser.add_argument('--baud', type=int, help='4800 or 9600 (default 9600)')
    parser.add_argument('--stop-bits', dest='stop_bits', type=int,
                        help='stop bits the PC sends: 1 or 2 (default 2)')
    parser.add_argument('--robot', choices=sorted(ROBOTS), help='robot to drive (default a)')
    parser.add_argument('--servo-config', dest='servo_config', metavar='FILE',
                        help='servo config YAML of the robot (default: the shipped one)')
    parser.add_argument('--command-timeout', dest='command_timeout', type=float,
                        help='seconds a streamed chromosome keeps running without a chromosome '
                             'message (default 2)')
    parser.add_argument('--max-steps', dest='max_steps', type=int,
                        help=f'gait cycles of a trial (default {MAX_STEPS_DEFAULT})')
    parser.add_argument('--run', action='store_const', const=True, default=None,
                        help='run every team or chromosome armed from the topics at once (a '
                             'team as a trial of max_steps gait cycles)')
    parser.add_argument('--realtime-priority', dest='realtime_priority', type=int, metavar='P',
                        help='SCHED_FIFO priority of the serial thread when the OS allows it '
                             '(default 10; 0 = normal scheduling)')
    parser.add_argument('--dry-run', action='store_true',
                        help='start the Stamp emulator (stamp_emulator) in this process and '
                             'drive it instead of a serial port')
    parser.add_argument('--gait', type=int, metavar='TURN',
                        help='run this gait index (0..31, 16 = straight) at start')
    parser.add_argument('--repetitions', type=int, metavar='R',
                        help='gait cycles for --gait (0..31, default 1)')
    return parser


def check_options(options):
    if options.baud is not None:
        protocol.check_baud(options.baud, '--baud')
    if options.stop_bits is not None:
        protocol.check_stop_bits(options.stop_bits, '--stop-bits')
    if options.command_timeout is not None:
        check_command_timeout(options.command_timeout, '--command-timeout')
    if options.max_steps is not None:
        check_max_steps(options.max_steps, '--max-steps')
    if options.realtime_priority is not None:
        check_priority(options.realtime_priority, '--realtime-priority')
    if options.dry_run and options.port:
        raise ValueError('--dry-run drives the built-in emulator: give --port or --dry-run')
    if options.servo_config is not None:
        load_servo_config(options.servo_config)
    if options.gait is not None:
        genes.check_turn(options.gait, '--gait')
        if options.repetitions is None:
            options.repetitions = 1
        genes.check_repetitions(options.repetitions, '--repetitions')
    elif options.repetitions is not None:   # it would be dropped without a word
        raise ValueError(f'--repetitions = {options.repetitions} is only for --gait: give '
                         '--gait TURN too')
    options.reconnect_backoff_max = None
    options.bumper_debounce = None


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
            servo = load_servo_config(options.servo_config, options.robot or 'a')
            emulator = StampEmulator(baud=options.baud or protocol.DEFAULT_BAUD,
                                     servo_config=servo).start()
            options.port = emulator.slave_path
        node = StampBridge(options)
    except (ValueError, ParameterException, KeyboardInterrupt) as exc:
        if not isinstance(exc, KeyboardInterrupt):   # Ctrl-C before the node was up: quiet
            print(f'stamp_bridge: {exc}', file=sys.stderr)
        if emulator is not None:
            emulator.stop()
        rclpy.try_shutdown()
        return 0 if isinstance(exc, KeyboardInterrupt) else 2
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

"""stamp_bridge's options, parameters and input checks (plain Python).

The command line (build_parser, check_options), each ROS parameter's default, description and
range (DEFAULTS, PARAMETERS, READ_ONLY), the settings a bridge runs with (bridge_settings), and
the checks of what it is given at run time: a parameter change, a chromosome for its robot, a
StartRun request. Each refusal is a ValueError (or a reason) naming the option, parameter or
field and its range.
"""
import argparse
import dataclasses

from servobot_msgs.msg import Chromosome
from servobot_sim import genes

from . import protocol
from .commands import (
    COMMAND_TIMEOUT_MAX,
    COMMAND_TIMEOUT_MIN,
    DEBOUNCE_MAX,
    MAX_STEPS_DEFAULT,
    MAX_STEPS_LIMIT,
    check_command_timeout,
    check_debounce,
    check_max_steps,
)
from .servo_config import load_servo_config

ROBOTS = {'a': Chromosome.ROBOT_A, 'b': Chromosome.ROBOT_B}
DEFAULTS = {'port': '/dev/ttyUSB0', 'baud': protocol.DEFAULT_BAUD,
            'stop_bits': protocol.DEFAULT_STOP_BITS, 'robot': 'a', 'command_timeout': 2.0,
            'max_steps': MAX_STEPS_DEFAULT, 'bumper_debounce': 2, 'servo_config': '',
            'run': False, 'reconnect_backoff_max': 0.5, 'realtime_priority': 10}
READ_ONLY = ('port', 'baud', 'stop_bits', 'robot', 'bumper_debounce', 'servo_config', 'run',
             'reconnect_backoff_max', 'realtime_priority')
# name: (description, range of its descriptor: ('integer', low, high, step), ('float', low,
# high) or None), in the order the node declares them
PARAMETERS = {
    'port': ('Serial device of the Stamp (e.g. /dev/serial/by-id/...)', None),
    'baud': ('Line rate, 4800 or 9600 (4800 keeps a 25.7 ms pulse, see doc/hardware.md)',
             ('integer', 4800, 9600, 4800)),
    'stop_bits': ('Stop bits the PC sends, 1 or 2 (2: Parallax advice for a PC sender)',
                  ('integer', 1, 2, 1)),
    'robot': ("Which robot this bridge drives: 'a' or 'b' (Chromosome.ROBOT_A/B)", None),
    'command_timeout': ('Seconds a streamed chromosome keeps running without a chromosome '
                        'message (its lease); then stand still. Trials have no lease',
                        ('float', COMMAND_TIMEOUT_MIN, COMMAND_TIMEOUT_MAX)),
    'max_steps': ('Gait cycles of a trial (a started Team) unless StartRun gives its own',
                  ('integer', 1, MAX_STEPS_LIMIT, 1)),
    'bumper_debounce': ('Statuses in a row the bumper must read closed to count as a contact',
                        ('integer', 1, DEBOUNCE_MAX, 1)),
    'servo_config': ("Servo config YAML of this robot (as its firmware was written with); "
                     "'' = the shipped servos_robot_<robot>.yaml", None),
    'run': ('Start every controller armed from the topics at once (--run)', None),
    'reconnect_backoff_max': ('Longest wait between reopen attempts after a serial fault, s',
                              ('float', 0.05, 2.0)),
    'realtime_priority': ('SCHED_FIFO priority of the serial thread, if the OS allows it '
                          '(0 = normal scheduling)', ('integer', 0, 99, 1)),
}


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


@dataclasses.dataclass(frozen=True)
class BridgeSettings:
    """What a bridge runs with: its parameters, checked."""
    port: str
    baud: int
    stop_bits: int
    robot: str
    command_timeout: float
    max_steps: int
    bumper_debounce: int
    servo: object                 # servo_config.ServoConfig
    run: bool
    reconnect_backoff_max: float
    realtime_priority: int

    @property
    def robot_id(self):
        return ROBOTS[self.robot]

    @property
    def period(self):
        """s between two pulses: the line rate, the stop bits and the servo pulse."""
        return protocol.pulse_period(self.baud, self.stop_bits, self.servo.forward_pulse_us)


def bridge_settings(values):
    """The BridgeSettings of the parameters' values {name: value}; ValueError naming the first
    that is wrong."""
    port = values['port']
    if not isinstance(port, str) or not port:
        raise ValueError(f'port = {port!r} must be a device path')
    baud = protocol.check_baud(values['baud'])
    stop_bits = protocol.check_stop_bits(values['stop_bits'])
    robot = check_robot(values['robot'])
    return BridgeSettings(
        port, baud, stop_bits, robot, check_command_timeout(values['command_timeout']),
        check_max_steps(values['max_steps']), check_debounce(values['bumper_debounce']),
        load_servo_config(values['servo_config'] or None, robot), bool(values['run']),
        check_backoff(values['reconnect_backoff_max']),
        check_priority(values['realtime_priority']))


def parameter_change_refusal(name, value):
    """Why parameter `name` may not change to `value` while the bridge runs, or None."""
    if name in READ_ONLY:
        return f'{name} is read-only: restart the bridge'
    try:
        if name == 'command_timeout':
            check_command_timeout(value)
        elif name == 'max_steps':
            check_max_steps(value)
    except ValueError as exc:
        return str(exc)
    return None


def chromosome_genes(chromosome, robot, field):
    """The genes of a Chromosome message for robot `robot` ('a' or 'b'); ValueError naming the
    field for a chromosome of another robot or malformed genes."""
    if chromosome.robot not in ROBOTS.values():
        raise ValueError(f'{field}.robot = {chromosome.robot} is an unknown robot '
                         f'(allowed: {Chromosome.ROBOT_A} = a, {Chromosome.ROBOT_B} = b)')
    if chromosome.robot != ROBOTS[robot]:
        other = 'ab'[chromosome.robot]
        raise ValueError(f'{field}.robot = {chromosome.robot} is robot {other}; this '
                         f'bridge drives robot {robot}')
    layout = genes.layout_named(chromosome.layout, f'{field}.layout')
    return genes.genes_from_cycles(chromosome.approach_cycle, chromosome.push_cycle, field,
                                   layout, chromosome.regain_cycle)


def start_request(request, robot, now, ros_now):
    """(genes or None, start or None) of a StartRun request: its chromosome (None: run the
    armed one) and its start time as a monotonic time (None: one pulse from now), given the
    monotonic time `now` and the ROS time `ros_now`; ValueError naming the field."""
    chromosome = None
    if len(request.chromosome.approach_cycle) or len(request.chromosome.push_cycle) \
            or len(request.chromosome.regain_cycle):
        chromosome = chromosome_genes(request.chromosome, robot, 'start.chromosome')
    stamp = request.start_time
    if stamp.nanosec >= 10 ** 9:   # not a time: it would be echoed back as given
        raise ValueError(f'start_time.nanosec = {stamp.nanosec} is out of range 0..999999999')
    if not (stamp.sec or stamp.nanosec):
        return chromosome, None
    return chromosome, now + (stamp.sec + stamp.nanosec * 1e-9 - ros_now)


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
    """Check the command line's options (ValueError naming the option); --gait's repetitions
    default to 1, and the options that are parameters only are None."""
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

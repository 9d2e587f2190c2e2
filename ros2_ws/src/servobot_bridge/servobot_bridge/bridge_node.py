"""stamp_bridge: run gait commands and CGA chromosomes on a ServoBot through its BASIC Stamp II.

A thin rclpy layer: commands go to commands.Commander, frames come from frames.GaitTable, and
link.StampLink does the serial I/O and the pulse clock in its own thread; bridge_options checks
the options and parameters, bridge_diagnostics builds the status. A Team or Chromosome on the
topics only arms the bridge; the `start` service (or --run, or deploy) runs it. `stop` and the
/estop topic stand the robot at once. The bumper switch the firmware reports is published on
`bumper` and switches the CGA controller to its push cycle.

    ros2 run servobot_bridge stamp_bridge --port /dev/serial/by-id/usb-FTDI_...-port0 --robot a
    ./run servobot_bridge stamp_bridge --dry-run --gait 16 --repetitions 3
"""
import sys
import time

from builtin_interfaces.msg import Time
from diagnostic_msgs.msg import DiagnosticArray
from rcl_interfaces.msg import ParameterDescriptor, SetParametersResult
from rclpy.duration import Duration
from rclpy.node import Node
from rclpy.parameter import Parameter
from std_msgs.msg import Bool
from std_srvs.srv import Trigger

from servobot_msgs.msg import ActivationFrame, Chromosome, GaitCommand, GaitCycle, Team
from servobot_msgs.srv import StartRun
from servobot_sim import gait_command, genes, ros_layer, ros_names, team_trial
from servobot_sim.ros_params import unknown_parameter_error

from . import bridge_diagnostics, bridge_options, protocol
from .bridge_options import DEFAULTS, READ_ONLY
from .commands import ALIGN_TOLERANCE_PULSES, GAIT_OUTCOMES, Commander, RunStarts
from .emulator import StampEmulator
from .frames import load_gait_table
from .link import StampLink
from .servo_config import load_servo_config

ESTOP_TOPIC = ros_names.ESTOP_TOPIC


class StampBridge(Node):

    def __init__(self, options):
        overrides = [Parameter(name, value=getattr(options, name)) for name in DEFAULTS
                     if getattr(options, name, None) is not None]
        super().__init__('stamp_bridge', parameter_overrides=overrides)
        for name, (text, bounds) in bridge_options.PARAMETERS.items():
            ranges = {}
            if bounds and bounds[0] == 'integer':
                ranges['integer_range'] = ros_layer.integer_range(*bounds[1:])
            elif bounds:
                ranges['floating_point_range'] = ros_layer.float_range(*bounds[1:])
            self.declare_parameter(name, DEFAULTS[name], ParameterDescriptor(
                description=text, read_only=name in READ_ONLY, **ranges))
        unknown = unknown_parameter_error(self, DEFAULTS)
        if unknown:
            raise ValueError(unknown)
        self.settings = s = bridge_options.bridge_settings(
            {name: self.get_parameter(name).value for name in DEFAULTS})
        self.robot, self.robot_id = s.robot, s.robot_id
        # every line names the robot: robot_a.stamp_bridge in its namespace, else a child logger
        self.log = self.get_logger()
        if f'robot_{self.robot}' not in self.log.name.split('.'):
            self.log = self.log.get_child(f'robot_{self.robot}')
        self.add_on_set_parameters_callback(self._on_set_parameters)

        self.period = s.period
        self.gaits = load_gait_table()
        self.commander = Commander(self.gaits, s.command_timeout, self.period, s.max_steps,
                                   s.bumper_debounce)
        self.rejected = 0
        self.last_rejection = ''
        self._run_log = bridge_diagnostics.RunLog()
        self._gait_log = gait_command.ResendLog()
        self._bumper_published = None
        self._starts = RunStarts(self.period)   # the schedule deploy compares

        commands, latched = ros_layer.COMMANDS, ros_layer.LATCHED
        self.create_subscription(GaitCommand, ros_names.BRIDGE_GAIT_COMMAND,
                                 self._on_gait_command, commands)
        self.create_subscription(Chromosome, 'chromosome',
                                 lambda msg: self._arm(msg, 'chromosome', 'stream'), commands)
        # last-value topics: a late joiner gets the current one (the elite team, the bumper)
        self.create_subscription(Team, 'team', lambda msg: self._arm(
            getattr(msg, f'robot_{self.robot}'), f'team.robot_{self.robot}', 'trial'), latched)
        self.create_subscription(Bool, 'box_contact', lambda msg: self.commander.box_contact(
            bool(msg.data), time.monotonic()), commands)
        # a stop button: volatile and reliable, so any reliable publisher (latched or not)
        # matches; publish true to stand every robot, false to allow commands again
        self.create_subscription(Bool, ESTOP_TOPIC, self._on_estop, commands)
        self.frame_pub = self.create_publisher(ActivationFrame, 'activation_frame',
                                               ros_layer.STREAM)
        self.cycle_pub = self.create_publisher(GaitCycle, ros_names.BRIDGE_GAIT_CYCLE,
                                               ros_layer.STREAM)
        self.bumper_pub = self.create_publisher(Bool, ros_names.BRIDGE_BUMPER, latched)
        self.diag_pub = self.create_publisher(DiagnosticArray, ros_names.DIAGNOSTICS_TOPIC, 10)
        self.create_service(StartRun, ros_names.BRIDGE_START, self._on_start)
        self.create_service(Trigger, ros_names.BRIDGE_STOP, self._on_stop)
        self.create_timer(1.0, self._publish_diagnostics)   # few wakeups: the GIL stays free

        if getattr(options, 'gait', None) is not None:
            self.commander.run_gait(options.gait, options.repetitions, time.monotonic())
        self.link = StampLink(s.port, s.baud, self.commander.next_frame,
                              self.gaits.stand_still, on_frame=self._on_frame_sent,
                              on_event=self._on_link_event, backoff_max=s.reconnect_backoff_max,
                              period=self.period, realtime_priority=s.realtime_priority,
                              stop_bits=s.stop_bits, on_status=self._on_status,
                              robot=s.robot)
        self.link.start()
        runs = '--run starts them' if s.run else 'the start service runs them'
        self.log.info(
            f'robot {s.robot} on {s.port} at {s.baud} baud 8N{s.stop_bits}; one '
            f'pulse every {self.period * 1000:g} ms; servo config {s.servo.source} '
            f'({s.servo.describe()}: the Stamp must run firmware written from it); teams '
            f'and chromosomes arm, {runs}')

    # --- time
    def _ros_now(self) -> float:
        return self.get_clock().now().nanoseconds / 1e9

    def _to_ros(self, t_mono: float) -> Time:
        return team_trial.time_msg(self._ros_now() + (t_mono - time.monotonic()))

    # --- commands (executor thread)
    def _reject(self, topic, exc):
        self.rejected += 1
        self.last_rejection = f'{topic}: {exc}'
        self.log.warning(f'rejected {topic}, not sent: {exc}')

    def _on_gait_command(self, msg):
        now = time.monotonic()
        try:
            outcome = self.commander.run_gait(msg.turn, msg.repetitions, now, msg.speed)
        except ValueError as exc:
            self._reject('gait_command', exc)
            return
        repeats = self._gait_log.line((msg.turn, msg.speed, msg.repetitions, outcome), now)
        if repeats is not None:
            gait = genes.gait_label(genes.gait_code(msg.turn, msg.speed))
            self.log.info(f'gait_command: gait {gait} for {msg.repetitions} '
                          f'cycles: {GAIT_OUTCOMES[outcome]}'
                          f'{gait_command.resend_suffix(repeats)}')

    def _arm(self, chromosome, field, kind):
        now = time.monotonic()
        try:
            outcome = self.commander.arm(
                bridge_options.chromosome_genes(chromosome, self.robot, field), kind,
                chromosome.id, field, now)
        except ValueError as exc:
            self._reject(field.split('.')[0], exc)
            return
        if outcome != 'armed':
            return
        what = 'a trial of max_steps gait cycles' if kind == 'trial' else \
            'a stream (while it keeps arriving)'
        if self.settings.run:
            try:
                info = self._start_run(now)
            except ValueError as exc:
                self.log.warning(f'--run: {field} armed, not started: {exc}')
                return
            self._remember_start(info['run'], self._to_ros(info['start']))
            self._log_start(info, now)
        else:
            self.log.info(f'{field}: armed chromosome {chromosome.id} of robot '
                                   f'{self.robot} as {what}; call the start service to run it')

    def _on_estop(self, msg):
        engaged = bool(msg.data)
        if self.commander.estop(engaged, f'e-stop on {ESTOP_TOPIC}'):
            if engaged:
                self.log.error(f'e-stop engaged ({ESTOP_TOPIC}): standing; commands '
                                        'refused until it is released')
            else:
                self.log.warning(f'e-stop released ({ESTOP_TOPIC}): commands accepted')

    def _on_stop(self, request, response):
        self.commander.stop('stop service')
        response.success = True
        response.message = f'robot {self.robot} stands'
        self.log.warning('stop service: standing')
        return response

    def _start_run(self, now, start=None, max_steps=None, chromosome=None, ident=0):
        """Start a run on the link's pulse grid; returns the Commander's answer (ValueError)."""
        if start is None:
            start = self.link.grid_at_or_after(now + self.period)
        info = self.commander.start(now, start, max_steps, chromosome, ident)
        self.link.set_anchor(info['start'])
        return info

    def _remember_start(self, run, stamp):
        self._starts.remember(run, stamp.sec, stamp.nanosec)
        return Time(sec=stamp.sec, nanosec=stamp.nanosec)

    def _log_start(self, info, now):
        steps = f'{info["max_steps"]} gait cycles' if info['max_steps'] else 'under its lease'
        self.log.info(f'run {info["run"]}: {info["kind"]} of chromosome {info["id"]} '
                               f'({info["source"]}), {steps}, first gait cycle in '
                               f'{info["start"] - now:.3f} s')

    def _on_start(self, request, response):
        now = time.monotonic()
        try:
            chromosome, start = bridge_options.start_request(request, self.robot, now,
                                                             self._ros_now())
            info = self._start_run(now, start, request.max_steps or None, chromosome,
                                   request.chromosome.id)
        except ValueError as exc:
            response.accepted = False
            response.message = str(exc)
            self.rejected += 1
            self.last_rejection = f'start: {exc}'
            self.log.warning(f'start refused: {exc}')
            return response
        response.accepted, response.run, response.kind = True, info['run'], info['kind']
        response.start_time = self._remember_start(
            info['run'], request.start_time if start is not None else
            self._to_ros(info['start']))
        self._log_start(info, now)
        response.max_steps, response.pulse_period = info['max_steps'], self.period
        response.align_tolerance_pulses = ALIGN_TOLERANCE_PULSES
        response.message = (f'run {info["run"]}: {info["kind"]} of chromosome {info["id"]}'
                            f' ({info["source"]})')
        return response

    def _on_set_parameters(self, params):
        for p in params:
            reason = bridge_options.parameter_change_refusal(p.name, p.value)
            if reason:
                return SetParametersResult(successful=False, reason=reason)
        setters = {'command_timeout': self.commander.set_command_timeout,
                   'max_steps': self.commander.set_max_steps}
        for p in params:
            if p.name in setters:
                setters[p.name](p.value)
        return SetParametersResult(successful=True)

    def _log_stops(self):
        stop, finish = self._run_log.news(self.commander)
        if stop is not None:
            self.log.warning(f'standing still: {stop}')
        if finish is not None:
            self.log.info(finish)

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
        msg.gait, msg.speed = genes.gait_turn(frame.gait), genes.gait_speed(frame.gait)
        self.frame_pub.publish(msg)
        for start in frame.cycle_starts:
            cycle = GaitCycle(robot=self.robot_id, run=start.run, step=start.step,
                              gait=genes.gait_turn(start.gait),
                              speed=genes.gait_speed(start.gait), cycle=start.cycle,
                              scheduled=self._scheduled(start),
                              offset_pulses=start.offset_pulses,
                              dropped_pulses=min(start.dropped_pulses, 255),
                              skipped=start.skipped, last=start.last)
            cycle.header.stamp = msg.header.stamp
            self.cycle_pub.publish(cycle)

    def _scheduled(self, start) -> Time:
        """start_time + step * 29 * period, exactly: two bridges given one start agree."""
        due = self._starts.scheduled(start.run, start.step)
        return self._to_ros(start.scheduled) if due is None else Time(sec=due[0], nanosec=due[1])

    def _on_link_event(self, level, message):
        if not self.context.ok():   # after Ctrl-C rosout is gone; the console is not
            # the logger's name (robot_a.stamp_bridge) and the robot, as the node's lines say
            robot = '' if f'robot {self.robot}' in message else f'robot {self.robot}: '
            print(f'[{level.upper()}] [{self.log.name}]: {robot}{message}',
                  file=sys.stderr)
            return
        if level == 'error':   # one call site per severity: rclpy requires it
            self.log.error(message)
        elif level == 'warn':
            self.log.warning(message)
        else:
            self.log.info(message)

    def _publish_diagnostics(self):
        self._log_stops()
        level, message, values = bridge_diagnostics.link_status(
            self.link.stats(), self.link.alive, self.commander, self.settings, self.rejected,
            self.last_rejection, ESTOP_TOPIC)
        self.diag_pub.publish(bridge_diagnostics.diagnostics_msg(
            level, bridge_diagnostics.status_name(self.robot), self.settings.port, message,
            values, self.get_clock().now().to_msg()))

    def destroy_node(self):
        """Ctrl-C: one stand-still frame to the Stamp, then close the port."""
        link = getattr(self, 'link', None)   # None if __init__ rejected the parameters
        if link is None:
            return super().destroy_node()
        link.stop()
        self.link = None
        if link.final_stand_still_sent:
            self._on_link_event('info', f'sent robot {self.robot} a stand-still frame; port '
                                        'closed')
        else:
            self._on_link_event('warn', f'could not send a stand-still frame to robot '
                                        f'{self.robot} (no Stamp); port closed')
        super().destroy_node()


def main(args=None):
    argv, own = ros_layer.ros_argv(args)
    options = bridge_options.build_parser().parse_args(own)
    try:
        bridge_options.check_options(options)
    except ValueError as exc:
        print(f'stamp_bridge: {exc}', file=sys.stderr)
        return ros_layer.EXIT_USAGE
    sys.setswitchinterval(0.0005)   # the frame clock's thread never waits long for the GIL
    emulators = []   # --dry-run: the emulated Stamp this process drives

    def make_node():
        if options.dry_run:
            servo = load_servo_config(options.servo_config, options.robot or 'a')
            emulators.append(StampEmulator(baud=options.baud or protocol.DEFAULT_BAUD,
                                           servo_config=servo,
                                           robot=options.robot or 'a').start())
            options.port = emulators[0].slave_path
        try:
            node = StampBridge(options)
        except BaseException:
            cleanup(None, quiet=True)
            raise
        if emulators:
            node.log.info(f'dry run: emulated Stamp on {emulators[0].slave_path}')
        return node

    def cleanup(_node, quiet=False):
        for emulator in emulators:
            emulator.stop()
            if not quiet:
                print(f'stamp_bridge (robot {options.robot or "a"}): dry run: the emulated '
                      f'Stamp executed {len(emulator.frames)} frames', file=sys.stderr)
        emulators.clear()

    return ros_layer.run_node('stamp_bridge', make_node, argv, cleanup=cleanup)


if __name__ == '__main__':
    sys.exit(main())

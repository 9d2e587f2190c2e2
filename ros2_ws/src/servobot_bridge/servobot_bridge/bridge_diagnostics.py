"""stamp_bridge's status on /diagnostics (plain Python): the level, message and values of its
Stamp link and its commands, the status name by which deploy finds each robot's link, and the
DiagnosticArray of a status (the bridge's and deploy's), built from the message classes."""
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue

from .commands import ALIGN_TOLERANCE_PULSES
from .link import diagnostic_level

ERROR_RECENT = 5.0   # s: a serial error this recent makes the diagnostics WARN
LEVELS = {'ok': DiagnosticStatus.OK, 'warn': DiagnosticStatus.WARN,
          'error': DiagnosticStatus.ERROR}
STATUS_NAME = 'stamp_bridge: Stamp link (robot {robot})'
LINK_STATE = 'link_state'   # the value of the link's state ('up', 'reconnecting', ...)


def status_name(robot):
    """The name of robot `robot`'s bridge's status."""
    return STATUS_NAME.format(robot=robot)


def robot_of(name, robots=('a', 'b')):
    """The robot whose bridge's status is named `name`, or None (another node's status)."""
    return next((robot for robot in robots if name == status_name(robot)), None)


class RunLog:
    """What to log of a Commander's stops and finished runs since the last look."""

    def __init__(self):
        self.stops = self.finished_runs = 0

    def news(self, commander):
        """(the reason of its newest stop, its newest finished run's summary), each None if
        there was none since the last call."""
        stop = finish = None
        if commander.stops != self.stops:
            self.stops, stop = commander.stops, commander.last_stop_reason
        if commander.finished_runs != self.finished_runs:
            self.finished_runs, finish = commander.finished_runs, commander.last_finish
        return stop, finish


def link_status(stats, alive, commander, settings, rejected, last_rejection, estop_topic):
    """('ok' | 'warn' | 'error', message, {key: value}) of a bridge: its link's stats and
    whether its thread is alive, its Commander, its BridgeSettings, the inputs it rejected."""
    level, message = diagnostic_level(stats, alive, ERROR_RECENT)
    if commander.estopped:
        level = 'error' if level == 'error' else 'warn'
        message = f'e-stop engaged ({estop_topic}); {message}'
    values = dict(stats)
    values.update({f'command_{k}': v for k, v in commander.status().items()})
    values.update(rejected_inputs=rejected, last_rejection=last_rejection,
                  last_stop=commander.last_stop_reason, last_finish=commander.last_finish,
                  baud=settings.baud, stop_bits=settings.stop_bits,
                  pulse_period_ms=round(settings.period * 1000, 3),
                  align_tolerance_pulses=ALIGN_TOLERANCE_PULSES,
                  servo_config=f'{settings.servo.source}: {settings.servo.describe()}')
    return level, message, values


def diagnostics_msg(level, name, hardware_id, message, values, stamp):
    """A DiagnosticArray of one status: level 'ok', 'warn' or 'error', its values as strings."""
    status = DiagnosticStatus(level=LEVELS[level], name=name, hardware_id=hardware_id,
                              message=message)
    status.values = [KeyValue(key=k, value=str(v)) for k, v in values.items()]
    msg = DiagnosticArray(status=[status])
    msg.header.stamp = stamp
    return msg

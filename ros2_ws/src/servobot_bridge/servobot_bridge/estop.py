"""`estop on|off|status` without rclpy: the command line, each bridge's e-stop and command state
as its /diagnostics status reports it, the lines printed, and when every bridge has confirmed.

`on` and `off` publish /estop (std_msgs/Bool) and wait until every bridge on the graph reports
the new state in its diagnostics; `status` waits until each has reported once.
"""
import argparse
import dataclasses
import math
from typing import Optional

from . import bridge_diagnostics

ACTIONS = ('on', 'off', 'status')
BRIDGE_NODE = 'stamp_bridge'   # the bridges' node name (each in its robot's namespace)
TIMEOUT_DEFAULT = 10.0   # s: discovery (up to ~3 s on loopback) and a diagnostics period (1 s)
# s after the first bridge's report: a diagnostics period (1 s) and room for discovering the
# other bridges' processes, unless --bridges says how many to wait for
SETTLE = 2.5
EXIT_OK, EXIT_UNHEARD, EXIT_USAGE = 0, 1, 2


class _Parser(argparse.ArgumentParser):
    """A usage error is one line on stderr (exit 2)."""

    def error(self, message):
        self.exit(EXIT_USAGE, f'{self.prog}: error: {message} (see --help)\n')


def _timeout(text):
    try:
        value = float(text)
    except ValueError:
        value = math.nan
    if not (math.isfinite(value) and 0 < value <= 600):
        raise argparse.ArgumentTypeError(f'must be a number of seconds in (0, 600], got {text!r}')
    return value


def build_parser():
    parser = _Parser(
        prog='estop',
        description='Engage (on) or release (off) the e-stop of every robot on the graph, or '
                    "print every bridge's e-stop and command state (status), from the bridges' "
                    '/diagnostics. on: every bridge stands at its next pulse and refuses '
                    'commands until off. Without --bridges it waits %g s after the first '
                    "bridge's report for the others, then counts the bridges on the graph. "
                    'Exits 1 if no bridge confirmed within --timeout.' % SETTLE)
    parser.add_argument('action', choices=ACTIONS, metavar='ACTION',
                        help='on, off or status')
    parser.add_argument('--timeout', type=_timeout, default=TIMEOUT_DEFAULT, metavar='SECONDS',
                        help='how long to wait for the bridges to confirm (default: '
                             '%(default)s)')
    parser.add_argument('--bridges', type=_count, metavar='N',
                        help='wait until N bridges reported (default: every bridge seen on the '
                             f'graph within {SETTLE:g} s of the first report)')
    return parser


def _count(text):
    try:
        value = int(text)
    except ValueError:
        value = 0
    if not 1 <= value <= 2:
        raise argparse.ArgumentTypeError(f'must be 1 or 2 (the robots a and b), got {text!r}')
    return value


@dataclasses.dataclass
class BridgeState:
    """One bridge's state, from its diagnostics status."""

    robot: str
    port: str
    estop: Optional[bool]
    link: str
    mode: str
    run: str
    message: str

    def line(self):
        estop = {True: 'ENGAGED', False: 'released', None: 'unknown'}[self.estop]
        run = f', run {self.run}' if self.run else ''
        return (f'robot {self.robot} ({self.port}): e-stop {estop}; link {self.link}; command '
                f'{self.mode}{run}; {self.message}')


def bridge_state(status):
    """The BridgeState of a diagnostic_msgs/DiagnosticStatus, None if not a bridge's."""
    robot = bridge_diagnostics.robot_of(status.name)
    if robot is None:
        return None
    values = {kv.key: kv.value for kv in status.values}
    estop = {'True': True, 'False': False}.get(values.get('command_estop'))
    run = values.get('command_run', '')
    if run:
        run += f' ({values.get("command_run_kind", "?")}, step {values.get("command_step", "?")})'
    return BridgeState(robot=robot, port=status.hardware_id, estop=estop,
                       link=values.get(bridge_diagnostics.LINK_STATE, '?'),
                       mode=values.get('command_mode', '?'), run=run, message=status.message)


class Tally:
    """The bridges heard so far and whether they are in the wanted e-stop state."""

    def __init__(self, action):
        self.wanted = {'on': True, 'off': False}.get(action)
        self.states = {}   # robot -> its newest BridgeState

    def on_diagnostics(self, msg):
        for status in msg.status:
            state = bridge_state(status)
            if state is not None:
                self.states[state.robot] = state

    def confirmed(self, state):
        return self.wanted is None or state.estop is self.wanted

    def done(self, bridges_on_graph):
        """True once at least one bridge, and as many as the graph holds (an int), reported the
        wanted state."""
        ok = [s for s in self.states.values() if self.confirmed(s)]
        return bool(ok) and len(ok) == len(self.states) and len(ok) >= bridges_on_graph

    def lines(self):
        return [self.states[robot].line() for robot in sorted(self.states)]

    def failure(self, action, timeout, bridges_on_graph, domain):
        """The one line that says why the command did not complete."""
        where = f'ROS_DOMAIN_ID={domain}' if domain else 'the default ROS_DOMAIN_ID'
        if not self.states:
            return (f'no bridge reported on /diagnostics within {timeout:g} s in {where} '
                    f'({bridges_on_graph} {BRIDGE_NODE} node(s) seen): is the graph running, in '
                    'this domain?')
        late = sorted(r for r, s in self.states.items() if not self.confirmed(s))
        if late:
            return (f'robot {", ".join(late)} did not report the e-stop '
                    f'{"engaged" if self.wanted else "released"} within {timeout:g} s')
        return (f'{len(self.states)} of {bridges_on_graph} bridges reported within {timeout:g} s')

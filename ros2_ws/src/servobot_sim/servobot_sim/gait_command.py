"""The one rule for GaitCommands, used by the sim node and by stamp_bridge (pure: no rclpy).

A GaitCommand asks for gait `turn` at speed level `speed` (a gait code, genes.gait_code) for
`repetitions` gait cycles. A teleop republishes its command
several times a second, so a command must never restart the gait cycle that is running:

- Nothing running (the robot stands): the command starts at once with its first gait cycle.
- A gait cycle running: it always finishes, and the command's `repetitions` gait cycles follow it.
  With the same gait (turn and speed) that is seamless: the robot keeps its place in the cycle
  and the count restarts from the new value, so a command re-sent faster than a gait cycle
  keeps the robot walking and the last one still ends, `repetitions` cycles after the cycle it
  arrived in. A different gait takes over at the end of the running gait cycle.
- repetitions 0 stops at once (the robot stands on the next pulse, or the next sim step).

Both nodes work at gait-cycle resolution through `GaitCommandRule`: `command()` when a message
arrives, `next_cycle()` at every gait-cycle boundary. The bridge starts the first cycle itself
when `command()` answers START; the sim's next step does it. `ResendLog` throttles the
per-message log lines of both.
"""
from . import genes

START = 'start'   # nothing was running: call next_cycle() now for the command's first cycle
KEEP = 'keep'     # the same gait is running: it keeps its place, the count restarts
NEXT = 'next'     # another gait is running: this one takes over at the end of its gait cycle
STOP = 'stop'     # repetitions 0: stand at once


class GaitCommandRule:
    """One robot's GaitCommand, at gait-cycle resolution."""

    def __init__(self):
        self.clear()

    def clear(self):
        self.gait = None        # the command's gait code; None = no command
        self.cycles_left = 0    # its gait cycles not yet started

    @property
    def active(self) -> bool:
        return self.gait is not None and self.cycles_left > 0

    def command(self, turn, repetitions, running_gait=None, field='gait_command',
                speed=0) -> str:
        """A GaitCommand arrived; `running_gait` is the gait code of the running cycle (None:
        none).

        Returns START, KEEP, NEXT or STOP. ValueError (naming `field`) for a turn or repetitions
        out of 0..31 or a speed out of 0..3; the state is then unchanged.
        """
        turn = genes.check_turn(turn, f'{field}.turn')
        repetitions = genes.check_repetitions(repetitions, f'{field}.repetitions')
        gait = genes.gait_code(turn, genes.check_speed(speed, f'{field}.speed'))
        if repetitions == 0:
            self.clear()
            return STOP
        self.gait, self.cycles_left = gait, repetitions
        if running_gait is None:
            return START
        return KEEP if gait == running_gait else NEXT

    def next_cycle(self):
        """Gait code of the gait cycle that starts now, or None once the command is over."""
        if not self.active:
            self.clear()
            return None
        self.cycles_left -= 1
        return self.gait


class ResendLog:
    """When to log a per-message line: on a change, else at most once per `interval` seconds.

    `line(key, now)` returns None (stay quiet) or the number of identical messages since the
    last line that was logged (0 for a new key), to be appended as "(N more since)".
    """

    def __init__(self, interval: float = 5.0):
        self.interval = interval
        self._key = None
        self._logged_at = None
        self._suppressed = 0

    def line(self, key, now: float):
        if key != self._key or self._logged_at is None or now - self._logged_at >= self.interval:
            repeats = self._suppressed if key == self._key else 0
            self._key, self._logged_at, self._suppressed = key, now, 0
            return repeats
        self._suppressed += 1
        return None


def resend_suffix(repeats: int) -> str:
    return f' ({repeats} more like it since the last line)' if repeats else ''

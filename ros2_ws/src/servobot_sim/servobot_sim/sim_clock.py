"""The sim node's real-time step scheduler: how many gait cycles are due at a timer tick.

No rclpy. At `rate` the live arena runs one gait cycle per CYCLE_SECONDS / rate seconds of wall
clock, counted from a base (a time and the steps done then). A tick runs the steps that are
due, at most MAX_STEPS_PER_TICK: a machine that cannot keep up slows the sim down rather than
letting it burst. The clock is a callable (time.monotonic by default), so that a test drives
it with a fake one.
"""
import math
import time

from servobot_sim import genes

CYCLE_SECONDS = genes.PULSES_PER_CYCLE * 0.025   # one gait cycle: 29 pulses of ~25 ms
MIN_TICK = 0.02         # fastest timer; higher rates run several steps per tick
MAX_STEPS_PER_TICK = 500  # beyond this the machine cannot keep up; the sim slows down instead


def tick_period(rate):
    """Seconds between two timer ticks at `rate`: one gait cycle's time, at least MIN_TICK."""
    return max(CYCLE_SECONDS / rate, MIN_TICK)


class StepClock:
    """The wall-clock base that the steps of the live trial are counted from."""

    def __init__(self, clock=time.monotonic):
        self._clock = clock
        self.restart(0)

    def now(self):
        """The clock's time, in seconds."""
        return self._clock()

    def restart(self, steps):
        """Count from now, with `steps` steps done: a new trial, a new rate, an idle arena."""
        self._t0 = self._clock()
        self._base = steps

    def due(self, steps, rate, now):
        """Steps due at time `now` at `rate`, with `steps` done (0: none yet).

        A gait cycle is due a quarter of its time early (`+ 0.25`): a tick that comes a little
        early (timer jitter) still runs the step it is for. More than MAX_STEPS_PER_TICK due:
        MAX_STEPS_PER_TICK, and the base moves on so that the rest are dropped.
        """
        target = math.floor((now - self._t0) * rate / CYCLE_SECONDS + 0.25)
        due = target - (steps - self._base)
        if due <= 0:
            return 0
        if due > MAX_STEPS_PER_TICK:
            self.restart(steps + MAX_STEPS_PER_TICK)
            return MAX_STEPS_PER_TICK
        return due

"""The sim node's step clock (servobot_sim.sim_clock), driven by a fake clock: plain pytest, no
ROS and no waiting."""
import pytest

from servobot_sim import sim_clock
from servobot_sim.sim_clock import CYCLE_SECONDS, MAX_STEPS_PER_TICK, StepClock


class FakeClock:
    """A clock that moves only when told: `clock.t = ...` or `clock.advance(cycles, rate)`."""

    def __init__(self, t=100.0):
        self.t = t

    def __call__(self):
        return self.t

    def advance(self, cycles, rate=1.0):
        self.t += cycles * CYCLE_SECONDS / rate
        return self.t


def test_one_gait_cycle_a_cycle_time_at_rate_1():
    clock = FakeClock()
    steps = StepClock(clock)
    assert steps.due(0, 1.0, clock()) == 0
    assert steps.due(0, 1.0, clock.advance(0.7)) == 0
    assert steps.due(0, 1.0, clock.advance(0.1)) == 1   # due from 0.75 of a cycle on
    assert steps.due(1, 1.0, clock.advance(0.25)) == 0   # one done, the next not yet
    assert steps.due(1, 1.0, clock.advance(1.0)) == 1


def test_a_late_tick_catches_up():
    clock = FakeClock()
    steps = StepClock(clock)
    assert steps.due(0, 1.0, clock.advance(3.0)) == 3
    assert steps.due(3, 1.0, clock()) == 0
    assert steps.due(2, 1.0, clock()) == 1   # a step not taken (commands ended) stays due


@pytest.mark.parametrize('rate', [0.01, 0.5, 1.0, 10.0, 200.0, 1000.0])
def test_the_rate_multiplies_the_cycles_due(rate):
    clock = FakeClock()
    steps = StepClock(clock)
    assert steps.due(0, rate, clock.advance(7.0, rate)) == 7
    assert steps.due(0, rate, clock.advance(0.5, rate)) == 7   # 7.5 + 0.25 floors to 7
    assert steps.due(0, rate, clock.advance(0.3, rate)) == 8


def test_restart_counts_from_now_with_the_steps_done():
    clock = FakeClock()
    steps = StepClock(clock)
    clock.advance(50.0)
    steps.restart(12)   # an idle arena, or a new rate: the time before does not count
    assert steps.due(12, 1.0, clock()) == 0
    assert steps.due(12, 1.0, clock.advance(1.0)) == 1
    assert steps.due(12, 4.0, clock.advance(1.0, 4.0)) == 5   # rate 4 from the restart


def test_no_more_than_max_steps_per_tick_and_the_rest_is_dropped():
    clock = FakeClock()
    steps = StepClock(clock)
    assert steps.due(0, 1000.0, clock.advance(10 * MAX_STEPS_PER_TICK, 1000.0)) == \
        MAX_STEPS_PER_TICK
    # the base moved: once that burst is done nothing more is due until the clock moves on
    assert steps.due(MAX_STEPS_PER_TICK, 1000.0, clock()) == 0
    assert steps.due(MAX_STEPS_PER_TICK, 1000.0, clock.advance(3.0, 1000.0)) == 3


def test_the_timer_period():
    assert CYCLE_SECONDS == pytest.approx(0.725)
    assert sim_clock.tick_period(1.0) == CYCLE_SECONDS
    assert sim_clock.tick_period(10.0) == pytest.approx(0.0725)
    assert sim_clock.tick_period(1000.0) == sim_clock.MIN_TICK   # several steps per tick
    assert sim_clock.tick_period(0.01) == pytest.approx(72.5)


def test_now_is_the_clock():
    clock = FakeClock(t=3.5)
    assert StepClock(clock).now() == 3.5

"""The one GaitCommand rule of the sim node and stamp_bridge, and the resend log throttle."""
import pytest

from servobot_sim import gait_command
from servobot_sim.gait_command import KEEP, NEXT, START, STOP, GaitCommandRule, ResendLog


def cycles(rule, n):
    return [rule.next_cycle() for _ in range(n)]


def test_from_standing_a_command_starts_and_runs_its_repetitions():
    rule = GaitCommandRule()
    assert rule.command(16, 3) == START
    assert cycles(rule, 5) == [16, 16, 16, None, None]
    assert not rule.active


def test_a_resend_keeps_walking_and_the_last_one_still_ends():
    rule = GaitCommandRule()
    rule.command(16, 2)
    gaits = [rule.next_cycle()]          # the first cycle runs
    for _ in range(6):                   # a teleop re-sends during every cycle
        assert rule.command(16, 2, running_gait=16) == KEEP
        gaits.append(rule.next_cycle())
    assert gaits == [16] * 7
    assert cycles(rule, 4) == [16, None, None, None], '2 cycles after the last resend'


def test_another_turn_follows_the_running_cycle_and_zero_stops():
    rule = GaitCommandRule()
    rule.command(16, 5)
    rule.next_cycle()
    assert rule.command(3, 1, running_gait=16) == NEXT
    assert cycles(rule, 2) == [3, None]
    rule.command(9, 4)
    assert rule.command(9, 0, running_gait=9) == STOP
    assert rule.next_cycle() is None


@pytest.mark.parametrize('turn, repetitions, speed, message', [
    (32, 1, 0, 'robot_a/gait_command.turn = 32 is out of range 0..31'),
    (16, 40, 0, 'robot_a/gait_command.repetitions = 40 is out of range 0..31'),
    (16, 1, 4, 'robot_a/gait_command.speed = 4 is out of range 0..3')])
def test_bad_values_name_the_field_and_change_nothing(turn, repetitions, speed, message):
    rule = GaitCommandRule()
    rule.command(16, 2)
    with pytest.raises(ValueError, match=message):
        rule.command(turn, repetitions, 16, field='robot_a/gait_command', speed=speed)
    assert cycles(rule, 3) == [16, 16, None]


def test_a_speed_is_another_gait():
    rule = GaitCommandRule()
    assert rule.command(16, 2, speed=2) == START
    assert rule.command(16, 2, running_gait=rule.next_cycle(), speed=3) == NEXT
    assert cycles(rule, 3) == [112, 112, None]
    assert rule.command(16, 1, running_gait=112, speed=3) == KEEP


def test_resend_log_logs_changes_and_then_at_most_every_interval():
    log = ResendLog(interval=5.0)
    lines = [(t, log.line(('16', 2), t)) for t in (0.0, 0.1, 0.2, 0.3)]
    assert [r for _, r in lines] == [0, None, None, None]
    assert log.line(('16', 3), 0.4) == 0, 'a new command is logged at once'
    assert log.line(('16', 3), 0.5) is None
    assert log.line(('16', 3), 5.5) == 1, 'then, after the interval, with the count'
    assert gait_command.resend_suffix(1).startswith(' (1 more')
    assert gait_command.resend_suffix(0) == ''

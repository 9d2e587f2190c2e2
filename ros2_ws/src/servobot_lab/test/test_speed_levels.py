"""Speed levels on the lab robots (doc/hardware.md, "Speed levels"): the leg model walks each
level's frames, and every gait covers less ground at every higher level. Its turn keeps its
sign at every level on the shipped robot a and on a robot without deviations; robot b's
weakest sharp turns (gaits 1 and 2, about 7 degrees a cycle) stop turning at level 3, where
its own drift is as large as what is left of the turn, and a gentle turn its drift cancels
(gait 18, 0.4 degrees) changes sign: measured, and stated where the levels are chosen."""
import math

import pytest

from servobot_lab import calibrate
from servobot_lab import lab as lab_module
from servobot_sim import genes

SPEEDS = range(genes.SPEED_LEVELS)


def measured(lab, robot):
    """{(turn, speed): (distance, turn degrees)} of steady cycles of every gait and level."""
    codes = calibrate.speed_codes(range(1, genes.TURN_MAX + 1), SPEEDS)
    result = calibrate.calibrate_lab(robot, repetitions=1, cycles=4, gaits=codes, lab=lab,
                                     form='paper')
    out = {}
    for code, gait in result.results.items():
        s = gait.stats()
        out[(genes.gait_turn(code), genes.gait_speed(code))] = (s.distance, s.turn)
    return out


@pytest.fixture(scope='module')
def robots():
    return {'a': measured(lab_module.Lab(), 'a'), 'b': measured(lab_module.Lab(), 'b'),
            'ideal': measured(lab_module.Lab(deviations=False), 'a')}


@pytest.mark.parametrize('robot', ['a', 'b', 'ideal'])
def test_distance_falls_with_the_speed_level_at_every_gait(robots, robot):
    for turn in range(1, genes.TURN_MAX + 1):
        distance = [robots[robot][(turn, s)][0] for s in SPEEDS]
        assert all(b < a - 0.2 for a, b in zip(distance, distance[1:])), (turn, distance)


@pytest.mark.parametrize('robot', ['a', 'ideal'])
def test_the_turn_keeps_its_sign(robots, robot):
    for turn in range(1, genes.TURN_MAX + 1):
        if turn == genes.TURN_STRAIGHT and robot == 'ideal':
            continue
        signs = {math.copysign(1.0, robots[robot][(turn, s)][1]) for s in SPEEDS}
        assert len(signs) == 1, (turn, [robots[robot][(turn, s)][1] for s in SPEEDS])


def test_robot_b_keeps_its_turns_but_where_its_drift_is_as_large(robots):
    b = robots['b']
    flips = sorted(turn for turn in range(1, genes.TURN_MAX + 1) if turn != 16
                   and len({math.copysign(1.0, b[(turn, s)][1]) for s in SPEEDS}) > 1)
    assert flips == [1, 2, 18]
    assert all(abs(b[(turn, 3)][1]) < 0.6 for turn in (1, 2))
    assert abs(b[(18, 0)][1]) < 1.0

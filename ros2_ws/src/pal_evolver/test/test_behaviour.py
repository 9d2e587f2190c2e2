"""The behaviour measures on hand-made trials: joint-push share and the circling partner."""
import math

import numpy as np
import pytest

from pal_evolver import behaviour
from pal_evolver.behaviour import CircleRule
from servobot_sim import arena_config, gait_tables, model

HALF = 9.0


class Builder:
    """A hand-made stage-2 trial: the box and both robots, step by step."""

    def __init__(self):
        self.box = [(125.0, 125.0)]
        self.rows = {r: [(125.0 if r == 'a' else 116.0, 116.0 if r == 'a' else 125.0,
                          math.pi / 2 if r == 'a' else 0.0, False, False)] for r in 'ab'}

    def step(self, box=(0.0, 0.0), a=None, b=None):
        """One step: the box moves by `box`; a/b: (x, y, heading_deg, pushing, contact) or None
        to stay put out of contact."""
        bx, by = self.box[-1]
        self.box.append((bx + box[0], by + box[1]))
        for name, pose in (('a', a), ('b', b)):
            x, y, h, _, _ = self.rows[name][-1]
            if pose is None:
                pose = (x, y, math.degrees(h), False, False)
            x, y, h, pushing, contact = pose
            self.rows[name].append((x, y, math.radians(h), pushing, contact or pushing))
        return self

    def push(self, n, a=True, b=True):
        """n steps of pushing the box up (A, bottom face) and right (B, left face)."""
        for _ in range(n):
            bx, by = self.box[-1]
            mx, my = (2.0 if b else 0.0), (2.0 if a else 0.0)
            self.step((mx, my),
                      a=(bx + mx, by + my - HALF, 90.0, True, True) if a else None,
                      b=(bx + mx - HALF, by + my, 0.0, True, True) if b else None)
        return self

    def trajectory(self):
        box = np.array(self.box)
        robots = {}
        for name, rows in self.rows.items():
            x, y, h, pushing, contact = (np.array(c) for c in zip(*rows))
            n = len(rows)
            robots[name] = model.RobotPath(present=True, x=x, y=y, heading=h,
                                           gait=np.zeros(n, np.uint8),
                                           cycle=np.zeros(n, np.uint8),
                                           endurance=np.zeros(n, np.int64),
                                           box_contact=contact.astype(bool),
                                           pushing=pushing.astype(bool))
        return model.Trajectory(box_x=box[:, 0], box_y=box[:, 1], robots=robots, snapshots=())


def circle_out(builder, robot='b', turn=360.0, radius=12.0, steps=12, partner_pushes=True,
               headings=None):
    """`robot` leaves its face, walks a loop `radius` out turning `turn` degrees in all (or
    through `headings`, one per step), and touches the box again; the partner pushes meanwhile
    (or stands)."""
    headings = headings or [turn * i / steps for i in range(1, steps + 1)]
    steps = len(headings)
    for i, heading in enumerate(headings, start=1):
        bx, by = builder.box[-1]
        my = 2.0 if partner_pushes else 0.0
        out = radius * math.sin(math.pi * i / (steps + 1))
        back = i == steps
        if robot == 'b':
            pose_b = (bx - HALF - (0.0 if back else out), by + my, heading, False, back)
            pose_a = (bx, by + my - HALF, 90.0, True, True) if partner_pushes else None
        else:
            pose_a = (bx, by + my - HALF - (0.0 if back else out), 90.0 + heading, False, back)
            pose_b = None
        builder.step((0.0, my), a=pose_a, b=pose_b)
    return builder


def test_a_team_that_always_pushes_together_has_share_one_and_no_excursions():
    result = behaviour.analyse(Builder().push(20).trajectory(), HALF)
    assert (result.steps, result.moving_steps, result.joint_steps) == (20, 20, 20)
    assert result.joint_share == 1.0 and result.excursions == () and result.circles == ()
    assert result.pushes == {'a': 20, 'b': 20}
    assert '20 (100%) with both pushing' in result.describe()


def test_the_papers_partner_circles_away_and_comes_back_while_the_other_pushes():
    b = circle_out(Builder().push(5), turn=360.0).push(5)
    result = behaviour.analyse(b.trajectory(), HALF)
    assert len(result.circles) == 1
    circle = result.circles[0]
    assert (circle.robot, circle.start, circle.end) == ('b', 6, 17)
    assert circle.turn == pytest.approx(360.0, abs=1e-9) and circle.away > 6.0
    assert circle.partner_pushes == circle.steps
    # 22 box-moving steps: 10 joint, 12 with A alone
    assert (result.moving_steps, result.joint_steps) == (22, 10)
    assert result.joint_share == pytest.approx(10 / 22)
    assert 'circled away while the partner pushed: B (steps 6-17' in result.describe()
    mirrored = behaviour.analyse(circle_out(Builder().push(3), turn=-330.0).push(2)
                                 .trajectory(), HALF)
    assert len(mirrored.circles) == 1 and mirrored.circles[0].turn < 0


@pytest.mark.parametrize('case', ['turns_back', 'partner_idle', 'stays_close', 'never_back',
                                  'half_circle'])
def test_leaving_the_box_without_the_papers_circle_is_not_one(case):
    b = Builder().push(5)
    if case == 'turns_back':       # turns away and back again: a net turn of 0
        circle_out(b, headings=[30.0 * i for i in range(1, 7)] + [150.0 - 30.0 * i
                                                                  for i in range(6)])
    elif case == 'partner_idle':
        circle_out(b, partner_pushes=False)
    elif case == 'stays_close':
        circle_out(b, radius=4.0)
    elif case == 'never_back':     # the trial ends while it is away
        circle_out(b)
        b.rows['b'][-1] = b.rows['b'][-1][:3] + (False, False)
    else:
        circle_out(b, turn=180.0)
    b.push(2, b=case != 'never_back')
    result = behaviour.analyse(b.trajectory(), HALF)
    assert result.circles == ()
    left = [e for e in result.excursions if e.robot == 'b']
    assert len(left) == (0 if case == 'never_back' else 1)


def test_the_rule_is_a_parameter_and_is_checked():
    b = circle_out(Builder().push(3), turn=200.0).push(2)
    assert behaviour.analyse(b.trajectory(), HALF).circles == ()
    assert len(behaviour.analyse(b.trajectory(), HALF, CircleRule(turn=180.0)).circles) == 1
    with pytest.raises(ValueError, match='circle rule partner_share = 2 is out of range'):
        CircleRule(partner_share=2)


def test_the_share_is_pooled_over_trials_and_nan_when_the_box_never_moves():
    joint = behaviour.analyse(Builder().push(30).trajectory(), HALF)
    alone = behaviour.analyse(Builder().push(10, b=False).trajectory(), HALF)
    still = behaviour.analyse(Builder().step().step().trajectory(), HALF)
    assert behaviour.pooled_joint_share([joint, alone]) == pytest.approx(30 / 40)
    assert math.isnan(still.joint_share) and math.isnan(behaviour.pooled_joint_share([still]))
    assert still.describe().startswith('the box never moved')


def test_a_real_trial_of_the_model_is_read_the_same_way():
    from servobot_sim import genes
    straight = genes.genes_from_cycles([(genes.TURN_STRAIGHT, 31)] + [(0, 0)] * 8,
                                       [(genes.TURN_STRAIGHT, 31)] + [(0, 0)] * 8)
    # classic arena, ideal table: the pair pushes jointly all the way to the corner
    config = arena_config.ArenaConfig(**arena_config.preset_options('classic'),
                                      start_a=(125.0, 116.0, math.pi / 4),
                                      start_b=(116.0, 125.0, math.pi / 4))
    (result,) = behaviour.team_behaviour(straight, straight, config,
                                         gait_tables.load_gait_table('ideal'))
    assert result.joint_share == 1.0 and result.moving_steps == result.joint_steps > 30

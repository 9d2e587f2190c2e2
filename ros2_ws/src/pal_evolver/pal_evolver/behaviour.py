"""What a team's robots do in a trial: how often they push together, and whether one of them
circles away and comes back while the other keeps pushing.

doc/experiments.md, "What a team's robots do", defines the two measures this module implements
(the joint-push share, pooled over trials, and the circle, `CircleRule`) and the paper's words
they test. Both read a trial's trajectory (servobot_sim.model.Trajectory, rows 0..steps; row i
is the state after step i). No rclpy here.
"""
import dataclasses
import math

import numpy as np

from pal_evolver import config as config_mod
from pal_evolver.evaluator import STREAM_RESCORE, model_from_resolved, resolve_model
from servobot_sim import execution_noise, model

ROBOTS = ('a', 'b')


@dataclasses.dataclass(frozen=True)
class CircleRule:
    """When an excursion counts as the paper's circle (doc/experiments.md, "What a team's
    robots do")."""

    turn: float = 270.0          # degrees of net heading change, at least
    away: float = 6.0            # units from the box's surface at the farthest, at least
    partner_share: float = 0.5   # share of the excursion's steps the partner pushes, at least

    def __post_init__(self):
        for name, low, high in (('turn', 0.0, 3600.0), ('away', 0.0, 1000.0),
                                ('partner_share', 0.0, 1.0)):
            value = getattr(self, name)
            if not (isinstance(value, (int, float)) and math.isfinite(value)
                    and low <= value <= high):
                raise ValueError(f'circle rule {name} = {value!r} is out of range {low}..{high}')


@dataclasses.dataclass(frozen=True)
class Excursion:
    """One robot out of contact with the box between two contacts: steps start..end - 1 out,
    step end back in contact."""

    robot: str
    start: int
    end: int
    turn: float            # net heading change over steps start..end, degrees (+ = left)
    away: float            # farthest distance from the box's surface, units
    partner_pushes: int    # steps of start..end - 1 in which the partner pushed
    circle: bool           # counts as the paper's circle under the CircleRule used

    @property
    def steps(self):
        return self.end - self.start


@dataclasses.dataclass(frozen=True)
class TrialBehaviour:
    steps: int
    moving_steps: int      # steps in which the box moved
    joint_steps: int       # of those, steps in which both robots pushed
    pushes: dict           # robot -> steps in which it pushed
    excursions: tuple      # every Excursion of both robots, in order of start

    @property
    def joint_share(self):
        return self.joint_steps / self.moving_steps if self.moving_steps else math.nan

    @property
    def circles(self):
        return tuple(e for e in self.excursions if e.circle)

    def describe(self):
        """One line: what the box and the robots did."""
        if self.moving_steps == 0:
            return f'the box never moved ({self.steps} steps)'
        share = f'{self.joint_share:.0%}'
        left = {r: sum(1 for e in self.excursions if e.robot == r) for r in ROBOTS}
        circles = [f'{e.robot.upper()} (steps {e.start}-{e.end}, turned {e.turn:+.0f} deg, '
                   f'{e.away:.0f} units out)' for e in self.circles]
        return (f'box moved in {self.moving_steps} of {self.steps} steps, {self.joint_steps} '
                f'({share}) with both pushing; A pushed in {self.pushes["a"]} steps, B in '
                f'{self.pushes["b"]}; left the box and came back: A {left["a"]}, B {left["b"]} '
                f'times; circled away while the partner pushed: '
                + (', '.join(circles) if circles else 'never'))


def box_moving(trajectory):
    """(steps,) bool: the box moved in step i + 1."""
    return (np.diff(trajectory.box_x) != 0.0) | (np.diff(trajectory.box_y) != 0.0)


def _surface_distance(x, y, box_x, box_y, half):
    dx = np.maximum(np.abs(x - box_x) - half, 0.0)
    dy = np.maximum(np.abs(y - box_y) - half, 0.0)
    return np.hypot(dx, dy)


def excursions(trajectory, robot, half_box, rule=CircleRule()):
    """Every excursion of `robot` (out of contact between two contacts), judged by `rule`."""
    path = trajectory.robots[robot]
    partner = trajectory.robots[ROBOTS[1 - ROBOTS.index(robot)]]
    contact = np.asarray(path.box_contact, dtype=bool)
    turn = np.degrees(np.remainder(np.diff(path.heading) + math.pi, 2 * math.pi) - math.pi)
    away = _surface_distance(path.x, path.y, trajectory.box_x, trajectory.box_y, half_box)
    found = []
    last = None                       # the last row (step) in contact
    for i in range(1, len(contact)):
        if not contact[i]:
            continue
        if last is not None and i > last + 1:
            start, end = last + 1, i
            net = float(turn[start - 1:end].sum())          # rows start-1 -> end
            far = float(away[start:end].max())
            pushes = int(np.asarray(partner.pushing[start:end], dtype=bool).sum())
            circle = (abs(net) >= rule.turn and far >= rule.away
                      and pushes >= rule.partner_share * (end - start))
            found.append(Excursion(robot, start, end, net, far, pushes, circle))
        last = i
    return found


def analyse(trajectory, half_box, rule=CircleRule()):
    """The TrialBehaviour of a stage-2 trial's trajectory."""
    moving = box_moving(trajectory)
    a, b = (np.asarray(trajectory.robots[r].pushing[1:], dtype=bool) for r in ROBOTS)
    found = excursions(trajectory, 'a', half_box, rule) + excursions(trajectory, 'b',
                                                                    half_box, rule)
    return TrialBehaviour(steps=len(moving), moving_steps=int(moving.sum()),
                          joint_steps=int((moving & a & b).sum()),
                          pushes={'a': int(a.sum()), 'b': int(b.sum())},
                          excursions=tuple(sorted(found, key=lambda e: (e.start, e.robot))))


def pooled_joint_share(behaviours):
    """Joint box-moving steps over box-moving steps, summed over the trials (NaN if the box
    never moved)."""
    moving = sum(b.moving_steps for b in behaviours)
    return sum(b.joint_steps for b in behaviours) / moving if moving else math.nan


def team_trials(genes_a, genes_b, config, tables, noise_key=None, trials=1):
    """The recorded trajectories of a team: one trial, or with execution noise `trials` of
    them keyed (*noise_key, 0..trials - 1)."""
    keys = [None] if noise_key is None else [(*noise_key, t) for t in range(trials)]
    return [model.run_trial(genes_a, genes_b, config=config, table=tables, record=True,
                            noise_key=key).trajectory for key in keys]


def team_behaviour(genes_a, genes_b, config, tables, noise_key=None, trials=1,
                   rule=CircleRule()):
    """TrialBehaviour of each of a team's trials (see team_trials)."""
    return [analyse(t, config.half_box, rule)
            for t in team_trials(genes_a, genes_b, config, tables, noise_key, trials)]


@dataclasses.dataclass(frozen=True)
class TeamSummary:
    """A run's final elite team over its trials (one, or the re-scoring trials with noise)."""

    name: str
    kind: str              # 'elite' (the last generation's elite) or 'best' (older folders)
    trials: tuple          # TrialBehaviour of each trial

    @property
    def joint_share(self):
        return pooled_joint_share(self.trials)

    @property
    def circling(self):
        """The team circles if at least half of its trials show a circle."""
        return 2 * sum(1 for t in self.trials if t.circles) >= len(self.trials) > 0

    def describe(self):
        first = self.trials[0].describe() if self.trials else 'no elite team'
        if len(self.trials) <= 1:
            return first
        circled = sum(1 for t in self.trials if t.circles)
        return (f'over {len(self.trials)} noisy trials: joint-push share '
                f'{_share(self.joint_share)}, a circle in {circled} of them; first trial: '
                f'{first}')


def _share(value):
    return 'n/a (the box never moved)' if math.isnan(value) else f'{value:.2f}'


def run_summary(result, config, rule=CircleRule()):
    """TeamSummary of a run summary's final elite team (runner.run_one's), on the model the
    run evaluated on; with execution noise, on the trials its fitness was re-scored on."""
    elite = result.get('elite')
    if elite is None:
        return TeamSummary(result['name'], 'none', ())
    resolved = result.get('resolved') or resolve_model(config_mod.upgrade(config))
    arena, tables = model_from_resolved(resolved)
    noisy = execution_noise.noise_on(arena.execution_noise, tables)
    key = (config['seed'], STREAM_RESCORE, elite['generation']) if noisy else None
    trials = config['evaluator.rescore_trials'] if noisy else 1
    return TeamSummary(result['name'], elite['kind'],
                       tuple(team_behaviour(elite['genes_a'], elite['genes_b'], arena, tables,
                                            key, trials, rule)))


def pooled(summaries):
    """(joint-push share pooled over every trial of the teams, teams circling, teams)."""
    trials = [t for s in summaries for t in s.trials]
    return pooled_joint_share(trials), sum(1 for s in summaries if s.circling), len(summaries)

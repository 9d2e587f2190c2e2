"""Anytime learning's model update: a robot's gait table re-estimated from its robot trials.

doc/anytime.md, "Model update", gives the estimator this module implements: which gait cycles
count as observations (`cycle_observations`) and the closed-form estimate
(`estimate_table`: pooled spread, shared correction of the prior table, shrinkage per gait).
Distances are in units and turns in degrees per gait cycle, as in servobot_sim's gait tables.
No rclpy here.
"""
import dataclasses
import math

import numpy as np

from servobot_sim import gait_tables, poses
from servobot_sim import genes as genes_mod
from servobot_sim.team_trial import END_LEFT_ARENA

GAITS = gait_tables.GAITS
TURN_MAX_PER_CYCLE = 90.0      # degrees: no gait of a ServoBot turns more in one cycle
DISTANCE_MAX_PER_CYCLE = 50.0  # units: nor walks farther
NEAR_FACTOR = 2.0              # robots closer than this many diameters may block each other
VARIANCE_FLOOR = 1e-8          # units^2 / degrees^2: a spread of 0 would make weights infinite
FIT_ITERATIONS = 50


@dataclasses.dataclass(frozen=True)
class Hyper:
    """The estimator's prior on the systematic correction (doc/anytime.md, "Model update")."""

    scale_sd: float = 0.5            # k ~ N(1, scale_sd^2), distance and turn
    distance_offset_sd: float = 1.0  # c ~ N(0, sd^2), units per cycle
    turn_offset_sd: float = 5.0      # c ~ N(0, sd^2), degrees per cycle


def cycle_motion(start, end):
    """(distance, turn_deg) of one gait cycle between two poses (x, y, heading): the
    calibration's measure (servobot_sim.poses.cycle_motion)."""
    distance, turn, _ = poses.cycle_motion(tuple(start), tuple(end))
    return distance, turn


def cycle_observations(trial, robot, arena):
    """[(gait, distance, turn)] of the cycles of `robot` ('a' or 'b') in a robot trial that
    measure its gait (the rules: doc/anytime.md, "Model update"). trial: a
    team_trial.TeamTrial; arena: the ArenaConfig (its size and robot diameter)."""
    path = np.asarray(trial.paths.get(robot, ()), dtype=float)
    gaits = list(trial.gaits.get(robot, ()))
    steps = len(gaits)
    if steps == 0 or path.shape[0] < steps + 1:
        return []
    contact = list(trial.contact.get(robot, ())) or [False] * steps
    other = np.asarray(trial.paths.get('b' if robot == 'a' else 'a', ()), dtype=float)
    near = NEAR_FACTOR * arena.robot_diameter
    last = steps - 1 if trial.end_reason == END_LEFT_ARENA else steps
    out = []
    for k in range(1, last):       # cycle k runs from path row k to row k + 1; 0 is from rest
        gait = int(gaits[k])
        if gait == genes_mod.TURN_STAND_STILL or (k < len(contact) and contact[k]):
            continue
        if other.shape[0] > k + 1 and any(
                math.hypot(path[i, 0] - other[i, 0], path[i, 1] - other[i, 1]) < near
                for i in (k, k + 1)):
            continue
        distance, turn = cycle_motion(path[k], path[k + 1])
        if abs(turn) > TURN_MAX_PER_CYCLE or abs(distance) > DISTANCE_MAX_PER_CYCLE:
            continue
        out.append((gait, float(distance), float(turn)))
    return out


@dataclasses.dataclass
class QuantityFit:
    """One quantity's estimate: per gait (index 0..31) mean and sd, and the fit's summary."""

    mean: np.ndarray
    sd: np.ndarray
    offset: float
    scale: float
    tau: float
    gaits_seen: int


def _fit(prior, s0, nu0, samples, offset_sd, scale_sd):
    """The estimate of one quantity (distance or turn) for gaits 1..31.

    prior, s0, nu0: arrays (32,) (index 0 unused); samples: {gait: [values]}."""
    n = np.zeros(GAITS + 1)
    mean = np.zeros(GAITS + 1)
    ss = np.zeros(GAITS + 1)
    for gait, values in samples.items():
        v = np.asarray(values, dtype=float)
        n[gait], mean[gait] = v.size, v.mean()
        ss[gait] = float(((v - v.mean()) ** 2).sum())
    seen = np.flatnonzero(n[1:] > 0) + 1
    var = (nu0 * s0 ** 2 + ss) / np.maximum(nu0 + np.maximum(n - 1, 0), 1e-12)
    var = np.maximum(var, VARIANCE_FLOOR)
    theta0 = np.array([0.0, 1.0])
    precision0 = np.diag([1.0 / offset_sd ** 2, 1.0 / scale_sd ** 2])
    theta, tau2 = theta0.copy(), 0.0
    if seen.size:
        x, y, noise = prior[seen], mean[seen], var[seen] / n[seen]
        design = np.stack([np.ones_like(x), x], axis=1)
        tau2 = max(0.0, float(np.mean((y - x) ** 2 - noise)))
        for _ in range(FIT_ITERATIONS):
            weight = 1.0 / (tau2 + noise)
            lhs = design.T @ (design * weight[:, None]) + precision0
            rhs = design.T @ (weight * y) + precision0 @ theta0
            theta = np.linalg.solve(lhs, rhs)
            residual = y - design @ theta
            new_tau2 = max(0.0, float(np.mean(residual ** 2 - noise)))
            if abs(new_tau2 - tau2) <= 1e-12 * max(1.0, tau2):
                tau2 = new_tau2
                break
            tau2 = new_tau2
    base = theta[0] + theta[1] * prior
    weight = np.where(n > 0, n * tau2 / np.maximum(n * tau2 + var, 1e-300), 0.0)
    estimate = base + weight * (mean - base)
    sd = np.where(n > 0, np.sqrt(var), s0)
    estimate[0], sd[0] = 0.0, 0.0
    return QuantityFit(estimate, sd, float(theta[0]), float(theta[1]), math.sqrt(tau2),
                       int(seen.size))


def spread_prior(spread_table):
    """(distance_sd, turn_sd, nu0) arrays (32,) of the table whose measured spread is the
    prior spread: its sds and cycles - 1 degrees of freedom (1 where it gives no count)."""
    nu0 = np.array([0.0] + [max(1.0, (c or 2) - 1.0) for c in spread_table.cycles[1:]])
    return (np.asarray(spread_table.distance_sd, float), np.asarray(spread_table.turn_sd, float),
            nu0)


def estimate_table(prior, spread_table, observations, hyper=Hyper(), description='',
                   provenance=None, source='anytime estimate'):
    """The re-estimated gait table (servobot_sim.gait_tables.GaitTable) and a summary dict.

    prior: the run's first table of this robot; spread_table: a table with a measured spread
    (the prior itself when it has one); observations: [(gait, distance, turn)]."""
    if not spread_table.has_spread:
        raise ValueError('the spread table has no measured spread (distance_sd, turn_sd)')
    distance_sd0, turn_sd0, nu0 = spread_prior(spread_table)
    by_gait_d, by_gait_t = {}, {}
    for gait, distance, turn in observations:
        if not 1 <= gait <= GAITS:
            raise ValueError(f'observation of gait {gait}: gaits are 1..{GAITS}')
        by_gait_d.setdefault(gait, []).append(distance)
        by_gait_t.setdefault(gait, []).append(turn)
    fit_d = _fit(np.asarray(prior.distance, float), distance_sd0, nu0, by_gait_d,
                 hyper.distance_offset_sd, hyper.scale_sd)
    fit_t = _fit(np.asarray(prior.turn, float), turn_sd0, nu0, by_gait_t,
                 hyper.turn_offset_sd, hyper.scale_sd)
    counts = [len(by_gait_d.get(g, ())) for g in range(GAITS + 1)]
    rows = []
    for g in range(1, GAITS + 1):
        row = {'gait': g, 'distance': round(max(0.0, float(fit_d.mean[g])), 6),
               'turn': round(min(180.0, max(-180.0, float(fit_t.mean[g]))), 6),
               'distance_sd': round(float(fit_d.sd[g]), 6),
               'turn_sd': round(min(180.0, float(fit_t.sd[g])), 6)}
        if counts[g]:
            row['cycles'] = counts[g]
        rows.append(row)
    summary = {'observed_cycles': len(observations),
               'gaits_seen': fit_d.gaits_seen,
               'distance_offset': round(fit_d.offset, 6), 'distance_scale': round(fit_d.scale, 6),
               'distance_tau': round(fit_d.tau, 6),
               'turn_offset': round(fit_t.offset, 6), 'turn_scale': round(fit_t.scale, 6),
               'turn_tau': round(fit_t.tau, 6)}
    calibration = {'tool': 'pal_evolver anytime learning (model update)'}
    calibration.update(provenance or {})
    calibration.update(summary)
    table = gait_tables.GaitTable.from_dict(
        {'description': description, 'calibration': calibration, 'gaits': rows}, source=source)
    return table, summary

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


def cycle_observations(trial, robot, arena):
    """[(gait, distance, turn)] of the cycles of `robot` ('a' or 'b') in a robot trial that
    measure its gait (the rules: doc/anytime.md, "Model update"). trial: a
    team_trial.TeamTrial; arena: the ArenaConfig (its size and robot diameter)."""
    return [(gait, distance, turn) for k, previous, gait, distance, turn, _ in
            _usable_cycles(trial, robot, arena)
            if k > 0 and gait != genes_mod.TURN_STAND_STILL]


def cycle_records(trial, robot, arena):
    """[(previous, gait, distance, turn, lateral)] of the cycles of `robot` that measure its
    motion, for a table with the terms beyond the two columns: as cycle_observations, and
    also the first cycle (previous 0: from rest) and the stand-still cycles (the settle after
    walking; previous 0 after a stand-still cycle: the legs are at rest again)."""
    return [(previous, gait, distance, turn, lateral) for _, previous, gait, distance, turn,
            lateral in _usable_cycles(trial, robot, arena)
            if not (gait == genes_mod.TURN_STAND_STILL and previous == gait)
            and abs(lateral) <= DISTANCE_MAX_PER_CYCLE]


def _usable_cycles(trial, robot, arena):
    """(k, previous gait, gait, distance, turn, lateral) of every cycle k that the rules keep."""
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
    for k in range(0, last):       # cycle k runs from path row k to row k + 1; 0 is from rest
        gait = int(gaits[k])
        previous = int(gaits[k - 1]) if k > 0 else genes_mod.TURN_STAND_STILL
        if k < len(contact) and contact[k]:
            continue
        if other.shape[0] > k + 1 and any(
                math.hypot(path[i, 0] - other[i, 0], path[i, 1] - other[i, 1]) < near
                for i in (k, k + 1)):
            continue
        distance, turn, lateral = poses.cycle_motion(tuple(path[k]), tuple(path[k + 1]))
        if abs(turn) > TURN_MAX_PER_CYCLE or abs(distance) > DISTANCE_MAX_PER_CYCLE:
            continue
        out.append((k, previous, gait, float(distance), float(turn), float(lateral)))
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


def _fit(prior, s0, nu0, samples, offset_sd, scale_sd, first_index=1):
    """The estimate of one quantity (distance, turn, lateral, or a first cycle's difference
    from the steady one) for entries first_index.. of `prior` (gaits 1..31, index 0 unused, by
    default; first_index 0 for a list of gait pairs).

    prior, s0, nu0: arrays of one entry per index; samples: {index: [values]}."""
    size = len(prior)
    n = np.zeros(size)
    mean = np.zeros(size)
    ss = np.zeros(size)
    for gait, values in samples.items():
        v = np.asarray(values, dtype=float)
        n[gait], mean[gait] = v.size, v.mean()
        ss[gait] = float(((v - v.mean()) ** 2).sum())
    seen = np.flatnonzero(n[first_index:] > 0) + first_index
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
    if first_index == 1:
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
                   provenance=None, source='anytime estimate', records=None):
    """The re-estimated gait table (servobot_sim.gait_tables.GaitTable) and a summary dict.

    prior: the run's first table of this robot; spread_table: a table with a measured spread
    (the prior itself when it has one); observations: [(gait, distance, turn)]. A prior with
    the terms beyond the two columns (lateral, first, transitions) is estimated from `records`
    (cycle_records) instead, each term in the same form (estimate_terms)."""
    if prior.terms:
        return estimate_terms(prior, spread_table, records or [], hyper, description,
                              provenance, source)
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


def estimate_terms(prior, spread_table, records, hyper=Hyper(), description='', provenance=None,
                   source='anytime estimate'):
    """estimate_table for a prior with terms, from records [(previous, gait, distance, turn,
    lateral)] (doc/anytime.md, "Model update", "The terms beyond two columns"):

    - steady cycles (previous == gait): distance, turn and lateral, each fitted as the two
      columns are (lateral with the distance's offset prior, in units);
    - first cycles from rest (previous 0): their differences from the new steady cycle,
      fitted with the prior's differences as the prior;
    - first cycles after another gait: the same, over the gait pairs the prior lists or the
      trials saw; pairs neither lists nor saw are interpolated by the table's own rule."""
    if not spread_table.has_spread:
        raise ValueError('the spread table has no measured spread (distance_sd, turn_sd)')
    d_sd0, t_sd0, nu0 = spread_prior(spread_table)
    l_sd0 = np.asarray(spread_table.lateral_sd, float)
    l_sd0 = np.where(l_sd0 > 0, l_sd0, d_sd0)   # a table without a lateral spread: distance's
    s0 = (d_sd0, t_sd0, l_sd0)
    offset = (hyper.distance_offset_sd, hyper.turn_offset_sd, hyper.distance_offset_sd)
    steady, first, after = ({}, {}, {}), ({}, {}, {}), {}
    for previous, gait, *motion in records:
        if not (0 <= previous <= GAITS and 0 <= gait <= GAITS):
            raise ValueError(f'record of gait {previous} -> {gait}: gaits are 0..{GAITS}')
        if previous == gait:
            for k in range(3):
                steady[k].setdefault(gait, []).append(motion[k])
        elif previous == genes_mod.TURN_STAND_STILL:
            for k in range(3):
                first[k].setdefault(gait, []).append(motion[k])
        else:
            after.setdefault((previous, gait), []).append(motion)
    prior_steady = (np.asarray(prior.distance, float), np.asarray(prior.turn, float),
                    np.asarray(prior.lateral, float))
    fits = [_fit(prior_steady[k], s0[k], nu0, steady[k], offset[k], hyper.scale_sd)
            for k in range(3)]
    new_steady = np.stack([f.mean for f in fits], axis=1)     # (32, 3)
    new_steady[:, 0] = np.maximum(new_steady[:, 0], 0.0)
    new_steady[:, 1] = np.clip(new_steady[:, 1], -180.0, 180.0)
    prior_deltas = prior.transition_deltas()
    first_rows = None
    if prior.first is not None or any(first):
        deltas = np.zeros((GAITS + 1, 3))
        for k in range(3):
            samples = {g: [v - new_steady[g, k] for v in values]
                       for g, values in first[k].items() if g != genes_mod.TURN_STAND_STILL}
            deltas[:, k] = _fit(prior_deltas[0, :, k], s0[k], nu0, samples, offset[k],
                                hyper.scale_sd).mean
        first_rows = new_steady + deltas
    pairs = sorted(set(prior.transitions) | set(after))
    transitions = []
    if pairs:
        index = {pair: i for i, pair in enumerate(pairs)}
        fitted = np.zeros((len(pairs), 3))
        for k in range(3):
            samples = {index[pair]: [m[k] - new_steady[pair[1], k] for m in values]
                       for pair, values in after.items()}
            # a pair's spread prior is its gait's; the settle's (gait 0 has none) its walk's
            walk = [q if q != genes_mod.TURN_STAND_STILL else p for p, q in pairs]
            fitted[:, k] = _fit(np.array([prior_deltas[p, q, k] for p, q in pairs]),
                                np.array([s0[k][g] for g in walk]),
                                np.array([nu0[g] for g in walk]), samples, offset[k],
                                hyper.scale_sd, first_index=0).mean
        for (p, q), delta in zip(pairs, fitted):
            motion = new_steady[q] + delta
            item = {'from': p, 'to': q, 'distance': round(float(motion[0]), 6) if q == 0
                    else round(max(0.0, float(motion[0])), 6),
                    'turn': round(min(180.0, max(-180.0, float(motion[1]))), 6),
                    'lateral': round(float(motion[2]), 6)}
            if (p, q) in after:
                item['cycles'] = len(after[(p, q)])
            transitions.append(item)
    rows = []
    for g in range(1, GAITS + 1):
        row = {'gait': g, 'distance': round(float(new_steady[g, 0]), 6),
               'turn': round(float(new_steady[g, 1]), 6),
               'lateral': round(float(new_steady[g, 2]), 6),
               'distance_sd': round(float(fits[0].sd[g]), 6),
               'turn_sd': round(min(180.0, float(fits[1].sd[g])), 6),
               'lateral_sd': round(float(fits[2].sd[g]), 6)}
        if steady[0].get(g):
            row['cycles'] = len(steady[0][g])
        if first_rows is not None:
            row.update(first_distance=round(max(0.0, float(first_rows[g, 0])), 6),
                       first_turn=round(min(180.0, max(-180.0, float(first_rows[g, 1]))), 6),
                       first_lateral=round(float(first_rows[g, 2]), 6))
        rows.append(row)
    summary = {'observed_cycles': len(records),
               'steady_cycles': sum(len(v) for v in steady[0].values()),
               'first_cycles': sum(len(v) for v in first[0].values()),
               'transition_cycles': sum(len(v) for v in after.values()),
               'gaits_seen': fits[0].gaits_seen}
    for name, fit in zip(('distance', 'turn', 'lateral'), fits):
        summary.update({f'{name}_offset': round(fit.offset, 6),
                        f'{name}_scale': round(fit.scale, 6), f'{name}_tau': round(fit.tau, 6)})
    calibration = {'tool': 'pal_evolver anytime learning (model update)'}
    calibration.update(provenance or {})
    calibration.update(summary)
    data = {'description': description, 'calibration': calibration, 'gaits': rows}
    if transitions:
        data['transitions'] = transitions
    return gait_tables.GaitTable.from_dict(data, source=source), summary

"""Anytime learning's model update: a robot's gait table re-estimated from its robot trials.

doc/anytime.md, "Model update", gives the estimator this module implements: which gait cycles
count as observations (`cycle_observations`) and the closed-form estimate
(`estimate_table`: pooled spread, shared correction of the prior table, shrinkage per gait;
each speed level of a table with a speed axis on its own). Gaits are codes (turn + 32 x speed).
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


def _levels(prior):
    """The speed levels a table holds rows of: 0, or 0..3 with a speed axis."""
    return range(genes_mod.SPEED_LEVELS) if prior.has_speed else (0,)


def speed_level(table, speed):
    """The table of one speed level without a speed axis (0: the speed-0 rows and the
    transitions). A table without the axis stands for every level: a spread measured at speed
    0 only is the prior spread of every level."""
    if not table.has_speed:
        return table
    return table.without_speeds() if speed == 0 else table.speeds[speed - 1]


def _check_code(prior, code, what, low):
    """A gait code (turn + 32 x speed) of an observation or record, against the prior's."""
    if low <= code < prior.codes and (code == 0 or genes_mod.gait_turn(code) != 0):
        return
    if prior.has_speed:
        raise ValueError(f'{what}: gaits are codes {low}..{prior.codes - 1} (turn + 32 x '
                         'speed; stand still is 0 at every speed)')
    hint = ' (a gait at a speed level: the table has no speed axis)' if code > GAITS else ''
    raise ValueError(f'{what}: gaits are {low}..{GAITS}{hint}')


def _speed_summary(summary, speed, level_summary):
    """A level's fit summary beside speed 0's: speed 0's keys as they are, level s's prefixed
    speed<s>_ (a calibration mapping is flat)."""
    prefix = f'speed{speed}_' if speed else ''
    summary.update({prefix + k: v for k, v in level_summary.items()})


def _table(description, calibration, levels, transitions=()):
    """The GaitTable of the estimate's rows: levels[s] the 31 rows of speed level s."""
    data = {'description': description, 'calibration': calibration, 'gaits': levels[0]}
    if transitions:
        data['transitions'] = transitions
    if len(levels) > 1:
        data['speeds'] = [{'speed': s, 'gaits': levels[s]} for s in range(1, len(levels))]
    return data


def _two_columns(prior, spread_table, by_gait_d, by_gait_t, hyper):
    """The rows of one speed level (a table without a speed axis) from its observations
    {turn: [values]}, and the fit's summary: the estimate of doc/anytime.md."""
    distance_sd0, turn_sd0, nu0 = spread_prior(spread_table)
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
    summary = {'gaits_seen': fit_d.gaits_seen,
               'distance_offset': round(fit_d.offset, 6), 'distance_scale': round(fit_d.scale, 6),
               'distance_tau': round(fit_d.tau, 6),
               'turn_offset': round(fit_t.offset, 6), 'turn_scale': round(fit_t.scale, 6),
               'turn_tau': round(fit_t.tau, 6)}
    return rows, summary


def estimate_table(prior, spread_table, observations, hyper=Hyper(), description='',
                   provenance=None, source='anytime estimate', records=None):
    """The re-estimated gait table (servobot_sim.gait_tables.GaitTable) and a summary dict.

    prior: the run's first table of this robot; spread_table: a table with a measured spread
    (the prior itself when it has one); observations: [(gait code, distance, turn)]. A prior
    with a speed axis has each level's rows fitted from the cycles run at that level, with that
    level's prior rows and spread (the spread table's level, or its speed-0 rows when it has no
    axis). A prior with the terms beyond the two columns (lateral, first, transitions) is
    estimated from `records` (cycle_records) instead, each term in the same form
    (estimate_terms)."""
    if prior.terms:
        return estimate_terms(prior, spread_table, records or [], hyper, description,
                              provenance, source)
    if not spread_table.has_spread:
        raise ValueError('the spread table has no measured spread (distance_sd, turn_sd)')
    samples = {s: ({}, {}) for s in _levels(prior)}
    for gait, distance, turn in observations:
        _check_code(prior, gait, f'observation of gait {gait}', 1)
        by_gait_d, by_gait_t = samples[genes_mod.gait_speed(gait)]
        by_gait_d.setdefault(genes_mod.gait_turn(gait), []).append(distance)
        by_gait_t.setdefault(genes_mod.gait_turn(gait), []).append(turn)
    summary = {'observed_cycles': len(observations)}
    levels = []
    for speed, (by_gait_d, by_gait_t) in samples.items():
        rows, level_summary = _two_columns(speed_level(prior, speed),
                                           speed_level(spread_table, speed), by_gait_d,
                                           by_gait_t, hyper)
        levels.append(rows)
        _speed_summary(summary, speed, level_summary)
    calibration = {'tool': 'pal_evolver anytime learning (model update)'}
    calibration.update(provenance or {})
    calibration.update(summary)
    table = gait_tables.GaitTable.from_dict(_table(description, calibration, levels),
                                            source=source)
    return table, summary


def estimate_terms(prior, spread_table, records, hyper=Hyper(), description='', provenance=None,
                   source='anytime estimate'):
    """estimate_table for a prior with terms, from records [(previous, gait, distance, turn,
    lateral)] of gait codes (doc/anytime.md, "Model update", "The terms beyond two columns"):

    - steady cycles (previous == gait): distance, turn and lateral, each fitted as the two
      columns are (lateral with the distance's offset prior, in units), per speed level;
    - first cycles from rest (previous 0): their differences from the new steady cycle of
      their level, fitted with that level's prior differences as the prior;
    - first cycles after another gait: the same, over the pairs of turns the prior lists or
      the trials saw (a table measures them at speed 0 and applies them at every level); pairs
      neither lists nor saw are interpolated by the table's own rule. A cycle after a change
      of speed alone (the same turn) has no term (the model runs it as steady): not used."""
    if not spread_table.has_spread:
        raise ValueError('the spread table has no measured spread (distance_sd, turn_sd)')
    levels = _levels(prior)
    steady = {s: ({}, {}, {}) for s in levels}
    first = {s: ({}, {}, {}) for s in levels}
    after = {}
    speed_changes = 0
    for previous, gait, *motion in records:
        for code in (previous, gait):
            _check_code(prior, code, f'record of gait {previous} -> {gait}', 0)
        speed, turn = genes_mod.gait_speed(gait), genes_mod.gait_turn(gait)
        if previous == gait:
            for k in range(3):
                steady[speed][k].setdefault(turn, []).append(motion[k])
        elif previous == genes_mod.TURN_STAND_STILL:
            for k in range(3):
                first[speed][k].setdefault(turn, []).append(motion[k])
        elif genes_mod.gait_turn(previous) == turn:
            speed_changes += 1
        else:
            after.setdefault((genes_mod.gait_turn(previous), turn), []).append((speed, motion))
    fits, new_steady, first_rows, prior_s0 = {}, {}, {}, None
    for speed in levels:
        level, spread = speed_level(prior, speed), speed_level(spread_table, speed)
        d_sd0, t_sd0, nu0 = spread_prior(spread)
        l_sd0 = np.asarray(spread.lateral_sd, float)
        l_sd0 = np.where(l_sd0 > 0, l_sd0, d_sd0)   # a table without a lateral spread: distance's
        s0 = (d_sd0, t_sd0, l_sd0)
        if speed == 0:
            prior_s0 = (s0, nu0)     # a transition's spread prior: speed 0's, where it is measured
        offset = (hyper.distance_offset_sd, hyper.turn_offset_sd, hyper.distance_offset_sd)
        prior_steady = (np.asarray(level.distance, float), np.asarray(level.turn, float),
                        np.asarray(level.lateral, float))
        fits[speed] = [_fit(prior_steady[k], s0[k], nu0, steady[speed][k], offset[k],
                            hyper.scale_sd) for k in range(3)]
        rows = np.stack([f.mean for f in fits[speed]], axis=1)     # (32, 3)
        rows[:, 0] = np.maximum(rows[:, 0], 0.0)
        rows[:, 1] = np.clip(rows[:, 1], -180.0, 180.0)
        new_steady[speed] = rows
        first_rows[speed] = None
        if level.first is not None or any(first[speed]):
            prior_deltas = level.transition_deltas()
            deltas = np.zeros((GAITS + 1, 3))
            for k in range(3):
                samples = {g: [v - rows[g, k] for v in values]
                           for g, values in first[speed][k].items()
                           if g != genes_mod.TURN_STAND_STILL}
                deltas[:, k] = _fit(prior_deltas[0, :, k], s0[k], nu0, samples, offset[k],
                                    hyper.scale_sd).mean
            first_rows[speed] = rows + deltas
    offset = (hyper.distance_offset_sd, hyper.turn_offset_sd, hyper.distance_offset_sd)
    base = speed_level(prior, 0)
    pairs = sorted(set(base.transitions) | set(after))
    transitions = []
    if pairs:
        (s0, nu0), steady0 = prior_s0, new_steady[0]
        prior_deltas = base.transition_deltas()
        index = {pair: i for i, pair in enumerate(pairs)}
        fitted = np.zeros((len(pairs), 3))
        for k in range(3):
            samples = {index[pair]: [m[k] - new_steady[s][pair[1], k] for s, m in values]
                       for pair, values in after.items()}
            # a pair's spread prior is its gait's; the settle's (gait 0 has none) its walk's
            walk = [q if q != genes_mod.TURN_STAND_STILL else p for p, q in pairs]
            fitted[:, k] = _fit(np.array([prior_deltas[p, q, k] for p, q in pairs]),
                                np.array([s0[k][g] for g in walk]),
                                np.array([nu0[g] for g in walk]), samples, offset[k],
                                hyper.scale_sd, first_index=0).mean
        for (p, q), delta in zip(pairs, fitted):
            motion = steady0[q] + delta
            item = {'from': p, 'to': q, 'distance': round(float(motion[0]), 6) if q == 0
                    else round(max(0.0, float(motion[0])), 6),
                    'turn': round(min(180.0, max(-180.0, float(motion[1]))), 6),
                    'lateral': round(float(motion[2]), 6)}
            if (p, q) in after:
                item['cycles'] = len(after[(p, q)])
            transitions.append(item)
    level_rows = []
    for speed in levels:
        fit, rows_s, first_s = fits[speed], new_steady[speed], first_rows[speed]
        rows = []
        for g in range(1, GAITS + 1):
            row = {'gait': g, 'distance': round(float(rows_s[g, 0]), 6),
                   'turn': round(float(rows_s[g, 1]), 6),
                   'lateral': round(float(rows_s[g, 2]), 6),
                   'distance_sd': round(float(fit[0].sd[g]), 6),
                   'turn_sd': round(min(180.0, float(fit[1].sd[g])), 6),
                   'lateral_sd': round(float(fit[2].sd[g]), 6)}
            if steady[speed][0].get(g):
                row['cycles'] = len(steady[speed][0][g])
            if first_s is not None:
                row.update(first_distance=round(max(0.0, float(first_s[g, 0])), 6),
                           first_turn=round(min(180.0, max(-180.0, float(first_s[g, 1]))), 6),
                           first_lateral=round(float(first_s[g, 2]), 6))
            rows.append(row)
        level_rows.append(rows)
    summary = {'observed_cycles': len(records),
               'steady_cycles': sum(len(v) for s in levels for v in steady[s][0].values()),
               'first_cycles': sum(len(v) for s in levels for v in first[s][0].values()),
               'transition_cycles': sum(len(v) for v in after.values()),
               'gaits_seen': fits[0][0].gaits_seen}
    if prior.has_speed:
        summary['speed_change_cycles'] = speed_changes
    for speed in levels:
        level_summary = {} if speed == 0 else {'gaits_seen': fits[speed][0].gaits_seen}
        for name, fit in zip(('distance', 'turn', 'lateral'), fits[speed]):
            level_summary.update({f'{name}_offset': round(fit.offset, 6),
                                  f'{name}_scale': round(fit.scale, 6),
                                  f'{name}_tau': round(fit.tau, 6)})
        _speed_summary(summary, speed, level_summary)
    calibration = {'tool': 'pal_evolver anytime learning (model update)'}
    calibration.update(provenance or {})
    calibration.update(summary)
    return gait_tables.GaitTable.from_dict(
        _table(description, calibration, level_rows, transitions), source=source), summary

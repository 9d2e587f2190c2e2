"""Gait tables for tests: a table with every term beyond the paper's two columns (lateral,
first cycles from rest, transitions), drawn from a seed around a given table, at about the
sizes the lab robots show (doc/model.md, "What the gait table leaves out")."""
import numpy as np

from servobot_sim import gait_tables, genes

# previous gaits a calibration measures transitions from (and the settle into stand-still)
NODES = (1, 8, 16, 24, 31)


def full_table(base, seed=1, spread=True, transitions=NODES, settle=True):
    """`base` (a GaitTable) with lateral drift, first cycles from rest, and the first cycles
    after each gait of `transitions` (of every gait), drawn from `seed`; its spread is base's,
    or a fixed one with a lateral spread when `spread`."""
    rng = np.random.default_rng(seed)
    rows = []
    for g in range(1, genes.TURN_MAX + 1):
        d, t = float(base.distance[g]), float(base.turn[g])
        row = {'gait': g, 'distance': d, 'turn': t,
               'lateral': round(float(rng.normal(0.0, 0.5)), 3)}
        if spread:
            row.update(distance_sd=0.12, turn_sd=0.5, lateral_sd=0.03, cycles=12)
        row.update(first_distance=round(max(0.0, d + float(rng.normal(0.0, 0.4))), 3),
                   first_turn=round(t + float(rng.normal(0.0, 3.0)), 3),
                   first_lateral=round(row['lateral'] + float(rng.normal(0.0, 0.5)), 3))
        rows.append(row)
    items = []
    targets = list(range(1, genes.TURN_MAX + 1)) + ([genes.TURN_STAND_STILL] if settle else [])
    for g in targets:
        d = float(base.distance[g]) if g else 0.0
        t = float(base.turn[g]) if g else 0.0
        for p in transitions:
            if p == g:
                continue
            items.append({'from': p, 'to': g,
                          'distance': round(max(0.0, d + float(rng.normal(0.0, 0.5))), 3)
                          if g else round(float(rng.normal(0.0, 0.6)), 3),
                          'turn': round(t + float(rng.normal(0.0, 4.0)), 3),
                          'lateral': round(float(rng.normal(0.0, 0.8)), 3), 'cycles': 1})
    return gait_tables.GaitTable.from_rows(rows, source=f'test full table (seed {seed})',
                                           transitions=items)


def with_speeds(base, seed=1, full=False):
    """`base` with a speed axis drawn from `seed`: at level s every gait slower by about 20 %
    per level and turning a little less, with base's spread; full: each level with lateral
    drift and first cycles from rest too (as full_table draws them)."""
    rng = np.random.default_rng(seed)
    levels = []
    for speed in range(1, genes.SPEED_LEVELS):
        scale = 1.0 - 0.2 * speed
        rows = [(round(float(base.distance[g]) * scale * float(rng.uniform(0.9, 1.1)), 3),
                 round(float(base.turn[g]) * (1.0 - 0.1 * speed), 3))
                for g in range(1, genes.TURN_MAX + 1)]
        level = gait_tables.GaitTable(
            [0.0] + [d for d, _ in rows], [0.0] + [t for _, t in rows],
            f'test speed {speed}', base.distance_sd, base.turn_sd, base.cycles)
        if full:
            level = full_table(level, seed=seed * 10 + speed, transitions=())
        levels.append(level)
    return gait_tables.GaitTable(
        base.distance, base.turn, f'{base.source} with speeds (seed {seed})', base.distance_sd,
        base.turn_sd, base.cycles, lateral=base.lateral if base.has_lateral else None,
        lateral_sd=base.lateral_sd if base.has_lateral else None, first=base.first,
        transitions=base.transitions, speeds=levels)

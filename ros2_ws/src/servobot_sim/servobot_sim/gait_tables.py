"""Gait tables: the distance (units) and turn (degrees) of each gait per gait cycle, as the
paper's table holds them, optionally with their measured spread and the terms a robot's motion
needs beyond the paper's two columns (doc/model.md, "What the gait table leaves out"): the
sideways drift (lateral), the first cycle from rest, and the first cycle after another gait
(transitions). A table may also hold a speed axis: the rows of every gait at each speed level
(doc/model.md, "Speed levels"). Named tables live in this package's config/. No numba, no
rclpy.
"""
import dataclasses
import datetime
import hashlib
import json
import math
import pathlib

import numpy as np
import yaml

from . import genes, yaml_files
from .arena_config import ROBOTS, check_number
from .execution_noise import noise_on, normal_levels
from .resources import config_file

GAITS = genes.TURN_MAX            # gaits in a table; gait 0 (stand still) is implicit

# Gait tables by name: config/<file> of this package. The default is one name, so switching
# every user of the default table (sim node, evolver, renderer) is one line.
GAIT_TABLES = {'ideal': 'gait_table_ideal.yaml', 'servobot': 'gait_table_servobot.yaml',
               'servobot_full': 'gait_table_servobot_full.yaml',
               'servobot_speed': 'gait_table_servobot_speed.yaml'}
DEFAULT_GAIT_TABLE = 'servobot'   # measured on lab robot A, as the paper measured its robot
ROBOT_GAIT_TABLE = 'servobot_full'   # the same robot with every term: for runs meant for robots
SPEED_GAIT_TABLE = 'servobot_speed'  # the same robot's two columns at every speed level

FIRST_KEYS = ('first_distance', 'first_turn', 'first_lateral')
ROW_KEYS = ('gait', 'distance', 'turn', 'lateral', 'distance_sd', 'turn_sd', 'lateral_sd',
            'cycles') + FIRST_KEYS
TABLE_KEYS = ('description', 'calibration', 'gaits', 'transitions', 'speeds')
SPEED_KEYS = ('speed', 'gaits')
TRANSITION_KEYS = ('from', 'to', 'distance', 'turn', 'lateral', 'cycles')
# The terms beyond the paper's two columns, each of which a table may hold or not.
TERMS = ('lateral', 'first', 'transitions')


@dataclasses.dataclass(frozen=True)
class Transition:
    """The first gait cycle of gait `to` right after gait `from` (units, degrees, units)."""

    distance: float
    turn: float
    lateral: float
    cycles: int = None   # cycles measured


class GaitTable:
    """Distance (units) and turn (degrees, + = left) of each gait per gait cycle.

    Arrays are indexed by gait 0..31; gait 0 is stand still (0, 0). `cos_half`/`sin_half` are
    the cosine and sine of half of each turn, computed once here so that stepping needs no libm.
    Optionally, as a calibration measures them: `distance_sd` (units) and `turn_sd` (degrees),
    the spread of a gait cycle, which execution noise uses; `cycles`, the gait cycles measured
    per gait; `calibration`, provenance (strings and numbers).

    The terms beyond the paper's table (keyword arguments; None = the table lacks the term):
    `lateral`, `lateral_sd` (units to the left of the cycle's mean heading, per cycle);
    `first` (32, 3): distance, turn, lateral of each gait's first cycle from rest (row 0 zeros);
    `transitions`: {(from, to): Transition}, the first cycle of `to` right after `from`.

    The speed axis (`speeds`, None = the table has none): one table per speed level 1..3, each
    with the rows of gaits 1..31 at that level (no transitions: those are measured at speed 0
    and hold at every level). Methods that take a gait take its code (genes.gait_code); a
    table without the axis knows the codes of speed 0 only, the turns.
    """

    def __init__(self, distance, turn, source='', distance_sd=None, turn_sd=None, cycles=None,
                 description='', calibration=None, *, lateral=None, lateral_sd=None,
                 first=None, transitions=None, speeds=None):
        self.distance = np.asarray(distance, dtype=np.float64).copy()
        self.turn = np.asarray(turn, dtype=np.float64).copy()
        if self.distance.shape != (GAITS + 1,) or self.turn.shape != (GAITS + 1,):
            raise ValueError(f'gaits must hold {GAITS + 1} entries (stand still and gaits '
                             f'1..{GAITS})')
        if self.distance[0] != 0.0 or self.turn[0] != 0.0:
            raise ValueError('gait 0 is stand still: distance and turn must be 0')
        self.has_lateral = lateral is not None or lateral_sd is not None
        spreads = []
        for name, values in (('distance_sd', distance_sd), ('turn_sd', turn_sd),
                             ('lateral', lateral), ('lateral_sd', lateral_sd)):
            values = np.zeros(GAITS + 1) if values is None else \
                np.asarray(values, dtype=np.float64).copy()
            if values.shape != (GAITS + 1,) or values[0] != 0.0:
                raise ValueError(f'{name} must hold {GAITS + 1} entries, 0 for stand still')
            spreads.append(values)
        self.distance_sd, self.turn_sd, self.lateral, self.lateral_sd = spreads
        self.cycles = [None] * (GAITS + 1) if cycles is None else list(cycles)
        if len(self.cycles) != GAITS + 1 or self.cycles[0] is not None:
            raise ValueError(f'cycles must hold {GAITS + 1} entries, None for stand still')
        for gait in range(1, GAITS + 1):
            check_row(self.distance[gait], self.turn[gait], f'gaits[{gait - 1}]',
                       self.distance_sd[gait], self.turn_sd[gait], self.cycles[gait])
            check_lateral(self.lateral[gait], self.lateral_sd[gait], f'gaits[{gait - 1}]')
        self.first = None
        if first is not None:
            self.first = np.asarray(first, dtype=np.float64).copy()
            if self.first.shape != (GAITS + 1, 3) or self.first[0].any():
                raise ValueError(f'first must hold {GAITS + 1} rows (distance, turn, lateral), '
                                 'zeros for stand still')
            for gait in range(1, GAITS + 1):
                check_motion(*self.first[gait], f'gaits[{gait - 1}].first')
        self.transitions = check_transitions(transitions or {})
        self.speeds = check_speeds(speeds)
        self.source = str(source)
        self.description = str(description)
        self.calibration = _check_calibration(calibration)
        self.cos_half, self.sin_half = half_turns(self.turn)
        for array in (self.distance, self.turn, self.cos_half, self.sin_half,
                      self.distance_sd, self.turn_sd, self.lateral, self.lateral_sd,
                      *(() if self.first is None else (self.first,))):
            array.flags.writeable = False
        self._levels = {}
        self._deltas = None

    @property
    def has_speed(self):
        """True if the table holds every gait at every speed level."""
        return self.speeds is not None

    @property
    def codes(self):
        """Gait codes the table knows: 32 (the turns at speed 0), or all 128 with speeds."""
        return genes.GAIT_CODES if self.has_speed else GAITS + 1

    def at_speed(self, speed):
        """The table of speed level `speed` (0: this one, its speed-0 rows)."""
        speed = genes.check_speed(speed)
        if speed == 0:
            return self
        if not self.has_speed:
            raise ValueError(f'gait table {self.source}: has no speed axis (speed {speed} '
                             'asked)')
        return self.speeds[speed - 1]

    def _row(self, gait):
        gait = genes.check_gait(gait)
        if gait >= self.codes:
            raise ValueError(f'gait {gait} (turn {genes.gait_turn(gait)} at speed '
                             f'{genes.gait_speed(gait)}): gait table {self.source} has no '
                             'speed axis')
        return self.at_speed(genes.gait_speed(gait)), genes.gait_turn(gait)

    @property
    def terms(self):
        """The terms this table holds beyond the paper's two columns, in TERMS order."""
        held = {'lateral': self.has_lateral, 'first': self.first is not None,
                'transitions': bool(self.transitions)}
        return tuple(t for t in TERMS if held[t])

    def with_terms(self, *terms):
        """This table holding only `terms` (of TERMS) beyond the paper's two columns: no
        argument gives the two-column table (with its spread)."""
        unknown = sorted(set(terms) - set(TERMS))
        if unknown:
            raise ValueError(f'term {unknown[0]!r} is not one of {", ".join(TERMS)}')
        keep = set(terms)
        label = ', '.join(t for t in TERMS if t in keep) or 'two columns'
        return GaitTable(
            self.distance, self.turn, f'{self.source} ({label})', self.distance_sd,
            self.turn_sd, self.cycles, self.description, self.calibration,
            lateral=self.lateral if 'lateral' in keep and self.has_lateral else None,
            lateral_sd=self.lateral_sd if 'lateral' in keep and self.has_lateral else None,
            first=self.first if 'first' in keep else None,
            transitions=self.transitions if 'transitions' in keep else None,
            speeds=None if self.speeds is None else
            tuple(t.with_terms(*(keep - {'transitions'})) for t in self.speeds))

    def without_speeds(self):
        """This table's speed-0 rows and terms, with no speed axis."""
        return GaitTable(
            self.distance, self.turn, self.source, self.distance_sd, self.turn_sd, self.cycles,
            self.description, self.calibration,
            lateral=self.lateral if self.has_lateral else None,
            lateral_sd=self.lateral_sd if self.has_lateral else None, first=self.first,
            transitions=self.transitions)

    def steady(self, gait):
        """(distance, turn, lateral) of a steady gait cycle of gait code `gait`."""
        table, turn = self._row(gait)
        return (float(table.distance[turn]), float(table.turn[turn]),
                float(table.lateral[turn]))

    def first_cycle(self, previous, gait):
        """(distance, turn, lateral) of a cycle of `gait` right after `previous` (0: from rest
        or after a stand-still cycle): steady if they are the same gait."""
        d, t, lat = self.transition_deltas()[previous, gait]
        steady = self.steady(gait)
        return (steady[0] + float(d), steady[1] + float(t), steady[2] + float(lat))

    def transition_deltas(self):
        """(codes, codes, 3): per (previous gait, gait), how the cycle's distance, turn and
        lateral differ from the gait's steady cycle. doc/model.md, "What the gait table leaves
        out", gives the rule for pairs a calibration did not measure: linear in the previous
        gait's index between the measured previous gaits and the gait itself (0, steady).
        With speeds ("Speed levels"): the first cycle from rest is each level's own; after
        another gait, the difference measured at speed 0 between their turns."""
        if self._deltas is None and self.has_speed:
            turns = self.without_speeds().transition_deltas()
            code = np.arange(genes.GAIT_CODES)
            deltas = turns[code[:, None] % (GAITS + 1), code[None, :] % (GAITS + 1)].copy()
            for speed in range(1, genes.SPEED_LEVELS):
                table = self.speeds[speed - 1]
                rows = slice(speed * (GAITS + 1) + 1, (speed + 1) * (GAITS + 1))
                deltas[0, rows] = 0.0
                if table.first is not None:
                    steady = np.stack([table.distance, table.turn, table.lateral], axis=1)
                    deltas[0, rows] = table.first[1:] - steady[1:]
            deltas[code, code] = 0.0
            deltas.flags.writeable = False
            self._deltas = deltas
        if self._deltas is None:
            deltas = np.zeros((GAITS + 1, GAITS + 1, 3))
            steady = np.stack([self.distance, self.turn, self.lateral], axis=1)
            if self.first is not None:
                deltas[0, 1:] = self.first[1:] - steady[1:]
            after = np.arange(1, GAITS + 1)
            for gait in range(GAITS + 1):
                nodes = {p: np.array([t.distance, t.turn, t.lateral]) - steady[gait]
                         for (p, g), t in self.transitions.items() if g == gait}
                if not nodes:
                    continue
                if gait != genes.TURN_STAND_STILL:
                    nodes[gait] = np.zeros(3)
                xs = sorted(nodes)
                for k in range(3):
                    deltas[1:, gait, k] = np.interp(after, xs, [nodes[x][k] for x in xs])
            for gait in range(GAITS + 1):
                deltas[gait, gait] = 0.0
            deltas.flags.writeable = False
            self._deltas = deltas
        return self._deltas

    def transition_arrays(self):
        """The kernel's form of transition_deltas: (distance, lateral, cos, sin) of each
        (previous, gait), cos and sin of half the turn's difference: arrays (codes, codes)."""
        deltas = self.transition_deltas()
        half = np.radians(deltas[..., 1]) / 2.0
        cos = np.array([[math.cos(h) for h in row] for row in half])
        sin = np.array([[math.sin(h) for h in row] for row in half])
        return deltas[..., 0].copy(), deltas[..., 2].copy(), cos, sin

    @classmethod
    def from_rows(cls, rows, source='rows', field='gaits', description='', calibration=None,
                  transitions=None, speeds=None):
        """A table from 31 rows for gaits 1..31: (distance, turn) pairs or mappings with keys
        distance, turn and optionally gait (which must then be the row's gait index),
        distance_sd, turn_sd, cycles, lateral, lateral_sd and first_distance, first_turn,
        first_lateral (lateral and the first cycle: on every row or none). transitions: the
        list of a table file's `transitions` mappings; speeds: its `speeds` list."""
        if isinstance(rows, (str, bytes, dict)) or not hasattr(rows, '__len__'):
            raise ValueError(f'{field} must be a list of {GAITS} gaits (indices 1..{GAITS}), '
                             f'got {type(rows).__name__}')
        if len(rows) != GAITS:
            raise ValueError(f'{field} must list exactly {GAITS} gaits (indices 1..{GAITS}), '
                             f'got {len(rows)}')
        columns = {key: [0.0] for key in ('distance', 'turn', 'distance_sd', 'turn_sd',
                                          'lateral', 'lateral_sd')}
        cycles, first = [None], [(0.0, 0.0, 0.0)]
        groups = {'lateral': None, 'first': None}   # which rows hold each optional group
        for i, row in enumerate(rows):
            name = f'{field}[{i}]'
            values = {'distance_sd': 0.0, 'turn_sd': 0.0, 'lateral': 0.0, 'lateral_sd': 0.0}
            count = None
            held = {'lateral': False, 'first': False}
            if isinstance(row, dict):
                unknown = sorted(str(k) for k in set(row) - set(ROW_KEYS))
                if unknown:
                    raise ValueError(f'{name}.{unknown[0]} is not a known key; allowed: '
                                     f'{", ".join(ROW_KEYS)}')
                for key in ('distance', 'turn'):
                    if key not in row:
                        raise ValueError(f'{name}.{key} is missing')
                if 'gait' in row and (isinstance(row['gait'], bool) or row['gait'] != i + 1):
                    raise ValueError(f'{name}.gait = {row["gait"]!r}: rows must list gaits '
                                     f'1..{GAITS} in order, expected {i + 1}')
                values.update({k: row[k] for k in values if k in row})
                values['distance'], values['turn'] = row['distance'], row['turn']
                count = row.get('cycles')
                held['lateral'] = 'lateral' in row or 'lateral_sd' in row
                present = [k for k in FIRST_KEYS if k in row]
                if present and len(present) != len(FIRST_KEYS):
                    missing = next(k for k in FIRST_KEYS if k not in row)
                    raise ValueError(f'{name}.{missing} is missing: the first cycle from rest '
                                     f'takes {", ".join(FIRST_KEYS)}')
                if present:
                    held['first'] = True
                    first.append(check_motion(*(row[k] for k in FIRST_KEYS), f'{name}.first'))
            else:
                try:
                    values['distance'], values['turn'] = row
                except (TypeError, ValueError):
                    raise ValueError(f'{name} must be a (distance, turn) pair or a mapping, '
                                     f'got {row!r}') from None
            for group, has in held.items():
                if groups[group] is None:
                    groups[group] = has
                elif groups[group] != has:
                    keys = 'lateral' if group == 'lateral' else 'first_distance'
                    raise ValueError(f'{name}: {keys} is on some rows but not on others: '
                                     f'give it on every row or on none')
            d, t, d_sd, t_sd, count = check_row(values['distance'], values['turn'], name,
                                                values['distance_sd'], values['turn_sd'], count)
            lateral, lateral_sd = check_lateral(values['lateral'], values['lateral_sd'], name)
            for key, value in (('distance', d), ('turn', t), ('distance_sd', d_sd),
                               ('turn_sd', t_sd), ('lateral', lateral),
                               ('lateral_sd', lateral_sd)):
                columns[key].append(value)
            cycles.append(count)
        has_lateral = bool(groups['lateral'])
        return cls(columns['distance'], columns['turn'], source, columns['distance_sd'],
                   columns['turn_sd'], cycles, description, calibration,
                   lateral=columns['lateral'] if has_lateral else None,
                   lateral_sd=columns['lateral_sd'] if has_lateral else None,
                   first=first if groups['first'] else None,
                   transitions=transitions_from_list(transitions),
                   speeds=speeds_from_list(speeds, source))

    @classmethod
    def from_dict(cls, data, source='table'):
        """A table from the mapping a gait table file holds (keys description, calibration,
        gaits, transitions); ValueError naming the field."""
        if not isinstance(data, dict):
            raise ValueError(f'must be a mapping with keys {", ".join(TABLE_KEYS)} (only '
                             f'gaits is required)')
        unknown = sorted(str(k) for k in set(data) - set(TABLE_KEYS))
        if unknown:
            raise ValueError(f'{unknown[0]} is not a known key; allowed: '
                             f'{", ".join(TABLE_KEYS)}')
        if 'gaits' not in data:
            raise ValueError(f'gaits is missing: list the {GAITS} gaits 1..{GAITS}')
        description = data.get('description', '')
        if description is None:
            description = ''
        if not isinstance(description, str):
            raise ValueError(f'description must be a string, got {description!r}')
        return cls.from_rows(data['gaits'], source=source, description=description,
                             calibration=data.get('calibration'),
                             transitions=data.get('transitions'), speeds=data.get('speeds'))

    def rows(self):
        """[(distance, turn)] of gaits 1..31."""
        return [(float(d), float(t)) for d, t in zip(self.distance[1:], self.turn[1:])]

    def to_dict(self):
        """The table as the mapping of a gait table file (from_dict reads it back). A term the
        table lacks writes no key, so a two-column table's file (and sha256) is as before."""
        out = {'description': self.description}
        if self.calibration:
            out['calibration'] = dict(self.calibration)
        out['gaits'] = self._gait_rows()
        if self.transitions:
            out['transitions'] = transitions_to_list(self.transitions)
        if self.speeds is not None:
            out['speeds'] = [{'speed': k, 'gaits': t._gait_rows()}
                             for k, t in enumerate(self.speeds, start=1)]
        return out

    def _gait_rows(self):
        gaits = []
        for g in range(1, GAITS + 1):
            row = {'gait': g, 'distance': float(self.distance[g]), 'turn': float(self.turn[g])}
            if self.has_lateral:
                row['lateral'] = float(self.lateral[g])
            if self.distance_sd[g] or self.turn_sd[g] or (self.has_lateral
                                                          and self.lateral_sd[g]):
                row['distance_sd'] = float(self.distance_sd[g])
                row['turn_sd'] = float(self.turn_sd[g])
                if self.has_lateral:
                    row['lateral_sd'] = float(self.lateral_sd[g])
            if self.cycles[g] is not None:
                row['cycles'] = int(self.cycles[g])
            if self.first is not None:
                row.update(zip(FIRST_KEYS, map(float, self.first[g])))
            gaits.append(row)
        return gaits

    @property
    def sha256(self):
        """Hash of the table's content (to_dict, canonical JSON): names one table exactly."""
        text = json.dumps(self.to_dict(), sort_keys=True, separators=(',', ':'))
        return hashlib.sha256(text.encode()).hexdigest()

    @property
    def has_spread(self):
        """True if some gait has a measured spread (distance_sd, turn_sd or lateral_sd > 0)."""
        return bool(self.distance_sd.any() or self.turn_sd.any() or self.lateral_sd.any()
                    or any(t.has_spread for t in self.speeds or ()))

    def motion_levels(self, noise=0.0):
        """Per gait code (rows 0..codes - 1), the quantised motion of one steady gait cycle
        under execution noise `noise` (a multiple of the table's spread): arrays distance,
        cos_half, sin_half, lateral of shape (codes, levels). Without noise (or spread) there
        is one level: the table.

        With noise, level i of a gait is its mean plus noise * sd * z_i, where z_i are the
        NOISE_LEVELS equiprobable quantiles of a standard normal (midpoints of equal-probability
        bins, rescaled to variance 1, so they span about +-2.9 sd). Distances are held >= 0,
        turns to -180..180 degrees. Level lookups need no libm at run time.
        """
        noise = float(noise)
        if noise not in self._levels and self.has_speed:
            # each level's rows at its codes; a speed level's row 0 (stand still) is never run
            width = 1 if not noise_on(noise, (self,)) else len(normal_levels())
            tables = (self.without_speeds(),) + self.speeds
            parts = [t.motion_levels(noise) if noise_on(noise, (self,)) and t.has_spread
                     else tuple(np.broadcast_to(a, (GAITS + 1, width))
                                for a in t.motion_levels(0.0)) for t in tables]
            arrays = tuple(np.ascontiguousarray(np.concatenate([p[k] for p in parts]))
                           for k in range(4))
            for a in arrays:
                a.flags.writeable = False
            self._levels[noise] = arrays
        if noise not in self._levels:
            if not noise_on(noise, (self,)):
                arrays = (self.distance[:, None], self.cos_half[:, None],
                          self.sin_half[:, None], self.lateral[:, None])
            else:
                z = normal_levels()
                distance = np.maximum(self.distance[:, None]
                                      + noise * self.distance_sd[:, None] * z[None, :], 0.0)
                turn = np.clip(self.turn[:, None] + noise * self.turn_sd[:, None] * z[None, :],
                               -180.0, 180.0)
                half = [[math.radians(float(t)) / 2.0 for t in row] for row in turn]
                lateral = self.lateral[:, None] + noise * self.lateral_sd[:, None] * z[None, :]
                arrays = (distance, np.array([[math.cos(h) for h in row] for row in half]),
                          np.array([[math.sin(h) for h in row] for row in half]), lateral)
            arrays = tuple(np.ascontiguousarray(a, dtype=np.float64) for a in arrays)
            for a in arrays:
                a.flags.writeable = False
            self._levels[noise] = arrays
        return self._levels[noise]

    def __eq__(self, other):
        return (isinstance(other, GaitTable)
                and all(np.array_equal(getattr(self, n), getattr(other, n))
                        for n in ('distance', 'turn', 'distance_sd', 'turn_sd', 'lateral',
                                  'lateral_sd'))
                and self.terms == other.terms
                and (self.first is None or np.array_equal(self.first, other.first))
                and self.transitions == other.transitions
                and self.speeds == other.speeds)

    __hash__ = None

    def __repr__(self):
        terms = f', terms={",".join(self.terms)}' if self.terms else ''
        speeds = ', speeds' if self.has_speed else ''
        return (f'GaitTable(source={self.source!r}, '
                f'straight={self.distance[genes.TURN_STRAIGHT]}{terms}{speeds})')


def half_turns(turn):
    """cos and sin of half of each turn (degrees), as arrays."""
    half = [math.radians(float(t)) / 2.0 for t in turn]
    return (np.array([math.cos(h) for h in half], dtype=np.float64),
            np.array([math.sin(h) for h in half], dtype=np.float64))


def check_row(distance, turn, field, distance_sd=0.0, turn_sd=0.0, cycles=None):
    distance = check_number(distance, f'{field}.distance')
    turn = check_number(turn, f'{field}.turn')
    if distance < 0.0:
        raise ValueError(f'{field}.distance = {distance} is out of range: >= 0 units')
    if not -180.0 <= turn <= 180.0:
        raise ValueError(f'{field}.turn = {turn} is out of range -180..180 degrees')
    distance_sd = check_number(distance_sd, f'{field}.distance_sd')
    if distance_sd < 0.0:
        raise ValueError(f'{field}.distance_sd = {distance_sd} is out of range: >= 0 units')
    turn_sd = check_number(turn_sd, f'{field}.turn_sd')
    if not 0.0 <= turn_sd <= 180.0:
        raise ValueError(f'{field}.turn_sd = {turn_sd} is out of range 0..180 degrees')
    cycles = check_cycles(cycles, field)
    return distance, turn, distance_sd, turn_sd, cycles


def check_cycles(cycles, field):
    if cycles is not None:
        if (isinstance(cycles, (bool, np.bool_)) or not isinstance(cycles, (int, np.integer))
                or cycles < 1):
            raise ValueError(f'{field}.cycles must be an integer >= 1 (gait cycles measured), '
                             f'got {cycles!r}')
        cycles = int(cycles)
    return cycles


LATERAL_MAX = 50.0   # units per cycle: as gait_estimate's distance bound, no robot drifts more


def check_lateral(lateral, lateral_sd, field):
    lateral = check_number(lateral, f'{field}.lateral')
    if abs(lateral) > LATERAL_MAX:
        raise ValueError(f'{field}.lateral = {lateral} is out of range -{LATERAL_MAX:g}..'
                         f'{LATERAL_MAX:g} units')
    lateral_sd = check_number(lateral_sd, f'{field}.lateral_sd')
    if not 0.0 <= lateral_sd <= LATERAL_MAX:
        raise ValueError(f'{field}.lateral_sd = {lateral_sd} is out of range 0..'
                         f'{LATERAL_MAX:g} units')
    return lateral, lateral_sd


def check_motion(distance, turn, lateral, field, backward=False):
    """(distance, turn, lateral) of one measured cycle; distance >= 0 unless `backward`."""
    distance = check_number(distance, f'{field} distance')
    turn = check_number(turn, f'{field} turn')
    lateral = check_number(lateral, f'{field} lateral')
    low = -LATERAL_MAX if backward else 0.0
    if not low <= distance <= LATERAL_MAX:
        raise ValueError(f'{field} distance = {distance} is out of range {low:g}..'
                         f'{LATERAL_MAX:g} units')
    if not -180.0 <= turn <= 180.0:
        raise ValueError(f'{field} turn = {turn} is out of range -180..180 degrees')
    if abs(lateral) > LATERAL_MAX:
        raise ValueError(f'{field} lateral = {lateral} is out of range -{LATERAL_MAX:g}..'
                         f'{LATERAL_MAX:g} units')
    return distance, turn, lateral


def check_transitions(transitions, field='transitions'):
    """{(from, to): Transition} checked: from 1..31 (from rest is each row's first cycle), to
    0..31 (0: the stand-still cycle that settles the legs), from != to."""
    if not isinstance(transitions, dict):
        raise ValueError(f'{field} must map (from, to) to a Transition')
    out = {}
    for (before, gait), t in transitions.items():
        name = f'{field}[{before}->{gait}]'
        for value, key, low in ((before, 'from', 1), (gait, 'to', 0)):
            if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, np.integer)) \
                    or not low <= value <= GAITS:
                extra = (" (the first cycle from rest is each gait row's first_distance, "
                         'first_turn, first_lateral)' if key == 'from' and value == 0 else '')
                raise ValueError(f'{name}.{key} = {value!r} is out of range {low}..{GAITS}'
                                 f'{extra}')
        if before == gait:
            raise ValueError(f'{name}: from and to are the same gait (a gait after itself is '
                             'its steady cycle, the gait row)')
        if not isinstance(t, Transition):
            raise ValueError(f'{name} must be a Transition, got {type(t).__name__}')
        d, turn, lateral = check_motion(t.distance, t.turn, t.lateral, name,
                                        backward=gait == genes.TURN_STAND_STILL)
        out[(int(before), int(gait))] = Transition(d, turn, lateral,
                                                   check_cycles(t.cycles, name))
    return dict(sorted(out.items()))


def check_keys(item, name, keys, required):
    """`item` is a mapping of `keys`, holding every one of `required`; ValueError names it."""
    if not isinstance(item, dict):
        raise ValueError(f'{name} must be a mapping with keys {", ".join(keys)}')
    unknown = sorted(str(k) for k in set(item) - set(keys))
    if unknown:
        raise ValueError(f'{name}.{unknown[0]} is not a known key; allowed: {", ".join(keys)}')
    for key in required:
        if key not in item:
            raise ValueError(f'{name}.{key} is missing')


def transitions_from_list(items, field='transitions'):
    """{(from, to): Transition} of a table file's `transitions` list; ValueError naming the
    entry."""
    if items is None:
        return {}
    if isinstance(items, (str, bytes, dict)) or not hasattr(items, '__len__'):
        raise ValueError(f'{field} must be a list of {{{", ".join(TRANSITION_KEYS)}}} '
                         f'mappings, got {type(items).__name__}')
    out = {}
    for i, item in enumerate(items):
        name = f'{field}[{i}]'
        check_keys(item, name, TRANSITION_KEYS, TRANSITION_KEYS[:5])
        key = (item['from'], item['to'])
        if key in out:
            raise ValueError(f'{name}: the transition {key[0]} -> {key[1]} is listed twice')
        out[key] = Transition(item['distance'], item['turn'], item['lateral'],
                              item.get('cycles'))
    try:
        return check_transitions(out, field)
    except ValueError as exc:
        raise ValueError(str(exc)) from None


def check_speeds(speeds, field='speeds'):
    """None, or the tables of speed levels 1..3 as a tuple; each a GaitTable without
    transitions or a speed axis of its own."""
    if speeds is None:
        return None
    speeds = tuple(speeds)
    if len(speeds) != genes.SPEED_MAX:
        raise ValueError(f'{field} must hold every speed level 1..{genes.SPEED_MAX}, got '
                         f'{len(speeds)}')
    for level, table in enumerate(speeds, start=1):
        name = f'{field}[speed {level}]'
        if not isinstance(table, GaitTable):
            raise ValueError(f'{name} must be a GaitTable, got {type(table).__name__}')
        if table.transitions or table.speeds is not None:
            raise ValueError(f'{name}: transitions are measured at speed 0 only, and a speed '
                             'level has no speed axis of its own')
    return speeds


def speeds_from_list(items, source='table', field='speeds'):
    """The speed tables of a table file's `speeds` list: [{speed: 1..3, gaits: [31 rows]}],
    every level once, in order; ValueError naming the entry."""
    if items is None:
        return None
    if isinstance(items, (str, bytes, dict)) or not hasattr(items, '__len__'):
        raise ValueError(f'{field} must be a list of {{speed, gaits}} mappings, one per speed '
                         f'level 1..{genes.SPEED_MAX}, got {type(items).__name__}')
    if len(items) != genes.SPEED_MAX:
        raise ValueError(f'{field} must list every speed level 1..{genes.SPEED_MAX} once, got '
                         f'{len(items)} entries')
    out = []
    for i, item in enumerate(items):
        name = f'{field}[{i}]'
        check_keys(item, name, SPEED_KEYS, SPEED_KEYS)
        speed = item['speed']
        if isinstance(speed, bool) or speed != i + 1:
            raise ValueError(f'{name}.speed = {speed!r}: list the speed levels 1..'
                             f'{genes.SPEED_MAX} in order, expected {i + 1}')
        out.append(GaitTable.from_rows(item['gaits'], source=f'{source} speed {speed}',
                                       field=f'{name}.gaits'))
    return tuple(out)


def transitions_to_list(transitions):
    out = []
    for (before, gait), t in sorted(transitions.items()):
        item = {'from': before, 'to': gait, 'distance': t.distance, 'turn': t.turn,
                'lateral': t.lateral}
        if t.cycles is not None:
            item['cycles'] = t.cycles
        out.append(item)
    return out


def _check_calibration(calibration):
    if calibration is None:
        return {}
    if not isinstance(calibration, dict):
        raise ValueError(f'calibration must be a mapping of provenance (strings and numbers), '
                         f'got {type(calibration).__name__}')
    out = {}
    for key, value in calibration.items():
        if not isinstance(key, str):
            raise ValueError(f'calibration key {key!r} must be a string')
        if isinstance(value, (datetime.date, datetime.datetime)):
            value = value.isoformat()   # YAML reads an unquoted date as a date
        if isinstance(value, bool) or not isinstance(value, (str, int, float)) or (
                isinstance(value, float) and not math.isfinite(value)):
            raise ValueError(f'calibration.{key} must be a string or a finite number, '
                             f'got {value!r}')
        out[key] = value
    return out


def gait_table_path(spec=None, field='gait_table'):
    """The file of gait table `spec`: '' / None / 'default' (DEFAULT_GAIT_TABLE), a name of
    GAIT_TABLES (config/<file> of this package), or a path. A named table whose file does not
    exist (yet) raises ValueError naming it; a path is returned as given (open() reports it)."""
    if spec is None or str(spec) in ('', 'default'):
        spec = DEFAULT_GAIT_TABLE
    spec = str(spec)
    if spec in GAIT_TABLES:
        try:
            return config_file('servobot_sim', GAIT_TABLES[spec])
        except FileNotFoundError:
            hint = (" (the lab's calibration writes it: ros2 run servobot_lab calibrate)"
                    if spec == 'servobot' else '')
            raise ValueError(f'{field} = {spec!r}: servobot_sim/config/{GAIT_TABLES[spec]} '
                             f'does not exist yet{hint}') from None
    return pathlib.Path(spec).expanduser()


def load_gait_table(path=None):
    """Load and validate a gait table: a name ('ideal', 'servobot'), a YAML file, or the
    default (None, '' or 'default': DEFAULT_GAIT_TABLE).

    The file is a mapping with `gaits` (31 rows {gait, distance, turn} and optionally
    distance_sd, turn_sd, cycles; gaits 1..31 in order) and optionally `description` and
    `calibration`; anything else is refused. Raises ValueError naming the field (OSError for a
    path that cannot be read).
    """
    path = gait_table_path(path)
    try:
        data = yaml_files.load(yaml_files.read_bytes(path))
    except yaml_files.NotRegularFileError as exc:
        raise ValueError(f'gait table {path}: {exc.strerror}') from None
    except yaml.YAMLError as exc:
        raise ValueError(f'gait table {path}: not valid YAML: '
                         f'{yaml_files.describe(exc)}') from None
    try:
        return GaitTable.from_dict(data, source=str(path))
    except ValueError as exc:
        raise ValueError(f'gait table {path}: {exc}') from None


def robot_tables(table=None):
    """(table_a, table_b) from None (the default table for both), one GaitTable or name (the
    same for both), or a pair / {'a': ..., 'b': ...} of them."""
    if isinstance(table, dict):
        unknown = sorted(set(table) - set(ROBOTS))
        if unknown:
            raise ValueError(f'table: robot {unknown[0]!r} is not a or b')
        table = (table.get('a'), table.get('b'))
    if isinstance(table, (tuple, list)):
        if len(table) != 2:
            raise ValueError(f'table must be one GaitTable or one per robot (a, b), got '
                             f'{len(table)}')
        a, b = (load_gait_table(t) if t is None or isinstance(t, (str, pathlib.Path)) else t
                for t in table)
    else:
        a = load_gait_table(table) if table is None or isinstance(table, (str, pathlib.Path)) \
            else table
        b = a
    for name, t in zip(ROBOTS, (a, b)):
        if not isinstance(t, GaitTable):
            raise ValueError(f'table of robot {name} must be a GaitTable, got '
                             f'{type(t).__name__}')
    return a, b


def check_tables_run(tables, layout, field='genes'):
    """A chromosome of `layout` runs on these tables (a speed layout needs every table's speed
    axis); ValueError names the field and the table."""
    layout = genes.layout_named(layout)
    if layout.speed:
        for name, table in zip(ROBOTS, tables):
            if not table.has_speed:
                raise ValueError(f'{field}: layout {layout.name} runs gaits at speed levels 1..'
                                 f'{genes.SPEED_MAX}, but the gait table of robot {name} '
                                 f'({table.source}) has no speed axis')


@dataclasses.dataclass(frozen=True)
class MotionArrays:
    """The kernel's motion tables of both robots. Steady cycles: distance, cos_half, sin_half,
    lateral, each (2, codes, levels), and the level mask (0 without noise). First cycles (a
    gait right after another, or from rest): their differences from the steady cycle, as
    GaitTable.transition_arrays gives them, each (2, codes, codes) [robot, previous, gait];
    `transitions` is 1 if either table holds first-cycle terms (0: the kernel skips them)."""

    distance: np.ndarray
    cos_half: np.ndarray
    sin_half: np.ndarray
    lateral: np.ndarray
    noise_mask: int
    first_distance: np.ndarray
    first_lateral: np.ndarray
    first_cos: np.ndarray
    first_sin: np.ndarray
    transitions: int


def motion_arrays(tables, noise):
    """MotionArrays of both robots' tables under execution noise `noise`."""
    levels = [t.motion_levels(noise) for t in tables]
    width = max(lv[0].shape[1] for lv in levels)
    codes = max(t.codes for t in tables)   # a robot's table without speeds: zeros above 31
    steady = []
    for part in range(4):
        stack = np.zeros((2, codes, width), np.float64)
        for r, lv in enumerate(levels):
            stack[r, :lv[part].shape[0]] = np.broadcast_to(lv[part], (lv[part].shape[0], width))
        steady.append(stack)
    first = []
    for k, parts in enumerate(zip(*(t.transition_arrays() for t in tables))):
        stack = np.full((2, codes, codes), 1.0 if k == 2 else 0.0)   # k 2: cos of no change
        for r, part in enumerate(parts):
            stack[r, :part.shape[0], :part.shape[1]] = part
        first.append(stack)
    on = any(t.first is not None or t.transitions for t in tables)
    return MotionArrays(*steady, width - 1, *(np.ascontiguousarray(a) for a in first), int(on))

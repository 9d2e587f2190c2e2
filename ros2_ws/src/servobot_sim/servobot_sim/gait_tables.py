"""Gait tables: the distance (units) and turn (degrees) of each gait per gait cycle, as the
paper's table holds them, optionally with their measured spread; named tables live in this
package's config/. No numba, no rclpy.
"""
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
GAIT_TABLES = {'ideal': 'gait_table_ideal.yaml', 'servobot': 'gait_table_servobot.yaml'}
DEFAULT_GAIT_TABLE = 'servobot'   # measured on lab robot A, as the paper measured its robot


ROW_KEYS = ('gait', 'distance', 'turn', 'distance_sd', 'turn_sd', 'cycles')
TABLE_KEYS = ('description', 'calibration', 'gaits')


class GaitTable:
    """Distance (units) and turn (degrees, + = left) of each gait per gait cycle.

    Arrays are indexed by gait 0..31; gait 0 is stand still (0, 0). `cos_half`/`sin_half` are
    the cosine and sine of half of each turn, computed once here so that stepping needs no libm.
    Optionally, as a calibration measures them: `distance_sd` (units) and `turn_sd` (degrees),
    the spread of a gait cycle, which execution noise uses; `cycles`, the gait cycles measured
    per gait; `calibration`, provenance (strings and numbers).
    """

    def __init__(self, distance, turn, source='', distance_sd=None, turn_sd=None, cycles=None,
                 description='', calibration=None):
        self.distance = np.asarray(distance, dtype=np.float64).copy()
        self.turn = np.asarray(turn, dtype=np.float64).copy()
        if self.distance.shape != (GAITS + 1,) or self.turn.shape != (GAITS + 1,):
            raise ValueError(f'gaits must hold {GAITS + 1} entries (stand still and gaits '
                             f'1..{GAITS})')
        if self.distance[0] != 0.0 or self.turn[0] != 0.0:
            raise ValueError('gait 0 is stand still: distance and turn must be 0')
        spreads = []
        for name, values in (('distance_sd', distance_sd), ('turn_sd', turn_sd)):
            values = np.zeros(GAITS + 1) if values is None else \
                np.asarray(values, dtype=np.float64).copy()
            if values.shape != (GAITS + 1,) or values[0] != 0.0:
                raise ValueError(f'{name} must hold {GAITS + 1} entries, 0 for stand still')
            spreads.append(values)
        self.distance_sd, self.turn_sd = spreads
        self.cycles = [None] * (GAITS + 1) if cycles is None else list(cycles)
        if len(self.cycles) != GAITS + 1 or self.cycles[0] is not None:
            raise ValueError(f'cycles must hold {GAITS + 1} entries, None for stand still')
        for gait in range(1, GAITS + 1):
            check_row(self.distance[gait], self.turn[gait], f'gaits[{gait - 1}]',
                       self.distance_sd[gait], self.turn_sd[gait], self.cycles[gait])
        self.source = str(source)
        self.description = str(description)
        self.calibration = _check_calibration(calibration)
        half = [math.radians(float(t)) / 2.0 for t in self.turn]
        self.cos_half = np.array([math.cos(h) for h in half], dtype=np.float64)
        self.sin_half = np.array([math.sin(h) for h in half], dtype=np.float64)
        for array in (self.distance, self.turn, self.cos_half, self.sin_half,
                      self.distance_sd, self.turn_sd):
            array.flags.writeable = False
        self._levels = {}

    @classmethod
    def from_rows(cls, rows, source='rows', field='gaits', description='', calibration=None):
        """A table from 31 rows for gaits 1..31: (distance, turn) pairs or mappings with keys
        distance, turn and optionally gait (which must then be the row's gait index),
        distance_sd, turn_sd and cycles."""
        if isinstance(rows, (str, bytes, dict)) or not hasattr(rows, '__len__'):
            raise ValueError(f'{field} must be a list of {GAITS} gaits (indices 1..{GAITS}), '
                             f'got {type(rows).__name__}')
        if len(rows) != GAITS:
            raise ValueError(f'{field} must list exactly {GAITS} gaits (indices 1..{GAITS}), '
                             f'got {len(rows)}')
        distance, turn, distance_sd, turn_sd, cycles = [0.0], [0.0], [0.0], [0.0], [None]
        for i, row in enumerate(rows):
            name = f'{field}[{i}]'
            d_sd = t_sd = 0.0
            count = None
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
                d, t = row['distance'], row['turn']
                d_sd, t_sd = row.get('distance_sd', 0.0), row.get('turn_sd', 0.0)
                count = row.get('cycles')
            else:
                try:
                    d, t = row
                except (TypeError, ValueError):
                    raise ValueError(f'{name} must be a (distance, turn) pair or a mapping, '
                                     f'got {row!r}') from None
            d, t, d_sd, t_sd, count = check_row(d, t, name, d_sd, t_sd, count)
            distance.append(d)
            turn.append(t)
            distance_sd.append(d_sd)
            turn_sd.append(t_sd)
            cycles.append(count)
        return cls(distance, turn, source, distance_sd, turn_sd, cycles, description,
                   calibration)

    @classmethod
    def from_dict(cls, data, source='table'):
        """A table from the mapping a gait table file holds (keys description, calibration,
        gaits); ValueError naming the field."""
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
                             calibration=data.get('calibration'))

    def rows(self):
        """[(distance, turn)] of gaits 1..31."""
        return [(float(d), float(t)) for d, t in zip(self.distance[1:], self.turn[1:])]

    def to_dict(self):
        """The table as the mapping of a gait table file (from_dict reads it back)."""
        gaits = []
        for g in range(1, GAITS + 1):
            row = {'gait': g, 'distance': float(self.distance[g]), 'turn': float(self.turn[g])}
            if self.distance_sd[g] or self.turn_sd[g]:
                row['distance_sd'] = float(self.distance_sd[g])
                row['turn_sd'] = float(self.turn_sd[g])
            if self.cycles[g] is not None:
                row['cycles'] = int(self.cycles[g])
            gaits.append(row)
        out = {'description': self.description}
        if self.calibration:
            out['calibration'] = dict(self.calibration)
        out['gaits'] = gaits
        return out

    @property
    def sha256(self):
        """Hash of the table's content (to_dict, canonical JSON): names one table exactly."""
        text = json.dumps(self.to_dict(), sort_keys=True, separators=(',', ':'))
        return hashlib.sha256(text.encode()).hexdigest()

    @property
    def has_spread(self):
        """True if some gait has a measured spread (distance_sd or turn_sd above 0)."""
        return bool(self.distance_sd.any() or self.turn_sd.any())

    def motion_levels(self, noise=0.0):
        """Per gait (rows 0..31), the quantised motion of one gait cycle under execution noise
        `noise` (a multiple of the table's spread): arrays distance, cos_half, sin_half of
        shape (32, levels). Without noise (or spread) there is one level: the table itself.

        With noise, level i of a gait is its mean plus noise * sd * z_i, where z_i are the
        NOISE_LEVELS equiprobable quantiles of a standard normal (midpoints of equal-probability
        bins, rescaled to variance 1, so they span about +-2.9 sd). Distances are held >= 0,
        turns to -180..180 degrees. Level lookups need no libm at run time.
        """
        noise = float(noise)
        if noise not in self._levels:
            if not noise_on(noise, (self,)):
                arrays = (self.distance[:, None], self.cos_half[:, None],
                          self.sin_half[:, None])
            else:
                z = normal_levels()
                distance = np.maximum(self.distance[:, None]
                                      + noise * self.distance_sd[:, None] * z[None, :], 0.0)
                turn = np.clip(self.turn[:, None] + noise * self.turn_sd[:, None] * z[None, :],
                               -180.0, 180.0)
                half = [[math.radians(float(t)) / 2.0 for t in row] for row in turn]
                arrays = (distance, np.array([[math.cos(h) for h in row] for row in half]),
                          np.array([[math.sin(h) for h in row] for row in half]))
            arrays = tuple(np.ascontiguousarray(a, dtype=np.float64) for a in arrays)
            for a in arrays:
                a.flags.writeable = False
            self._levels[noise] = arrays
        return self._levels[noise]

    def __eq__(self, other):
        return (isinstance(other, GaitTable) and np.array_equal(self.distance, other.distance)
                and np.array_equal(self.turn, other.turn)
                and np.array_equal(self.distance_sd, other.distance_sd)
                and np.array_equal(self.turn_sd, other.turn_sd))

    __hash__ = None

    def __repr__(self):
        return f'GaitTable(source={self.source!r}, straight={self.distance[genes.TURN_STRAIGHT]})'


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
    if cycles is not None:
        if (isinstance(cycles, (bool, np.bool_)) or not isinstance(cycles, (int, np.integer))
                or cycles < 1):
            raise ValueError(f'{field}.cycles must be an integer >= 1 (gait cycles measured), '
                             f'got {cycles!r}')
        cycles = int(cycles)
    return distance, turn, distance_sd, turn_sd, cycles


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


def motion_arrays(tables, noise):
    """The kernel's motion tables of both robots: distance, cos_half, sin_half, each of shape
    (2, 32, levels), and the level mask (0 without noise)."""
    levels = [t.motion_levels(noise) for t in tables]
    width = max(lv[0].shape[1] for lv in levels)
    out = []
    for part in range(3):
        stack = np.empty((2, GAITS + 1, width), np.float64)
        for r, lv in enumerate(levels):
            stack[r] = np.broadcast_to(lv[part], (GAITS + 1, width))
        out.append(stack)
    return out[0], out[1], out[2], width - 1

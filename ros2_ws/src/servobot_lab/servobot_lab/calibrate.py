"""Gait calibration, as the paper made its table: measure every gait on the robot itself.

"The effects of each of the 15 left and right turns, plus no turn, were measured as they were
performed by the ServoBot being tested. These 31 performance values (measured in centimeters
moved and degrees turned) were recorded and stored in a table."

Per gait (and stand-still): several repetitions, each from rest. Each repetition's first gait
cycle is the gait's first cycle from rest; the others are its steady cycles: distance along the
cycle's mean heading, turn, and lateral drift, with their spread. Then, unless the paper's
two-column form is asked for, the first cycles after other gaits (transitions) by a design of
runs (TRANSITION_DESIGNS; doc/lab.md, "Calibration's cost in robot time"). With speed levels
(`speed_codes`), every gait is measured at each level too, and the table gains its speed axis.
The result is a gait table that servobot_sim loads. Warnings: stand-still drift, a left turn
that turns right (or the reverse), turns not monotone in sharpness; and the left/right
asymmetry, a sign of a wrong trim or servo polarity.

This module is the measurement logic and needs no ROS: `Source` classes deliver the poses (the
in-process lab here; a tracker topic, tape-measure prompts and the lab's services in
calibrate_node.py). The `calibrate` command is calibrate_cli.py; `calibrate --in-process` runs
this on the lab without any ROS graph. Imports run one way: calibrate_cli -> calibrate_node ->
calibrate, and the lab is loaded only by the lab paths (_lab below).
"""
import abc
import collections
import dataclasses
import datetime
import math
import os
import sys
import textwrap

import numpy as np
import yaml

from servobot_sim import gait_tables, genes
from servobot_sim.poses import cycle_motion, wrap_angle

GAITS = tuple(range(genes.TURN_MAX + 1))    # stand-still and the 31 gaits
REPETITIONS = 3
CYCLES = 5            # gait cycles per repetition; the first is dropped
DRIFT_DISTANCE = 0.2  # units per cycle of stand-still motion that is worth a warning
DRIFT_TURN = 0.5      # degrees per cycle, likewise
ASYMMETRY_WARN = 2.0  # degrees per cycle of mean left/right asymmetry worth a warning
DECIMALS = 3
REGENERATE_TOLERANCE = 0.002   # units and degrees: twice the rounding of a written table
TOOL = 'servobot_lab calibrate'
LAB_START = (60.0, 60.0, 0.0)   # units, radians: room for 6 cycles of any gait, clear of the box
FORMS = ('full', 'paper')       # every term of the table, or the paper's two columns
# Which first cycles after another gait are measured: after the node gaits only (the rest are
# interpolated, doc/model.md), after every gait, or none.
TRANSITION_DESIGNS = ('nodes', 'pairs', 'none')
TRANSITION_NODES = (1, 8, 16, 24, 31)   # sharpest and middle turns both ways, and straight
LEAD_CYCLES = 2          # cycles of the previous gait before a measured transition: the first
PER_RUN = 2              # settles its legs (from rest or another gait); transitions per run
CYCLE_S = genes.PULSES_PER_CYCLE * 0.025   # a gait cycle of robot time at the 25 ms pulse


def _lab():
    """servobot_lab.lab, imported when a lab path first needs it: the lab brings the leg
    model's numba kernel (heavy), which calibrate on hardware (a tracker, --manual) never
    loads."""
    from . import lab
    return lab


def steady_cycles(boundaries, drop=1):
    """Per-cycle motions from the poses at a repetition's cycle boundaries (row 0 = the start
    at rest), the first `drop` cycles left out."""
    boundaries = list(boundaries)
    return [cycle_motion(a, b) for a, b in zip(boundaries[drop:], boundaries[drop + 1:])]


def speed_codes(gaits, speeds=(0,)):
    """The gait codes of `gaits` (turns) at each of `speeds`: stand-still (0) only once."""
    return [genes.gait_code(t, s) for s in speeds for t in gaits
            if not (t == genes.TURN_STAND_STILL and s)]


def expand(sequence):
    """The gait of every cycle of a sequence [(gait, repetitions)]."""
    return [turn for turn, repetitions in sequence for _ in range(repetitions)]


def transition_runs(design, gaits):
    """The runs that measure the first cycles after other gaits: [(sequence, measured)], where
    sequence is [(turn, repetitions)] run from rest and measured [(cycle index, (from, to))].
    Each measured cycle of gait `to` follows LEAD_CYCLES of gait `from`; PER_RUN transitions
    share a run. Targets are `gaits` (0 is the stand-still cycle that settles the legs)."""
    if design not in TRANSITION_DESIGNS:
        raise ValueError(f'transitions = {design!r} must be one of '
                         f'{", ".join(TRANSITION_DESIGNS)}')
    gaits = [g for g in gaits if genes.gait_speed(g) == 0]   # measured at speed 0 only
    if design == 'none':
        return []
    previous = TRANSITION_NODES if design == 'nodes' else range(1, genes.TURN_MAX + 1)
    runs = []
    for gait in gaits:
        pairs = [(p, gait) for p in previous if p != gait]
        for i in range(0, len(pairs), PER_RUN):
            sequence, measured = [], []
            for before, after in pairs[i:i + PER_RUN]:
                sequence += [(before, LEAD_CYCLES), (after, 1)]
                measured.append((len(expand(sequence)) - 1, (before, after)))
            runs.append((sequence, measured))
    return runs


def robot_time(gaits, repetitions, cycles, design):
    """(gait cycles, runs from a placement, minutes) of a calibration's robot time."""
    runs = transition_runs(design, gaits)
    n = len(gaits) * repetitions * cycles + sum(len(expand(seq)) for seq, _ in runs)
    placements = len(gaits) * repetitions + len(runs)
    return n, placements, n * CYCLE_S / 60.0


def _relative(start, end):
    """end as seen from start: (x, y, heading) in start's frame."""
    x0, y0, h0 = start
    dx, dy = end[0] - x0, end[1] - y0
    c, s = math.cos(h0), math.sin(h0)
    return c * dx + s * dy, -s * dx + c * dy, wrap_angle(end[2] - h0)


def steady_from_endpoints(rest, after_first, after_all, cycles):
    """One steady cycle's (distance, turn_deg, lateral), averaged, from a tape measure's three
    readings: at rest, after one cycle from rest, and after a second run of `cycles` cycles from
    rest (that run's first cycle moves as the first run did). For a robot whose only poses are
    its start and end (no tracker)."""
    if cycles < 2:
        raise ValueError(f'cycles = {cycles} must be 2 or more (one dropped, one measured)')
    fx, fy, fh = _relative(rest, after_first)     # the first cycle from rest
    tx, ty, th = _relative(after_first, after_all)   # first cycle + (cycles - 1) steady ones
    # steady = first^-1 o total: undo the first cycle's motion in its own frame
    c, s = math.cos(fh), math.sin(fh)
    rx, ry = tx - fx, ty - fy
    sx, sy = c * rx + s * ry, -s * rx + c * ry
    n = cycles - 1
    total_turn = wrap_angle(th - fh)
    turn = total_turn / n
    # n equal cycles of chord d and turn t move the robot d * sin(n t / 2) / sin(t / 2) along
    # their mean heading n t / 2
    mid = total_turn / 2
    along = sx * math.cos(mid) + sy * math.sin(mid)
    lateral = -sx * math.sin(mid) + sy * math.cos(mid)
    factor = n if abs(turn) < 1e-9 else math.sin(n * turn / 2) / math.sin(turn / 2)
    return along / factor, math.degrees(turn), lateral / n


Stats = collections.namedtuple(
    'Stats', 'distance distance_sd turn turn_sd lateral lateral_sd')


def _stats(samples, per_repetition=False, cycles_each=1):
    arr = np.asarray(samples, dtype=float)
    mean = arr.mean(axis=0)
    sd = arr.std(axis=0, ddof=1) if len(arr) > 1 else np.zeros(3)
    if per_repetition:   # spread of n-cycle means -> per-cycle spread
        sd = sd * math.sqrt(cycles_each)
    return Stats(float(mean[0]), float(sd[0]), float(mean[1]), float(sd[1]), float(mean[2]),
                 float(sd[2]))


def last_cycle(lead, both):
    """The motion of the cycle that a run `both` (rest, end) has beyond a run `lead` (rest,
    end) of the same start: each end read in its own run's rest frame, as a tape measure reads
    two runs from one mark (the robot repeats its lead)."""
    return cycle_motion(_relative(*lead), _relative(*both))


@dataclasses.dataclass
class GaitResult:
    gait: int
    samples: list = dataclasses.field(default_factory=list)   # steady [(distance, turn, lateral)]
    per_repetition: bool = False   # samples are repetition means of `cycles_each` cycles
    cycles_each: int = 1
    first: list = dataclasses.field(default_factory=list)     # each repetition's first cycle

    @property
    def cycles(self):
        return len(self.samples) * (self.cycles_each if self.per_repetition else 1)

    def stats(self):
        """Stats: means and per-cycle spreads of the steady cycles."""
        if not self.samples:
            raise ValueError(f'gait {self.gait}: no cycle was measured')
        return _stats(self.samples, self.per_repetition, self.cycles_each)

    def first_stats(self):
        """Stats of the first cycles from rest (None if none was measured)."""
        return _stats(self.first) if self.first else None


@dataclasses.dataclass
class Calibration:
    robot: str
    results: dict                  # gait -> GaitResult
    repetitions: int
    cycles: int
    source: str
    provenance: dict = dataclasses.field(default_factory=dict)
    transitions: dict = dataclasses.field(default_factory=dict)   # (from, to) -> [samples]
    form: str = 'full'
    design: str = 'nodes'

    @property
    def speeds(self):
        """The speed levels measured, in order."""
        return sorted({genes.gait_speed(g) for g in self.results})

    def rows(self, speed=0):
        """[{gait, distance, turn, lateral, distance_sd, turn_sd, lateral_sd, cycles} and the
        first cycle from rest (first_distance, first_turn, first_lateral) where measured] for
        gaits 1..31 measured at speed level `speed`."""
        out = []
        for turn in range(1, genes.TURN_MAX + 1):
            code = genes.gait_code(turn, speed)
            if code not in self.results:
                continue
            result = self.results[code]
            s = result.stats()
            row = {'gait': turn, 'distance': s.distance, 'turn': s.turn, 'lateral': s.lateral,
                   'distance_sd': s.distance_sd, 'turn_sd': s.turn_sd,
                   'lateral_sd': s.lateral_sd, 'cycles': result.cycles}
            first = result.first_stats()
            if first is not None:
                row.update(first_distance=first.distance, first_turn=first.turn,
                           first_lateral=first.lateral)
            out.append(row)
        return out

    def warnings(self):
        out = check_table(self.rows(), self.results.get(genes.TURN_STAND_STILL))
        for speed in self.speeds:
            if speed:
                out += [f'speed {speed}: {w}' for w in check_table(self.rows(speed))]
        return out

    def asymmetry(self):
        return asymmetry(self.rows())

    def table(self, description=None):
        """The gait table document (servobot_sim's format) of a full calibration: every term
        (form 'full'), or the paper's two columns and their spread (form 'paper')."""
        full = self.form == 'full'
        speeds = self.speeds
        if speeds not in ([0], list(range(genes.SPEED_LEVELS))):
            raise ValueError(f'a gait table holds speed 0, or every speed level 0..'
                             f'{genes.SPEED_MAX}; measured: {speeds}')
        levels = [self._table_rows(speed, full) for speed in speeds]
        return self._document(description, full, levels)

    def _table_rows(self, speed, full):
        rows = self.rows(speed)
        if len(rows) != genes.TURN_MAX:
            missing = sorted(set(range(1, genes.TURN_MAX + 1)) - {r['gait'] for r in rows})
            at = f' at speed {speed}' if speed else ''
            raise ValueError(f'a gait table needs all 31 gaits{at}; not measured: {missing}')
        table_rows = []
        for r in rows:
            row = {'gait': r['gait'], 'distance': _rounded(r['distance'], 0.0),
                   'turn': round(r['turn'], DECIMALS)}
            if full:
                row['lateral'] = round(r['lateral'], DECIMALS)
            row.update(distance_sd=round(r['distance_sd'], DECIMALS),
                       turn_sd=round(r['turn_sd'], DECIMALS))
            if full:
                row['lateral_sd'] = round(r['lateral_sd'], DECIMALS)
            row['cycles'] = r['cycles']
            if full and 'first_distance' in r:
                row.update(first_distance=_rounded(r['first_distance'], 0.0),
                           first_turn=round(r['first_turn'], DECIMALS),
                           first_lateral=round(r['first_lateral'], DECIMALS))
            table_rows.append(row)
        return table_rows

    def _description(self, description, full):
        if description is None:
            description = (f'measured: robot {self.robot}, {self.source}, {self.repetitions} '
                           f'repetitions of {self.cycles} cycles from rest, first dropped')
            if full:
                description = (f'measured: robot {self.robot}, {self.source}, every term: '
                               f'{self.repetitions} repetitions of {self.cycles} cycles from '
                               f'rest, transitions by the {self.design} design')
            if self.speeds != [0]:
                description += f', at speed levels 0..{genes.SPEED_MAX}'
        return description

    def _document(self, description, full, levels):
        calibration = {'robot': self.robot, 'source': self.source, 'tool': TOOL,
                       'repetitions': self.repetitions, 'cycles_per_repetition': self.cycles,
                       'dropped_cycles': 1}
        if full:
            calibration['transitions'] = self.design
        calibration.update(self.provenance)
        out = {'description': self._description(description, full),
               'calibration': calibration, 'gaits': levels[0]}
        if full and self.transitions:
            out['transitions'] = []
            for (before, gait), samples in sorted(self.transitions.items()):
                s = _stats(samples)
                out['transitions'].append({
                    'from': before, 'to': gait,
                    'distance': _rounded(s.distance, None if gait == 0 else 0.0),
                    'turn': round(s.turn, DECIMALS), 'lateral': round(s.lateral, DECIMALS),
                    'cycles': len(samples)})
        if len(levels) > 1:
            out['speeds'] = [{'speed': k, 'gaits': rows} for k, rows in enumerate(levels)
                             if k]
        return out


def _rounded(value, low):
    """Rounded to DECIMALS; held at `low` (servobot_sim's tables hold forward motion only,
    warned) unless None."""
    value = round(value, DECIMALS)
    return max(low, value) if low is not None else value


def check_table(rows, stand_still=None):
    """Warnings about a measured table: drift at stand-still, turns of the wrong sign, turns
    not monotone in sharpness (beyond the two gaits' spread)."""
    out = []
    if stand_still is not None and stand_still.samples:
        still = stand_still.stats()
        moved, t = math.hypot(still.distance, still.lateral), still.turn
        if moved > DRIFT_DISTANCE or abs(t) > DRIFT_TURN:
            out.append(f'stand-still drifts {moved:.2f} units and {t:+.2f} deg per cycle: the '
                       'robot should not move on gait 0 (a servo that hunts, a leg that '
                       'slips, or the tracker drifts)')
    by_gait = {r['gait']: r for r in rows}
    for r in rows:
        g, t = r['gait'], r['turn']
        if g < genes.TURN_STRAIGHT and t <= 0.0:
            out.append(f'gait {g} is a left turn but turns {t:+.2f} deg per cycle (right)')
        elif g > genes.TURN_STRAIGHT and t >= 0.0:
            out.append(f'gait {g} is a right turn but turns {t:+.2f} deg per cycle (left)')
    for side, sign in (('left', 1), ('right', -1)):
        level = [genes.TURN_STRAIGHT - sign * k for k in range(0, genes.TURN_LEVELS + 1)]
        for gentler, sharper in zip(level, level[1:]):
            if gentler not in by_gait or sharper not in by_gait:
                continue
            a, b = by_gait[gentler], by_gait[sharper]
            spread = math.hypot(a['turn_sd'], b['turn_sd'])
            margin = 2.0 * spread / math.sqrt(max(1, min(a['cycles'], b['cycles'])))
            if sign * (b['turn'] - a['turn']) < -margin:
                out.append(f'gait {sharper} is a sharper {side} turn than gait {gentler} but '
                           f'turns less ({b["turn"]:+.2f} vs {a["turn"]:+.2f} deg per cycle)')
    return out


def asymmetry(rows):
    """Left/right asymmetry: per turn level k (1..15), the left turn (gait 16 - k) and the right
    turn (16 + k) relative to gait 16 should mirror each other. Returns a dict: straight (gait
    16's turn), mean (mean of left + right relative turns: 0 when symmetric; > 0 = the left
    turns are the stronger), ratio (mean |left| / mean |right| relative turn), levels."""
    by_gait = {r['gait']: r['turn'] for r in rows}
    straight = by_gait.get(genes.TURN_STRAIGHT)
    if straight is None:
        return None
    levels = []
    for k in range(1, genes.TURN_LEVELS + 1):
        left, right = by_gait.get(genes.TURN_STRAIGHT - k), by_gait.get(genes.TURN_STRAIGHT + k)
        if left is None or right is None:
            continue
        levels.append((k, left - straight, right - straight))
    if not levels:
        return {'straight': straight, 'mean': 0.0, 'ratio': float('nan'), 'levels': []}
    mean = float(np.mean([lt + rt for _, lt, rt in levels]))
    right_mag = float(np.mean([abs(rt) for _, _, rt in levels]))
    ratio = float(np.mean([abs(lt) for _, lt, _ in levels])) / right_mag if right_mag else \
        float('inf')
    return {'straight': straight, 'mean': mean, 'ratio': ratio, 'levels': levels}


def asymmetry_advice(report):
    """Warnings from asymmetry(): a drifting straight gait, lopsided or reversed turns."""
    if report is None:
        return []
    out = []
    if abs(report['straight']) > DRIFT_TURN * 2:
        way = 'left' if report['straight'] > 0 else 'right'
        out.append(f'gait 16 (straight) turns {report["straight"]:+.2f} deg per cycle ({way}): '
                   'check the servo trims (the pulse widths) and that no leg is longer')
    levels = report['levels']
    if levels and all(lt < 0 for _, lt, _ in levels):
        out.append('every left turn turns right of gait 16: a side is reversed (check the '
                   'servo polarity: the invert mask of the servo config)')
    if levels and all(rt > 0 for _, _, rt in levels):
        out.append('every right turn turns left of gait 16: a side is reversed (check the '
                   'servo polarity: the invert mask of the servo config)')
    if abs(report['mean']) > ASYMMETRY_WARN:
        stronger = 'left' if report['mean'] > 0 else 'right'
        out.append(f'left and right turns differ by {report["mean"]:+.2f} deg per cycle on '
                   f'average ({stronger} turns stronger, ratio {report["ratio"]:.2f}): a likely '
                   'sign of a wrong trim or polarity on one side')
    return out


HEADER = """\
# ServoBot gait table: what one gait cycle (29 pulses) of each gait does, as measured.
# gait: index as Gene.turn (1..15 left sharpest->gentlest, 16 straight, 17..31 right
#       gentlest->sharpest; 0 = stand still is implicit and not listed)
# distance: units (~1 cm) the robot's centre moves per gait cycle, along the cycle's mean heading
# turn: degrees the heading changes per gait cycle, + = left (counter-clockwise)
# distance_sd (units), turn_sd (degrees): spread of one steady gait cycle; cycles: how many
#
"""
HEADER_TERMS = """\
# lateral, lateral_sd: units to the left of the mean heading per steady cycle, and its spread
# first_distance, first_turn, first_lateral: the gait's first cycle from rest
# transitions: the first cycle of gait `to` right after gait `from` (from 1..31; to 0 is the
# stand-still cycle that settles the legs); pairs not listed are interpolated (doc/model.md)
#
"""
HEADER_SPEEDS = """\
# speeds: the same rows for each speed level 1..3, where every leg gets 2 pulses fewer per
# level (doc/hardware.md, "Speed levels"); the rows above are speed 0
#
"""
ROW_ORDER = ('gait', 'distance', 'turn', 'lateral', 'distance_sd', 'turn_sd', 'lateral_sd',
             'cycles', 'first_distance', 'first_turn', 'first_lateral')
TRANSITION_ORDER = ('from', 'to', 'distance', 'turn', 'lateral', 'cycles')


def table_text(document, header_lines=()):
    """The YAML text of a gait table document, with the header and `header_lines` comments."""
    full = 'transitions' in document or any('lateral' in r for r in document['gaits'])
    lines = [HEADER.rstrip('\n')] + ([HEADER_TERMS.rstrip('\n')] if full else [])
    lines += [HEADER_SPEEDS.rstrip('\n')] if 'speeds' in document else []
    lines += [f'# {line}'.rstrip() for line in header_lines]
    body = {'description': document['description'], 'calibration': document['calibration']}
    text = '\n'.join(lines) + '\n' + yaml.safe_dump(body, sort_keys=False, width=99)
    for key, items, order in (('gaits', document['gaits'], ROW_ORDER),
                              ('transitions', document.get('transitions'), TRANSITION_ORDER)):
        if items is None:
            continue
        text += f'{key}:\n'
        for item in items:
            text += '  - {' + ', '.join(f'{k}: {item[k]}' for k in order if k in item) + '}\n'
    if 'speeds' in document:
        text += 'speeds:\n'
        for level in document['speeds']:
            text += f'  - speed: {level["speed"]}\n    gaits:\n'
            for item in level['gaits']:
                text += ('      - {' + ', '.join(f'{k}: {item[k]}' for k in ROW_ORDER if k in item)
                         + '}\n')
    return text


# --------------------------------------------------------------------------------------------
# The procedure, and the in-process lab as a source

class Source(abc.ABC):
    """Where poses come from. poses(sequence) runs a sequence [(turn, repetitions)] from where
    the robot stands and returns its poses at the cycle boundaries (row 0 = the start);
    reposition(gait, repetition) puts the robot back at rest before a run (or asks for it)."""

    name = 'source'
    per_repetition = False   # run() returns one averaged steady sample per repetition

    def reposition(self, gait, repetition):  # noqa: B027 - optional: by default it goes on
        """Before each run; by default the robot goes on from where it stopped."""

    @abc.abstractmethod
    def poses(self, sequence):
        """The poses at the cycle boundaries of one run of `sequence`, row 0 = its start."""

    def run(self, gait, cycles):
        """One repetition of `cycles` cycles of `gait` from rest: (its first cycle, the
        steady samples [(distance, turn, lateral)] of the others)."""
        path = self.poses([(gait, cycles)])
        return cycle_motion(path[0], path[1]), steady_cycles(path)

    def run_sequence(self, sequence, measured):
        """The motions of the cycles `measured` (indices into expand(sequence)) of one run."""
        path = self.poses(sequence)
        return [cycle_motion(path[k], path[k + 1]) for k in measured]


def check_lab_run(gait, end_reason, contact, where, robot_contact=()):
    """A lab run that left the arena, touched the box or ran into the other robot measured
    something else: refuse it."""
    if any(robot_contact):
        raise RuntimeError(f'gait {gait}: the robot ran into the other robot during the '
                           f'measurement (move that robot out of the way, or {where} clear '
                           'of it)')
    if end_reason:
        raise RuntimeError(f'gait {gait}: the robot left the arena during the measurement '
                           f'({where} with more room)')
    if any(contact):
        raise RuntimeError(f'gait {gait}: the robot touched the box during the measurement '
                           f'({where} farther from the box)')


class LabSource(Source):
    """The in-process lab (lab.run_gaits): exact poses at the cycle boundaries."""

    name = 'virtual lab, in-process'

    def __init__(self, lab, robot='a', start=LAB_START):
        self.lab = lab
        self.robot = robot
        self.start = start
        lab.robot(robot)   # ValueError if absent

    def reposition(self, gait, repetition):
        placement = {f'robot_{self.robot}': self.start}
        self.lab.place(**placement, rest_legs=True)

    def poses(self, sequence):
        run = _lab().run_gaits(self.lab, self.robot, sequence)
        check_lab_run(describe(sequence), run.end_reason, run.contact, 'start it somewhere',
                      run.robot_contact)
        return run.path


def describe(sequence):
    """A run's gaits for a message: '16' or '1 x2, 16, 31 x2, 16 at speed 2'."""
    if len(sequence) == 1:
        return genes.gait_label(sequence[0][0])
    return ', '.join(genes.gait_label(g) + ('' if r == 1 else f' x{r}') for g, r in sequence)


def check_counts(repetitions, cycles):
    if isinstance(repetitions, bool) or not isinstance(repetitions, int) \
            or not 1 <= repetitions <= 50:
        raise ValueError(f'repetitions = {repetitions!r} is out of range 1..50')
    if isinstance(cycles, bool) or not isinstance(cycles, int) or not 2 <= cycles <= 31:
        raise ValueError(f'cycles = {cycles!r} is out of range 2..31 (one dropped, at least '
                         'one measured; a GaitCommand runs at most 31)')
    return repetitions, cycles


def check_gaits(gaits, field='gaits'):
    """Distinct gait codes (genes.gait_code: the turns 0..31 at speed 0)."""
    out = []
    for g in gaits:
        out.append(genes.check_gait(g, field))
    if not out or len(set(out)) != len(out):
        raise ValueError(f'{field} must list distinct gait indices 0..31')
    return out


def run_calibration(source, robot='a', gaits=GAITS, repetitions=REPETITIONS, cycles=CYCLES,
                    progress=None, provenance=None, done=None, on_gait=None, form='full',
                    design='nodes', on_transition=None):
    """Measure `gaits` on `source`; returns a Calibration. progress(gait, GaitResult): after
    every gait. done: what a resumed run already measured ({gait: {'steady': samples, 'first':
    samples}, 'transitions': {(from, to): samples}}), which is not measured again;
    on_gait(gait, result) and on_transition({pair: samples}): after each newly measured gait or
    transition run (to save progress). form 'paper' measures no transitions."""
    repetitions, cycles = check_counts(repetitions, cycles)
    gaits = check_gaits(gaits)
    if form not in FORMS:
        raise ValueError(f'form = {form!r} must be one of {", ".join(FORMS)}')
    design = 'none' if form == 'paper' else design
    runs = transition_runs(design, gaits)
    done = done or {}
    results = {}
    for gait in gaits:
        result = GaitResult(gait, per_repetition=source.per_repetition,
                            cycles_each=cycles - 1)
        if gait in done:
            result.samples = [tuple(v) for v in done[gait]['steady']]
            result.first = [tuple(v) for v in done[gait]['first']]
        else:
            for repetition in range(repetitions):
                source.reposition(gait, repetition)
                first, steady = source.run(gait, cycles)
                result.first.append(tuple(first))
                result.samples.extend(steady)
            if on_gait is not None:
                on_gait(gait, result)
        results[gait] = result
        if progress is not None:
            progress(gait, result)
    transitions = {pair: list(v) for pair, v in done.get('transitions', {}).items()}
    for sequence, measured in runs:
        pairs = [pair for _, pair in measured]
        if all(pair in transitions for pair in pairs):
            continue
        source.reposition(sequence[-1][0], 0)
        new = {}
        for pair, sample in zip(pairs, source.run_sequence(sequence, [k for k, _ in measured])):
            transitions.setdefault(pair, []).append(tuple(sample))
            new[pair] = [tuple(sample)]
        if on_transition is not None:
            on_transition(new)
    info = {'date': datetime.date.today().isoformat()}
    info.update(provenance or {})
    return Calibration(robot=robot, results=results, repetitions=repetitions, cycles=cycles,
                       source=source.name, provenance=info, transitions=transitions, form=form,
                       design=design)


class Progress:
    """Samples measured so far, saved after every gait and transition run (PATH.partial.yaml)
    so an interrupted calibration resumes where it stopped. A file of other settings is
    refused, not mixed in."""

    VERSION = 2   # steady and first samples per gait, and transitions

    def __init__(self, path, settings):
        self.path = f'{path}.partial.yaml'
        self.settings = dict(settings, progress_version=self.VERSION)
        self.samples = {}
        self.transitions = {}

    def load(self):
        try:
            with open(self.path, encoding='utf-8') as stream:
                data = yaml.safe_load(stream)
        except FileNotFoundError:
            return {}
        except (OSError, yaml.YAMLError) as exc:
            raise ValueError(f'{self.path}: cannot read the saved progress: {exc}') from None
        if not isinstance(data, dict) or data.get('settings') != self.settings \
                or not isinstance(data.get('samples'), dict):
            raise ValueError(f'{self.path} holds a calibration with other settings '
                             f'({data.get("settings") if isinstance(data, dict) else data!r}); '
                             'delete it or run with the same options')
        try:
            self.samples = {int(g): {part: [tuple(float(v) for v in s) for s in kept[part]]
                                     for part in ('steady', 'first')}
                            for g, kept in data['samples'].items()}
            self.transitions = {tuple(int(v) for v in key.split('->')):
                                [tuple(float(v) for v in s) for s in samples]
                                for key, samples in (data.get('transitions') or {}).items()}
        except (TypeError, ValueError, KeyError, AttributeError) as exc:
            raise ValueError(f'{self.path}: cannot read the saved progress ({exc!r}); delete '
                             'it or run with --restart') from None
        return dict(self.samples, transitions=self.transitions)

    def save(self, gait, result):
        self.samples[gait] = {'steady': [tuple(s) for s in result.samples],
                              'first': [tuple(s) for s in result.first]}
        self._write()

    def save_transitions(self, new):
        for pair, samples in new.items():
            self.transitions.setdefault(pair, []).extend(tuple(s) for s in samples)
        self._write()

    def _write(self):
        samples = {g: {part: [list(map(float, s)) for s in kept[part]] for part in kept}
                   for g, kept in self.samples.items()}
        transitions = {f'{a}->{b}': [list(map(float, s)) for s in v]
                       for (a, b), v in self.transitions.items()}
        tmp = f'{self.path}.tmp'
        with open(tmp, 'w', encoding='utf-8') as stream:
            yaml.safe_dump({'settings': self.settings, 'samples': samples,
                            'transitions': transitions}, stream)
        os.replace(tmp, self.path)

    def remove(self):
        for path in (self.path, f'{self.path}.tmp'):
            if os.path.exists(path):
                os.remove(path)


def lab_source(lab, robot='a', start=LAB_START):
    """(LabSource, provenance) of a lab robot: its deviation seed, model file, pulse."""
    params = lab.robot(robot).legs.params
    return LabSource(lab, robot, start), {'deviation_seed': params.deviations.seed,
                                          'model': params.config.source,
                                          'pulse_s': _lab().fast_pulse_s()}


def calibrate_lab(robot='a', repetitions=REPETITIONS, cycles=CYCLES, gaits=GAITS, lab=None,
                  start=LAB_START, progress=None, form='full', design='nodes'):
    """A calibration of a lab robot in-process (the fast path): the same procedure and
    measurement logic as through a stamp_bridge, with the lab's own poses at the boundaries."""
    lab = _lab().Lab() if lab is None else lab
    source, provenance = lab_source(lab, robot, start)
    return run_calibration(source, robot, gaits, repetitions, cycles, progress, provenance,
                           form=form, design=design)


def format_result(result):
    s = result.stats()
    first = result.first_stats()
    start = '' if first is None else (f'; from rest {first.distance:.2f} units, '
                                      f'{first.turn:+.2f} deg')
    return (f'gait {genes.gait_label(result.gait):>2}: {s.distance:7.3f} +- '
            f'{s.distance_sd:5.3f} units, '
            f'{s.turn:+8.3f} +- {s.turn_sd:5.3f} deg per cycle (lateral {s.lateral:+.2f}'
            f'{start}; {result.cycles} cycles)')


def format_transition(pair, sample):
    before, gait = pair
    d, t, lateral = sample
    return (f'transition {before:2d} -> {gait:2d}: {d:7.3f} units, {t:+8.3f} deg '
            f'(lateral {lateral:+.2f})')


def report(calibration, out=print):
    """Print the asymmetry and the warnings; returns the warnings."""
    rep = calibration.asymmetry()
    if rep is not None:
        out(f'asymmetry: gait 16 turns {rep["straight"]:+.2f} deg per cycle; left + right '
            f'relative turns average {rep["mean"]:+.2f} deg (0 = mirror images), '
            f'|left| / |right| = {rep["ratio"]:.2f}')
    warnings = calibration.warnings() + asymmetry_advice(rep)
    for w in warnings:
        out(f'WARNING: {w}')
    return warnings


def write_table(calibration, path, header_lines=()):
    text = table_text(calibration.table(), header_lines)
    with open(path, 'w', encoding='utf-8') as stream:
        stream.write(text)
    return text


def progress_settings(options, gaits, start, mode):
    return {'robot': options.robot, 'gaits': list(gaits), 'repetitions': options.repetitions,
            'cycles': options.cycles, 'mode': mode, 'start': [round(v, 6) for v in start],
            'form': options.form, 'transitions': options.transitions,
            'speeds': sorted({genes.gait_speed(g) for g in gaits})}


def header_lines(calibration, command=None):
    """Comment lines saying how a table was measured, and the command that measured it."""
    text = [f'Measured by `{TOOL}`: robot {calibration.robot}, {calibration.source}; '
            f'{calibration.repetitions} repetitions of {calibration.cycles} gait cycles from '
            'rest per gait, the first cycle of each dropped; distance and turn are the means '
            'of the steady cycles, distance_sd and turn_sd their spread.']
    if calibration.form == 'full':
        text.append('The first cycle of each repetition is the first cycle from rest; '
                    f'transitions by the {calibration.design} design: each measured cycle '
                    f'follows {LEAD_CYCLES} cycles of the previous gait.')
    if 'virtual lab' in calibration.source:
        seed = calibration.provenance.get('deviation_seed')
        seeded = '' if seed is None else f', deviation seed {seed}'
        text.append("This robot is the virtual lab's leg model (servobot_lab/leg_model.py, "
                    f'config/servobot_robot.yaml{seeded}), not hardware: see '
                    'doc/lab.md, "Leg model".')
    if calibration.source == LabSource.name:
        text.append('In-process the lab is deterministic (its noise is seeded): the command '
                    'below reproduces this file, and servobot_lab/test/'
                    'test_gait_table_servobot.py holds the shipped table to it within '
                    f'{REGENERATE_TOLERANCE} units and degrees (the values are rounded to '
                    f'{10 ** -DECIMALS:g}).')
    lines = []
    for paragraph in text:
        lines += textwrap.wrap(paragraph, 96, break_on_hyphens=False) + ['']
    if command:
        lines.append(f'Command: {command}')   # unwrapped: it is copied to a shell
    return lines


def _saved_and_shown(saved, new):
    saved.save_transitions(new)
    for pair, samples in new.items():
        for sample in samples:
            print(format_transition(pair, sample), flush=True)


CHECK_LIMIT = 3.0   # standard errors: a larger difference from the table is a drift


def drift(calibration, table, limit=CHECK_LIMIT):
    """Each measured gait's steady motion against `table` (a GaitTable): [(gait code,
    quantity, measured, table's, difference in standard errors, drifted)]. The standard error
    pools the new measurement's and the table's (its sd over its cycles; a table without a
    spread or a cycle count is taken as precise as the new measurement)."""
    rows = []
    for code in sorted(calibration.results):
        if code == genes.TURN_STAND_STILL:
            continue
        result = calibration.results[code]
        s = result.stats()
        level, turn = table.at_speed(genes.gait_speed(code)), genes.gait_turn(code)
        n = max(result.cycles, 1)
        n_table = level.cycles[turn] or n
        quantities = [('distance', s.distance, s.distance_sd, level.distance[turn],
                       level.distance_sd[turn]),
                      ('turn', s.turn, s.turn_sd, level.turn[turn], level.turn_sd[turn])]
        if level.has_lateral:
            quantities.append(('lateral', s.lateral, s.lateral_sd, level.lateral[turn],
                               level.lateral_sd[turn]))
        for name, value, sd, expected, expected_sd in quantities:
            expected_sd = expected_sd if expected_sd > 0 else sd
            se = max(math.sqrt(sd * sd / n + expected_sd * expected_sd / n_table), 1e-3)
            z = (value - float(expected)) / se
            rows.append((code, name, value, float(expected), z, abs(z) > limit))
    return rows


def format_drift(rows):
    return [f"gait {genes.gait_label(code):>2} {name:8s}: {value:+8.3f} against the table's "
            f'{expected:+8.3f} ({z:+.1f} standard errors){"  DRIFTED" if bad else ""}'
            for code, name, value, expected, z, bad in rows]


def measure(options, gaits, start, mode, source_factory, provenance=None, command=None):
    """The run of every mode: resume saved progress, measure, report, write. Returns the exit
    code (0; 2 if a measurement failed with a reason)."""
    output = options.output or f'gait_table_robot_{options.robot}.yaml'
    saved = Progress(output, progress_settings(options, gaits, start, mode))
    if options.restart:
        saved.remove()
    try:
        done = saved.load()
    except ValueError as exc:
        print(f'calibrate: {exc}', file=sys.stderr)
        return 2
    if done:
        gaits_done = sorted(g for g in done if g != 'transitions')
        print(f'calibrate: resuming from {saved.path}: gaits {gaits_done} and '
              f'{len(done.get("transitions", {}))} transitions already measured', flush=True)
    check = getattr(options, 'check', None)
    # a drift check compares the steady cycles only: no transition runs
    design = 'none' if options.form == 'paper' or check else options.transitions
    n, placements, minutes = robot_time(gaits, options.repetitions, options.cycles, design)
    speeds = sorted({genes.gait_speed(g) for g in gaits})
    at = '' if speeds == [0] else f', speed levels {",".join(map(str, speeds))}'
    print(f'calibrate: {n} gait cycles in {placements} runs from a placement: about '
          f'{minutes:.0f} min of robot time (form {options.form}, transitions {design}{at})',
          flush=True)
    try:
        source, info = source_factory()
        calibration = run_calibration(
            source, options.robot, gaits, options.repetitions, options.cycles,
            progress=lambda g, r: print(format_result(r), flush=True),
            provenance=dict(info, **(provenance or {})), done=done, on_gait=saved.save,
            form=options.form, design=design,
            on_transition=lambda new: _saved_and_shown(saved, new))
    except (ValueError, RuntimeError, OSError) as exc:
        print(f'calibrate: {exc}', file=sys.stderr)
        if saved.samples:
            print(f'calibrate: progress kept in {saved.path}; run the same command again to '
                  'resume', file=sys.stderr)
        return 2
    report(calibration)
    if check:
        saved.remove()
        return check_drift(calibration, check)
    if len(calibration.rows()) == genes.TURN_MAX:
        try:
            write_table(calibration, output, header_lines(calibration, command))
        except OSError as exc:
            print(f'calibrate: --output {output}: {exc.strerror or exc}; progress kept in '
                  f'{saved.path}: run the same command again to write it', file=sys.stderr)
            return 2
        print(f'calibrate: wrote {output} (servobot_sim loads it: gait_table:={output})')
    else:
        print('calibrate: not every gait 1..31 was measured: no table written')
    saved.remove()
    return 0


def check_drift(calibration, spec):
    """--check TABLE: print each measured gait against the table; 0 if none drifted, 1 if
    one did (re-calibrate before a long run)."""
    table = gait_tables.load_gait_table(spec)
    rows = drift(calibration, table)
    for line in format_drift(rows):
        print(line)
    drifted = [genes.gait_label(code) for code in sorted({c for c, *_, bad in rows if bad})]
    if drifted:
        print(f'calibrate: gaits {", ".join(drifted)} drifted from {spec} (more than '
              f'{CHECK_LIMIT:g} standard errors): calibrate the robot again before a long run')
        return 1
    print(f'calibrate: no drift from {spec}: every measured gait is within {CHECK_LIMIT:g} '
          'standard errors of it')
    return 0


if __name__ == '__main__':   # the command is calibrate_cli's (imports run one way: not from here)
    print('calibrate: the command is servobot_lab.calibrate_cli: run `calibrate ARGS`, or '
          '`python -m servobot_lab.calibrate_cli ARGS`', file=sys.stderr)
    sys.exit(2)

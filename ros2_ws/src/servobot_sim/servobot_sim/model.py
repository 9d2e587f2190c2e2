"""The paper's arena as a plain-Python model: two ServoBots push an 18 x 18 box in 250 x 250.

This is the scalar reference of the batch evaluator (batch.py). One step is one gait cycle of
each present robot, both at once. The float helpers in the "Geometry" section are plain
functions of numbers that numba can compile: the batch kernel runs these same functions, so the
two do the same float operations in the same order (only + - * / and comparisons: the gaits'
cos/sin are computed once, in GaitTable). README.md documents every modelling choice.
No numba and no rclpy here.
"""
import dataclasses
import math

import numpy as np
import yaml

from . import genes
from .resources import config_file

ROBOTS = ('a', 'b')
GAITS = genes.TURN_MAX            # gaits in a table; gait 0 (stand still) is implicit
STAGE_APPROACH = 1
STAGE_TEAM = 2
MAX_STEPS_LIMIT = 100000
INF = math.inf
AXIS_NONE = -1                # box_entry: the path does not enter the box


# --------------------------------------------------------------------------------------------
# Configuration

def _number(value, field):
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, float, np.number)):
        raise ValueError(f'{field} must be a finite number, got {value!r}')
    value = float(value)
    if not math.isfinite(value):
        raise ValueError(f'{field} must be a finite number, got {value!r}')
    return value


def _sequence(value, field, names):
    if isinstance(value, (str, bytes)) or not hasattr(value, '__len__'):
        raise ValueError(f'{field} must be a sequence ({", ".join(names)}), got {value!r}')
    if len(value) != len(names):
        raise ValueError(f'{field} must have {len(names)} values ({", ".join(names)}), '
                         f'got {len(value)}')
    return tuple(_number(v, f'{field}.{n}') for v, n in zip(value, names))


@dataclasses.dataclass(frozen=True)
class ArenaConfig:
    """The arena's geometry and the trial length (the paper's values by default).

    Start poses are (x, y, heading): units, and radians counter-clockwise from +x.
    Raises ValueError naming the field for a bad value (e.g. 'start_b.y must be a finite number,
    got nan').
    """

    arena_size: float = 250.0
    box_size: float = 18.0
    box_start: tuple = (125.0, 125.0)
    robot_diameter: float = 6.0
    start_a: tuple = (10.0, 5.0, 0.0)
    start_b: tuple = (5.0, 10.0, math.pi / 2)
    max_steps: int = 200

    def __post_init__(self):
        size = _number(self.arena_size, 'arena_size')
        if size <= 0.0:
            raise ValueError(f'arena_size = {size} must be > 0')
        box = _number(self.box_size, 'box_size')
        if not 0.0 < box < size:
            raise ValueError(f'box_size = {box} is out of range: > 0 and < arena_size ({size})')
        diameter = _number(self.robot_diameter, 'robot_diameter')
        if not 0.0 <= diameter <= size:
            raise ValueError(f'robot_diameter = {diameter} is out of range 0..{size}')
        box_start = _sequence(self.box_start, 'box_start', ('x', 'y'))
        for value, axis in zip(box_start, 'xy'):
            if not 0.0 <= value <= size:
                raise ValueError(f'box_start.{axis} = {value} is outside the arena 0..{size}')
        steps = self.max_steps
        if isinstance(steps, (bool, np.bool_)) or not isinstance(steps, (int, np.integer)):
            raise ValueError(f'max_steps must be an integer in 1..{MAX_STEPS_LIMIT}, '
                             f'got {steps!r}')
        if not 1 <= steps <= MAX_STEPS_LIMIT:
            raise ValueError(f'max_steps = {steps} is out of range 1..{MAX_STEPS_LIMIT}')
        half = box / 2.0
        for name in ('start_a', 'start_b'):
            pose = _sequence(getattr(self, name), name, ('x', 'y', 'heading'))
            for value, axis in zip(pose[:2], 'xy'):
                if not 0.0 <= value <= size:
                    raise ValueError(f'{name}.{axis} = {value} is outside the arena 0..{size}')
            if (abs(pose[0] - box_start[0]) < half and abs(pose[1] - box_start[1]) < half):
                raise ValueError(f'{name} = ({pose[0]}, {pose[1]}) lies inside the box at its '
                                 f'start; robots start outside it')
            object.__setattr__(self, name, pose)
        object.__setattr__(self, 'arena_size', size)
        object.__setattr__(self, 'box_size', box)
        object.__setattr__(self, 'robot_diameter', diameter)
        object.__setattr__(self, 'box_start', box_start)
        object.__setattr__(self, 'max_steps', int(steps))

    @classmethod
    def from_dict(cls, data, field='arena'):
        """An ArenaConfig from a mapping of its field names (e.g. a YAML section)."""
        if not isinstance(data, dict):
            raise ValueError(f'{field} must be a mapping of '
                             f'{", ".join(f.name for f in dataclasses.fields(cls))}')
        names = {f.name for f in dataclasses.fields(cls)}
        unknown = sorted(set(data) - names)
        if unknown:
            raise ValueError(f'{field}.{unknown[0]} is not a known key; allowed: '
                             f'{", ".join(sorted(names))}')
        return cls(**data)

    @property
    def half_box(self):
        return self.box_size / 2.0

    def start(self, robot):
        """Start pose (x, y, heading) of robot 'a' or 'b'."""
        return {'a': self.start_a, 'b': self.start_b}[_robot_name(robot)]


def heading_vector(angle):
    """Unit heading vector of `angle` radians; exact along the axes, so +y is (0.0, 1.0)."""
    c, s = math.cos(angle), math.sin(angle)
    if abs(c) < 1e-12:
        return 0.0, math.copysign(1.0, s)
    if abs(s) < 1e-12:
        return math.copysign(1.0, c), 0.0
    return c, s


def heading_angle(hx, hy):
    """Heading in (-pi, pi] of a heading vector (for display only; the model keeps vectors)."""
    angle = math.atan2(hy, hx)
    return math.pi if angle == -math.pi else angle


def _robot_name(robot):
    if robot in (0, 'a', 'A'):
        return 'a'
    if robot in (1, 'b', 'B'):
        return 'b'
    raise ValueError(f"robot must be 'a' or 'b', got {robot!r}")


# --------------------------------------------------------------------------------------------
# Gait table

class GaitTable:
    """Distance (units) and turn (degrees, + = left) of each gait per gait cycle.

    Arrays are indexed by gait 0..31; gait 0 is stand still (0, 0). `cos_half`/`sin_half` are
    the cosine and sine of half of each turn, computed once here so that stepping needs no libm.
    """

    def __init__(self, distance, turn, source=''):
        self.distance = np.asarray(distance, dtype=np.float64).copy()
        self.turn = np.asarray(turn, dtype=np.float64).copy()
        if self.distance.shape != (GAITS + 1,) or self.turn.shape != (GAITS + 1,):
            raise ValueError(f'gaits must hold {GAITS + 1} entries (stand still and gaits '
                             f'1..{GAITS})')
        if self.distance[0] != 0.0 or self.turn[0] != 0.0:
            raise ValueError('gait 0 is stand still: distance and turn must be 0')
        for gait in range(1, GAITS + 1):
            _check_row(self.distance[gait], self.turn[gait], f'gaits[{gait - 1}]')
        self.source = str(source)
        half = [math.radians(float(t)) / 2.0 for t in self.turn]
        self.cos_half = np.array([math.cos(h) for h in half], dtype=np.float64)
        self.sin_half = np.array([math.sin(h) for h in half], dtype=np.float64)
        for array in (self.distance, self.turn, self.cos_half, self.sin_half):
            array.flags.writeable = False
        # (distance, cos_half, sin_half) of each gait as Python floats, for the scalar model
        self.motion = tuple(zip(self.distance.tolist(), self.cos_half.tolist(),
                                self.sin_half.tolist()))

    @classmethod
    def from_rows(cls, rows, source='rows', field='gaits'):
        """A table from 31 rows for gaits 1..31: (distance, turn) pairs or mappings with keys
        distance, turn and optionally gait (which must then be the row's gait index)."""
        if isinstance(rows, (str, bytes, dict)) or not hasattr(rows, '__len__'):
            raise ValueError(f'{field} must be a list of {GAITS} gaits (indices 1..{GAITS}), '
                             f'got {type(rows).__name__}')
        if len(rows) != GAITS:
            raise ValueError(f'{field} must list exactly {GAITS} gaits (indices 1..{GAITS}), '
                             f'got {len(rows)}')
        distance, turn = [0.0], [0.0]
        for i, row in enumerate(rows):
            name = f'{field}[{i}]'
            if isinstance(row, dict):
                unknown = sorted(set(row) - {'gait', 'distance', 'turn'})
                if unknown:
                    raise ValueError(f'{name}.{unknown[0]} is not a known key; allowed: '
                                     f'gait, distance, turn')
                for key in ('distance', 'turn'):
                    if key not in row:
                        raise ValueError(f'{name}.{key} is missing')
                if 'gait' in row and (isinstance(row['gait'], bool) or row['gait'] != i + 1):
                    raise ValueError(f'{name}.gait = {row["gait"]!r}: rows must list gaits '
                                     f'1..{GAITS} in order, expected {i + 1}')
                d, t = row['distance'], row['turn']
            else:
                try:
                    d, t = row
                except (TypeError, ValueError):
                    raise ValueError(f'{name} must be a (distance, turn) pair or a mapping, '
                                     f'got {row!r}') from None
            d, t = _check_row(d, t, name)
            distance.append(d)
            turn.append(t)
        return cls(distance, turn, source)

    def rows(self):
        """[(distance, turn)] of gaits 1..31."""
        return [(float(d), float(t)) for d, t in zip(self.distance[1:], self.turn[1:])]

    def __eq__(self, other):
        return (isinstance(other, GaitTable) and np.array_equal(self.distance, other.distance)
                and np.array_equal(self.turn, other.turn))

    def __repr__(self):
        return f'GaitTable(source={self.source!r}, straight={self.distance[genes.TURN_STRAIGHT]})'


def _check_row(distance, turn, field):
    distance = _number(distance, f'{field}.distance')
    turn = _number(turn, f'{field}.turn')
    if distance < 0.0:
        raise ValueError(f'{field}.distance = {distance} is out of range: >= 0 units')
    if not -180.0 <= turn <= 180.0:
        raise ValueError(f'{field}.turn = {turn} is out of range -180..180 degrees')
    return distance, turn


def load_gait_table(path=None):
    """Load and validate a gait table YAML file; default: the package's config/gait_table.yaml.

    The file is a mapping with `gaits` (31 rows {gait, distance, turn}, gaits 1..31 in order)
    and optionally `description`; anything else is refused. Raises ValueError naming the field.
    """
    if path is None:
        path = config_file('servobot_sim', 'gait_table.yaml')
    with open(path, encoding='utf-8') as stream:
        try:
            data = yaml.safe_load(stream)
        except yaml.YAMLError as exc:
            raise ValueError(f'gait table {path}: not valid YAML: {exc}') from None
    try:
        if not isinstance(data, dict):
            raise ValueError('must be a mapping with keys gaits and optionally description')
        unknown = sorted(set(data) - {'gaits', 'description'})
        if unknown:
            raise ValueError(f'{unknown[0]} is not a known key; allowed: description, gaits')
        if 'gaits' not in data:
            raise ValueError(f'gaits is missing: list the {GAITS} gaits 1..{GAITS}')
        description = data.get('description', '')
        if not isinstance(description, str):
            raise ValueError(f'description must be a string, got {description!r}')
        return GaitTable.from_rows(data['gaits'], source=str(path))
    except ValueError as exc:
        raise ValueError(f'gait table {path}: {exc}') from None


# --------------------------------------------------------------------------------------------
# Geometry: plain float functions, compiled unchanged by numba in batch.py.

def move(distance, cos_half, sin_half, hx, hy):
    """One gait cycle from heading (hx, hy): turn half, walk `distance`, turn the other half.

    Returns the displacement (dx, dy) and the new heading vector.
    """
    ux = hx * cos_half - hy * sin_half
    uy = hx * sin_half + hy * cos_half
    return (distance * ux, distance * uy,
            ux * cos_half - uy * sin_half, ux * sin_half + uy * cos_half)


def robots_collide(xa, ya, xa1, ya1, xb, yb, xb1, yb1, min_d2):
    """True if the step from (xa, ya), (xb, yb) to (xa1, ya1), (xb1, yb1) leaves the two centres
    closer than the diameter (min_d2 = d^2).

    A pair that already overlaps (only if it started or was placed so) may still move apart:
    the step is refused only if it also brings the centres closer.
    """
    ex = xa1 - xb1
    ey = ya1 - yb1
    new2 = ex * ex + ey * ey
    if new2 >= min_d2:
        return False
    ox = xa - xb
    oy = ya - yb
    return new2 < ox * ox + oy * oy


def box_entry(x0, y0, dx, dy, lo_x, hi_x, lo_y, hi_y):
    """Where the straight path (x0, y0) -> (x0 + dx, y0 + dy) enters the box's interior.

    Returns (axis, sign, force): axis 0 (an x face) or 1 (a y face), AXIS_NONE if the path
    does not enter; sign +1/-1 is the push direction along that axis (the face's inward
    normal); force is how far the path's end lies past the face along the normal (the robot's
    would-be full force F). Starting on a face and moving inward enters; moving along a face or
    grazing a corner does not. At a corner entered exactly diagonally, the x face wins.
    """
    if dx == 0.0 and dy == 0.0:
        return AXIS_NONE, 0, 0.0
    x1 = x0 + dx
    y1 = y0 + dy
    if dx >= 0.0:
        x_min, x_max = x0, x1
    else:
        x_min, x_max = x1, x0
    if dy >= 0.0:
        y_min, y_max = y0, y1
    else:
        y_min, y_max = y1, y0
    if x_max <= lo_x or x_min >= hi_x or y_max <= lo_y or y_min >= hi_y:
        return AXIS_NONE, 0, 0.0
    if dx > 0.0:
        tx_in = (lo_x - x0) / dx
        tx_out = (hi_x - x0) / dx
    elif dx < 0.0:
        tx_in = (hi_x - x0) / dx
        tx_out = (lo_x - x0) / dx
    else:
        tx_in = -INF
        tx_out = INF
    if dy > 0.0:
        ty_in = (lo_y - y0) / dy
        ty_out = (hi_y - y0) / dy
    elif dy < 0.0:
        ty_in = (hi_y - y0) / dy
        ty_out = (lo_y - y0) / dy
    else:
        ty_in = -INF
        ty_out = INF
    t_in = tx_in if tx_in >= ty_in else ty_in
    t_out = tx_out if tx_out <= ty_out else ty_out
    if t_in >= t_out or t_out <= 0.0 or t_in >= 1.0:
        return AXIS_NONE, 0, 0.0
    if tx_in >= ty_in:
        if dx > 0.0:
            return 0, 1, x1 - lo_x
        return 0, -1, hi_x - x1
    if dy > 0.0:
        return 1, 1, y1 - lo_y
    return 1, -1, hi_y - y1


def push_box(axis_a, sign_a, force_a, scale_a, axis_b, sign_b, force_b, scale_b):
    """The box's move (mx, my) from this step's pushes; scale = 2^-E of a lone pusher.

    Both pushing: a joint push at full force; on the same face the larger push moves the box,
    on different faces the pushes add. One pushing alone: its force times 2^-E.
    """
    mx = 0.0
    my = 0.0
    if axis_a != AXIS_NONE and axis_b != AXIS_NONE:
        if axis_a == axis_b and sign_a == sign_b:
            m = sign_a * (force_a if force_a >= force_b else force_b)
            if axis_a == 0:
                mx = m
            else:
                my = m
            return mx, my
        if axis_a == 0:
            mx = sign_a * force_a
        else:
            my = sign_a * force_a
        if axis_b == 0:
            mx = mx + sign_b * force_b
        else:
            my = my + sign_b * force_b
        return mx, my
    if axis_a != AXIS_NONE:
        m = sign_a * (force_a * scale_a)
        if axis_a == 0:
            mx = m
        else:
            my = m
    elif axis_b != AXIS_NONE:
        m = sign_b * (force_b * scale_b)
        if axis_b == 0:
            mx = m
        else:
            my = m
    return mx, my


def place_pusher(x, y, axis, sign, lo_x, hi_x, lo_y, hi_y):
    """Final position of a robot that pushed, from its walked end (x, y) and the moved box.

    It keeps its slid (tangential) coordinate and stops on the pushed face, or short of it if
    the box moved away faster than it walked (a joint push on one face): a robot is never
    carried further than it walked.
    """
    if axis == 0:
        if sign > 0:
            return (lo_x if x > lo_x else x), y
        return (hi_x if x < hi_x else x), y
    if sign > 0:
        return x, (lo_y if y > lo_y else y)
    return x, (hi_y if y < hi_y else y)


def put_back(x, y, lo_x, hi_x, lo_y, hi_y):
    """A robot left strictly inside the moved box goes to its nearest face: (x, y, moved).

    Ties go to the first of left, right, bottom, top.
    """
    if not (lo_x < x and x < hi_x and lo_y < y and y < hi_y):
        return x, y, False
    best = x - lo_x
    face = 0
    if hi_x - x < best:
        best = hi_x - x
        face = 1
    if y - lo_y < best:
        best = y - lo_y
        face = 2
    if hi_y - y < best:
        face = 3
    if face == 0:
        return lo_x, y, True
    if face == 1:
        return hi_x, y, True
    if face == 2:
        return x, lo_y, True
    return x, hi_y, True


def resolve_contact(xa, ya, dxa, dya, scale_a, present_a, xb, yb, dxb, dyb, scale_b, present_b,
                    box_x, box_y, h, min_d2):
    """One step of both robots against the box and each other, from their start positions,
    displacements and 2^-E.

    The step is first resolved as if the robots could not touch each other: box entries (the
    box as it was at the start), the push, pushers placed on the moved faces, robots left
    inside the box put back. The robot-robot rule then judges the final positions (a pusher's
    walked end lies inside the box): if refused, both translations are cancelled, so nobody
    enters the box and it stays. An absent robot neither moves nor blocks.
    Returns (box_x, box_y, xa, ya, pushed_a, moved_a, xb, yb, pushed_b, moved_b); moved: put
    back by the box.
    """
    lo_x = box_x - h
    hi_x = box_x + h
    lo_y = box_y - h
    hi_y = box_y + h
    axis_a, sign_a, force_a = AXIS_NONE, 0, 0.0
    axis_b, sign_b, force_b = AXIS_NONE, 0, 0.0
    if present_a:
        axis_a, sign_a, force_a = box_entry(xa, ya, dxa, dya, lo_x, hi_x, lo_y, hi_y)
    if present_b:
        axis_b, sign_b, force_b = box_entry(xb, yb, dxb, dyb, lo_x, hi_x, lo_y, hi_y)
    xa1 = xa + dxa
    ya1 = ya + dya
    xb1 = xb + dxb
    yb1 = yb + dyb
    box_x1 = box_x
    box_y1 = box_y
    moved_a = False
    moved_b = False
    # Only a push moves the box, so only then can it land on a robot.
    if axis_a != AXIS_NONE or axis_b != AXIS_NONE:
        mx, my = push_box(axis_a, sign_a, force_a, scale_a, axis_b, sign_b, force_b, scale_b)
        box_x1 = box_x + mx
        box_y1 = box_y + my
        lo_x = box_x1 - h
        hi_x = box_x1 + h
        lo_y = box_y1 - h
        hi_y = box_y1 + h
        if present_a:
            if axis_a != AXIS_NONE:
                xa1, ya1 = place_pusher(xa1, ya1, axis_a, sign_a, lo_x, hi_x, lo_y, hi_y)
            xa1, ya1, moved_a = put_back(xa1, ya1, lo_x, hi_x, lo_y, hi_y)
        if present_b:
            if axis_b != AXIS_NONE:
                xb1, yb1 = place_pusher(xb1, yb1, axis_b, sign_b, lo_x, hi_x, lo_y, hi_y)
            xb1, yb1, moved_b = put_back(xb1, yb1, lo_x, hi_x, lo_y, hi_y)
    if present_a and present_b and robots_collide(xa, ya, xa1, ya1, xb, yb, xb1, yb1, min_d2):
        return box_x, box_y, xa, ya, False, False, xb, yb, False, False
    return (box_x1, box_y1, xa1, ya1, axis_a != AXIS_NONE, moved_a,
            xb1, yb1, axis_b != AXIS_NONE, moved_b)


def outside(x, y, size):
    """True if (x, y) has left the arena [0, size]^2."""
    return x < 0.0 or x > size or y < 0.0 or y > size


def trial_fitness(box_x, box_y, stage, scorer, size, start_x, start_y):
    """Fitness of the box's final centre, held to the arena in each axis.

    Stage 1 (scorer 0 = robot A alone): the box's y if it moved in +y, else 0; robot B
    (scorer 1) likewise with x. Stage 2: (x - x0)(y - y0) if the box moved toward the target
    corner in both axes, else 0.
    """
    cx = 0.0 if box_x < 0.0 else (size if box_x > size else box_x)
    cy = 0.0 if box_y < 0.0 else (size if box_y > size else box_y)
    if stage == STAGE_APPROACH:
        if scorer == 0:
            return cy if cy > start_y else 0.0
        return cx if cx > start_x else 0.0
    if cx > start_x and cy > start_y:
        return (cx - start_x) * (cy - start_y)
    return 0.0


# Functions numba compiles for the kernel; batch.py keys its compiled cache on their source.
KERNEL_HELPERS = (move, robots_collide, box_entry, push_box, place_pusher, put_back,
                  resolve_contact, outside, trial_fitness)


# --------------------------------------------------------------------------------------------
# The reference model

class Robot:
    """One robot's state in a trial. Heading is kept as a unit vector (hx, hy)."""

    def __init__(self, name, present, pose, controller=None):
        self.name = name
        self.present = bool(present)
        self.controller = controller
        self.reset(pose)

    def reset(self, pose):
        self.x, self.y = float(pose[0]), float(pose[1])
        self.hx, self.hy = heading_vector(pose[2])
        self.endurance = 0       # E: unaided pushes since the last joint push
        self.gait = genes.TURN_STAND_STILL  # gait of the last step
        self.box_contact = False  # touched the box in the last step (pushed, or moved by it)
        self.pushing = False     # pushed the box in the last step
        self.pushes = 0          # steps in which it pushed, this trial
        if self.controller is not None:
            self.controller.reset()

    @property
    def heading(self):
        return heading_angle(self.hx, self.hy)

    @property
    def cycle(self):
        return self.controller.cycle if self.controller is not None else genes.APPROACH

    def snapshot(self):
        c = self.controller
        return RobotSnapshot(
            name=self.name, present=self.present, x=self.x, y=self.y, heading=self.heading,
            endurance=self.endurance, cycle=self.cycle, gene=c.gene if c else 0,
            repetition=c.repetition if c else 0, gait=self.gait,
            box_contact=self.box_contact, pushing=self.pushing)


@dataclasses.dataclass(frozen=True)
class RobotSnapshot:
    """A robot after a step. gene/repetition: where its controller's program stands (the gene
    the next gait cycle comes from, and how many cycles of it already ran); gait: last gait."""

    name: str
    present: bool
    x: float
    y: float
    heading: float
    endurance: int
    cycle: int
    gene: int
    repetition: int
    gait: int
    box_contact: bool
    pushing: bool


@dataclasses.dataclass(frozen=True)
class ArenaSnapshot:
    """The arena after `step` steps (0 = the start)."""

    step: int
    stage: int
    finished: bool
    fitness: float
    box_x: float
    box_y: float
    robots: dict

    @property
    def a(self):
        return self.robots['a']

    @property
    def b(self):
        return self.robots['b']


class ArenaModel:
    """The arena with robots 'a' and 'b' and the box; `step()` advances one gait cycle.

    A robot with genes runs a genes.CycleController; a present robot without genes walks the
    gait it is given in `step(gaits={'a': turn})` (stand still if none). Stage 1 runs one robot
    alone (the other is absent: it does not exist in the trial); by default the one with genes.
    Stage 2 runs both.
    """

    def __init__(self, config=None, table=None, genes_a=None, genes_b=None, stage=STAGE_TEAM,
                 present=None):
        self.config = ArenaConfig() if config is None else config
        if not isinstance(self.config, ArenaConfig):
            raise ValueError(f'config must be an ArenaConfig, got {type(config).__name__}')
        self.table = load_gait_table() if table is None else table
        if not isinstance(self.table, GaitTable):
            raise ValueError(f'table must be a GaitTable, got {type(table).__name__}')
        if stage not in (STAGE_APPROACH, STAGE_TEAM):
            raise ValueError(f'stage = {stage!r} is out of range: 1 (robot alone) or 2 (team)')
        self.stage = int(stage)
        given = {'a': genes_a, 'b': genes_b}
        if present is None:
            if self.stage == STAGE_TEAM:
                present = ROBOTS
            else:
                present = tuple(r for r in ROBOTS if given[r] is not None)
        present = tuple(_robot_name(r) for r in present)
        need = 2 if self.stage == STAGE_TEAM else 1
        if len(set(present)) != need:
            raise ValueError(
                'present: stage 2 runs both robots' if need == 2 else
                'present: stage 1 runs exactly one robot alone (give genes for one robot, or '
                'name it with present=)')
        self.robots = {}
        for name in ROBOTS:
            controller = None
            if given[name] is not None:
                if name not in present:
                    raise ValueError(f'genes_{name}: robot {name} is absent in this trial')
                checked = genes.validate_genes(given[name], f'genes_{name}')
                controller = genes.CycleController(checked)
            self.robots[name] = Robot(name, name in present, self.config.start(name),
                                      controller)
        self.reset()

    @property
    def a(self):
        return self.robots['a']

    @property
    def b(self):
        return self.robots['b']

    def reset(self):
        """Back to the start poses; controllers restart at their approach cycle."""
        for name, robot in self.robots.items():
            robot.reset(self.config.start(name))
        self.box_x, self.box_y = self.config.box_start
        self.steps = 0
        self.joint_pushes = 0  # steps in which both robots pushed
        self.finished = False

    def place_robot(self, robot, x, y, heading):
        """Put a robot at (x, y) facing `heading` radians (not strictly inside the box)."""
        name = _robot_name(robot)
        x, y, heading = _sequence((x, y, heading), f'robot {name} pose', ('x', 'y', 'heading'))
        h = self.config.half_box
        if abs(x - self.box_x) < h and abs(y - self.box_y) < h:
            raise ValueError(f'robot {name} pose ({x}, {y}) lies inside the box')
        r = self.robots[name]
        r.x, r.y = x, y
        r.hx, r.hy = heading_vector(heading)

    def place_box(self, x, y):
        """Put the box's centre at (x, y) (no robot may end up strictly inside it)."""
        x, y = _sequence((x, y), 'box', ('x', 'y'))
        h = self.config.half_box
        for r in self.robots.values():
            if r.present and abs(r.x - x) < h and abs(r.y - y) < h:
                raise ValueError(f'box at ({x}, {y}) would cover robot {r.name}')
        self.box_x, self.box_y = x, y

    def step(self, gaits=None):
        """Advance one gait cycle of every present robot and return the new ArenaSnapshot.

        gaits: {robot: gait index 0..31} for present robots without genes (GaitCommand mode).
        """
        self.advance(gaits)
        return self.snapshot()

    def advance(self, gaits=None):
        """step() without building the snapshot (for loops that only need the end)."""
        if self.finished:
            raise RuntimeError('the trial has finished; reset() to run another')
        commands = self._commands(gaits)
        cfg, table = self.config, self.table
        active = [r for r in self.robots.values() if r.present]
        moves = {name: (0.0, 0.0) for name in ROBOTS}
        for r in active:
            g = r.controller.next_gait() if r.controller is not None else commands.get(r.name, 0)
            r.gait = g
            distance, cos_half, sin_half = table.motion[g]
            dx, dy, r.hx, r.hy = move(distance, cos_half, sin_half, r.hx, r.hy)
            moves[r.name] = (dx, dy)
        a, b = self.a, self.b
        (self.box_x, self.box_y, xa, ya, pushed_a, moved_a, xb, yb, pushed_b,
         moved_b) = resolve_contact(
            a.x, a.y, *moves['a'], math.ldexp(1.0, -a.endurance), a.present,
            b.x, b.y, *moves['b'], math.ldexp(1.0, -b.endurance), b.present,
            self.box_x, self.box_y, cfg.half_box, cfg.robot_diameter * cfg.robot_diameter)
        joint = pushed_a and pushed_b
        if joint:
            self.joint_pushes += 1
        for r, x, y, pushing, moved in ((a, xa, ya, pushed_a, moved_a),
                                        (b, xb, yb, pushed_b, moved_b)):
            if not r.present:
                continue
            r.x, r.y = x, y
            r.pushing = pushing
            r.box_contact = pushing or moved
            if pushing:
                r.pushes += 1
            if joint:
                r.endurance = 0
            elif pushing:
                r.endurance += 1
            if r.box_contact and r.controller is not None:
                r.controller.touch_box()
        self.steps += 1
        size = cfg.arena_size
        left = outside(self.box_x, self.box_y, size) or any(
            outside(r.x, r.y, size) for r in active)
        self.finished = left or self.steps >= cfg.max_steps

    def _commands(self, gaits):
        if not gaits:
            return {}
        commands = {}
        for robot, gait in dict(gaits).items():
            name = _robot_name(robot)
            r = self.robots[name]
            if not r.present:
                raise ValueError(f'gaits[{name}]: robot {name} is absent in this trial')
            if r.controller is not None:
                raise ValueError(f'gaits[{name}]: robot {name} runs its genes; gait commands '
                                 f'drive only a robot without genes')
            commands[name] = genes.check_turn(gait, f'gaits[{name}]')
        return commands

    def fitness(self):
        """Fitness of the box's position now (final once finished)."""
        cfg = self.config
        scorer = 0 if self.a.present else 1
        return trial_fitness(self.box_x, self.box_y, self.stage, scorer, cfg.arena_size,
                             cfg.box_start[0], cfg.box_start[1])

    def snapshot(self):
        return ArenaSnapshot(step=self.steps, stage=self.stage, finished=self.finished,
                             fitness=self.fitness(), box_x=self.box_x, box_y=self.box_y,
                             robots={n: r.snapshot() for n, r in self.robots.items()})


# --------------------------------------------------------------------------------------------
# Whole trials

@dataclasses.dataclass(frozen=True)
class RobotPath:
    """One robot over a trial; row 0 is the start, row i the state after step i."""

    present: bool
    x: np.ndarray
    y: np.ndarray
    heading: np.ndarray
    gait: np.ndarray
    cycle: np.ndarray
    endurance: np.ndarray
    box_contact: np.ndarray
    pushing: np.ndarray


@dataclasses.dataclass(frozen=True)
class Trajectory:
    """Per-step record of a trial (steps + 1 rows), for plots and animations."""

    box_x: np.ndarray
    box_y: np.ndarray
    robots: dict
    snapshots: tuple

    @classmethod
    def from_snapshots(cls, snapshots):
        snapshots = tuple(snapshots)
        robots = {}
        for name in ROBOTS:
            rs = [s.robots[name] for s in snapshots]
            robots[name] = RobotPath(
                present=rs[0].present,
                x=np.array([r.x for r in rs]), y=np.array([r.y for r in rs]),
                heading=np.array([r.heading for r in rs]),
                gait=np.array([r.gait for r in rs], dtype=np.uint8),
                cycle=np.array([r.cycle for r in rs], dtype=np.uint8),
                endurance=np.array([r.endurance for r in rs], dtype=np.int64),
                box_contact=np.array([r.box_contact for r in rs], dtype=bool),
                pushing=np.array([r.pushing for r in rs], dtype=bool))
        return cls(box_x=np.array([s.box_x for s in snapshots]),
                   box_y=np.array([s.box_y for s in snapshots]), robots=robots,
                   snapshots=snapshots)

    @property
    def steps(self):
        return len(self.snapshots) - 1


@dataclasses.dataclass(frozen=True)
class TrialResult:
    fitness: float
    steps: int
    stage: int
    final: ArenaSnapshot
    trajectory: Trajectory = None


def run_trial(genes_a, genes_b, stage=STAGE_TEAM, config=None, table=None, record=False):
    """Run one trial to its end with the scalar reference model.

    Stage 2 needs both chromosomes; stage 1 exactly one (that robot runs alone).
    """
    if stage == STAGE_TEAM and (genes_a is None or genes_b is None):
        raise ValueError('stage 2 needs both genes_a and genes_b')
    model = ArenaModel(config, table, genes_a, genes_b, stage)
    snapshots = [model.snapshot()] if record else None
    while not model.finished:
        model.advance()
        if record:
            snapshots.append(model.snapshot())
    final = model.snapshot()
    return TrialResult(fitness=final.fitness, steps=model.steps, stage=model.stage,
                       final=final,
                       trajectory=Trajectory.from_snapshots(snapshots) if record else None)

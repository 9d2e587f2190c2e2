"""The paper's arena as a plain-Python model: two ServoBots push an 18 x 18 box in 250 x 250.

This is the scalar reference of the batch evaluator (batch.py). One step is one gait cycle of
each present robot, both at once, resolved by the kernel's own helpers (kernel_helpers.py), so
the reference and the kernel do the same float operations in the same order. The arena and
its model options are arena_config.py's; the gait tables gait_tables.py's; execution noise
execution_noise.py's. doc/model.md documents every modelling choice. No numba, no rclpy.
"""
import dataclasses
import math

import numpy as np

from . import genes
from .arena_config import (
    BUMPER_REACH,
    OPTIONS,
    ROBOTS,
    STAGE_APPROACH,
    STAGE_TEAM,
    ArenaConfig,
    arena_options_from_dict,
    check_sequence,
    robot_name,
)
from .execution_noise import NOISE_BITS, NOISE_MASK, check_noise_key
from .gait_tables import GaitTable, check_tables_run, motion_arrays, robot_tables
from .kernel_helpers import (
    bumper_closed,
    first_cycle,
    move,
    noise_draw,
    noise_stream,
    outside,
    resolve_step,
    trial_fitness,
)
from .poses import heading_angle, heading_vector


def model_from_record(resolved, source='resolved'):
    """(ArenaConfig, (table_a, table_b)) of a run's model record (the `resolved` section of an
    evolve run's config.yaml: arena options, both gait tables with content and sha256);
    ValueError naming the field. An option the record lacks (written before the option
    existed) is off."""
    try:
        if not isinstance(resolved, dict) or not {'arena', 'gait_tables'} <= set(resolved):
            raise ValueError('must be a mapping with arena and gait_tables')
        arena = resolved['arena']
        if not isinstance(arena, dict):
            raise ValueError('arena must be a mapping of model options')
        options = {name: option.off for name, option in OPTIONS.items()}
        options.update(arena_options_from_dict({'preset': 'classic', **arena}, 'arena'))
        tables = []
        for robot in ROBOTS:
            entry = resolved['gait_tables'].get(robot) if isinstance(
                resolved['gait_tables'], dict) else None
            if not isinstance(entry, dict) or 'table' not in entry:
                raise ValueError(f'gait_tables.{robot} must hold the table')
            table = GaitTable.from_dict(entry['table'], source=entry.get('source', ''))
            if entry.get('sha256') and entry['sha256'] != table.sha256:
                raise ValueError(f'gait_tables.{robot}: its content does not match its sha256 '
                                 '(edited after the run started?)')
            tables.append(table)
        return ArenaConfig(**options), tuple(tables)
    except ValueError as exc:
        raise ValueError(f'{source}: {exc}') from None



# --------------------------------------------------------------------------------------------
# The reference model

class Robot:
    """One robot's state in a trial. Heading is kept as a unit vector (hx, hy)."""

    def __init__(self, name, present, pose, controller=None):
        self.name = name
        self.index = ROBOTS.index(name)   # 0 = a, 1 = b: its noise draws and motion tables
        self.present = bool(present)
        self.controller = controller
        self.reset(pose)

    def reset(self, pose):
        self.x, self.y = float(pose[0]), float(pose[1])
        self.hx, self.hy = heading_vector(pose[2])
        self.endurance = 0       # E: unaided pushes since the last joint push
        self.gait = genes.TURN_STAND_STILL  # gait of the last step (0: at rest)
        self.box_contact = False  # touched the box in the last step (pushed, slid, moved)
        self.bumper = False      # its bumper closed after the last step (regain layouts)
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
            box_contact=self.box_contact, pushing=self.pushing, bumper=self.bumper)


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
    bumper: bool = False   # regain layouts: its bumper closed (the contact its controller sensed)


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
    gait it is given in `step(gaits={'a': gait})`, a gait code (genes.gait_code; stand still if
    none). Stage 1 runs one robot
    alone (the other is absent: it does not exist in the trial); by default the one with genes.
    Stage 2 runs both.

    table: one GaitTable (or name) for both robots, or one per robot (a pair, or {'a', 'b'});
    None: the default table. noise_key: (seed, stream, generation, trial), the key of this
    trial's execution noise (used when config.execution_noise > 0 and a table has a spread).
    """

    def __init__(self, config=None, table=None, genes_a=None, genes_b=None, stage=STAGE_TEAM,
                 present=None, noise_key=None):
        self.config = ArenaConfig() if config is None else config
        if not isinstance(self.config, ArenaConfig):
            raise ValueError(f'config must be an ArenaConfig, got {type(config).__name__}')
        self.tables = robot_tables(table)
        self.table = self.tables[0]
        motion = motion_arrays(self.tables, self.config.execution_noise)
        self.noisy = motion.noise_mask > 0
        self._motion = [(motion.distance[r].tolist(), motion.cos_half[r].tolist(),
                         motion.sin_half[r].tolist(), motion.lateral[r].tolist())
                        for r in range(len(ROBOTS))]
        self._first = [(motion.first_distance[r].tolist(), motion.first_lateral[r].tolist(),
                        motion.first_cos[r].tolist(), motion.first_sin[r].tolist())
                       for r in range(len(ROBOTS))] if motion.transitions else None
        self._rules = self.config.contact_rules
        self.noise_key = check_noise_key((0, 0, 0, 0) if noise_key is None else noise_key)
        if stage not in (STAGE_APPROACH, STAGE_TEAM):
            raise ValueError(f'stage = {stage!r} is out of range: 1 (robot alone) or 2 (team)')
        self.stage = int(stage)
        given = {'a': genes_a, 'b': genes_b}
        if present is None:
            if self.stage == STAGE_TEAM:
                present = ROBOTS
            else:
                present = tuple(r for r in ROBOTS if given[r] is not None)
        present = tuple(robot_name(r) for r in present)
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
                check_tables_run(self.tables, controller.layout, f'genes_{name}')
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
        """Back to the start poses; controllers restart at their approach cycle (and the noise
        draws at the trial's first)."""
        self._keys = noise_stream(*self.noise_key)
        for name, robot in self.robots.items():
            robot.reset(self.config.start(name))
        self.box_x, self.box_y = self.config.box_start
        self.steps = 0
        self.joint_pushes = 0  # steps in which both robots pushed
        self.finished = False

    def place_robot(self, robot, x, y, heading):
        """Put a robot at (x, y) facing `heading` radians (not strictly inside the box)."""
        name = robot_name(robot)
        x, y, heading = check_sequence((x, y, heading), f'robot {name} pose',
                                       ('x', 'y', 'heading'))
        h = self.config.half_box
        if abs(x - self.box_x) < h and abs(y - self.box_y) < h:
            raise ValueError(f'robot {name} pose ({x}, {y}) lies inside the box')
        r = self.robots[name]
        r.x, r.y = x, y
        r.hx, r.hy = heading_vector(heading)

    def place_box(self, x, y):
        """Put the box's centre at (x, y) (no robot may end up strictly inside it)."""
        x, y = check_sequence((x, y), 'box', ('x', 'y'))
        h = self.config.half_box
        for r in self.robots.values():
            if r.present and abs(r.x - x) < h and abs(r.y - y) < h:
                raise ValueError(f'box at ({x}, {y}) would cover robot {r.name}')
        self.box_x, self.box_y = x, y

    def step(self, gaits=None):
        """Advance one gait cycle of every present robot and return the new ArenaSnapshot.

        gaits: {robot: gait code} for present robots without genes (GaitCommand mode).
        """
        self.advance(gaits)
        return self.snapshot()

    def advance(self, gaits=None):
        """step() without building the snapshot (for loops that only need the end)."""
        if self.finished:
            raise RuntimeError('the trial has finished; reset() to run another')
        commands = self._commands(gaits)
        cfg = self.config
        active = [r for r in self.robots.values() if r.present]
        moves = {r.name: (0.0, 0.0, r.hx, r.hy) for r in self.robots.values()}
        for r in active:
            g = r.controller.next_gait() if r.controller is not None else commands.get(r.name, 0)
            level_d = level_t = level_l = 0
            if self.noisy:
                bits = noise_draw(self._keys[0], self._keys[1], 2 * self.steps + r.index)
                level_d, level_t = bits & NOISE_MASK, (bits >> NOISE_BITS) & NOISE_MASK
                level_l = (bits >> (2 * NOISE_BITS)) & NOISE_MASK
            distance, cos_half, sin_half, lateral = self._motion[r.index]
            d, lat, c, s = (distance[g][level_d], lateral[g][level_l], cos_half[g][level_t],
                            sin_half[g][level_t])
            if self._first is not None and g != r.gait:
                fd, fl, fc, fs = self._first[r.index]
                p = r.gait
                d, lat, c, s = first_cycle(d, lat, c, s, fd[p][g], fl[p][g], fc[p][g], fs[p][g])
            r.gait = g
            moves[r.name] = move(d, lat, c, s, r.hx, r.hy)
        a, b = self.a, self.b
        (self.box_x, self.box_y, xa, ya, hxa, hya, pushed_a, touched_a,
         xb, yb, hxb, hyb, pushed_b, touched_b) = resolve_step(
            a.x, a.y, *moves['a'], math.ldexp(1.0, -a.endurance), a.present,
            b.x, b.y, *moves['b'], math.ldexp(1.0, -b.endurance), b.present,
            self.box_x, self.box_y, cfg.half_box, cfg.robot_diameter * cfg.robot_diameter,
            self._rules)
        joint = pushed_a and pushed_b
        if joint:
            self.joint_pushes += 1
        reach = cfg.half_box + BUMPER_REACH
        for r, x, y, hx, hy, pushing, touched in (
                (a, xa, ya, hxa, hya, pushed_a, touched_a),
                (b, xb, yb, hxb, hyb, pushed_b, touched_b)):
            if not r.present:
                continue
            r.x, r.y, r.hx, r.hy = x, y, hx, hy
            r.pushing = pushing
            r.box_contact = pushing or touched
            if pushing:
                r.pushes += 1
            if joint:
                r.endurance = 0
            elif pushing:
                r.endurance += 1
            if r.controller is None:
                continue
            contact = r.box_contact
            if r.controller.layout.regain:   # the robot's sense: its bumper
                r.bumper = contact or bumper_closed(r.x, r.y, self.box_x, self.box_y, reach)
                contact = r.bumper
            if contact:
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
            name = robot_name(robot)
            r = self.robots[name]
            if not r.present:
                raise ValueError(f'gaits[{name}]: robot {name} is absent in this trial')
            if r.controller is not None:
                raise ValueError(f'gaits[{name}]: robot {name} runs its genes; gait commands '
                                 f'drive only a robot without genes')
            gait = genes.check_gait(gait, f'gaits[{name}]')
            if gait >= self.tables[r.index].codes:
                raise ValueError(f'gaits[{name}] = {gait} (turn {genes.gait_turn(gait)} at '
                                 f'speed {genes.gait_speed(gait)}): the gait table of robot '
                                 f'{name} has no speed axis')
            commands[name] = gait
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


def run_trial(genes_a, genes_b, stage=STAGE_TEAM, config=None, table=None, record=False,
              noise_key=None):
    """Run one trial to its end with the scalar reference model.

    Stage 2 needs both chromosomes; stage 1 exactly one (that robot runs alone). table and
    noise_key as ArenaModel's.
    """
    if stage == STAGE_TEAM and (genes_a is None or genes_b is None):
        raise ValueError('stage 2 needs both genes_a and genes_b')
    model = ArenaModel(config, table, genes_a, genes_b, stage, noise_key=noise_key)
    snapshots = [model.snapshot()] if record else None
    while not model.finished:
        model.advance()
        if record:
            snapshots.append(model.snapshot())
    final = model.snapshot()
    return TrialResult(fitness=final.fitness, steps=model.steps, stage=model.stage,
                       final=final,
                       trajectory=Trajectory.from_snapshots(snapshots) if record else None)

"""The virtual lab: the paper's colony space with its box and one or two leg-model ServoBots.

doc/lab.md, "Virtual lab", gives the rules this module implements on the lab's world
(config/lab_arena.yaml, lab_config.LabConfig): contact once per pulse (`resolve_contact`),
per-cycle endurance (on the serial path its cycles follow the bridge's run, `set_schedule`),
the bumper, the arena's edge, and the pairing of two Stamps' holds into one lockstep pulse
(PAIR_WINDOW). No rclpy here: lab_node.py is the ROS layer, and tracker.py what an overhead
camera sees of the lab.

Three ways to drive it:
- `stamp_pulse(name, pins, t)`: robot `name`'s (emulated) Stamp starts a servo pulse at time t,
  ending the hold of its previous activation, which is paired with the partner's. The lab node
  calls it from each emulator's on_pulse.
- `pulse(name, servos, duration, frame=True)`: one robot's pulse alone; the other stands.
- `run_gaits` / `run_team`: whole gait sequences or team trials in-process, both robots pulsing
  in lockstep with the Stamp's pulse period (`fast_pulse_s`), faster than real time.
"""
import dataclasses
import math
import threading

import numpy as np

from servobot_bridge import commands, frames, protocol
from servobot_sim import arena_config, genes, kernel_helpers, team_trial
from servobot_sim.team_trial import END_LEFT_ARENA, END_MAX_STEPS

from . import leg_model
from .lab_config import LabConfig, check_finite

ROBOTS = ('a', 'b')
PAIR_WINDOW = 0.5  # pulse periods: two robots' holds that end this close are one lockstep pulse
HOLD_MAX_S = 0.1   # s: a Stamp loop lasts <= ~45 ms (a missed window); a longer hold between two
# pulses of a robot is its host stalling, not time its servos saw


def fast_pulse_s(baud=protocol.DEFAULT_BAUD, stop_bits=protocol.DEFAULT_STOP_BITS):
    """Seconds of one Stamp loop at this line setting (protocol.pulse_period: 25 ms, or what a
    mode really keeps): the in-process lab's pulse."""
    return float(protocol.pulse_period(baud, stop_bits))


def resolve_contact(xa, ya, dxa, dya, scale_a, present_a, xb, yb, dxb, dyb, scale_b, present_b,
                    box_x, box_y, h, min_d2, rules):
    """The kernel's resolve_step for the lab, which moves robots by displacements and keeps
    headings itself (once per pulse): every rule but the contact turn, which needs the
    heading. rules: ArenaConfig.contact_rules of the lab's own arena (LabConfig).
    Returns (box_x, box_y, xa, ya, pushed_a, moved_a, xb, yb, pushed_b, moved_b); moved: in
    contact without pushing (put back by the box, or slid along a face).
    """
    rules = (rules[0], 1.0, 0.0, rules[3], rules[4], rules[5])
    r = kernel_helpers.resolve_step(xa, ya, dxa, dya, 1.0, 0.0, scale_a, present_a,
                                    xb, yb, dxb, dyb, 1.0, 0.0, scale_b, present_b, box_x,
                                    box_y, h, min_d2, rules)
    return r[0], r[1], r[2], r[3], r[6], r[7], r[8], r[9], r[12], r[13]


@dataclasses.dataclass
class LabRobot:
    """One robot in the lab: its legs and body, and its trial bookkeeping."""

    name: str
    legs: leg_model.LegModel
    servos: int                  # the activation it holds
    endurance: int = 0           # E: gait cycles pushed alone since the last joint push
    frames_in_cycle: int = 0     # executed frames of the running gait cycle, 0..28
    cycles: int = 0              # gait cycles completed since the last reset or placement
    pushed_in_cycle: bool = False
    joint_in_cycle: bool = False
    pushing: bool = False        # pushed in its last pulse
    contact: bool = False        # touched the box in its last pulse (pushed or put back)
    bumper: bool = False         # the switch: closed while it touches the box
    t: float = 0.0               # time of its last pulse (the caller's clock)
    pushes: int = 0              # pulses in which it pushed, since the last reset
    held: int = None             # stamp_pulse: the activation its Stamp holds since `held_t`
    held_t: float = None         # ...walked up to this time (the caller's clock)
    held_frame: bool = False     # ...and it is an executed frame, counted when its hold ends
    pending: object = None       # a _Hold that ended and waits for the partner's to pair with
    schedule: tuple = None       # (start, period): its bridge's run, gait cycle k from
    #                              start + k * 29 * period (the caller's clock); None: count frames
    window: int = None           # the scheduled gait cycle its endurance window is in
    pushed_in_hold: bool = False

    @property
    def pose(self):
        return self.legs.pose


@dataclasses.dataclass(frozen=True)
class _Hold:
    """An activation a robot held until its Stamp's pulse at `t`, not yet walked."""
    servos: int
    duration: float
    frame: bool     # counts as an executed frame of its gait cycle (no schedule)
    t: float
    window: int     # the scheduled gait cycle of the frame that follows it (None: none)


@dataclasses.dataclass(frozen=True)
class PulseOutcome:
    robot: str
    pushed: bool
    contact: bool
    bumper: bool
    cycle_done: bool
    ended: str
    blocked: bool = False   # its move would have run into the other robot, and was refused


class Lab:
    """The arena's state; every public method is thread-safe (one lock)."""

    def __init__(self, config=None, robots=ROBOTS, model_config=None, gait_table=None,
                 deviations=True, seeds=None, noise_seeds=None):
        """seeds: {'a': int, 'b': int}, deviation seeds that replace config/servobot_robot.yaml's
        (a lab of other robots); noise_seeds: seeds of each robot's foot-slip draws (default:
        its deviation seed). ValueError names the field."""
        self.config = LabConfig() if config is None else config
        if not isinstance(self.config, LabConfig):
            raise ValueError(f'config must be a LabConfig, got {type(config).__name__}')
        self.model_config = (leg_model.load_model_config() if model_config is None
                             else model_config)
        if seeds:
            self.model_config = dataclasses.replace(
                self.model_config, seeds={**self.model_config.seeds, **_seeds(seeds, 'seeds')})
        noise = _seeds(noise_seeds, 'noise_seeds') if noise_seeds else {}
        self.gait_table = frames.load_gait_table() if gait_table is None else gait_table
        names = tuple(robots)
        if not names or len(set(names)) != len(names) or any(n not in ROBOTS for n in names):
            raise ValueError(f"robots must name 'a', 'b' or both, got {robots!r}")
        self.lock = threading.RLock()
        self.pulse_period = fast_pulse_s()   # the Stamps' loop: stamp_pulse pairs holds by it
        rest = self.gait_table.stand_still
        self.robots = {}
        for name in ROBOTS:
            if name in names:
                params = leg_model.robot_params(self.model_config, name, deviations=deviations,
                                                noise_seed=noise.get(name))
                self.robots[name] = LabRobot(name, leg_model.LegModel(params, rest=rest), rest)
        self.ended = ''
        self.joint_pushes = 0
        # stamp_pulse: holds resolved with the partner's, alone, the worst gap between paired
        # pulses (s), and the longest hold walked
        self.hold_stats = {'paired': 0, 'alone': 0, 'worst_pair_gap': 0.0, 'longest': 0.0}
        self.reset()

    # --- state
    @property
    def half_box(self):
        return self.config.arena.half_box

    def reset(self):
        """Robots at their start poses with their legs at rest, the box at its start."""
        with self.lock:
            cfg = self.config.arena
            for name, robot in self.robots.items():
                robot.legs.rest()
                robot.legs.set_pose(*cfg.start(name))
                robot.servos = self.gait_table.stand_still
                self._clear(robot)
                robot.pushes = 0
                robot.pending = None   # a hold in flight ends at the start pose, legs at rest
            self.box_x, self.box_y = cfg.box_start
            self.ended = ''
            self.joint_pushes = 0
            self._update_bumpers()

    @staticmethod
    def _clear(robot):
        robot.endurance = robot.frames_in_cycle = robot.cycles = 0
        robot.pushed_in_cycle = robot.joint_in_cycle = robot.pushed_in_hold = False
        robot.pushing = robot.contact = False

    def poses(self):
        """{'a': (x, y, heading), 'b': ..., 'box': (x, y, 0.0)} in arena units and radians."""
        with self.lock:
            out = {name: r.pose for name, r in self.robots.items()}
            out['box'] = (self.box_x, self.box_y, 0.0)
            return out

    def bumper(self, name):
        """The robot's contact switch: True while it touches the box."""
        with self.lock:
            robot = self.robots.get(name)
            return bool(robot is not None and robot.bumper)

    def robot(self, name):
        if name not in self.robots:
            raise ValueError(f"robot {name!r} is not in this lab (robots: "
                             f"{', '.join(self.robots)})")
        return self.robots[name]

    # --- placement
    def check_placement(self, robot_a=None, robot_b=None, box=None):
        """The poses the placement would leave (units, radians); ValueError names the field."""
        cfg = self.config.arena
        size = cfg.arena_size
        poses = {name: r.pose for name, r in self.robots.items()}
        box_xy = (self.box_x, self.box_y)
        for name, pose in (('a', robot_a), ('b', robot_b)):
            if pose is None:
                continue
            field = f'robot_{name}'
            if name not in self.robots:
                raise ValueError(f'{field}: robot {name} is not in this lab (robots: '
                                 f'{", ".join(self.robots)})')
            x, y, heading = (check_finite(v, f'{field}.{k}')
                             for v, k in zip(_triple(pose, field), ('x', 'y', 'heading')))
            for value, axis in ((x, 'x'), (y, 'y')):
                if not 0.0 <= value <= size:
                    raise ValueError(f'{field}.{axis} = {value:g} units is outside the arena '
                                     f'0..{size:g}')
            poses[name] = (x, y, heading)
        if box is not None:
            bx, by, bh = (check_finite(v, f'box.{k}')
                          for v, k in zip(_triple(box, 'box'), ('x', 'y', 'heading')))
            if bh != 0.0:
                raise ValueError(f'box.heading = {bh:g} must be 0: the box does not turn')
            h = self.half_box
            for value, axis in ((bx, 'x'), (by, 'y')):
                if not h <= value <= size - h:
                    raise ValueError(f'box.{axis} = {value:g} units is out of range '
                                     f'{h:g}..{size - h:g} (the whole box inside the arena)')
            box_xy = (bx, by)
        h = self.half_box
        for name in self.robots:
            x, y, _ = poses[name]
            if abs(x - box_xy[0]) < h and abs(y - box_xy[1]) < h:
                field = f'robot_{name}' if (robot_a, robot_b)[ROBOTS.index(name)] is not None \
                    else 'box'
                raise ValueError(f'{field}: robot {name} at ({x:g}, {y:g}) would be inside the '
                                 f'box at ({box_xy[0]:g}, {box_xy[1]:g}); robots stand outside it')
        if len(self.robots) == 2:
            (xa, ya, _), (xb, yb, _) = poses['a'], poses['b']
            d = cfg.robot_diameter
            if (xa - xb) ** 2 + (ya - yb) ** 2 < d * d and (robot_a or robot_b) is not None:
                field = 'robot_b' if robot_b is not None else 'robot_a'
                raise ValueError(f'{field}: robots a and b would overlap (centres '
                                 f'{math.hypot(xa - xb, ya - yb):.2f} units apart, less than '
                                 f'the robot diameter {d:g})')
        return poses, box_xy

    def place(self, robot_a=None, robot_b=None, box=None, rest_legs=False):
        """Move the given robots (x, y, heading) and/or the box (x, y[, 0]); all or nothing.

        A placed robot starts a new trial of its own: its endurance and cycle count restart. The
        trial's end (a centre that left the arena) is cleared when everything is back inside.
        """
        with self.lock:
            poses, (bx, by) = self.check_placement(robot_a, robot_b, box)
            for name, pose in (('a', robot_a), ('b', robot_b)):
                if pose is None:
                    continue
                robot = self.robots[name]
                if rest_legs:
                    robot.legs.rest()
                    robot.servos = self.gait_table.stand_still
                robot.legs.set_pose(*poses[name])
                self._clear(robot)
            self.box_x, self.box_y = bx, by
            size = self.config.arena.arena_size
            if not any(kernel_helpers.outside(x, y, size) for x, y, _ in self.poses().values()):
                self.ended = ''
            self._update_bumpers()

    # --- pulses
    def pulse(self, name, servos, duration, frame=True, t=None):
        """One pulse of robot `name` (its Stamp holds `servos` for `duration` s); the other robot
        stands. frame: a new frame was executed on this pulse (counts toward its gait cycle)."""
        with self.lock:
            robot = self.robot(name)
            frames.check_servos(servos)
            moves = {name: self._walk(robot, servos, duration)}
            outcome = self._resolve(moves, t, frame_of={name: frame})
            return outcome[name]

    def stamp_pulse(self, name, pins, t, frame=True, hold_max=HOLD_MAX_S, frame_t=None):
        """Robot `name`'s Stamp starts a servo pulse with `pins` at `t` (s, one clock for all
        robots), so the activation it held since its last pulse ends: that hold (at most
        `hold_max` s) is walked and resolved together with the partner's hold that ends within
        PAIR_WINDOW pulse periods of it, as one pulse_both, so two Stamps a few ms apart push,
        meet and are scored as the lockstep run does. A hold whose partner pulse has not come
        yet waits for it (at most until the robot's next pulse, or a pulse of the partner's too
        far off); a robot whose partner's Stamp is silent walks alone. Then `name` holds `pins`.
        frame: `pins` is a newly executed frame; frame_t: when it reached the Stamp (default
        t), which places it on the robot's schedule (set_schedule); without a schedule a frame
        counts toward the robot's gait cycle when its hold ends, 29 to a cycle.
        Returns {robot: PulseOutcome} of the robots whose holds were resolved now."""
        with self.lock:
            robot = self.robot(name)
            frames.check_servos(pins)
            t = check_finite(t, 't')
            out = {}
            if robot.pending is not None:   # its last hold found no partner: it walks alone
                out.update(self._resolve_holds([robot]))
            window = None
            if frame and robot.schedule is not None:
                window = _window(robot.schedule, t if frame_t is None else frame_t)
            if robot.held is not None:
                duration = min(max(t - robot.held_t, 0.0), hold_max)
                robot.pending = _Hold(robot.held, duration, robot.held_frame
                                      and robot.schedule is None, t, window)
            elif window is not None and window != robot.window:
                self._close_window(robot)
                robot.window = window
            robot.held, robot.held_t, robot.held_frame = pins, t, bool(frame)
            if robot.pending is None:
                return out
            pair = PAIR_WINDOW * self.pulse_period
            partners = [o for o in self.robots.values() if o is not robot]
            stale = [o for o in partners if o.pending is not None and t - o.pending.t > pair]
            if stale:
                out.update(self._resolve_holds(stale))
            paired = [o for o in partners if o.pending is not None]
            expected = [o for o in partners if o.pending is None and o.held is not None
                        and t - o.held_t < hold_max]
            if paired:
                out.update(self._resolve_holds([robot] + paired))
            elif not expected:
                out.update(self._resolve_holds([robot]))
            return out

    def _resolve_holds(self, robots):
        """Walk the pending holds of `robots` and resolve them in one contact resolution."""
        moves, frame_of = {}, {}
        for robot in robots:
            hold = robot.pending
            moves[robot.name] = self._walk(robot, hold.servos, hold.duration)
            frame_of[robot.name] = hold.frame
        t = max(robot.pending.t for robot in robots)
        stats = self.hold_stats
        stats['paired' if len(robots) > 1 else 'alone'] += len(robots)
        stats['worst_pair_gap'] = max(stats['worst_pair_gap'],
                                      t - min(robot.pending.t for robot in robots))
        stats['longest'] = max([stats['longest']] + [r.pending.duration for r in robots])
        out = self._resolve(moves, t, frame_of)
        for robot in robots:
            window = robot.pending.window
            robot.pending = None
            if window is not None and window != robot.window:   # its next gait cycle began
                self._close_window(robot)
                robot.window = window
        return out

    def set_schedule(self, name, start, period):
        """Robot `name`'s endurance windows follow its bridge's run: a frame that reaches its
        Stamp at time u (the caller's clock, s) is in the run's pulse slot round((u - start) /
        period) and gait cycle slot // 29, as the bridge schedules gait cycle k from
        start + k * 29 * period, so windows are the run's gait cycles, not counts of frames
        since a placement (a robot that stands before its start time executes frames too).
        Learned a frame or two late, the window in progress keeps its pushes. start None:
        count 29 executed frames to a cycle again."""
        with self.lock:
            robot = self.robot(name)
            if start is None:
                robot.schedule = robot.window = None
                robot.frames_in_cycle = 0
                return
            start, period = check_finite(start, 'start'), check_finite(period, 'period')
            if not 0.001 <= period <= 1.0:
                raise ValueError(f'period = {period:g} s is out of range 0.001..1')
            if robot.schedule == (start, period):
                return
            robot.schedule = (start, period)
            # the frame it holds, and the window it is in, by the new schedule
            u = robot.held_t if robot.held_t is not None else start
            robot.window = _window(robot.schedule, u)
            robot.frames_in_cycle = 0

    def _close_window(self, robot):
        """The end of a gait cycle: E grows by one if it pushed alone in it."""
        if robot.pushed_in_cycle and not robot.joint_in_cycle:
            robot.endurance += 1
        robot.cycles += 1
        robot.frames_in_cycle = 0
        robot.pushed_in_cycle = robot.joint_in_cycle = False

    def pulse_both(self, servos, duration, t=None):
        """One pulse of every robot at once: servos = {'a': activation, 'b': activation} (a
        robot not named holds its activation). Returns {name: PulseOutcome}."""
        with self.lock:
            moves = {}
            for name, robot in self.robots.items():
                s = servos.get(name, robot.servos)
                moves[name] = self._walk(robot, s, duration)
            return self._resolve(moves, t, frame_of={n: n in servos for n in self.robots})

    def _walk(self, robot, servos, duration):
        x, y, heading = robot.pose
        robot.servos = servos
        robot.legs.pulse(servos, duration)
        nx, ny, _ = robot.pose
        if self.ended:   # the trial is over: nothing moves until it is reset or placed
            robot.legs.set_pose(x, y, heading)
            return x, y, 0.0, 0.0
        return x, y, nx - x, ny - y

    def _resolve(self, moves, t, frame_of, ends=None):
        """One contact resolution of the robots in `moves`; ends: the robots whose pulse ends
        here (default: all that moved; the others walked part of a hold)."""
        cfg = self.config.arena
        a, b = self.robots.get('a'), self.robots.get('b')
        xa, ya, dxa, dya = moves.get('a') or _standing(a)
        xb, yb, dxb, dyb = moves.get('b') or _standing(b)
        scale_a = math.ldexp(1.0, -a.endurance) if a else 1.0
        scale_b = math.ldexp(1.0, -b.endurance) if b else 1.0
        (box_x, box_y, xa1, ya1, pushed_a, moved_a, xb1, yb1, pushed_b,
         moved_b) = resolve_contact(
            xa, ya, dxa, dya, scale_a, a is not None, xb, yb, dxb, dyb, scale_b, b is not None,
            self.box_x, self.box_y, cfg.half_box, cfg.robot_diameter * cfg.robot_diameter,
            cfg.contact_rules)
        # the rule refuses a step that would bring the robots closer than a diameter: both
        # stay where they were with no contact; any other step with a move changes a pose or
        # reports a contact with the box
        blocked = (a is not None and b is not None and (dxa, dya, dxb, dyb) != (0, 0, 0, 0)
                   and (xa1, ya1, xb1, yb1) == (xa, ya, xb, yb)
                   and not (pushed_a or moved_a or pushed_b or moved_b))
        self.box_x, self.box_y = box_x, box_y
        joint = pushed_a and pushed_b
        if joint:
            self.joint_pushes += 1
        out = {}
        for robot, x1, y1, pushed, moved in ((a, xa1, ya1, pushed_a, moved_a),
                                             (b, xb1, yb1, pushed_b, moved_b)):
            if robot is None or robot.name not in moves:
                continue
            heading = robot.pose[2]
            robot.legs.set_pose(x1, y1, heading)
            robot.pushing = pushed
            robot.contact = pushed or moved
            if t is not None:
                robot.t = t
            if pushed:
                robot.pushed_in_hold = robot.pushed_in_cycle = True
            if ends is None or robot.name in ends:
                robot.pushes += robot.pushed_in_hold
                robot.pushed_in_hold = False
        if joint:
            for robot in (a, b):
                robot.endurance = 0
                robot.joint_in_cycle = True
        size = cfg.arena_size
        if not self.ended and (kernel_helpers.outside(self.box_x, self.box_y, size) or any(
                kernel_helpers.outside(*r.pose[:2], size) for r in self.robots.values())):
            self.ended = END_LEFT_ARENA
        self._update_bumpers()
        for robot in self.robots.values():
            if robot.name not in moves:
                continue
            done = False
            if frame_of.get(robot.name):
                robot.frames_in_cycle += 1
                if robot.frames_in_cycle >= frames.PULSES_PER_CYCLE:
                    done = True
                    self._close_window(robot)
            out[robot.name] = PulseOutcome(robot.name, robot.pushing, robot.contact,
                                           robot.bumper, done, self.ended, blocked)
        return out

    def _update_bumpers(self):
        reach = self.half_box + self.config.bumper_reach
        for robot in self.robots.values():
            x, y, _ = robot.pose
            near = max(abs(x - self.box_x), abs(y - self.box_y)) <= reach
            robot.bumper = robot.contact or near

    def adopt(self, solo):
        """After a stage-1 trial: take the box and the trial's end from its solo arena."""
        with self.lock:
            self.box_x, self.box_y = solo.box_x, solo.box_y
            self.ended = solo.ended
            self._update_bumpers()

    def snapshot(self):
        with self.lock:
            return {
                'box': (self.box_x, self.box_y),
                'ended': self.ended,
                'joint_pushes': self.joint_pushes,
                'holds': dict(self.hold_stats),
                'robots': {n: dict(pose=r.pose, endurance=r.endurance, cycles=r.cycles,
                                   frames_in_cycle=r.frames_in_cycle, bumper=r.bumper,
                                   pushes=r.pushes, servos=r.servos)
                           for n, r in self.robots.items()},
            }


def _window(schedule, u):
    """The gait cycle (from 0; -1 and below: before the run) of a frame at time u."""
    start, period = schedule
    return round((u - start) / period) // frames.PULSES_PER_CYCLE


def _seeds(seeds, field):
    """{'a'|'b': seed} checked: robot names and seeds 0..2^63-1."""
    if not isinstance(seeds, dict) or any(name not in ROBOTS for name in seeds):
        raise ValueError(f"{field} must map robot 'a' and/or 'b' to a seed, got {seeds!r}")
    return {name: leg_model.check_seed(seed, f'{field}.{name}') for name, seed in seeds.items()}


def _standing(robot):
    """(x, y, dx, dy) of a robot that does not move this pulse (an absent one: the origin)."""
    if robot is None:
        return 0.0, 0.0, 0.0, 0.0
    x, y, _ = robot.pose
    return x, y, 0.0, 0.0


def _triple(pose, field):
    if isinstance(pose, (str, bytes)) or not hasattr(pose, '__len__') or len(pose) not in (2, 3):
        raise ValueError(f'{field} must be (x, y[, heading]), got {pose!r}')
    return tuple(pose) if len(pose) == 3 else (pose[0], pose[1], 0.0)


# --------------------------------------------------------------------------------------------
# In-process runs (faster than real time, no serial link)

@dataclasses.dataclass(frozen=True)
class GaitRun:
    """A robot's gait sequence: row 0 is the start, row k the state after gait cycle k."""

    robot: str
    gaits: tuple          # gait of each cycle
    path: np.ndarray      # (cycles + 1, 3): x, y, heading (units, radians)
    box: np.ndarray       # (cycles + 1, 2)
    contact: tuple        # touched the box during cycle k
    end_reason: str       # '' or END_LEFT_ARENA
    pulse_s: float
    robot_contact: tuple = ()   # ran into the other robot during cycle k

    @property
    def cycles(self):
        return len(self.gaits)


def check_gait_sequence(gaits, field='gaits', max_genes=64):
    """[(gait, repetitions)] with gait a code (genes.gait_code: the turn 0..31 at speed 0) and
    repetitions 1..31, from such pairs or from Gene messages (turn, repetitions, speed);
    ValueError names the gene."""
    if isinstance(gaits, (str, bytes)) or not hasattr(gaits, '__len__'):
        raise ValueError(f'{field} must be a list of (gait, repetitions) pairs')
    if not 1 <= len(gaits) <= max_genes:
        raise ValueError(f'{field} must hold 1..{max_genes} genes, got {len(gaits)}')
    out = []
    for i, gene in enumerate(gaits):
        if hasattr(gene, 'turn'):
            turn = genes.check_turn(gene.turn, f'{field}[{i}].turn')
            gait = genes.gait_code(turn, genes.check_speed(getattr(gene, 'speed', 0),
                                                           f'{field}[{i}].speed'))
            repetitions = gene.repetitions
        else:
            try:
                gait, repetitions = gene
            except (TypeError, ValueError):
                raise ValueError(f'{field}[{i}] must be a (gait, repetitions) pair, '
                                 f'got {gene!r}') from None
            gait = genes.check_gait(gait, f'{field}[{i}].gait')
        repetitions = genes.check_repetitions(repetitions, f'{field}[{i}].repetitions')
        if repetitions == 0:
            raise ValueError(f'{field}[{i}].repetitions = 0 is out of range 1..31')
        out.append((gait, repetitions))
    return out


def run_gaits(lab, robot, gaits, rest_legs=False, pulse_s=None):
    """Run `gaits` [(gait, repetitions)] on one lab robot in-process, the other standing; the
    lab's state moves on with it. Stops early if something leaves the arena."""
    gaits = check_gait_sequence(gaits)
    pulse_s = fast_pulse_s() if pulse_s is None else check_finite(pulse_s, 'pulse_s')
    with lab.lock:
        r = lab.robot(robot)
        if rest_legs:
            r.legs.rest()
            r.servos = lab.gait_table.stand_still
        path, box, run, contact, robot_contact = [r.pose], [(lab.box_x, lab.box_y)], [], [], []
        for turn, repetitions in gaits:
            for _ in range(repetitions):
                if lab.ended:
                    break
                touched = blocked = False   # the box; the other robot
                for servos in lab.gait_table.cycle(turn):
                    outcome = lab.pulse_both({robot: servos}, pulse_s)[robot]
                    touched |= outcome.contact or outcome.bumper
                    blocked |= outcome.blocked
                    if outcome.ended:
                        break
                run.append(turn)
                contact.append(touched)
                robot_contact.append(blocked)
                path.append(r.pose)
                box.append((lab.box_x, lab.box_y))
        return GaitRun(robot=robot, gaits=tuple(run), path=np.array(path), box=np.array(box),
                       contact=tuple(contact), end_reason=lab.ended, pulse_s=pulse_s,
                       robot_contact=tuple(robot_contact))


def run_team(lab, genes_a=None, genes_b=None, max_steps=None, from_start_poses=True,
             pulse_s=None, on_cycle=None, should_stop=None, bumper_debounce=2):
    """One trial of a team (or of one robot alone) in the lab, in-process.

    Each robot runs its chromosome as the paper's CGA controller (servobot_sim.genes): one gait
    cycle of 29 frames per step, both robots in lockstep, pulse by pulse. The bumper is read
    as the bridge reads it: sampled at each Stamp status (before each pulse), closed after
    `bumper_debounce` closed samples in a row (the bridge's parameter, default 2), and once
    closed the robot switches to its push cycle at its next gait cycle.
    Stage 2 (both chromosomes) scores the team, stage 1 (one) the robot alone with the other
    taken out of the arena for the trial. from_start_poses: place the paper's start poses first
    (legs at rest, box at its start); else start from the lab as it stands (ValueError, and
    nothing run, if a robot or the box stands outside the arena or at its edge:
    team_trial.check_start).
    on_cycle(step, lab, contact): called after every gait cycle (contact: {name: its
    debounced bumper closed during the cycle}); should_stop(): polled at every cycle,
    True ends the trial early ('cancelled'). Fitness: the kernel's trial_fitness. Returns a
    servobot_sim.team_trial.TeamTrial (rows without times: the caller's clock stamps them).
    """
    given = {'a': genes_a, 'b': genes_b}
    names = [n for n in ROBOTS if given[n] is not None]
    if not names:
        raise ValueError('run_team needs genes_a, genes_b or both')
    controllers = {}
    for name in names:
        if name not in lab.robots:
            raise ValueError(f'genes_{name}: robot {name} is not in this lab')
        chromosome = genes.validate_genes(given[name], f'genes_{name}')
        layout = genes.layout_of(chromosome)
        if chromosome.shape != layout.shape:
            raise ValueError(f'genes_{name} must be one chromosome of shape '
                             f'{layout.shape}, got {chromosome.shape}')
        controllers[name] = genes.CycleController(chromosome)
    cfg = lab.config.arena
    steps_max = cfg.max_steps if max_steps is None else max_steps
    if isinstance(steps_max, bool) or not isinstance(steps_max, (int, np.integer)) \
            or not 1 <= steps_max <= arena_config.MAX_STEPS_LIMIT:
        raise ValueError(f'max_steps must be an integer in 1..{arena_config.MAX_STEPS_LIMIT}, '
                         f'got {steps_max!r}')
    pulse_s = fast_pulse_s() if pulse_s is None else check_finite(pulse_s, 'pulse_s')
    stage = arena_config.STAGE_TEAM if len(names) == 2 else arena_config.STAGE_APPROACH
    with lab.lock:
        solo = lab if stage == arena_config.STAGE_TEAM or len(lab.robots) == 1 else _solo_lab(lab,
                                                                                       names[0])
        if from_start_poses:
            solo.reset()
        else:   # one rule with the other servers: never a trial that cannot take a step
            team_trial.check_start({**{n: solo.robots[n].pose for n in names},
                                    'box': (solo.box_x, solo.box_y)}, cfg)
        record = {n: [solo.robots[n].pose] for n in names}
        record['box'] = [(solo.box_x, solo.box_y)]
        gaits = {n: [] for n in names}
        contact = {n: [] for n in names}
        endurance = {n: [] for n in names}
        cycle = {n: [] for n in names}
        end = END_MAX_STEPS
        steps = 0
        # the bridges' debouncers: the robots stood before the trial, sampled as they stand
        bumpers = {n: commands.Debounce(bumper_debounce) for n in names}
        for n in names:
            for _ in range(bumpers[n].n):
                bumpers[n].sample(solo.robots[n].bumper)
        while steps < steps_max:
            if should_stop is not None and should_stop():
                end = 'cancelled'
                break
            touched = {n: False for n in names}
            for p in range(frames.PULSES_PER_CYCLE):
                for n in names:   # the status before the pulse (its frame comes after it)
                    bumpers[n].sample(solo.robots[n].bumper)
                    if bumpers[n].closed:
                        touched[n] = True
                        controllers[n].touch_box()
                if p == 0:
                    ran = {n: controllers[n].next_gait() for n in names}   # gait codes
                    cycles = {n: solo.gait_table.cycle(ran[n]) for n in names}
                solo.pulse_both({n: cycles[n][p] for n in names}, pulse_s)
                if solo.ended:
                    break
            steps += 1
            for n in names:
                record[n].append(solo.robots[n].pose)
                gaits[n].append(ran[n])
                contact[n].append(touched[n])
                endurance[n].append(solo.robots[n].endurance)
                cycle[n].append(controllers[n].cycle)
            record['box'].append((solo.box_x, solo.box_y))
            if on_cycle is not None:
                on_cycle(steps, solo, dict(touched))
            if solo.ended:
                end = solo.ended
                break
        scorer = 0 if names[0] == 'a' else 1
        fitness = kernel_helpers.trial_fitness(solo.box_x, solo.box_y, stage, scorer,
                                               cfg.arena_size, cfg.box_start[0],
                                               cfg.box_start[1])
        if solo is not lab:
            lab.adopt(solo)
        rows = [{k: tuple(float(x) for x in v[i]) for k, v in record.items()}
                for i in range(steps + 1)]
        return team_trial.TeamTrial(end_reason=end, fitness=float(fitness), steps=steps,
                                    worst_offset_pulses=0,   # lockstep, pulse by pulse
                                    rows=rows, gaits=gaits, contact=contact,
                                    endurance=endurance, cycle=cycle,
                                    joint_pushes=solo.joint_pushes, stage=stage,
                                    pulse_s=pulse_s)


def _solo_lab(lab, name):
    """A lab holding only robot `name` (sharing its legs): the stage-1 arena, partner absent."""
    solo = Lab.__new__(Lab)
    solo.config, solo.model_config, solo.gait_table = lab.config, lab.model_config, lab.gait_table
    solo.lock = lab.lock
    solo.pulse_period = lab.pulse_period
    solo.robots = {name: lab.robots[name]}
    solo.box_x, solo.box_y = lab.box_x, lab.box_y
    solo.ended = lab.ended
    solo.joint_pushes = 0
    return solo

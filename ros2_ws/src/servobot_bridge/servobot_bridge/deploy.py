"""deploy: one team trial on two ServoBots behind stamp_bridges, measured by a tracker (pure).

The rules of the `deploy` node (deploy_trial.py runs them in order, deploy_node.py is its thin
rclpy layer). Times are passed in (ROS time, seconds), poses in arena units and radians, so
tests drive them without waiting.

- Settings: the node's parameters, each checked against its range (PARAMETERS); load_model:
  the arena and gait table its predictions run on.
- TrackerView: the tracker's poses of robot a, robot b and the box. Liveness is judged by message
  age: the time since the newest message whose stamp moved on was received. A latched or
  re-sent last pose (same stamp, or older) never counts as fresh.
- placement_offsets / placement_prompt: how far each entity stands from the paper's start poses,
  and what to tell the person placing them.
- TrialMonitor: one trial from its shared start time. It pairs the gait cycles the two bridges
  report (GaitCycle, by step) for the worst start offset between the robots, keeps each robot's
  bumper for its per-cycle contact, samples the tracker at every gait-cycle boundary (the rows
  of the result and the feedback), and decides when the trial ends: a robot or the box outside
  the arena (left_arena), a bridge that reported no gait cycle `link_timeout` after one was due
  (link_lost), a tracker entity older than `tracker_timeout` (tracker_silent); max_steps once
  the last gait cycle's time is over.
"""
import collections
import dataclasses
import math

from servobot_sim import arena_config, gait_tables, kernel_helpers, team_trial
from servobot_sim.poses import wrap_angle
from servobot_sim.units import to_metres, to_units

from .frames import PULSES_PER_CYCLE

ROBOTS = ('a', 'b')
ENTITIES = team_trial.ENTITIES            # 'a', 'b', 'box'
NAMES = {'a': 'robot_a', 'b': 'robot_b', 'box': 'box'}
PLACEMENTS = ('wait', 'lab')
PLACEMENT_HOLD = 0.5      # s the start poses must hold before a trial starts (a hand leaving)
PROMPT_EVERY = 10.0       # s between two placement prompts in the log
HISTORY = 1000            # tracker samples kept per entity (25 s at 40 Hz)

# name: (default, low, high, unit, description); every float parameter of the node
PARAMETERS = {
    'tracker_timeout': (0.5, 0.05, 10.0, 's', 'A tracker pose older than this (by message age) '
                        'ends a trial: tracker_silent'),
    'link_timeout': (1.5, 0.2, 30.0, 's', 'A bridge that reports no gait cycle this long after '
                     'it was due ends a trial: link_lost'),
    'start_delay': (1.0, 0.2, 30.0, 's', 'The shared start time lies this far ahead of the '
                    'start calls (both bridges must answer within it)'),
    'settle_time': (0.3, 0.0, 5.0, 's', 'After the trial the fitness is measured on the first '
                    'box pose captured this long after its end'),
    'position_tolerance': (0.03, 0.001, 0.5, 'm', 'Start poses: each robot and the box within '
                           "this distance of the paper's"),
    'heading_tolerance': (0.17, 0.001, math.pi, 'rad', 'Start poses: each robot within this of '
                          "the paper's heading"),
    'placement_timeout': (0.0, 0.0, 3600.0, 's', 'Give up waiting for the start poses after '
                          'this long (0 = wait until cancelled)'),
}


def check_parameter(name, value):
    """A float parameter of PARAMETERS, or ValueError naming it and its range."""
    default, low, high, unit, _ = PARAMETERS[name]
    if isinstance(value, bool) or not isinstance(value, (int, float)) \
            or not math.isfinite(value) or not low <= value <= high:
        raise ValueError(f'{name} = {value!r} is out of range {low:g}..{high:g} {unit}')
    return float(value)


def check_placement(value, field='placement'):
    if value not in PLACEMENTS:
        raise ValueError(f"{field} = {value!r} must be 'wait' (hardware: wait until the tracker "
                         "sees the start poses) or 'lab' (place them with lab/place)")
    return value


@dataclasses.dataclass(frozen=True)
class Settings:
    tracker_timeout: float = PARAMETERS['tracker_timeout'][0]
    link_timeout: float = PARAMETERS['link_timeout'][0]
    start_delay: float = PARAMETERS['start_delay'][0]
    settle_time: float = PARAMETERS['settle_time'][0]
    position_tolerance: float = PARAMETERS['position_tolerance'][0]   # m
    heading_tolerance: float = PARAMETERS['heading_tolerance'][0]
    placement_timeout: float = PARAMETERS['placement_timeout'][0]
    placement: str = 'wait'

    def __post_init__(self):
        for name in PARAMETERS:
            object.__setattr__(self, name, check_parameter(name, getattr(self, name)))
        check_placement(self.placement)

    @property
    def position_tolerance_units(self):
        return to_units(self.position_tolerance)


def load_model(gait_table, arena_spec):
    """(ArenaConfig, GaitTable) of the prediction model; ValueError naming the parameter. The
    default table ('') is the one meant for robots (gait_tables.ROBOT_GAIT_TABLE)."""
    config = arena_config.ArenaConfig(**arena_config.arena_options(arena_spec, 'arena'))
    gait_table = gait_table or gait_tables.ROBOT_GAIT_TABLE
    try:
        table = gait_tables.load_gait_table(gait_tables.gait_table_path(gait_table, 'gait_table'))
    except OSError as exc:
        raise ValueError(f'gait_table = {gait_table!r}: cannot read: '
                         f'{exc.strerror or exc}') from None
    except ValueError as exc:
        message = str(exc)
        raise ValueError(message if message.startswith('gait_table') else
                         f'gait_table: {message}') from None
    return config, table


# --------------------------------------------------------------------------------------------
# The tracker

@dataclasses.dataclass(frozen=True)
class Sample:
    stamp: float      # capture time (the message's header stamp), ROS s
    receipt: float    # when it arrived, ROS s
    x: float          # units
    y: float
    heading: float    # rad

    @property
    def pose(self):
        return (self.x, self.y, self.heading)


class TrackerView:
    """The newest tracker poses of each entity; thread-safety is the caller's."""

    def __init__(self, history=HISTORY):
        self._samples = {e: collections.deque(maxlen=history) for e in ENTITIES}
        self._fresh = {e: None for e in ENTITIES}
        self.stale = {e: 0 for e in ENTITIES}   # messages whose stamp did not move on

    def add(self, entity, stamp, receipt, x, y, heading=0.0) -> bool:
        """Record a pose; False (and not fresh) if its stamp is not newer than the last one."""
        samples = self._samples[entity]
        if samples and stamp <= samples[-1].stamp:
            self.stale[entity] += 1
            return False
        samples.append(Sample(float(stamp), float(receipt), float(x), float(y), float(heading)))
        self._fresh[entity] = float(receipt)
        return True

    def age(self, entity, now) -> float:
        """Seconds since the newest fresh message of `entity` arrived; inf if none did."""
        receipt = self._fresh[entity]
        return math.inf if receipt is None else now - receipt

    def silent(self, now, timeout):
        """[(entity, age)] of every entity with no fresh message within `timeout` s."""
        return [(e, self.age(e, now)) for e in ENTITIES if self.age(e, now) > timeout]

    def latest(self, entity):
        samples = self._samples[entity]
        return samples[-1] if samples else None

    def first_after(self, entity, t):
        """The first sample captured at or after `t`, or None (not yet)."""
        for sample in self._samples[entity]:
            if sample.stamp >= t:
                return sample
        return None

    def at(self, entity, t):
        """The sample captured nearest to `t`, once one at or after `t` exists; else None."""
        samples = self._samples[entity]
        if not samples or samples[-1].stamp < t:
            return None
        best = None
        for sample in samples:
            if best is None or abs(sample.stamp - t) < abs(best.stamp - t):
                best = sample
            if sample.stamp >= t:
                break
        return best


# --------------------------------------------------------------------------------------------
# The start poses

def start_poses(config):
    """{'a': (x, y, heading), 'b': ..., 'box': (x, y, 0)}: the paper's, in units and radians."""
    return {'a': tuple(config.start_a), 'b': tuple(config.start_b),
            'box': (config.box_start[0], config.box_start[1], 0.0)}


def placement_offsets(view, config, settings, now):
    """(placed, [(entity, text)]): whether every entity stands within the tolerances of its
    start pose, as last tracked (a silent entity is not placed), and what is off."""
    tolerance = settings.position_tolerance_units
    off = []
    for entity, (x0, y0, h0) in start_poses(config).items():
        sample = view.latest(entity)
        if sample is None or view.age(entity, now) > settings.tracker_timeout:
            off.append((entity, 'not seen by the tracker'))
            continue
        d = math.hypot(sample.x - x0, sample.y - y0)
        turn = abs(wrap_angle(sample.heading - h0)) if entity != 'box' else 0.0
        if d > tolerance or turn > settings.heading_tolerance:
            where = f'at ({_m(sample.x)}, {_m(sample.y)}) m'
            if entity != 'box':
                where += f' facing {math.degrees(sample.heading):.0f} deg'
            off.append((entity, f'{where}: {_m(d)} m and {math.degrees(turn):.0f} deg off'))
    return not off, off


def _m(units):
    return f'{to_metres(units):.3f}'


def placement_prompt(config, settings, off):
    """The log line asking a person to put the robots and box at their start poses."""
    poses = start_poses(config)
    want = '; '.join(
        f'{NAMES[e]} at ({_m(x)}, {_m(y)}) m' + ('' if e == 'box' else
                                                f' facing {math.degrees(h):.0f} deg')
        for e, (x, y, h) in poses.items())
    wrong = '; '.join(f'{NAMES[e]} {text}' for e, text in off)
    return (f'place the robots and the box at their start poses (within '
            f'{settings.position_tolerance:g} m and {math.degrees(settings.heading_tolerance):.0f}'
            f' deg; frame arena): {want}. Now: {wrong}')


# --------------------------------------------------------------------------------------------
# One trial

@dataclasses.dataclass(frozen=True)
class CycleReport:
    """One GaitCycle message of a robot in this trial's run."""
    step: int
    gait: int
    offset_pulses: int
    skipped: bool
    last: bool
    sent: float       # header stamp: when its first frame went to the Stamp, ROS s
    receipt: float


class TrialMonitor:
    """One trial: both bridges run from `start` (ROS s) with `period` s pulses."""

    def __init__(self, settings, config, max_steps, start, period, runs,
                 stage=arena_config.STAGE_TEAM, scorer=0):
        self.settings = settings
        self.config = config
        self.max_steps = int(max_steps)
        self.start = float(start)
        self.period = float(period)
        self.cycle_s = PULSES_PER_CYCLE * self.period
        self.runs = dict(runs)                 # robot -> its run number on its bridge
        self.stage, self.scorer = stage, scorer
        self.cycles = {r: {} for r in ROBOTS}   # robot -> step -> CycleReport
        self._bumper = {r: [] for r in ROBOTS}  # robot -> [(t, closed)]
        self.rows = []                          # poses at boundary k, k = 0, 1, ...
        self.times = []
        self.contacts = []                      # {robot: closed during cycle k}, k = 1, ...

    @property
    def end_time(self):
        return self.boundary(self.max_steps)

    def boundary(self, k):
        """When gait cycle k is due (k = max_steps: when the last one is over)."""
        return self.start + k * self.cycle_s

    def begun(self, t):
        """Gait cycles begun by time t (by the schedule), 0..max_steps."""
        if t < self.start:
            return 0
        return min(self.max_steps, int(math.floor((t - self.start) / self.cycle_s)) + 1)

    # --- inputs
    def on_gait_cycle(self, robot, run, step, gait, offset_pulses, skipped, last, sent,
                      receipt):
        """A GaitCycle of `robot`'s bridge; those of other runs are ignored. True if taken."""
        if run != self.runs.get(robot):
            return False
        self.cycles[robot][int(step)] = CycleReport(int(step), int(gait), int(offset_pulses),
                                                    bool(skipped), bool(last), float(sent),
                                                    float(receipt))
        return True

    def gaits(self, robot, steps):
        """The gait robot ran in each of its first `steps` gait cycles: the one its bridge
        reported, 0 (stand still) for a cycle it skipped standing or never reported."""
        cycles = self.cycles[robot]
        return [cycles[k].gait if k in cycles and not cycles[k].skipped else 0
                for k in range(steps)]

    def on_bumper(self, robot, closed, t):
        self._bumper[robot].append((float(t), bool(closed)))

    def contact(self, robot, k):
        """The robot's bumper was closed at some time during gait cycle k (1-based)."""
        t0, t1 = self.boundary(k - 1), self.boundary(k)
        state = False
        for t, closed in self._bumper[robot]:
            if t <= t0:
                state = closed
            elif t < t1:
                if closed:
                    return True
            else:
                break
        return state

    # --- outputs
    def worst_offset(self):
        """The worst start offset between the two robots over the gait cycles both ran, pulses
        (-1 if none): the difference of how late each started against the shared schedule."""
        a, b = self.cycles['a'], self.cycles['b']
        both = [k for k in a if k in b and not a[k].skipped and not b[k].skipped]
        if not both:
            return -1
        return max(abs(a[k].offset_pulses - b[k].offset_pulses) for k in both)

    def worst_sent_gap(self):
        """The worst gap between the two robots' first frames of the same gait cycle, s."""
        a, b = self.cycles['a'], self.cycles['b']
        gaps = [abs(a[k].sent - b[k].sent) for k in a
                if k in b and not a[k].skipped and not b[k].skipped]
        return max(gaps) if gaps else math.nan

    def skipped(self):
        return {r: sum(1 for c in self.cycles[r].values() if c.skipped) for r in ROBOTS}

    def finished_by_bridges(self):
        """Both bridges reported their last gait cycle (then each stands by itself)."""
        return all(any(c.last for c in self.cycles[r].values()) for r in ROBOTS)

    def next_row(self, view, now):
        """(k, poses, t, contact) for the next gait-cycle boundary k (0 = the start) whose
        tracker poses are in, else None; contact is {} for k = 0."""
        k = len(self.rows)
        if k > self.max_steps:
            return None
        t = self.boundary(k)
        if now < t:
            return None
        poses = {}
        for entity in ENTITIES:
            sample = view.at(entity, t)
            if sample is None:
                return None
            poses[entity] = sample.pose if entity != 'box' else sample.pose[:2]
        contact = {} if k == 0 else {r: self.contact(r, k) for r in ROBOTS}
        self.rows.append(poses)
        self.times.append(t)
        if k:
            self.contacts.append(contact)
        return k, poses, t, contact

    def rows_ready(self, view, now):
        """Every next_row() that is ready now, in order."""
        rows = []
        row = self.next_row(view, now)
        while row is not None:
            rows.append(row)
            row = self.next_row(view, now)
        return rows

    # --- decisions
    def check(self, view, now, link_states=None):
        """(end_reason, message) if the trial must end now, else None."""
        settings = self.settings
        silent = view.silent(now, settings.tracker_timeout)
        if silent:
            entity, age = silent[0]
            age = 'never seen' if math.isinf(age) else f'silent for {age:.2f} s'
            return team_trial.END_TRACKER_SILENT, (
                f'tracker: no {NAMES[entity]} pose ({age}; tracker_timeout '
                f'{settings.tracker_timeout:g} s)')
        size = self.config.arena_size
        for entity in ENTITIES:
            sample = view.latest(entity)
            if sample is not None and sample.stamp >= self.start \
                    and kernel_helpers.outside(sample.x, sample.y, size):
                return team_trial.END_LEFT_ARENA, (
                    f'{NAMES[entity]} left the arena at ({_m(sample.x)}, {_m(sample.y)}) m '
                    f'(tracked, gait cycle {self.begun(sample.stamp)})')
        due = self.begun(now - settings.link_timeout)
        for robot in ROBOTS:
            reported = self.cycles[robot]
            if due and (due - 1) not in reported:
                missing = next(k for k in range(due) if k not in reported)
                state = (link_states or {}).get(robot)
                where = f'; its link_state: {state}' if state else ''
                late = now - self.boundary(missing)
                return team_trial.END_LINK_LOST, (
                    f'{NAMES[robot]}: its bridge reported no gait cycle {missing} {late:.1f} s '
                    f'after it was due (link_timeout {settings.link_timeout:g} s){where}')
        return None

    def over(self, now):
        """The last gait cycle's time is over and the settle time has passed."""
        return now >= self.end_time + self.settings.settle_time

    def measure(self, view, t_end, final=False):
        """(fitness, poses, t) of the first tracker poses captured at or after t_end +
        settle_time; None until they are in (with final=True: the latest poses instead)."""
        t = t_end + self.settings.settle_time
        poses = {}
        stamp = None
        for entity in ENTITIES:
            sample = view.first_after(entity, t) if not final else view.latest(entity)
            if sample is None:
                return None
            poses[entity] = sample.pose if entity != 'box' else sample.pose[:2]
            if entity == 'box':
                stamp = sample.stamp
        fitness = team_trial.box_fitness(poses['box'][0], poses['box'][1], self.stage,
                                         self.scorer, self.config)
        return fitness, poses, stamp

    def record(self, end_reason, t_end, measured, predicted, message):
        """The TeamTrial: rows at every boundary before t_end, then the measured poses."""
        steps = self.max_steps if end_reason == team_trial.END_MAX_STEPS else self.begun(t_end)
        record = team_trial.TeamTrial(end_reason, predicted_fitness=predicted, steps=steps,
                                        worst_offset_pulses=self.worst_offset())
        record.gaits = {r: self.gaits(r, steps) for r in ROBOTS}
        record.contact = {r: [self.contact(r, k + 1) for k in range(steps)] for r in ROBOTS}
        for poses, t in zip(self.rows, self.times):
            if t < t_end or (end_reason == team_trial.END_MAX_STEPS and t < self.end_time):
                record.add_row(poses, t)
        if measured is not None:
            fitness, poses, stamp = measured
            record.fitness = fitness
            record.add_row(poses, stamp)
        record.message = message
        return record

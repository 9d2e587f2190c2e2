"""The RunTeam action's rules, shared by its three servers (sim node, virtual_lab, deploy).

One implementation of each: the goal's validation, the predicted fitness (the simulator on the
server's model), the measured fitness of a box position (kernel_helpers.trial_fitness), the
reality gap (measured - predicted) / predicted, and the trial's record as RunTeam result and
feedback messages (poses in metres, REP 103). No rclpy: messages are read by attribute and
built from the classes the caller passes, as team_io does.
"""
import dataclasses
import math

import numpy as np

from servobot_sim import arena_config, gait_tables, genes, kernel_helpers, model, team_io
from servobot_sim.poses import yaw_of, yaw_quaternion
from servobot_sim.units import to_metres, to_units

# servobot_msgs/action/RunTeam's END_* constants (test_team_trial holds them equal)
END_MAX_STEPS = 'max_steps'
END_LEFT_ARENA = 'left_arena'
END_CANCELLED = 'cancelled'
END_STOPPED = 'stopped'
END_LINK_LOST = 'link_lost'
END_TRACKER_SILENT = 'tracker_silent'
END_REJECTED = 'rejected'
# a trial that ran to the paper's end (its length, or something left the arena) succeeded
SUCCEEDED = (END_MAX_STEPS, END_LEFT_ARENA)

MAX_STEPS_PAPER = 200            # goal.max_steps 0: the paper's 200 steps
MAX_STEPS_LIMIT = arena_config.MAX_STEPS_LIMIT
FRAME = 'arena'
ENTITIES = ('a', 'b', 'box')


def check_max_steps(value, field='max_steps') -> int:
    """Gait cycles of a trial: 1..MAX_STEPS_LIMIT, 0 = the paper's 200; else ValueError."""
    if isinstance(value, bool) or not isinstance(value, int) \
            or not 0 <= value <= MAX_STEPS_LIMIT:
        raise ValueError(f'{field} = {value!r} is out of range 0..{MAX_STEPS_LIMIT} (gait '
                         f"cycles; 0 = {MAX_STEPS_PAPER}, the paper's trial)")
    return value or MAX_STEPS_PAPER


def check_goal(goal, stages=(team_io.STAGE_APPROACH, team_io.STAGE_TEAM)):
    """(TeamSpec, max_steps) of a RunTeam goal; ValueError naming the field and its range.

    A chromosome for the wrong robot (team.robot_a.robot must be ROBOT_A, robot_b ROBOT_B) is
    refused. `stages`: the stages this server runs (deploy: 2 only).
    """
    team = team_io.team_from_msg(goal.team, 'team')
    if team.stage not in stages:
        raise ValueError(f'team.stage = {team.stage}: this server runs stage '
                         f'{" or ".join(map(str, stages))} only (a stage-1 trial needs the '
                         'partner taken out of the arena, which only a model can do)')
    return team, check_max_steps(int(goal.max_steps), 'max_steps')


def check_start(poses, config=None):
    """Refuse a trial whose robots or box stand outside the arena, or too close to its edge
    to take a step: a robot's centre nearer an edge than its radius, the box's nearer than
    half its side (either already overhangs the edge, and the first gait cycle would end the
    trial left_arena). poses: {'a': (x, y[, heading]), 'b': ..., 'box': (x, y)}, arena units;
    absent entities are not checked. ValueError naming the entity, its place and the range.
    """
    config = arena_config.ArenaConfig() if config is None else config
    size = config.arena_size
    for name in ENTITIES:
        if name not in poses:
            continue
        x, y = (float(v) for v in poses[name][:2])
        margin = config.half_box if name == 'box' else config.robot_diameter / 2
        label = 'the box' if name == 'box' else f'robot_{name}'
        if not (margin <= x <= size - margin and margin <= y <= size - margin):
            edge = 'outside the arena' if kernel_helpers.outside(x, y, size) else \
                'too close to its edge to take a step'
            raise ValueError(
                f'{label} stands at ({to_metres(x):.3f}, {to_metres(y):.3f}) m, '
                f'{edge}: its centre must lie in {to_metres(margin):.3f}..'
                f'{to_metres(size - margin):.3f} m on both axes (frame {FRAME}); place the '
                'robots and the box inside, or send from_start_poses: true')


def scorer_of(team) -> int:
    """Whose stage-1 score counts: 0 = robot A (its genes are given), 1 = robot B."""
    return 0 if team.genes_a is not None else 1


def trial_config(config, max_steps):
    """The ArenaConfig of a trial of `max_steps` gait cycles."""
    config = arena_config.ArenaConfig() if config is None else config
    return dataclasses.replace(config, max_steps=int(max_steps))


def predicted_fitness(team, max_steps, config=None, tables=None, start=None) -> float:
    """The simulator's fitness of `team` (TeamSpec) for a trial of `max_steps` from the start
    poses, on `config` (ArenaConfig; None = the default arena) and `tables` (None = the default
    gait table; for a team of the speed layout, gait_tables.SPEED_GAIT_TABLE): the scalar
    reference model, which the evolver's batch kernel equals. NaN for a speed-layout team on
    tables without a speed axis: they cannot predict it. start: the poses the trial really
    started from (run_model_trial's), else the paper's. ValueError where the model cannot place
    them (a robot inside the box)."""
    if team.layout.speed:
        tables = gait_tables.robot_tables(gait_tables.SPEED_GAIT_TABLE if tables is None
                                          else tables)
        if not all(t.has_speed for t in tables):
            return math.nan
    if start is not None:
        return float(run_model_trial(team, max_steps, config, tables, start=start,
                                     predicted=math.nan).fitness)
    result = model.run_trial(team.genes_a, team.genes_b, stage=team.stage,
                             config=trial_config(config, max_steps), table=tables)
    return float(result.fitness)


def box_fitness(box_x, box_y, stage, scorer, config=None) -> float:
    """servobot_sim's fitness rule for a box centre at (box_x, box_y), arena units."""
    config = arena_config.ArenaConfig() if config is None else config
    return float(kernel_helpers.trial_fitness(float(box_x), float(box_y), int(stage), int(scorer),
                                              config.arena_size, config.box_start[0],
                                              config.box_start[1]))


def reality_gap(measured, predicted) -> float:
    """(measured - predicted) / predicted; NaN when undefined (predicted 0 or not finite)."""
    if not (math.isfinite(measured) and math.isfinite(predicted)) or predicted == 0.0:
        return math.nan
    return (measured - predicted) / predicted


# --------------------------------------------------------------------------------------------
# Messages (classes passed in or imported lazily, so the module runs without a ROS install)

def time_msg(seconds):
    """builtin_interfaces/Time of `seconds` (ROS time, float)."""
    from builtin_interfaces.msg import Time  # lazy: messages need a ROS install
    sec = math.floor(seconds)
    nanosec = min(int(round((seconds - sec) * 1e9)), 999_999_999)
    return Time(sec=int(sec), nanosec=nanosec)


def seconds_of(stamp) -> float:
    return stamp.sec + stamp.nanosec * 1e-9


def pose_msg(pose, stamp):
    """geometry_msgs/PoseStamped in frame 'arena': (x, y[, heading]) in arena units and radians
    become metres and a rotation about z. stamp: a builtin_interfaces/Time or seconds."""
    from geometry_msgs.msg import PoseStamped  # lazy: messages need a ROS install
    x, y = float(pose[0]), float(pose[1])
    heading = float(pose[2]) if len(pose) > 2 else 0.0
    msg = PoseStamped()
    msg.header.frame_id = FRAME
    msg.header.stamp = time_msg(stamp) if isinstance(stamp, (int, float)) else stamp
    msg.pose.position.x = to_metres(x)
    msg.pose.position.y = to_metres(y)
    q = msg.pose.orientation
    q.x, q.y, q.z, q.w = yaw_quaternion(heading)
    return msg


@dataclasses.dataclass
class TeamTrial:
    """One team trial (or one robot's stage-1 trial), however it ran: in the simulator, in the
    lab in-process, on robots through deploy, or read back from a RunTeam result or a robot-test
    log. The one record every server fills and every learner reads.

    rows[k]: the poses after gait cycle k (row 0 = the start), {'a': (x, y, heading), 'b': ...,
    'box': (x, y)} in arena units and radians (an absent robot: missing), stamped times[k] (ROS
    seconds; empty where a trial has no clock). gaits[robot][k] / contact[robot][k]: the gait
    robot 'a' or 'b' ran in gait cycle k (from row k to row k + 1) and whether its bumper
    closed. endurance, cycle (per gait cycle), joint_pushes and pulse_s: where the server knows
    them (the lab). predicted_fitness: the server's own prediction.
    """

    end_reason: str
    message: str = ''
    fitness: float = math.nan
    predicted_fitness: float = math.nan
    steps: int = 0
    worst_offset_pulses: int = -1
    rows: list = dataclasses.field(default_factory=list)
    times: list = dataclasses.field(default_factory=list)
    gaits: dict = dataclasses.field(default_factory=dict)
    contact: dict = dataclasses.field(default_factory=dict)
    endurance: dict = dataclasses.field(default_factory=dict)
    cycle: dict = dataclasses.field(default_factory=dict)
    joint_pushes: int = -1
    stage: int = team_io.STAGE_TEAM
    pulse_s: float = math.nan

    @property
    def success(self):
        return self.end_reason in SUCCEEDED

    @property
    def reality_gap(self):
        return reality_gap(self.fitness, self.predicted_fitness)

    @property
    def paths(self):
        """{'a': (steps + 1, 3) x, y, heading, 'b': ..., 'box': (steps + 1, 2)} as arrays, of
        the entities every row holds."""
        names = [n for n in ENTITIES if self.rows and all(n in row for row in self.rows)]
        return {n: np.asarray([row[n] for row in self.rows], dtype=float) for n in names}

    def add_row(self, poses, t=None):
        self.rows.append(dict(poses))
        if t is not None:
            self.times.append(float(t))

    def to_dict(self):
        """The trial as one line of a robot-test log (robot_tests.jsonl): JSON-safe."""
        return {'fitness': float(self.fitness), 'steps': int(self.steps),
                'end_reason': self.end_reason,
                'paths': {k: v.tolist() for k, v in self.paths.items()},
                'gaits': {k: [int(g) for g in v] for k, v in self.gaits.items()},
                'contact': {k: [bool(c) for c in v] for k, v in self.contact.items()},
                'message': self.message, 'server_predicted': float(self.predicted_fitness),
                'worst_offset_pulses': int(self.worst_offset_pulses)}

    @classmethod
    def from_dict(cls, data):
        """A trial of to_dict's mapping (KeyError or ValueError for a malformed one)."""
        paths = {k: [tuple(float(x) for x in row) for row in v]
                 for k, v in data['paths'].items()}
        length = {len(v) for v in paths.values()}
        if len(length) > 1:
            raise ValueError(f'paths: entities of {sorted(length)} rows')
        rows = [{k: v[i] for k, v in paths.items()} for i in range(length.pop() if length else 0)]
        return cls(end_reason=str(data['end_reason']), fitness=float(data['fitness']),
                   steps=int(data['steps']), rows=rows,
                   gaits={k: [int(g) for g in v] for k, v in data['gaits'].items()},
                   contact={k: [bool(c) for c in v] for k, v in data['contact'].items()},
                   message=str(data.get('message', '')),
                   predicted_fitness=float(data.get('server_predicted', math.nan)),
                   worst_offset_pulses=int(data.get('worst_offset_pulses', -1)))


def result_msg(result_cls, record):
    """A RunTeam.Result of a TeamTrial."""
    result = result_cls()
    result.success = bool(record.success)
    result.end_reason = record.end_reason
    result.message = record.message
    result.fitness = float(record.fitness)
    result.predicted_fitness = float(record.predicted_fitness)
    result.reality_gap = float(record.reality_gap)
    result.steps = int(record.steps)
    result.worst_offset_pulses = int(record.worst_offset_pulses)
    times = record.times if len(record.times) == len(record.rows) else [0.0] * len(record.rows)
    for name, field in (('a', 'robot_a_path'), ('b', 'robot_b_path'), ('box', 'box_path')):
        setattr(result, field, [pose_msg(row[name], t) for row, t in
                                zip(record.rows, times) if name in row])
    for name in ('a', 'b'):
        ran = record.gaits.get(name, ())
        setattr(result, f'robot_{name}_gaits', [genes.gait_turn(g) for g in ran])
        if any(genes.gait_speed(g) for g in ran):   # the paper's layout: empty, as before
            setattr(result, f'robot_{name}_speeds', [genes.gait_speed(g) for g in ran])
        setattr(result, f'robot_{name}_contact',
                [bool(c) for c in record.contact.get(name, ())])
    return result


def feedback_msg(feedback_cls, step, poses, t, contact):
    """A RunTeam.Feedback: gait cycles completed, poses (units) as tracked, box contact."""
    feedback = feedback_cls()
    feedback.step = int(step)
    stamp = time_msg(t)
    for name, field in (('a', 'robot_a'), ('b', 'robot_b'), ('box', 'box')):
        if name in poses:
            setattr(feedback, field, pose_msg(poses[name], stamp))
    feedback.contact_a = bool(contact.get('a', False))
    feedback.contact_b = bool(contact.get('b', False))
    return feedback


def prediction_from(team, max_steps, start, config=None, tables=None):
    """(predicted fitness, '' or why it is NaN) of a trial that started from `start` (None:
    the paper's start poses), on the server's model."""
    try:
        return predicted_fitness(team, max_steps, config, tables, start), ''
    except ValueError as exc:
        return math.nan, f'no prediction from the poses it started at: {exc}'


def refused(message, predicted=math.nan):
    """The record of a goal refused before it started (end_reason 'rejected')."""
    return TeamTrial(END_REJECTED, message, predicted_fitness=predicted)


def trial_from_result(result, genes_a, genes_b, feedback_contact=None):
    """The TeamTrial of a servobot_msgs/action/RunTeam result (read by attribute: no rclpy), as
    an action client reads it back. Poses come back to arena units and radians. The gaits are
    the result's; a server that reports none has them replayed from the chromosomes and the
    per-cycle contact (the result's, else feedback_contact: {'a': [...], 'b': [...]} from the
    feedback). ValueError naming the field for a gait outside 0..31, paths of different
    lengths, or a fitness that is not a number."""
    steps = int(result.steps)
    paths = {}
    for name, field in (('a', 'robot_a_path'), ('b', 'robot_b_path'), ('box', 'box_path')):
        paths[name] = [(to_units(p.pose.position.x), to_units(p.pose.position.y),
                        yaw_of(p.pose.orientation)) for p in getattr(result, field)]
        if name == 'box':
            paths[name] = [row[:2] for row in paths[name]]
    lengths = {len(v) for v in paths.values()}
    if len(lengths) > 1:
        raise ValueError('result.robot_a_path, robot_b_path and box_path must hold one pose per '
                         f'row each, got {", ".join(f"{k} {len(v)}" for k, v in paths.items())}')
    rows = [{k: v[i] for k, v in paths.items()} for i in range(lengths.pop())]
    gaits, contact = {}, {}
    for robot, chromosome in (('a', genes_a), ('b', genes_b)):
        reported = [bool(c) for c in getattr(result, f'robot_{robot}_contact', ())]
        if len(reported) != steps and feedback_contact is not None:
            reported = list(feedback_contact.get(robot, ()))[:steps]
        contact[robot] = reported if len(reported) == steps else []
        # a gait outside 0..31 would index past the gait table in the model update, and be
        # read back from the log on every resume
        ran = [genes.check_turn(g, f'result.robot_{robot}_gaits[{k}]')
               for k, g in enumerate(getattr(result, f'robot_{robot}_gaits', ()))]
        speeds = list(getattr(result, f'robot_{robot}_speeds', ()))
        if speeds:
            if len(speeds) != len(ran):
                raise ValueError(f'result.robot_{robot}_speeds holds {len(speeds)} entries, '
                                 f'robot_{robot}_gaits {len(ran)}: one per gait cycle each')
            ran = [genes.gait_code(g, genes.check_speed(s, f'result.robot_{robot}_speeds[{k}]'))
                   for k, (g, s) in enumerate(zip(ran, speeds))]
        if len(ran) == steps:
            gaits[robot] = ran
        elif contact[robot]:
            gaits[robot] = replay_gaits(chromosome, contact[robot])
        else:
            gaits[robot] = []    # nothing to attribute the cycles to: no observations
    fitness = float(result.fitness)
    if not math.isfinite(fitness):   # fitness biasing would take it for the worst measurement
        raise ValueError(f'result.fitness = {fitness!r}: a trial that ended '
                         f'{result.end_reason!r} must carry its measured fitness')
    return TeamTrial(end_reason=str(result.end_reason), message=str(result.message),
                     fitness=fitness, predicted_fitness=float(result.predicted_fitness),
                     steps=steps, worst_offset_pulses=int(result.worst_offset_pulses),
                     rows=rows, gaits=gaits, contact=contact)


def replay_gaits(chromosome, contact):
    """The gait of each cycle a CGA controller ran, from its chromosome and the per-cycle bumper
    contact (a server that reports contact but not gaits): the controller is deterministic."""
    controller = genes.CycleController(chromosome)
    out = []
    for touched in contact:
        out.append(controller.next_gait())
        if touched:
            controller.touch_box()
    return out


# rclpy's ActionClient drops feedback that arrives after the result: a server whose trial runs
# faster than real time holds its result this long after its last feedback
FEEDBACK_GRACE = 0.3   # s


def finish_goal(goal_handle, record, result_cls):
    """End an action goal as its record says (canceled, succeeded or aborted); the result."""
    if record.end_reason == END_CANCELLED and goal_handle.is_cancel_requested:
        goal_handle.canceled()
    elif record.success:
        goal_handle.succeed()
    else:
        goal_handle.abort()
    return result_msg(result_cls, record)


# --------------------------------------------------------------------------------------------
# The simulated trial (the sim node's run_team)

CYCLE_S = genes.PULSES_PER_CYCLE * 0.025   # simulated seconds of one gait cycle


def model_poses(arena_model):
    """{'a': (x, y, heading), 'b': ..., 'box': (x, y)} of the present robots and the box."""
    poses = {name: (r.x, r.y, r.heading) for name, r in arena_model.robots.items() if r.present}
    poses['box'] = (arena_model.box_x, arena_model.box_y)
    return poses


def run_model_trial(team, max_steps, config=None, tables=None, start=None, t0=0.0,
                    on_cycle=None, should_stop=None, predicted=None):
    """One trial of `team` in the simulator, gait cycle by gait cycle, as a TeamTrial.

    start: None (the paper's start poses) or {'a': (x, y, heading), 'b': ..., 'box': (x, y)}
    to start from (a robot not given starts at its start pose). Row k is stamped t0 + k * CYCLE_S
    (simulated time). on_cycle(step, poses, contact, t): after every gait cycle;
    should_stop(): polled before each, True ends the trial 'cancelled'. predicted: the predicted
    fitness if known (else computed). ValueError for a start pose inside the box.
    """
    config = trial_config(config, max_steps)
    arena_model = model.ArenaModel(config, tables, team.genes_a, team.genes_b, team.stage)
    if start:
        arena_model.box_x, arena_model.box_y = (float(v) for v in start['box'][:2])
        for name, robot in arena_model.robots.items():
            if robot.present and name in start:
                arena_model.place_robot(name, *start[name])
    if predicted is None:   # from the poses it starts at, on the same model
        predicted = predicted_fitness(team, max_steps, config, tables, start)
    record = TeamTrial(END_MAX_STEPS, predicted_fitness=predicted, worst_offset_pulses=-1,
                       stage=team.stage)
    record.add_row(model_poses(arena_model), t0)
    while not arena_model.finished:
        if should_stop is not None and should_stop():
            record.end_reason = END_CANCELLED
            break
        snapshot = arena_model.step()
        poses = model_poses(arena_model)
        t = t0 + snapshot.step * CYCLE_S
        record.add_row(poses, t)
        contact = {name: r.box_contact for name, r in snapshot.robots.items() if r.present}
        for name, r in snapshot.robots.items():
            if r.present:
                record.gaits.setdefault(name, []).append(r.gait)
                record.contact.setdefault(name, []).append(r.box_contact)
        if on_cycle is not None:
            on_cycle(snapshot.step, poses, contact, t)
    size = config.arena_size
    if record.end_reason == END_MAX_STEPS and any(
            kernel_helpers.outside(p[0], p[1], size) for p in record.rows[-1].values()):
        record.end_reason = END_LEFT_ARENA
    record.steps = arena_model.steps
    record.fitness = float(arena_model.fitness())
    where = 'from the start poses' if not start else 'from the poses given'
    record.message = (f'simulated {record.steps} gait cycles {where}: {record.end_reason}; '
                      f'fitness {record.fitness:.1f}')
    return record

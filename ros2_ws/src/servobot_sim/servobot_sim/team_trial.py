"""The RunTeam action's rules, shared by its three servers (sim node, virtual_lab, deploy).

One implementation of each: the goal's validation, the predicted fitness (the simulator on the
server's model), the measured fitness of a box position (kernel_helpers.trial_fitness), the
reality gap (measured - predicted) / predicted, and the trial's record as RunTeam result and
feedback messages (poses in metres, REP 103). No rclpy: messages are read by attribute and
built from the classes the caller passes, as team_io does.
"""
import dataclasses
import math

from servobot_sim import arena_config, genes, kernel_helpers, model, team_io
from servobot_sim.units import to_metres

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


def scorer_of(team) -> int:
    """Whose stage-1 score counts: 0 = robot A (its genes are given), 1 = robot B."""
    return 0 if team.genes_a is not None else 1


def trial_config(config, max_steps):
    """The ArenaConfig of a trial of `max_steps` gait cycles."""
    config = arena_config.ArenaConfig() if config is None else config
    return dataclasses.replace(config, max_steps=int(max_steps))


def predicted_fitness(team, max_steps, config=None, tables=None) -> float:
    """The simulator's fitness of `team` (TeamSpec) for a trial of `max_steps` from the start
    poses, on `config` (ArenaConfig; None = the default arena) and `tables` (None = the default
    gait table): the scalar reference model, which the evolver's batch kernel equals."""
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
    from builtin_interfaces.msg import Time
    sec = math.floor(seconds)
    nanosec = min(int(round((seconds - sec) * 1e9)), 999_999_999)
    return Time(sec=int(sec), nanosec=nanosec)


def seconds_of(stamp) -> float:
    return stamp.sec + stamp.nanosec * 1e-9


def pose_msg(pose, stamp):
    """geometry_msgs/PoseStamped in frame 'arena': (x, y[, heading]) in arena units and radians
    become metres and a rotation about z. stamp: a builtin_interfaces/Time or seconds."""
    from geometry_msgs.msg import PoseStamped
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


def yaw_quaternion(heading):
    """(x, y, z, w) of a rotation by `heading` radians about z."""
    return 0.0, 0.0, math.sin(heading / 2.0), math.cos(heading / 2.0)


def yaw_of(orientation):
    """Heading (rad) of a quaternion rotating about z (other components tolerated)."""
    q = orientation
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


@dataclasses.dataclass
class TrialRecord:
    """What a server measured; rows[k] = poses after gait cycle k (row 0 = the start), each
    {'a': (x, y, heading), 'b': ..., 'box': (x, y)} in arena units (an absent robot: missing),
    stamped with times[k] (ROS seconds). gaits[robot][k] / contacts[robot][k]: the gait robot
    'a' or 'b' ran in gait cycle k (from row k to row k + 1) and whether its bumper closed."""

    end_reason: str
    message: str = ''
    fitness: float = math.nan
    predicted_fitness: float = math.nan
    steps: int = 0
    worst_offset_pulses: int = -1
    rows: list = dataclasses.field(default_factory=list)
    times: list = dataclasses.field(default_factory=list)
    gaits: dict = dataclasses.field(default_factory=dict)
    contacts: dict = dataclasses.field(default_factory=dict)

    @property
    def success(self):
        return self.end_reason in SUCCEEDED

    @property
    def reality_gap(self):
        return reality_gap(self.fitness, self.predicted_fitness)

    def add_row(self, poses, t):
        self.rows.append(dict(poses))
        self.times.append(float(t))


def result_msg(result_cls, record):
    """A RunTeam.Result of a TrialRecord."""
    result = result_cls()
    result.success = bool(record.success)
    result.end_reason = record.end_reason
    result.message = record.message
    result.fitness = float(record.fitness)
    result.predicted_fitness = float(record.predicted_fitness)
    result.reality_gap = float(record.reality_gap)
    result.steps = int(record.steps)
    result.worst_offset_pulses = int(record.worst_offset_pulses)
    for name, field in (('a', 'robot_a_path'), ('b', 'robot_b_path'), ('box', 'box_path')):
        setattr(result, field, [pose_msg(row[name], t) for row, t in
                                zip(record.rows, record.times) if name in row])
    for name in ('a', 'b'):
        setattr(result, f'robot_{name}_gaits', [int(g) for g in record.gaits.get(name, ())])
        setattr(result, f'robot_{name}_contact',
                [bool(c) for c in record.contacts.get(name, ())])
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


def refused(message, predicted=math.nan):
    """The record of a goal refused before it started (end_reason 'rejected')."""
    return TrialRecord(END_REJECTED, message, predicted_fitness=predicted)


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
    """One trial of `team` in the simulator, gait cycle by gait cycle, as a TrialRecord.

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
    if predicted is None:
        predicted = predicted_fitness(team, max_steps, config, tables)
    record = TrialRecord(END_MAX_STEPS, predicted_fitness=predicted, worst_offset_pulses=-1)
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
                record.contacts.setdefault(name, []).append(r.box_contact)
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

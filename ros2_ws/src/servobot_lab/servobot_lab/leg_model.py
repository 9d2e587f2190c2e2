"""The virtual ServoBot, leg by leg: 12-bit activations in, the body's planar motion out.

doc/lab.md, "Leg model", gives the physics this module implements (servos that slew at a finite
rate for as long as a pulse lasts, stance from the legs' vertical compliance, the body's
weighted least-squares fit to the stance feet's strokes, seeded foot slip) and the physical
reason of each parameter in config/servobot_robot.yaml. One numba kernel (`_pulse`) is the only
implementation of the physics: the per-pulse call and the batched walk both run it. No rclpy
here.

Body frame: x forward, y left, heading counter-clockwise; lengths in arena units (~1 cm).
"""
import dataclasses
import math
import pathlib

import numba
import numpy as np

from servobot_bridge import frames
from servobot_sim import yaml_files
from servobot_sim.resources import config_file

GRAVITY = 9.81
CONFIG_FILE = 'servobot_robot.yaml'
LEGS = frames.LEGS
ROBOT_NAMES = ('a', 'b')
PULSE_S_MAX = 1.0   # s: a pulse longer than this is a stalled host; servos settle well before

# (section, key): (low, high, inclusive low) -- validated ranges of the YAML
_RANGES = {
    ('geometry', 'hip_spacing'): (1.0, 50.0),
    ('geometry', 'hip_offset'): (1.0, 50.0),
    ('geometry', 'leg_reach'): (0.5, 50.0),
    ('servos', 'travel'): (10.0, 180.0),
    ('servos', 'seconds_per_60deg'): (0.05, 1.0),
    ('legs', 'lift'): (0.2, 20.0),
    ('legs', 'stiffness'): (0.1, 1000.0),
    ('body', 'mass'): (0.05, 20.0),
    ('feet', 'friction'): (0.05, 2.0),
    ('feet', 'slip_mean'): (0.0, 0.5),
    ('feet', 'slip_sd'): (0.0, 0.5),
    ('deviations', 'trim_sd'): (0.0, 10.0),
    ('deviations', 'slew_sd'): (0.0, 0.3),
    ('deviations', 'long_leg'): (0.0, 2.0),
    ('deviations', 'friction_sd'): (0.0, 0.5),
    ('model', 'substep'): (0.0005, 0.025),
}
SECTIONS = ('geometry', 'servos', 'legs', 'body', 'feet', 'deviations', 'robots', 'model')


def _number(value, field, low, high):
    if isinstance(value, bool) or not isinstance(value, (int, float)) \
            or not math.isfinite(float(value)):
        raise ValueError(f'{field} must be a finite number in {low:g}..{high:g}, '
                         f'got {value!r}')
    value = float(value)
    if not low <= value <= high:
        raise ValueError(f'{field} = {value:g} is out of range {low:g}..{high:g}')
    return value


def check_seed(seed, field='seed'):
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) \
            or not 0 <= seed < 2 ** 63:
        raise ValueError(f'{field} must be an integer in 0..2^63-1, got {seed!r}')
    return int(seed)


@dataclasses.dataclass(frozen=True)
class ModelConfig:
    """The validated YAML: physical constants shared by every robot, and the robots' seeds."""

    hip_spacing: float
    hip_offset: float
    leg_reach: float
    travel: float
    seconds_per_60deg: float
    lift: float
    stiffness: float
    mass: float
    friction: float
    slip_mean: float
    slip_sd: float
    trim_sd: float
    slew_sd: float
    long_leg: float
    friction_sd: float
    substep: float
    seeds: dict
    source: str = ''

    @classmethod
    def from_dict(cls, data, source=CONFIG_FILE):
        if not isinstance(data, dict):
            raise ValueError(f'{source}: must be a mapping with sections {", ".join(SECTIONS)}')
        for key in data:
            if key not in SECTIONS:
                raise ValueError(f'{source}: unknown section {key!r} '
                                 f'(allowed: {", ".join(SECTIONS)})')
        values = {}
        for section in SECTIONS:
            if section not in data:
                raise ValueError(f'{source}: missing section {section!r}')
            body = data[section]
            if not isinstance(body, dict):
                raise ValueError(f'{source}: {section} must be a mapping')
            if section == 'robots':
                continue
            keys = [k for s, k in _RANGES if s == section]
            for key in body:
                if key not in keys:
                    raise ValueError(f'{source}: unknown key {section}.{key} '
                                     f'(allowed: {", ".join(keys)})')
            for key in keys:
                if key not in body:
                    raise ValueError(f'{source}: missing key {section}.{key}')
                low, high = _RANGES[(section, key)]
                values[key] = _number(body[key], f'{source}: {section}.{key}', low, high)
        robots = data['robots']
        seeds = {}
        for name, entry in robots.items():
            if name not in ROBOT_NAMES:
                raise ValueError(f'{source}: unknown robot robots.{name} (allowed: a, b)')
            if not isinstance(entry, dict) or set(entry) != {'seed'}:
                raise ValueError(f'{source}: robots.{name} must be a mapping {{seed: integer}}')
            seeds[name] = check_seed(entry['seed'], f'{source}: robots.{name}.seed')
        for name in ROBOT_NAMES:
            if name not in seeds:
                raise ValueError(f'{source}: missing robot robots.{name}')
        reach, spacing, travel = values['leg_reach'], values['hip_spacing'], values['travel']
        sweep = 2 * reach * math.sin(math.radians(travel / 2))
        if sweep >= spacing:
            raise ValueError(f'{source}: geometry.leg_reach = {reach:g}: adjacent feet would '
                             f'collide (2 * leg_reach * sin(travel / 2) = {sweep:.2f} must be '
                             f'< geometry.hip_spacing = {spacing:g})')
        return cls(**values, seeds=seeds, source=str(source))

    @property
    def weight(self):
        return self.mass * GRAVITY


def load_model_config(path=None) -> ModelConfig:
    """Load and validate config/servobot_robot.yaml (or `path`); ValueError names the key."""
    if path is None:
        path = config_file('servobot_lab', CONFIG_FILE)
    path = pathlib.Path(path)
    data = yaml_files.load_file(path)
    return ModelConfig.from_dict(data, path.name)


# --------------------------------------------------------------------------------------------
# One robot's parameters, deviations included

# columns of RobotParams.legs
L_HIP_X, L_HIP_Y, L_SIDE, L_REACH, L_DEPTH, L_FRICTION, L_H0, L_H1, L_V0, L_V1, L_HRATE, \
    L_VRATE = range(12)
LEG_COLUMNS = 12
# RobotParams.scalars
S_LIFT_PER_DEG, S_STIFFNESS, S_WEIGHT, S_SLIP_MEAN, S_SLIP_SD, S_SUBSTEP = range(6)
SCALARS = 6


@dataclasses.dataclass(frozen=True)
class Deviations:
    """A robot's own small differences from the nominal ServoBot, as drawn from its seed."""

    seed: int
    trims: tuple        # degrees, per servo in frames' order: (leg, vertical/horizontal)
    slew: tuple         # relative slew-rate deviation, per servo, same order
    long_leg: int       # leg index whose leg is longer, -1 if none
    long_leg_by: float  # units
    friction: tuple     # relative foot-pad friction deviation, per leg

    def describe(self):
        trims = ', '.join(f'{t:+.1f}' for t in self.trims)
        slew = ', '.join(f'{100 * s:+.0f}' for s in self.slew)
        friction = ', '.join(f'{100 * f:+.0f}' for f in self.friction)
        leg = (f'leg {self.long_leg} longer by {self.long_leg_by * 10:.1f} mm'
               if self.long_leg >= 0 else 'no long leg')
        return (f'seed {self.seed}: trims (deg, legs 0..5 vertical/horizontal) [{trims}]; '
                f'slew (%) [{slew}]; {leg}; foot friction (%) [{friction}]')


NO_DEVIATIONS = Deviations(seed=0, trims=(0.0,) * 12, slew=(0.0,) * 12, long_leg=-1,
                           long_leg_by=0.0, friction=(0.0,) * 6)


def draw_deviations(config: ModelConfig, seed) -> Deviations:
    """The deviations of the robot built with `seed`, drawn in the YAML's documented order."""
    seed = check_seed(seed)
    rng = np.random.default_rng(seed)
    trims = rng.normal(0.0, config.trim_sd, 12)
    slew = np.clip(rng.normal(0.0, config.slew_sd, 12), -0.5, 0.5)
    long_leg = int(rng.integers(0, LEGS))
    friction = np.clip(rng.normal(0.0, config.friction_sd, LEGS), -0.5, 0.5)
    return Deviations(seed=seed, trims=tuple(float(t) for t in trims),
                      slew=tuple(float(s) for s in slew), long_leg=long_leg,
                      long_leg_by=config.long_leg, friction=tuple(float(f) for f in friction))


@dataclasses.dataclass(frozen=True, eq=False)
class RobotParams:
    """What the kernel needs of one robot: per-leg rows and scalars (arena units, degrees)."""

    name: str
    config: ModelConfig
    deviations: Deviations
    legs: np.ndarray      # (6, LEG_COLUMNS)
    scalars: np.ndarray   # (SCALARS,)
    noise_seed: int

    def describe(self):
        return f'robot {self.name}: {self.deviations.describe()}'


def robot_params(config=None, robot='a', deviations=True, noise_seed=None) -> RobotParams:
    """Parameters of lab robot 'a' or 'b' (its seed from the YAML), or of `robot` given as an
    integer seed. deviations: True = drawn from the seed, False = the nominal robot (no trims,
    spread or long leg), or a Deviations to build. noise_seed: seed of the foot-slip draws
    (default: the robot's seed)."""
    config = load_model_config() if config is None else config
    if isinstance(robot, str):
        if robot not in config.seeds:
            raise ValueError(f"robot must be 'a', 'b' or an integer seed, got {robot!r}")
        name, seed = robot, config.seeds[robot]
    else:
        seed = check_seed(robot, 'robot seed')
        name = f'seed {seed}'
    if isinstance(deviations, Deviations):
        dev = deviations
    elif deviations:
        dev = draw_deviations(config, seed)
    else:
        dev = dataclasses.replace(NO_DEVIATIONS, seed=seed)
    noise_seed = seed if noise_seed is None else check_seed(noise_seed, 'noise_seed')
    rate = 60.0 / config.seconds_per_60deg   # deg/s
    half = config.travel / 2.0
    legs = np.zeros((LEGS, LEG_COLUMNS))
    for leg in range(LEGS):
        row = legs[leg]
        row[L_HIP_X] = config.hip_spacing * (1 - leg // 2)   # front, middle, rear
        row[L_SIDE] = 1.0 if leg in frames.LEFT_LEGS else -1.0
        row[L_HIP_Y] = row[L_SIDE] * config.hip_offset
        longer = config.long_leg if leg == dev.long_leg else 0.0
        row[L_REACH] = config.leg_reach + longer
        row[L_DEPTH] = longer
        row[L_FRICTION] = config.friction * (1.0 + dev.friction[leg])
        v_trim = dev.trims[2 * leg + frames.VERTICAL]
        h_trim = dev.trims[2 * leg + frames.HORIZONTAL]
        # horizontal: bit 0 = foot reaching forward, bit 1 = swept back (end of power stroke)
        row[L_H0], row[L_H1] = half + h_trim, -half + h_trim
        # vertical: bit 0 = down, bit 1 = lifted; a trim raises (or lowers) both ends
        row[L_V0], row[L_V1] = v_trim, config.travel + v_trim
        row[L_VRATE] = rate * (1.0 + dev.slew[2 * leg + frames.VERTICAL])
        row[L_HRATE] = rate * (1.0 + dev.slew[2 * leg + frames.HORIZONTAL])
    scalars = np.zeros(SCALARS)
    scalars[S_LIFT_PER_DEG] = config.lift / config.travel
    scalars[S_STIFFNESS] = config.stiffness
    scalars[S_WEIGHT] = config.weight
    scalars[S_SLIP_MEAN] = config.slip_mean
    scalars[S_SLIP_SD] = config.slip_sd
    scalars[S_SUBSTEP] = config.substep
    legs.flags.writeable = False
    scalars.flags.writeable = False
    return RobotParams(name=name, config=config, deviations=dev, legs=legs, scalars=scalars,
                       noise_seed=noise_seed)


# --------------------------------------------------------------------------------------------
# The kernel. State vector layout:
X, Y, HEADING = 0, 1, 2
PHI = 3            # 6 horizontal servo angles, deg (0 = leg straight out, + = foot forward)
PSI = PHI + LEGS   # 6 vertical servo angles, deg (0 = down end of a leg without trim)
SLIP = PSI + LEGS  # 6 current slip fractions
FALLS = SLIP + LEGS   # 6 footfall counters
LOADED = FALLS + LEGS  # 6 flags: foot carried load at the last step
STATE_SIZE = LOADED + LEGS

_MASK64 = (1 << 64) - 1


@numba.njit(cache=True)
def _splitmix(x):
    x = (x + np.uint64(0x9E3779B97F4A7C15))
    z = x
    z = (z ^ (z >> np.uint64(30))) * np.uint64(0xBF58476D1CE4E5B9)
    z = (z ^ (z >> np.uint64(27))) * np.uint64(0x94D049BB133111EB)
    return z ^ (z >> np.uint64(31))


@numba.njit(cache=True)
def _normal(seed, leg, count):
    """A standard normal draw that depends only on (seed, leg, footfall count)."""
    key = _splitmix(np.uint64(seed) ^ _splitmix(np.uint64(leg * 1000003 + 7)
                                                 ^ _splitmix(np.uint64(count))))
    a = _splitmix(key)
    b = _splitmix(a)
    u1 = ((a >> np.uint64(11)) + np.uint64(1)) * (1.0 / 9007199254740993.0)
    u2 = (b >> np.uint64(11)) * (1.0 / 9007199254740992.0)
    return math.sqrt(-2.0 * math.log(u1)) * math.cos(2.0 * math.pi * u2)


@numba.njit(cache=True)
def _draw_slip(st, legs, scalars, seed, leg):
    s = scalars[S_SLIP_MEAN] + scalars[S_SLIP_SD] * _normal(seed, leg, int(st[FALLS + leg]))
    st[SLIP + leg] = min(max(s, 0.0), 0.5)


@numba.njit(cache=True)
def _loads(st, legs, scalars, loads):
    """Foot loads (N) from the legs' compliance: the body settles until the springs of the feet
    it touches carry its weight. A foot's depth below the body is its leg length minus its lift."""
    depth = np.empty(LEGS)
    for i in range(LEGS):
        depth[i] = legs[i, L_DEPTH] - scalars[S_LIFT_PER_DEG] * st[PSI + i]
    order = np.argsort(-depth)
    k = scalars[S_STIFFNESS]
    w = scalars[S_WEIGHT]
    total = 0.0
    ground = 0.0
    for n in range(1, LEGS + 1):
        total += depth[order[n - 1]]
        ground = (total - w / k) / n
        if n == LEGS or depth[order[n]] <= ground:
            break
    for i in range(LEGS):
        loads[i] = k * (depth[i] - ground) if depth[i] > ground else 0.0


@numba.njit(cache=True)
def _feet(st, legs, fx, fy):
    for i in range(LEGS):
        phi = math.radians(st[PHI + i])
        fx[i] = legs[i, L_HIP_X] + legs[i, L_REACH] * math.sin(phi)
        fy[i] = legs[i, L_HIP_Y] + legs[i, L_SIDE] * legs[i, L_REACH] * math.cos(phi)


@numba.njit(cache=True)
def _pulse(servos, duration, st, legs, scalars, seed):
    """Hold activation `servos` for `duration` s; updates the state, returns (dx, dy, dheading)
    of the body in the world frame."""
    h_target = np.empty(LEGS)
    v_target = np.empty(LEGS)
    for i in range(LEGS):
        v_bit = (servos >> (11 - 2 * i)) & 1
        h_bit = (servos >> (10 - 2 * i)) & 1
        h_target[i] = legs[i, L_H1] if h_bit else legs[i, L_H0]
        v_target[i] = legs[i, L_V1] if v_bit else legs[i, L_V0]
    steps = max(1, int(math.ceil(duration / scalars[S_SUBSTEP] - 1e-9)))
    dt = duration / steps
    x0, y0, h0 = st[X], st[Y], st[HEADING]
    loads = np.empty(LEGS)
    px = np.empty(LEGS)
    py = np.empty(LEGS)
    qx = np.empty(LEGS)
    qy = np.empty(LEGS)
    for _ in range(steps):
        _loads(st, legs, scalars, loads)
        for i in range(LEGS):
            loaded = loads[i] > 0.0
            if loaded and st[LOADED + i] == 0.0:   # a footfall: a new patch of floor
                st[FALLS + i] += 1.0
                _draw_slip(st, legs, scalars, seed, i)
            st[LOADED + i] = 1.0 if loaded else 0.0
        _feet(st, legs, qx, qy)
        for i in range(LEGS):
            dh = h_target[i] - st[PHI + i]
            step = legs[i, L_HRATE] * dt
            st[PHI + i] += min(max(dh, -step), step)
            dv = v_target[i] - st[PSI + i]
            step = legs[i, L_VRATE] * dt
            st[PSI + i] += min(max(dv, -step), step)
        _feet(st, legs, px, py)
        # weighted least squares: the rigid motion taking the feet's new body-frame positions p
        # onto their ground points q (where they were, less the slip along the stroke)
        wsum = 0.0
        cpx = cpy = cqx = cqy = 0.0
        for i in range(LEGS):
            wi = loads[i] * legs[i, L_FRICTION]
            s = st[SLIP + i]
            qx[i] += s * (px[i] - qx[i])
            qy[i] += s * (py[i] - qy[i])
            wsum += wi
            cpx += wi * px[i]
            cpy += wi * py[i]
            cqx += wi * qx[i]
            cqy += wi * qy[i]
        if wsum <= 0.0:
            continue
        cpx /= wsum
        cpy /= wsum
        cqx /= wsum
        cqy /= wsum
        a = 0.0
        b = 0.0
        for i in range(LEGS):
            wi = loads[i] * legs[i, L_FRICTION]
            ax = px[i] - cpx
            ay = py[i] - cpy
            bx = qx[i] - cqx
            by = qy[i] - cqy
            a += wi * (ax * bx + ay * by)
            b += wi * (ax * by - ay * bx)
        angle = math.atan2(b, a)
        c = math.cos(angle)
        s = math.sin(angle)
        tx = cqx - (c * cpx - s * cpy)
        ty = cqy - (s * cpx + c * cpy)
        ch = math.cos(st[HEADING])
        sh = math.sin(st[HEADING])
        st[X] += ch * tx - sh * ty
        st[Y] += sh * tx + ch * ty
        st[HEADING] += angle
    return st[X] - x0, st[Y] - y0, st[HEADING] - h0


@numba.njit(cache=True)
def _walk(frames_, durations, st, legs, scalars, seed, poses):
    """Run many pulses; poses[k] = (x, y, heading) after pulse k."""
    for k in range(frames_.shape[0]):
        _pulse(frames_[k], durations[k], st, legs, scalars, seed)
        poses[k, 0] = st[X]
        poses[k, 1] = st[Y]
        poses[k, 2] = st[HEADING]


def settle_state(params: RobotParams, servos: int, st=None):
    """A state with every servo at the end `servos` commands (legs at rest there)."""
    st = np.zeros(STATE_SIZE) if st is None else st
    legs = params.legs
    for i in range(LEGS):
        v_bit = (servos >> (11 - 2 * i)) & 1
        h_bit = (servos >> (10 - 2 * i)) & 1
        st[PHI + i] = legs[i, L_H1] if h_bit else legs[i, L_H0]
        st[PSI + i] = legs[i, L_V1] if v_bit else legs[i, L_V0]
    return st


class LegModel:
    """One virtual ServoBot: its servos, feet and body pose (arena units, radians)."""

    def __init__(self, params: RobotParams, pose=(0.0, 0.0, 0.0), rest=None):
        if not isinstance(params, RobotParams):
            raise ValueError(f'params must be RobotParams, got {type(params).__name__}')
        self.params = params
        self.stand_still = frames.load_gait_table().stand_still if rest is None else rest
        self.state = np.zeros(STATE_SIZE)
        self.rest()
        self.set_pose(*pose)

    def rest(self, servos=None):
        """Put every servo at rest on `servos` (default: the stand-still frame), feet down."""
        servos = self.stand_still if servos is None else frames.check_servos(servos)
        settle_state(self.params, servos, self.state)
        for i in range(LEGS):   # the settled feet are where they stand: no footfall to come
            self.state[LOADED + i] = 0.0
        loads = np.empty(LEGS)
        _loads(self.state, self.params.legs, self.params.scalars, loads)
        for i in range(LEGS):
            if loads[i] > 0.0:
                self.state[LOADED + i] = 1.0
                self.state[FALLS + i] += 1.0
                _draw_slip(self.state, self.params.legs, self.params.scalars,
                           self.params.noise_seed, i)

    def set_pose(self, x, y, heading):
        for value, name in ((x, 'x'), (y, 'y'), (heading, 'heading')):
            if isinstance(value, bool) or not isinstance(value, (int, float, np.floating)) \
                    or not math.isfinite(value):
                raise ValueError(f'pose.{name} must be a finite number, got {value!r}')
        self.state[X], self.state[Y], self.state[HEADING] = float(x), float(y), float(heading)

    @property
    def pose(self):
        return float(self.state[X]), float(self.state[Y]), float(self.state[HEADING])

    def pulse(self, servos: int, duration: float):
        """Hold `servos` for `duration` s (clipped to PULSE_S_MAX); returns the body's world
        displacement (dx, dy, dheading)."""
        duration = min(max(float(duration), 0.0), PULSE_S_MAX)
        if duration <= 0.0:
            return 0.0, 0.0, 0.0
        return _pulse(int(servos), duration, self.state, self.params.legs, self.params.scalars,
                      self.params.noise_seed)

    def walk(self, frames_, duration):
        """Run a sequence of activations, each held `duration` s (a number or one per frame);
        returns the poses (n, 3) after each pulse."""
        frames_ = np.asarray(frames_, dtype=np.int64)
        durations = np.broadcast_to(np.clip(np.asarray(duration, dtype=np.float64), 0.0,
                                            PULSE_S_MAX), frames_.shape).copy()
        poses = np.empty((frames_.shape[0], 3))
        _walk(frames_, durations, self.state, self.params.legs, self.params.scalars,
              self.params.noise_seed, poses)
        return poses

    def copy(self):
        other = LegModel.__new__(LegModel)
        other.params = self.params
        other.stand_still = self.stand_still
        other.state = self.state.copy()
        return other


def warmup():
    """Compile (or load from numba's cache) the kernel."""
    params = robot_params(robot='a', deviations=False)
    model = LegModel(params)
    model.pulse(model.stand_still, 0.025)
    model.walk([model.stand_still], 0.025)

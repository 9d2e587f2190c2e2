"""12-bit activation frames: the servo/leg bit mapping, the tripod gait cycle and its turns.

doc/hardware.md, "Activation frames", gives what this module implements: the bit layout and
meaning of an activation (`servo_bit`, `bits_of`), the tripod gait cycle (`GaitTable`, from
config/tripod_gait.yaml) and its turns, whose dropped pulses open each step (`lift_starts`,
`GaitTable.steps`) and are shared between the steps (`dropped_pulses`), and its speed levels,
which take pulses from every leg by the same rule ("Speed levels"). An activation is an int of
12 bits (bit 0 = LSB), one per servo, held for one pulse. No rclpy here.
"""
import math
import pathlib

from servobot_sim import genes, yaml_files
from servobot_sim.resources import config_file

SERVOS = 12
LEGS = 6
SERVO_MASK = (1 << SERVOS) - 1
VERTICAL = 0
HORIZONTAL = 1
SERVO_NAMES = ('vertical', 'horizontal')
RIGHT_LEGS = (0, 2, 4)
LEFT_LEGS = (1, 3, 5)
PULSES_PER_CYCLE = genes.PULSES_PER_CYCLE
GAIT_FILE = 'tripod_gait.yaml'


def servo_bit(leg: int, servo: int) -> int:
    """Bit index (0 = LSB) of a leg's vertical (0) or horizontal (1) servo."""
    if not 0 <= leg < LEGS:
        raise ValueError(f'leg = {leg} is out of range 0..{LEGS - 1}')
    if servo not in (VERTICAL, HORIZONTAL):
        raise ValueError(f'servo = {servo} must be {VERTICAL} (vertical) or {HORIZONTAL} '
                         '(horizontal)')
    return SERVOS - 1 - (2 * leg + servo)


def servo_mask(leg: int, servo: int) -> int:
    return 1 << servo_bit(leg, servo)


def legs_mask(legs, servos=(VERTICAL, HORIZONTAL)) -> int:
    """Mask of the given servos of the given legs."""
    mask = 0
    for leg in legs:
        for servo in servos:
            mask |= servo_mask(leg, servo)
    return mask


RIGHT_MASK = legs_mask(RIGHT_LEGS)
LEFT_MASK = legs_mask(LEFT_LEGS)
VERTICAL_MASK = legs_mask(range(LEGS), (VERTICAL,))
HORIZONTAL_MASK = legs_mask(range(LEGS), (HORIZONTAL,))


def servo_of_bit(bit: int) -> tuple:
    """(leg, servo) driven by bit index `bit` (0 = LSB)."""
    if not 0 <= bit < SERVOS:
        raise ValueError(f'bit = {bit} is out of range 0..{SERVOS - 1}')
    char = SERVOS - 1 - bit
    return char // 2, char % 2


def bits_of(servos: int) -> str:
    """The 12-character string of a frame, in the paper's order (first character = bit 11)."""
    check_servos(servos)
    return format(servos, '012b')


def frame_from_bits(text, field: str = 'bits') -> int:
    """Parse a 12-character string of 0s and 1s (the paper's notation) into a frame."""
    if not isinstance(text, str) or len(text) != SERVOS or set(text) - {'0', '1'}:
        raise ValueError(f'{field} must be a quoted {SERVOS}-character string of 0s and 1s, '
                         f'got {text!r}')
    return int(text, 2)


def check_servos(servos, field: str = 'servos') -> int:
    if isinstance(servos, bool) or not isinstance(servos, int) or not 0 <= servos <= SERVO_MASK:
        raise ValueError(f'{field} must be an integer in 0..{SERVO_MASK}, got {servos!r}')
    return servos


def dropped_pulses(dropped: int, steps) -> tuple:
    """Pulse indices on which a side gets no new activation: the first pulses of each step.

    `steps` are (start, length) of the cycle's steps; `dropped` is split between them in
    proportion to their lengths (largest remainders, earlier steps first on ties), at most a
    step's length each.
    """
    steps = tuple(steps)
    pulses = sum(length for _, length in steps)
    if not 0 <= dropped <= pulses:
        raise ValueError(f'dropped = {dropped} is out of range 0..{pulses}')
    shares = [dropped * length / pulses for _, length in steps]
    counts = [math.floor(s) for s in shares]
    order = sorted(range(len(steps)), key=lambda i: (counts[i] - shares[i], i))
    for i in order[:dropped - sum(counts)]:
        counts[i] += 1
    return tuple(sorted(p for (start, _), k in zip(steps, counts)
                        for p in range(start, start + k)))


def lift_starts(cycle) -> tuple:
    """Pulses at which some foot is lifted that was down on the pulse before (cyclically)."""
    return tuple(p for p, servos in enumerate(cycle)
                 if servos & VERTICAL_MASK & ~cycle[p - 1])


def side_dropped(gait) -> tuple:
    """Pulses of the cycle on which (right, left) legs get no new activation, for gait code
    `gait`: the turn's inner side loses |turn - 16|, and at speed level s every leg loses
    genes.SPEED_PULSES * s more."""
    gait = genes.check_gait(gait)
    turn, speed = genes.gait_turn(gait), genes.gait_speed(gait)
    if turn == genes.TURN_STAND_STILL:
        return (PULSES_PER_CYCLE, PULSES_PER_CYCLE)
    slower = genes.SPEED_PULSES * speed
    return tuple(PULSES_PER_CYCLE - side + slower for side in genes.side_pulses(turn))


class GaitTable:
    """The 29 frames of every gait code (a turn 0..31 at a speed level 0..3), built from the
    base tripod cycle."""

    def __init__(self, activations, stand_still: int, source: str = 'gait table'):
        self.source = source
        self.activations = tuple((check_servos(s, f'{source}: activation servos'), int(h))
                                 for s, h in activations)
        self.stand_still = check_servos(stand_still, f'{source}: stand_still')
        base = []
        for servos, hold in self.activations:
            base.extend([servos] * hold)
        if len(base) != PULSES_PER_CYCLE:
            raise ValueError(f'{source}: activations: hold counts sum to {len(base)}, must sum '
                             f'to {PULSES_PER_CYCLE} (pulses per gait cycle)')
        self.base_cycle = tuple(base)
        starts = lift_starts(self.base_cycle) or (0,)
        ends = starts[1:] + (starts[0] + PULSES_PER_CYCLE,)
        # (start, length) of each step; a step that wraps round the cycle's end is kept whole
        self.steps = tuple((start, end - start) for start, end in zip(starts, ends))
        self._cycles = {}
        self._schedules = {}

    def schedule(self, gait: int) -> tuple:
        """Per pulse, (right side steps, left side steps) for gait code `gait`."""
        gait = genes.check_gait(gait)
        if gait not in self._schedules:
            right, left = side_dropped(gait)
            right_off = {p % PULSES_PER_CYCLE for p in dropped_pulses(right, self.steps)}
            left_off = {p % PULSES_PER_CYCLE for p in dropped_pulses(left, self.steps)}
            self._schedules[gait] = tuple((p not in right_off, p not in left_off)
                                          for p in range(PULSES_PER_CYCLE))
        return self._schedules[gait]

    def cycle(self, gait: int) -> tuple:
        """The 29 frames of gait code `gait` (0 = stand still, 16 = straight, see Gene.msg;
        at speed level s, gait + 32 * s: genes.gait_code)."""
        gait = genes.check_gait(gait)
        if gait not in self._cycles:
            if gait == genes.TURN_STAND_STILL:
                frames = (self.stand_still,) * PULSES_PER_CYCLE
            else:
                frames = []
                previous = self.base_cycle[-1]  # the rest pose the cycle starts from
                for servos, steps in zip(self.base_cycle, self.schedule(gait)):
                    for side_steps, side in zip(steps, (RIGHT_MASK, LEFT_MASK)):
                        if not side_steps:
                            servos = (servos & ~side) | (previous & side)  # holds its last
                    frames.append(servos)
                    previous = servos
                frames = tuple(frames)
            self._cycles[gait] = frames
        return self._cycles[gait]

    def lift_pulses(self, gait: int) -> tuple:
        """(right, left): the pulses on which a side's stepping feet are lifted, summed over
        the cycle's steps (the straight gait at speed 0: 6 per step, 12)."""
        cycle = self.cycle(gait)
        out = []
        for side in (RIGHT_LEGS, LEFT_LEGS):
            total = 0
            for start, length in self.steps:
                pulses = [(start + k) % PULSES_PER_CYCLE for k in range(length)]
                stepping = [leg for leg in side if any(
                    self.base_cycle[p] & servo_mask(leg, VERTICAL) for p in pulses)]
                total += sum(1 for p in pulses
                             if any(cycle[p] & servo_mask(leg, VERTICAL) for leg in stepping))
            out.append(total)
        return tuple(out)


_TOP_KEYS = {'stand_still': 'a 12-character bit string', 'activations': 'a list'}
_ACTIVATION_KEYS = ('bits', 'hold', 'name')


def gait_table_from_dict(data, source: str = GAIT_FILE) -> GaitTable:
    """Validate the YAML document of a gait table; ValueError names the key and allowed range."""
    if not isinstance(data, dict):
        raise ValueError(f'{source}: must be a mapping with keys {", ".join(_TOP_KEYS)}')
    for key in data:
        if key not in _TOP_KEYS:
            raise ValueError(f'{source}: unknown key {key!r} (allowed: {", ".join(_TOP_KEYS)})')
    for key, what in _TOP_KEYS.items():
        if key not in data:
            raise ValueError(f'{source}: missing key {key!r} ({what})')
    stand_still = frame_from_bits(data['stand_still'], f'{source}: stand_still')
    if stand_still & VERTICAL_MASK:
        raise ValueError(f'{source}: stand_still = {data["stand_still"]!r} must have every '
                         'vertical servo bit (characters 0, 2, 4, 6, 8, 10) 0: all feet down')
    acts = data['activations']
    if not isinstance(acts, list) or not acts:
        raise ValueError(f'{source}: activations must be a non-empty list of '
                         '{bits, hold, name} mappings')
    activations = []
    for i, act in enumerate(acts):
        field = f'{source}: activations[{i}]'
        if not isinstance(act, dict):
            raise ValueError(f'{field} must be a mapping with keys {", ".join(_ACTIVATION_KEYS)}')
        for key in act:
            if key not in _ACTIVATION_KEYS:
                raise ValueError(f'{field}: unknown key {key!r} '
                                 f'(allowed: {", ".join(_ACTIVATION_KEYS)})')
        for key in ('bits', 'hold'):
            if key not in act:
                raise ValueError(f'{field}: missing key {key!r}')
        servos = frame_from_bits(act['bits'], f'{field}.bits')
        hold = act['hold']
        if isinstance(hold, bool) or not isinstance(hold, int) \
                or not 1 <= hold <= PULSES_PER_CYCLE:
            raise ValueError(f'{field}.hold must be an integer in 1..{PULSES_PER_CYCLE}, '
                             f'got {hold!r}')
        if 'name' in act and not isinstance(act['name'], str):
            raise ValueError(f'{field}.name must be a string, got {act["name"]!r}')
        activations.append((servos, hold))
    return GaitTable(activations, stand_still, source)


def load_gait_table(path=None) -> GaitTable:
    """Load and validate config/tripod_gait.yaml (or `path`)."""
    if path is None:
        path = config_file('servobot_bridge', GAIT_FILE)
    path = pathlib.Path(path)
    data = yaml_files.load_file(path)
    return gait_table_from_dict(data, path.name)

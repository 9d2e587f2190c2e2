"""CGA genes, their layouts and the cycle controller that runs them: the one implementation.

A chromosome is held as a uint8 array of shape (cycles, genes per cycle, fields): cycle
(approach, push), gene, and the gene's fields. Its `Layout` names the fields and their bits:
the paper's layout (the default) is a 5-bit turn and 5-bit repetitions, shape (2, 9, 2); the
speed layout adds a 2-bit speed level per gene; the regain layouts add a third cycle, regain
(doc/evolution.md, "Chromosome layouts"). A gait is a turn at a speed level, indexed by its
code (`gait_code`): at speed 0 the code is the turn, so the paper's layout runs exactly as
before. The simulator's reference model, the evolver and the serial bridge all use this
module; the batch kernel compiles `switch_cycle` and re-implements the rest of
`CycleController` in numba, and a test holds the two equal. No rclpy here.
"""
import dataclasses
import math

import numpy as np

CYCLES = 2                  # the paper's layout; a regain layout has a third (Layout.cycles)
GENES_PER_CYCLE = 9
APPROACH = 0
PUSH = 1
REGAIN = 2                  # the regain layouts' third cycle (doc/evolution.md)
TURN = 0
REPETITIONS = 1
GENOME_SHAPE = (CYCLES, GENES_PER_CYCLE, 2)

TURN_STAND_STILL = 0
TURN_STRAIGHT = 16
TURN_MAX = 31
REPETITIONS_MAX = 31
PULSES_PER_CYCLE = 29
TURN_LEVELS = TURN_MAX - TURN_STRAIGHT  # 15 left turns, 15 right turns

CYCLE_NAMES = ('approach', 'push')
REGAIN_CYCLE_NAMES = CYCLE_NAMES + ('regain',)

# The regain trigger: push-cycle gait cycles without a bumper contact before the regain cycle
# starts. On the lab, pushing closes the bumper every cycle (gaps of 2 at most) and a robot that
# slipped off leaves the arena about 13 cycles later (doc/evolution.md, "The regain cycle").
REGAIN_AFTER = 3
REGAIN_AFTER_MAX = 31

# Speed variation (the paper's future work): at speed level s every leg gets SPEED_PULSES * s
# fewer of the cycle's pulses of motion (frames.py, doc/hardware.md "Speed levels").
SPEED = 2                     # the speed field's index in a gene of the speed layout
SPEED_MAX = 3
SPEED_LEVELS = SPEED_MAX + 1
SPEED_PULSES = 2              # even, so that both steps of the cycle lose the same
GAIT_CODES = (TURN_MAX + 1) * SPEED_LEVELS   # gait codes 0..127: turn + 32 * speed


def gait_code(turn, speed=0) -> int:
    """The index of gait `turn` at speed level `speed` (stand still is 0 at every speed)."""
    turn, speed = check_turn(turn), check_speed(speed)
    return 0 if turn == TURN_STAND_STILL else turn + (TURN_MAX + 1) * speed


def gait_turn(code) -> int:
    """The turn (Gene.turn, 0..31) of a gait code."""
    return int(code) % (TURN_MAX + 1)


def gait_speed(code) -> int:
    """The speed level (0..3) of a gait code."""
    return int(code) // (TURN_MAX + 1)


def gait_label(code) -> str:
    """A gait code for people: '16', or '16 at speed 2'."""
    speed = gait_speed(code)
    return f'{gait_turn(code)}' + (f' at speed {speed}' if speed else '')


def check_gait(code, field: str = 'gait') -> int:
    """Return a gait code as an int, or raise ValueError naming the field and the range."""
    code = _check_int(code, field, 0, GAIT_CODES - 1)
    if gait_turn(code) == TURN_STAND_STILL and code:
        raise ValueError(f'{field} = {code}: stand still is gait 0 at every speed')
    return code


def check_speed(speed, field: str = 'speed') -> int:
    """Return `speed` as an int, or raise ValueError naming the field and the range 0..3."""
    return _check_int(speed, field, 0, SPEED_MAX)


@dataclasses.dataclass(frozen=True)
class Layout:
    """A chromosome's shape: its cycles, genes per cycle, and each gene's fields (name, bits).

    The CGA's bit string is every field of every gene in order, most significant bit first.
    A field's values are 0..2**bits - 1.
    """

    name: str
    fields: tuple = (('turn', 5), ('repetitions', 5))
    cycles: tuple = CYCLE_NAMES
    genes_per_cycle: int = 9
    description: str = ''
    regain_after: int = 0   # N of the regain trigger; 0 for a layout without a regain cycle

    def __post_init__(self):
        if self.cycles not in (CYCLE_NAMES, REGAIN_CYCLE_NAMES):
            raise ValueError(f'layout {self.name}: cycles must be {CYCLE_NAMES} or '
                             f'{REGAIN_CYCLE_NAMES}, got {self.cycles}')
        if self.regain:
            if isinstance(self.regain_after, bool) or not isinstance(self.regain_after, int) \
                    or not 1 <= self.regain_after <= REGAIN_AFTER_MAX:
                raise ValueError(f'layout {self.name}: regain_after = {self.regain_after!r} is '
                                 f'out of range 1..{REGAIN_AFTER_MAX} gait cycles')
        elif self.regain_after != 0:
            raise ValueError(f'layout {self.name}: regain_after = {self.regain_after!r} needs '
                             'a regain cycle')

    @property
    def shape(self):
        return (len(self.cycles), self.genes_per_cycle, len(self.fields))

    @property
    def field_names(self):
        return tuple(name for name, _ in self.fields)

    @property
    def gene_bits(self):
        return sum(bits for _, bits in self.fields)

    @property
    def bits(self):
        """Bits of one robot's chromosome (the paper's: 180)."""
        return len(self.cycles) * self.genes_per_cycle * self.gene_bits

    @property
    def limits(self):
        return tuple((1 << bits) - 1 for _, bits in self.fields)

    @property
    def speed(self):
        """True if each gene carries a speed level."""
        return 'speed' in self.field_names

    @property
    def regain(self):
        """True if the layout has the regain cycle. Its contact is then the bumper's rule
        (kernel_helpers.bumper_closed) in the model too, so that the trigger means the same
        in the model and on a robot."""
        return len(self.cycles) > REGAIN


PAPER = Layout('paper', description="the paper's gene: 5-bit turn, 5-bit repetitions "
                                   '(180 bits)')
SPEED_LAYOUT = Layout('speed', fields=(('turn', 5), ('repetitions', 5), ('speed', 2)),
                      description='each gene also runs its gait at a speed level 0..3 '
                                  '(216 bits)')
REGAIN_LAYOUT = Layout('regain', cycles=REGAIN_CYCLE_NAMES, regain_after=REGAIN_AFTER,
                       description=f'a third cycle, regain, runs after {REGAIN_AFTER} push '
                                   'gait cycles without a bumper contact (270 bits)')
SPEED_REGAIN_LAYOUT = Layout('speed_regain', fields=SPEED_LAYOUT.fields,
                             cycles=REGAIN_CYCLE_NAMES, regain_after=REGAIN_AFTER,
                             description='the speed layout with the regain cycle (324 bits)')
LAYOUTS = {layout.name: layout for layout in (PAPER, SPEED_LAYOUT, REGAIN_LAYOUT,
                                              SPEED_REGAIN_LAYOUT)}
DEFAULT_LAYOUT = PAPER.name


def layout_named(name, field: str = 'layout') -> Layout:
    """The Layout called `name` ('' = the paper's, as files and messages from before layouts
    hold); ValueError names the field and the layouts there are."""
    if isinstance(name, Layout):
        return name
    if name in ('', None):
        return PAPER
    if name not in LAYOUTS:
        raise ValueError(f'{field} = {name!r} is not a chromosome layout; one of '
                         f'{", ".join(LAYOUTS)}')
    return LAYOUTS[name]


def layout_of(genes, field: str = 'genes') -> Layout:
    """The layout whose shape a chromosome (or a batch) has; ValueError if none has it."""
    shape = np.shape(genes)[-3:]
    for layout in LAYOUTS.values():
        if shape == layout.shape:
            return layout
    raise ValueError(f'{field} must have shape (..., C, {GENES_PER_CYCLE}, F): C cycles of '
                     f'{GENES_PER_CYCLE} genes of F fields, '
                     + '; '.join(f'{lay.shape[0]} x {lay.shape[2]} ({", ".join(lay.cycles)}; '
                                 f'{", ".join(lay.field_names)}: layout {lay.name})'
                                 for lay in LAYOUTS.values())
                     + f'; got shape {np.shape(genes)}')


def check_layout(genes, layout, field: str = 'genes') -> Layout:
    """The chromosome's layout, which must be `layout` (the reader's): ValueError names both."""
    expected = layout_named(layout)
    found = layout_of(genes, field)
    if found != expected:
        raise ValueError(f'{field} has layout {found.name} ({", ".join(found.field_names)}), '
                         f'expected layout {expected.name} ({", ".join(expected.field_names)})')
    return found


def side_pulses(turn: int) -> tuple:
    """Pulses of the gait cycle given to (right legs 0,2,4; left legs 1,3,5) for gait `turn`.

    The inner side of a turn gets PULSES_PER_CYCLE - |level| pulses, so 28 (gentlest) down to
    14 (sharpest); the paper's example of 15 of 29 pulses lies in that range.
    """
    check_turn(turn)
    if turn == TURN_STAND_STILL:
        return (0, 0)
    level = turn - TURN_STRAIGHT
    right = PULSES_PER_CYCLE - max(level, 0)
    left = PULSES_PER_CYCLE - max(-level, 0)
    return (right, left)


def check_turn(turn, field: str = 'turn') -> int:
    """Return `turn` as an int, or raise ValueError naming the field and the range 0..31."""
    return _check_int(turn, field, 0, TURN_MAX)


def check_repetitions(repetitions, field: str = 'repetitions') -> int:
    """Return `repetitions` as an int, or raise ValueError naming the field and the range 0..31."""
    return _check_int(repetitions, field, 0, REPETITIONS_MAX)


def _check_int(value, field, low, high):
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, np.integer, float)):
        raise ValueError(f'{field} must be an integer in {low}..{high}, got {value!r}')
    if isinstance(value, float) and (not math.isfinite(value) or value != int(value)):
        raise ValueError(f'{field} must be an integer in {low}..{high}, got {value!r}')
    if not low <= value <= high:
        raise ValueError(f'{field} = {value} is out of range {low}..{high}')
    return int(value)


def validate_genes(genes, field: str = 'genes', layout=None) -> np.ndarray:
    """Check a chromosome (or a batch of them) and return it as uint8 of shape (..., 2, 9, F).

    layout: the Layout (or name) it must have; None: any layout, found from its shape. Raises
    ValueError naming the first bad element, e.g. 'genes[push][3].turn = 40 is out of range
    0..31'.
    """
    arr = np.asarray(genes)
    if arr.ndim < 3:
        layout_of(arr, field)   # raises, naming the shapes there are
    found = layout_of(arr, field) if layout is None else check_layout(arr, layout, field)
    if arr.dtype.kind == 'f':
        bad = ~np.isfinite(arr) | (arr != np.round(arr))
        if bad.any():
            idx = tuple(int(i) for i in np.argwhere(bad)[0])
            raise ValueError(f'{_gene_field(field, idx, found)} must be an integer, '
                             f'got {arr[idx]!r}')
    elif arr.dtype.kind not in 'iub':
        raise ValueError(f'{field} must hold integers, got dtype {arr.dtype}')
    limits = np.array(found.limits)
    bad = (arr < 0) | (arr > limits)
    if bad.any():
        idx = tuple(int(i) for i in np.argwhere(bad)[0])
        value = arr[idx]
        value = int(value) if float(value).is_integer() else value
        raise ValueError(f'{_gene_field(field, idx, found)} = {value} is out of range '
                         f'0..{limits[idx[-1]]}')
    return arr.astype(np.uint8)


def _gene_field(field, idx, layout=PAPER):
    batch = ''.join(f'[{i}]' for i in idx[:-3])
    cycle, gene, part = idx[-3:]
    return f'{field}{batch}[{layout.cycles[cycle]}][{gene}].{layout.field_names[part]}'


def genes_from_cycles(approach_cycle, push_cycle, field: str = 'chromosome',
                      layout=None, regain_cycle=None) -> np.ndarray:
    """Build a chromosome from sequences of genes: (turn, repetitions) pairs, (turn,
    repetitions, speed) triples in a speed layout, or objects with those attributes (a
    Gene message). layout: None or '' is the paper's; a gene whose speed is not 0 needs a
    speed layout; a regain layout needs `regain_cycle`, the others refuse one that has genes."""
    layout = layout_named(layout)
    given = [('approach_cycle', approach_cycle), ('push_cycle', push_cycle)]
    regain_cycle = [] if regain_cycle is None else list(regain_cycle)
    if layout.regain:
        given.append(('regain_cycle', regain_cycle))
    elif regain_cycle:
        raise ValueError(f'{field}.regain_cycle has {len(regain_cycle)} genes: a regain cycle '
                         f'needs a regain layout (this chromosome has layout {layout.name})')
    cycles = []
    for name, cycle in given:
        cycle = list(cycle)
        if len(cycle) != layout.genes_per_cycle:
            raise ValueError(f'{field}.{name} must have {layout.genes_per_cycle} genes, '
                             f'got {len(cycle)}')
        cycles.append([_gene(g, f'{field}.{name}[{i}]', layout) for i, g in enumerate(cycle)])
    return np.array(cycles, dtype=np.uint8)


def _gene(gene, field, layout):
    if hasattr(gene, 'turn') and hasattr(gene, 'repetitions'):
        values = [gene.turn, gene.repetitions, getattr(gene, 'speed', 0)]
    else:
        try:
            values = list(gene)
        except TypeError:
            values = None
        if values is None or len(values) not in (2, len(layout.fields)):
            shape = ', '.join(layout.field_names)
            raise ValueError(f'{field} must be a ({shape}) gene, got {gene!r}')
        values += [0] * (3 - len(values))
    turn = check_turn(values[0], f'{field}.turn')
    repetitions = check_repetitions(values[1], f'{field}.repetitions')
    speed = check_speed(values[2], f'{field}.speed')
    if not layout.speed:
        if speed:
            raise ValueError(f'{field}.speed = {speed}: a speed level needs the speed layout '
                             f'(this chromosome has layout {layout.name})')
        return (turn, repetitions)
    return (turn, repetitions, speed)


def switch_cycle(cycle, touched, gap, after):
    """The cycle switch at a gait-cycle boundary: (cycle, gap, restart) for the next gait cycle.

    cycle: the cycle the last gait cycle came from; touched: a contact during it; gap: push
    gait cycles in a row without a contact so far; after: the layout's regain_after (0: the
    paper's two cycles). restart: the cycle starts at its first gene. The paper's rule: the
    first contact switches approach to push, for the rest of the trial. With a regain cycle,
    `after` push gait cycles without a contact switch to regain, and its next contact back to
    push. Plain integers only: the batch kernel compiles this function as it is.
    """
    if cycle == APPROACH:
        if touched:
            return PUSH, 0, True
        return APPROACH, 0, False
    if after == 0:
        return cycle, 0, False
    if cycle == PUSH:
        if touched:
            return PUSH, 0, False
        if gap + 1 >= after:
            return REGAIN, 0, True
        return PUSH, gap + 1, False
    if touched:
        return PUSH, 0, True
    return REGAIN, 0, False


class CycleController:
    """Runs one robot's chromosome, one gait cycle at a time, as the paper's CGA controller.

    The genes of the current cycle run in order, each for its repetitions, and the cycle
    repeats. A gene with 0 repetitions is skipped; a cycle whose genes all have 0 repetitions
    stands still. `touch_box()` records a contact; at the next gait cycle `switch_cycle` decides
    the cycle: in the paper's layouts the first contact ends the approach cycle and the push
    cycle starts from its first gene, once per trial; a regain layout also switches to its
    regain cycle after `layout.regain_after` push gait cycles without a contact, and back on the
    next contact, each from its first gene. `next_gait` gives gait codes (`gait_code`): in the
    paper's layout, the turn.
    """

    def __init__(self, genes, layout=None):
        self.genes = validate_genes(genes, layout=layout)
        self.layout = layout_of(self.genes)
        if self.genes.ndim != 3:
            raise ValueError(f'genes must be one chromosome of shape {self.layout.shape}, '
                             f'got shape {self.genes.shape}')
        self.reset()

    def reset(self):
        self.cycle = APPROACH
        self.gene = 0          # gene that the next gait cycle comes from (before skipping)
        self.repetition = 0    # gait cycles of that gene already run
        self.current_gene = 0  # gene the last gait cycle came from
        self.current_turn = TURN_STAND_STILL
        self.current_speed = 0
        self.gap = 0           # push gait cycles in a row without a contact (regain layouts)
        self._contact = False

    def touch_box(self):
        """Record a contact during the current gait cycle (the paper's layouts: only in the
        approach cycle, whose end it is)."""
        if self.cycle == APPROACH or self.layout.regain:
            self._contact = True

    def next_gait(self) -> int:
        """Return the gait code for the next gait cycle (the turn 0..31 at speed 0), and
        advance."""
        self.cycle, self.gap, restart = switch_cycle(self.cycle, self._contact, self.gap,
                                                     self.layout.regain_after)
        if restart:
            self.gene, self.repetition = 0, 0
        self._contact = False
        cycle = self.genes[self.cycle]
        for _ in range(GENES_PER_CYCLE):
            repetitions = int(cycle[self.gene, REPETITIONS])
            if repetitions > 0:
                break
            self.gene = (self.gene + 1) % GENES_PER_CYCLE
            self.repetition = 0
        else:
            self.current_turn, self.current_speed = TURN_STAND_STILL, 0
            return TURN_STAND_STILL
        self.current_gene = self.gene
        self.current_turn = int(cycle[self.gene, TURN])
        self.current_speed = int(cycle[self.gene, SPEED]) if self.layout.speed else 0
        self.repetition += 1
        if self.repetition >= repetitions:
            self.gene = (self.gene + 1) % GENES_PER_CYCLE
            self.repetition = 0
        if self.current_turn == TURN_STAND_STILL:
            self.current_speed = 0
        return self.current_turn + (TURN_MAX + 1) * self.current_speed

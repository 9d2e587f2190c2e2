"""CGA genes and the cycle controller that runs them: the one implementation of both.

A chromosome is held as a uint8 array of shape (CYCLES, GENES_PER_CYCLE, 2): cycle (approach,
push), gene, and (turn, repetitions). The simulator's reference model, the evolver and the
serial bridge all use this module; the batch kernel re-implements `CycleController` in numba
and a test holds the two equal. No rclpy here.
"""
import math

import numpy as np

CYCLES = 2
GENES_PER_CYCLE = 9
APPROACH = 0
PUSH = 1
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


def validate_genes(genes, field: str = 'genes') -> np.ndarray:
    """Check a chromosome (or a batch of them) and return it as uint8 of shape (..., 2, 9, 2).

    Raises ValueError naming the first bad element, e.g. 'genes[push][3].turn = 40 is out of
    range 0..31'.
    """
    arr = np.asarray(genes)
    if arr.ndim < 3 or arr.shape[-3:] != GENOME_SHAPE:
        raise ValueError(f'{field} must have shape (..., {CYCLES}, {GENES_PER_CYCLE}, 2): '
                         f'{CYCLES} cycles of {GENES_PER_CYCLE} (turn, repetitions) genes; '
                         f'got shape {arr.shape}')
    if arr.dtype.kind == 'f':
        bad = ~np.isfinite(arr) | (arr != np.round(arr))
        if bad.any():
            idx = tuple(int(i) for i in np.argwhere(bad)[0])
            raise ValueError(f'{_gene_field(field, idx)} must be an integer, got {arr[idx]!r}')
    elif arr.dtype.kind not in 'iub':
        raise ValueError(f'{field} must hold integers, got dtype {arr.dtype}')
    limits = np.array([TURN_MAX, REPETITIONS_MAX])
    bad = (arr < 0) | (arr > limits)
    if bad.any():
        idx = tuple(int(i) for i in np.argwhere(bad)[0])
        value = arr[idx]
        value = int(value) if float(value).is_integer() else value
        raise ValueError(f'{_gene_field(field, idx)} = {value} is out of range '
                         f'0..{limits[idx[-1]]}')
    return arr.astype(np.uint8)


def _gene_field(field, idx):
    batch = ''.join(f'[{i}]' for i in idx[:-3])
    cycle, gene, part = idx[-3:]
    return f'{field}{batch}[{CYCLE_NAMES[cycle]}][{gene}].{("turn", "repetitions")[part]}'


def genes_from_cycles(approach_cycle, push_cycle, field: str = 'chromosome') -> np.ndarray:
    """Build a (2, 9, 2) chromosome from two sequences of (turn, repetitions) pairs."""
    cycles = []
    for name, cycle in (('approach_cycle', approach_cycle), ('push_cycle', push_cycle)):
        cycle = list(cycle)
        if len(cycle) != GENES_PER_CYCLE:
            raise ValueError(f'{field}.{name} must have {GENES_PER_CYCLE} genes, '
                             f'got {len(cycle)}')
        cycles.append([_pair(g, f'{field}.{name}[{i}]') for i, g in enumerate(cycle)])
    return np.array(cycles, dtype=np.uint8)


def _pair(gene, field):
    if hasattr(gene, 'turn') and hasattr(gene, 'repetitions'):
        turn, repetitions = gene.turn, gene.repetitions
    else:
        try:
            turn, repetitions = gene
        except (TypeError, ValueError):
            raise ValueError(f'{field} must be a (turn, repetitions) pair, got {gene!r}') from None
    return (check_turn(turn, f'{field}.turn'),
            check_repetitions(repetitions, f'{field}.repetitions'))


class CycleController:
    """Runs one robot's chromosome, one gait cycle at a time, as the paper's CGA controller.

    The genes of the current cycle run in order, each for its repetitions, and the cycle
    repeats. A gene with 0 repetitions is skipped; a cycle whose genes all have 0 repetitions
    stands still. After `touch_box()`, the current gait cycle ends and the push cycle starts
    from its first gene; that switch happens once per trial.
    """

    def __init__(self, genes):
        self.genes = validate_genes(genes)
        if self.genes.ndim != 3:
            raise ValueError(f'genes must be one chromosome of shape {GENOME_SHAPE}, '
                             f'got shape {self.genes.shape}')
        self.reset()

    def reset(self):
        self.cycle = APPROACH
        self.gene = 0          # gene that the next gait cycle comes from (before skipping)
        self.repetition = 0    # gait cycles of that gene already run
        self.current_gene = 0  # gene the last gait cycle came from
        self.current_turn = TURN_STAND_STILL
        self._contact = False

    def touch_box(self):
        """Record a box contact; the push cycle begins with the next gait cycle."""
        if self.cycle == APPROACH:
            self._contact = True

    def next_gait(self) -> int:
        """Return the gait index (0..31) for the next gait cycle, and advance."""
        if self._contact:
            self._contact = False
            self.cycle, self.gene, self.repetition = PUSH, 0, 0
        cycle = self.genes[self.cycle]
        for _ in range(GENES_PER_CYCLE):
            repetitions = int(cycle[self.gene, REPETITIONS])
            if repetitions > 0:
                break
            self.gene = (self.gene + 1) % GENES_PER_CYCLE
            self.repetition = 0
        else:
            self.current_turn = TURN_STAND_STILL
            return TURN_STAND_STILL
        self.current_gene = self.gene
        self.current_turn = int(cycle[self.gene, TURN])
        self.repetition += 1
        if self.repetition >= repetitions:
            self.gene = (self.gene + 1) % GENES_PER_CYCLE
            self.repetition = 0
        return self.current_turn

"""The cyclic genetic algorithm: chromosome bits and the operators, vectorised over a population.

doc/evolution.md, "What a run does", gives the bit order of the 180-bit chromosome (one robot)
that `encode` and `decode` implement, and of the single scheme's 360-bit two-robot chromosome;
"Chromosome layouts" gives the other layouts' (genes.Layout: every field of every gene, most
significant bit first). A population is a uint8 array (k, layout.bits) of 0/1 values.

Operators take a `mask` of evolving bits: stage 1 evolves the approach bits only, stage 2 the
push bits (and a regain layout's regain bits: `stage_mask`), so an operator can never change a
bit outside the mask. No rclpy here.
"""
import numpy as np

from servobot_sim.arena_config import STAGE_APPROACH
from servobot_sim.genes import (
    APPROACH,
    LAYOUTS,
    PAPER,
    PUSH,
    REGAIN,
    layout_named,
    layout_of,
    validate_genes,
)

BITS_PER_NUMBER = 5
BITS_PER_GENE = PAPER.gene_bits                    # 10
BITS_PER_CYCLE = PAPER.genes_per_cycle * BITS_PER_GENE   # 90
CHROMOSOME_BITS = PAPER.bits                       # 180

SELECTIONS = ('sus', 'roulette')
CROSSOVERS = ('one_point', 'two_point', 'uniform')
STAGE1_PUSH = ('stand', 'approach', 'random')


def _field_bits(layout):
    """Per bit of one gene: (its field, its weight), fields in order, MSB first."""
    field = np.concatenate([np.full(bits, i) for i, (_, bits) in enumerate(layout.fields)])
    weight = np.concatenate([1 << np.arange(bits - 1, -1, -1) for _, bits in layout.fields])
    return field, weight.astype(np.uint8)


def encode(genes, layout=None):
    """Genes (..., cycles, genes, fields) -> bits (..., layout.bits); validates every value.
    layout: the one the genes must have (None: found from their shape)."""
    genes = validate_genes(genes, layout=layout)
    layout = layout_of(genes)
    field, weight = _field_bits(layout)
    bits = (genes[..., field] // weight) & 1
    return bits.reshape(genes.shape[:-3] + (layout.bits,)).astype(np.uint8)


def decode(bits, layout=None):
    """Bits (..., layout.bits) -> genes uint8 (..., cycles, genes, fields); layout None: the
    one whose chromosome has that many bits."""
    bits = np.asarray(bits, dtype=np.uint8)
    layout = _layout_of_bits(bits.shape[-1]) if layout is None else layout_named(layout)
    if bits.shape[-1] != layout.bits:
        raise ValueError(f'a chromosome of layout {layout.name} has {layout.bits} bits, got '
                         f'{bits.shape[-1]}')
    field, weight = _field_bits(layout)
    shaped = bits.reshape(bits.shape[:-1] + layout.shape[:2] + (layout.gene_bits,))
    out = np.zeros(bits.shape[:-1] + layout.shape, np.uint8)
    for i in range(len(layout.fields)):
        out[..., i] = (shaped[..., field == i] * weight[field == i]).sum(axis=-1,
                                                                          dtype=np.uint8)
    return out


def _layout_of_bits(n):
    for layout in LAYOUTS.values():
        if layout.bits == n:
            return layout
    raise ValueError('a chromosome has ' + ' or '.join(
        f'{lay.bits} bits (layout {lay.name})' for lay in LAYOUTS.values()) + f', got {n}')


def cycle_mask(cycle, robots=1, layout=PAPER):
    """Boolean mask (layout.bits * robots,) of the bits of `cycle` (0 approach, 1 push,
    2 regain; or a tuple of them) of every robot."""
    layout = layout_named(layout)
    per_cycle = layout.genes_per_cycle * layout.gene_bits
    one = np.zeros(layout.bits, dtype=bool)
    for c in np.atleast_1d(cycle):
        if not 0 <= c < len(layout.cycles):
            raise ValueError(f'cycle = {c} is out of range 0..{len(layout.cycles) - 1} '
                             f'(layout {layout.name}: {", ".join(layout.cycles)})')
        one[c * per_cycle:(c + 1) * per_cycle] = True
    return np.tile(one, robots)


def stage_cycles(stage, layout=PAPER):
    """The cycles that evolve in `stage`: 1, the approach; 2, the push (and regain)."""
    if stage == STAGE_APPROACH:
        return (APPROACH,)
    return (PUSH, REGAIN) if layout_named(layout).regain else (PUSH,)


def stage_mask(stage, robots=1, layout=PAPER):
    """cycle_mask of the cycles that evolve in `stage` (stage_cycles)."""
    return cycle_mask(stage_cycles(stage, layout), robots, layout)


def random_bits(rng, k, robots=1, layout=PAPER):
    """A random population of k chromosomes, each bit 0 or 1 with probability 1/2."""
    return rng.integers(0, 2, size=(k, layout_named(layout).bits * robots), dtype=np.uint8)


def select(rng, fitness, count, method='sus'):
    """Indices of `count` parents, drawn with probability proportional to fitness.

    'sus' is stochastic universal sampling (one spin, `count` equally spaced pointers: each
    individual is picked floor or ceil of its expected number of times); 'roulette' draws each
    parent independently. If every fitness is 0, selection is uniform. The order is shuffled,
    so consecutive parents form random pairs.
    """
    fitness = np.asarray(fitness, dtype=np.float64)
    if fitness.ndim != 1 or fitness.size == 0:
        raise ValueError(f'fitness must be a non-empty 1-D array, got shape {fitness.shape}')
    if not np.all(np.isfinite(fitness)) or np.any(fitness < 0):
        raise ValueError('fitness must be finite and non-negative for proportional selection')
    total = fitness.sum()
    weights = fitness / total if total > 0 else np.full(fitness.size, 1.0 / fitness.size)
    if method == 'roulette':
        chosen = rng.choice(fitness.size, size=count, p=weights)
    elif method == 'sus':
        cumulative = np.cumsum(weights)
        cumulative[-1] = 1.0  # rounding must not leave a pointer past the wheel
        pointers = (rng.random() + np.arange(count)) / count
        chosen = np.searchsorted(cumulative, pointers, side='right')
        chosen = np.minimum(chosen, fitness.size - 1)
        rng.shuffle(chosen)
    else:
        raise ValueError(f'ga.selection = {method!r} is not one of {", ".join(SELECTIONS)}')
    return chosen.astype(np.intp)


def crossover(rng, parents_a, parents_b, mask, rate, method='two_point'):
    """Cross pairs of parents on the masked bits; returns the two children arrays.

    Cut points are drawn among the masked bits only (in their order), so bits outside the mask
    always come from the child's own parent. Each pair is crossed with probability `rate`.
    """
    idx = np.flatnonzero(mask)
    pairs, m = parents_a.shape[0], idx.size
    child_a, child_b = parents_a.copy(), parents_b.copy()
    if pairs == 0 or m == 0:
        return child_a, child_b
    cross = rng.random(pairs) < rate
    pos = np.arange(m)
    if method == 'one_point':
        cut = rng.integers(1, m, size=pairs) if m > 1 else np.ones(pairs, dtype=np.int64)
        swap = pos[None, :] >= cut[:, None]
    elif method == 'two_point':
        cuts = np.sort(rng.integers(0, m + 1, size=(pairs, 2)), axis=1)
        swap = (pos[None, :] >= cuts[:, :1]) & (pos[None, :] < cuts[:, 1:])
    elif method == 'uniform':
        swap = rng.random((pairs, m)) < 0.5
    else:
        raise ValueError(f'ga.crossover = {method!r} is not one of {", ".join(CROSSOVERS)}')
    swap &= cross[:, None]
    a_masked, b_masked = parents_a[:, idx], parents_b[:, idx]
    child_a[:, idx] = np.where(swap, b_masked, a_masked)
    child_b[:, idx] = np.where(swap, a_masked, b_masked)
    return child_a, child_b


def mutate(rng, bits, mask, rate):
    """Flip each masked bit independently with probability `rate` (in place; returns bits)."""
    idx = np.flatnonzero(mask)
    if idx.size and bits.shape[0]:
        flips = rng.random((bits.shape[0], idx.size)) < rate
        bits[:, idx] ^= flips.astype(np.uint8)
    return bits


def elite_indices(fitness, count):
    """The `count` fittest individuals, best first; ties go to the lower index."""
    order = np.argsort(-np.asarray(fitness, dtype=np.float64), kind='stable')
    return order[:count]


def next_generation(rng, bits, fitness, mask, params):
    """One generation of the CGA: elitism, selection, crossover and mutation on `mask`.

    params: dict with selection, crossover, crossover_rate, mutation_rate, elitism.
    The elites (best first) fill the first rows and are never mutated. Returns new bits.
    """
    k = bits.shape[0]
    elites = elite_indices(fitness, params['elitism'])
    n_children = k - elites.size
    n_pairs = (n_children + 1) // 2
    parents = select(rng, fitness, 2 * n_pairs, params['selection'])
    child_a, child_b = crossover(rng, bits[parents[0::2]], bits[parents[1::2]], mask,
                                 params['crossover_rate'], params['crossover'])
    children = np.empty((2 * n_pairs, bits.shape[1]), dtype=np.uint8)
    children[0::2], children[1::2] = child_a, child_b
    children = mutate(rng, children[:n_children], mask, params['mutation_rate'])
    return np.concatenate([bits[elites], children], axis=0)


def stage1_genes(genes, push_cycle):
    """The chromosomes a lone robot runs in stage 1, where only the approach cycle evolves.

    'stand': the push cycle stands still (the trial scores where the approach left the box);
    'approach': the push cycle repeats the approach cycle; 'random': the push bits as they are
    (random, never evolved in stage 1). A regain cycle is treated as the push cycle. Returns a
    new array; `genes` is not changed.
    """
    out = np.array(genes, dtype=np.uint8, copy=True)
    later = slice(PUSH, None)   # the push cycle and a regain layout's regain cycle
    if push_cycle == 'stand':
        out[..., later, :, :] = 0
    elif push_cycle == 'approach':
        out[..., later, :, :] = out[..., APPROACH:APPROACH + 1, :, :]
    elif push_cycle != 'random':
        raise ValueError(f'stage1.push_cycle = {push_cycle!r} is not one of '
                         f'{", ".join(STAGE1_PUSH)}')
    return out


def ga_params(config):
    """The GA operator parameters from a flat config."""
    return {name: config[f'ga.{name}'] for name in
            ('selection', 'crossover', 'crossover_rate', 'mutation_rate', 'elitism')}

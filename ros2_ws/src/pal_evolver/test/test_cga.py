"""The CGA's chromosome and operators: encoding, selection statistics, masks, elitism."""
import numpy as np
import pytest

from pal_evolver import cga
from servobot_sim.genes import APPROACH, PUSH, REPETITIONS, TURN, layout_named, layout_of


def rng(seed=0):
    return np.random.Generator(np.random.PCG64(seed))


def random_genes(r, n):
    return r.integers(0, 32, size=(n, 2, 9, 2), dtype=np.uint8)


def test_encode_decode_round_trip():
    r = rng(1)
    genes = random_genes(r, 500)
    bits = cga.encode(genes)
    assert bits.shape == (500, cga.CHROMOSOME_BITS) and bits.dtype == np.uint8
    assert set(np.unique(bits)) <= {0, 1}
    np.testing.assert_array_equal(cga.decode(bits), genes)
    raw = cga.random_bits(r, 300)
    np.testing.assert_array_equal(cga.encode(cga.decode(raw)), raw)
    # Single chromosomes and two-robot stacks keep their leading shape.
    np.testing.assert_array_equal(cga.decode(cga.encode(genes[0])), genes[0])
    np.testing.assert_array_equal(cga.decode(cga.encode(genes[:6].reshape(3, 2, 2, 9, 2))),
                                  genes[:6].reshape(3, 2, 2, 9, 2))


def test_bit_order_is_documented_order():
    genes = np.zeros((2, 9, 2), dtype=np.uint8)
    genes[PUSH, 3, TURN] = 0b10000          # MSB of the push cycle's gene 3 turn
    genes[APPROACH, 0, REPETITIONS] = 0b00001  # LSB of the first repetitions
    bits = cga.encode(genes)
    assert np.flatnonzero(bits).tolist() == [0 * 90 + 0 * 10 + 5 + 4, 1 * 90 + 3 * 10 + 0]


def test_encode_rejects_out_of_range_genes():
    genes = np.zeros((2, 9, 2), dtype=np.int64)
    genes[1, 2, 0] = 40
    with pytest.raises(ValueError, match=r'push\]\[2\]\.turn = 40'):
        cga.encode(genes)


@pytest.mark.parametrize('method', ['sus', 'roulette'])
def test_selection_is_fitness_proportional(method):
    fitness = np.array([0.0, 1.0, 2.0, 3.0, 4.0, 10.0])
    expected_share = fitness / fitness.sum()
    r = rng(7)
    draws, count = 2000, 50
    counts = np.zeros(fitness.size)
    for _ in range(draws):
        counts += np.bincount(cga.select(r, fitness, count, method), minlength=fitness.size)
    expected = expected_share * draws * count
    assert counts[0] == 0                       # zero fitness is never picked
    nonzero = expected > 0
    chi2 = (((counts - expected) ** 2)[nonzero] / expected[nonzero]).sum()
    assert chi2 < 20.5, (counts, expected)      # 5 degrees of freedom: p ~ 0.001


def test_sus_gives_each_individual_floor_or_ceil_of_its_expectation():
    fitness = np.array([5.0, 1.0, 3.0, 0.5, 0.5, 2.0])
    r = rng(3)
    for _ in range(200):
        counts = np.bincount(cga.select(r, fitness, 12, 'sus'), minlength=6)
        expected = fitness / fitness.sum() * 12
        assert np.all(counts >= np.floor(expected)) and np.all(counts <= np.ceil(expected))


@pytest.mark.parametrize('method', ['sus', 'roulette'])
def test_all_zero_fitness_selects_uniformly(method):
    r = rng(11)
    counts = np.bincount(np.concatenate([cga.select(r, np.zeros(8), 40, method)
                                         for _ in range(500)]), minlength=8)
    expected = 500 * 40 / 8
    assert ((counts - expected) ** 2 / expected).sum() < 24.3   # 7 dof, p ~ 0.001


def test_selection_rejects_bad_fitness():
    with pytest.raises(ValueError, match='non-negative'):
        cga.select(rng(), np.array([1.0, -1.0]), 2)
    with pytest.raises(ValueError, match='ga.selection'):
        cga.select(rng(), np.ones(3), 2, 'tournament')


@pytest.mark.parametrize('method', ['one_point', 'two_point', 'uniform'])
def test_crossover_exchanges_only_masked_bits(method):
    r = rng(5)
    a, b = np.zeros((200, 180), np.uint8), np.ones((200, 180), np.uint8)
    mask = cga.cycle_mask(PUSH)
    ca, cb = cga.crossover(r, a, b, mask, 1.0, method)
    assert np.all(ca[:, ~mask] == 0) and np.all(cb[:, ~mask] == 1)
    assert np.all(ca ^ cb == 1)             # each bit comes from one parent each
    assert ca[:, mask].any()                # something was exchanged
    if method == 'one_point':
        # one cut: each child's masked part is 0...0 1...1
        assert np.all(np.diff(ca[:, mask].astype(int), axis=1) >= 0)


def test_crossover_rate_zero_copies_parents():
    r = rng(2)
    a, b = cga.random_bits(r, 50), cga.random_bits(r, 50)
    ca, cb = cga.crossover(r, a, b, cga.cycle_mask(PUSH), 0.0, 'two_point')
    np.testing.assert_array_equal(ca, a)
    np.testing.assert_array_equal(cb, b)


def test_mutation_flips_masked_bits_at_the_rate():
    r = rng(9)
    bits = np.zeros((400, 180), np.uint8)
    mask = cga.cycle_mask(APPROACH)
    cga.mutate(r, bits, mask, 0.05)
    assert not bits[:, ~mask].any()
    share = bits[:, mask].mean()
    assert 0.045 < share < 0.055


def test_elitism_keeps_the_best_unchanged():
    r = rng(4)
    bits = cga.random_bits(r, 10)
    fitness = np.array([3.0, 9.0, 1.0, 9.0, 0.0, 5.0, 2.0, 2.0, 8.0, 4.0])
    params = dict(selection='sus', crossover='two_point', crossover_rate=1.0,
                  mutation_rate=0.5, elitism=3)
    new = cga.next_generation(r, bits, fitness, cga.cycle_mask(PUSH), params)
    assert new.shape == bits.shape
    np.testing.assert_array_equal(new[:3], bits[[1, 3, 8]])   # ties: lower index first


@pytest.mark.parametrize('robots', [1, 2])
def test_stage2_operators_never_change_the_approach_cycle(robots):
    """Over many generations of heavy crossover and mutation, every approach cycle (each
    robot's, in a two-robot chromosome too) is one of the initial population's."""
    r = rng(6)
    k = 16
    bits = cga.random_bits(r, k, robots)
    n = cga.CHROMOSOME_BITS

    def approach_cycles(b):
        return {tuple(row) for robot in range(robots)
                for row in b[:, robot * n:robot * n + 90]}
    initial = approach_cycles(bits)
    mask = cga.cycle_mask(PUSH, robots)
    for method in ('one_point', 'two_point', 'uniform'):
        params = dict(selection='roulette', crossover=method, crossover_rate=1.0,
                      mutation_rate=0.3, elitism=1)
        for _ in range(50):
            fitness = r.random(k)
            parents = bits
            bits = cga.next_generation(r, bits, fitness, mask, params)
            assert approach_cycles(bits) <= initial
            assert not np.array_equal(bits[:, mask], parents[:, mask])
    # Per individual too: a child's approach bits are exactly its first parent's.
    a, b = cga.random_bits(r, 30, robots), cga.random_bits(r, 30, robots)
    ca, cb = cga.crossover(r, a, b, mask, 1.0, 'uniform')
    cga.mutate(r, ca, mask, 0.5)
    np.testing.assert_array_equal(ca[:, ~mask], a[:, ~mask])
    np.testing.assert_array_equal(cb[:, ~mask], b[:, ~mask])


def test_stage1_operators_only_change_the_approach_cycle():
    r = rng(8)
    bits = cga.random_bits(r, 12)
    params = dict(selection='sus', crossover='two_point', crossover_rate=0.9,
                  mutation_rate=0.2, elitism=1)
    pushes = {tuple(row) for row in bits[:, 90:]}
    for _ in range(30):
        bits = cga.next_generation(r, bits, r.random(12), cga.cycle_mask(APPROACH), params)
        assert {tuple(row) for row in bits[:, 90:]} <= pushes


def test_stage1_genes_push_cycle_choices():
    genes = random_genes(rng(1), 4)
    stand = cga.stage1_genes(genes, 'stand')
    assert not stand[:, PUSH].any()
    np.testing.assert_array_equal(stand[:, APPROACH], genes[:, APPROACH])
    same = cga.stage1_genes(genes, 'approach')
    np.testing.assert_array_equal(same[:, PUSH], genes[:, APPROACH])
    np.testing.assert_array_equal(cga.stage1_genes(genes, 'random'), genes)
    with pytest.raises(ValueError, match='stage1.push_cycle'):
        cga.stage1_genes(genes, 'walk')


def test_same_seed_same_generation():
    def one(seed):
        r = rng(seed)
        bits = cga.random_bits(r, 20)
        params = dict(selection='sus', crossover='one_point', crossover_rate=0.7,
                      mutation_rate=0.01, elitism=2)
        return cga.next_generation(r, bits, r.random(20), cga.cycle_mask(PUSH), params)
    np.testing.assert_array_equal(one(3), one(3))
    assert not np.array_equal(one(3), one(4))


def test_the_speed_layouts_bits():
    """216 bits: each gene's turn, repetitions and speed, most significant bit first; the
    paper's layout keeps its 180."""
    r = np.random.default_rng(3)
    genes = np.stack([r.integers(0, 32, (40, 2, 9)), r.integers(0, 32, (40, 2, 9)),
                      r.integers(0, 4, (40, 2, 9))], axis=-1).astype(np.uint8)
    bits = cga.encode(genes)
    assert bits.shape == (40, 216)
    np.testing.assert_array_equal(cga.decode(bits), genes)
    raw = cga.random_bits(r, 30, layout='speed')
    np.testing.assert_array_equal(cga.encode(cga.decode(raw)), raw)
    one = np.zeros((2, 9, 3), np.uint8)
    one[0, 0] = (16, 5, 2)
    assert cga.encode(one)[:12].tolist() == [1, 0, 0, 0, 0, 0, 0, 1, 0, 1, 1, 0]
    mask = cga.cycle_mask(PUSH, layout='speed')
    assert mask.sum() == 108 and mask[108:].all()
    with pytest.raises(ValueError, match='a chromosome has 180 bits .* or 216 bits .*got 200'):
        cga.decode(np.zeros(200, np.uint8))


@pytest.mark.parametrize('layout, bits', [('regain', 270), ('speed_regain', 324)])
def test_the_regain_layouts_bits_and_what_each_stage_evolves(layout, bits):
    """A regain layout's third cycle follows the push cycle's bits; stage 1 evolves the
    approach bits only, stage 2 the push and the regain bits."""
    lay = layout_named(layout)
    r = np.random.default_rng(4)
    raw = cga.random_bits(r, 30, layout=layout)
    assert raw.shape == (30, bits)
    genes = cga.decode(raw)
    assert genes.shape == (30,) + lay.shape and layout_of(genes) is lay
    np.testing.assert_array_equal(cga.encode(genes), raw)
    third = bits // 3
    approach, later = cga.stage_mask(1, layout=layout), cga.stage_mask(2, 2, layout)
    assert approach[:third].all() and not approach[third:].any()
    assert later.shape == (2 * bits,) and later.sum() == 4 * third
    assert not later[:third].any() and later[third:bits].all()
    np.testing.assert_array_equal(cga.stage_mask(2, layout='paper'), cga.cycle_mask(PUSH))
    with pytest.raises(ValueError, match=r'cycle = 2 is out of range 0\.\.1 \(layout paper'):
        cga.cycle_mask(2)
    # stage 1's push-cycle rule covers the regain cycle too
    stood = cga.stage1_genes(genes, 'stand')
    assert not stood[:, 1:].any() and np.array_equal(stood[:, 0], genes[:, 0])
    copied = cga.stage1_genes(genes, 'approach')
    assert np.array_equal(copied[:, 2], genes[:, 0]) and np.array_equal(copied[:, 1], genes[:, 0])

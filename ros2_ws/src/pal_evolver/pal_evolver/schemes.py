"""Stage-2 partner schemes behind one interface: how each individual's team fitness is found.

A scheme's `evaluate(evaluator, rng, generation, genes_a, genes_b)` runs the generation's trials
through the batch evaluator in one call and returns an `Evaluation`: each individual's fitness,
the generation's elite team (the evaluated pair with the highest team fitness), the alphas, and
the exact number of trials. Schemes that remember partners across generations (the alphas of
PAL, the representatives of CCA) keep them as chromosomes, since indices do not survive
reproduction; `state()` / `restore()` carry them through checkpoints. No rclpy here.

doc/evolution.md, "Partner schemes", gives each scheme's partners and its trials per
generation. `single` is one population of two-robot chromosomes: its individual i is the team
(genes_a[i], genes_b[i]).
"""
from dataclasses import dataclass

import numpy as np

SCHEMES = ('pal', 'pal-sampled', 'cca', 'single', 'random')
CREDITS = ('mean', 'max')


@dataclass
class Evaluation:
    fitness_a: np.ndarray      # (k,) fitness of each individual of population A
    fitness_b: np.ndarray      # (k,) of B (single: the same array as fitness_a)
    elite_a: np.ndarray        # (2, 9, 2) robot A of the generation's elite team
    elite_b: np.ndarray        # (2, 9, 2) robot B of it
    elite_fitness: float       # its team fitness
    trials: int                # trials evaluated this generation
    punctuated: bool = False
    alpha_a: int = -1          # index in this generation's population A, -1 if none
    alpha_b: int = -1
    # Index of each elite member in this generation's population; a remembered partner that
    # is no longer in it keeps the index it had when it was chosen, with in_population False.
    elite_id_a: int = 0
    elite_id_b: int = 0
    elite_in_population_a: bool = True
    elite_in_population_b: bool = True


def _credit(scores, axis, credit):
    return scores.max(axis=axis) if credit == 'max' else scores.mean(axis=axis)


def _index_of(genes, chromosome):
    """Index of the first individual equal to `chromosome`, or -1."""
    if chromosome is None:
        return -1
    same = np.flatnonzero(np.all(genes == chromosome, axis=(1, 2, 3)))
    return int(same[0]) if same.size else -1


class _Partner:
    """A remembered partner: its chromosome and the index it had when it was chosen."""

    def __init__(self, genes=None, index=-1):
        self.genes, self.index = genes, index

    def current_index(self, population):
        return _index_of(population, self.genes)


def _evaluate_pairs(evaluator, genes_a, genes_b, index_a, index_b, k,
                    partner_a=None, partner_b=None, current_a=-1, current_b=-1):
    """Team fitness of the pairs (genes_a[index_a[t]], genes_b[index_b[t]]) in one call.

    Rows k of genes_a/genes_b (if present) are the remembered partners. Returns the scores
    and the elite's fields of an Evaluation.
    """
    scores = np.asarray(evaluator.evaluate_team(genes_a, genes_b, index_a, index_b),
                        dtype=np.float64)
    best = int(np.argmax(scores))

    def member(i, partner, current):
        if i < k:
            return i, True
        if current >= 0:
            return current, True
        return partner.index, False
    ia, in_a = member(int(index_a[best]), partner_a, current_a)
    ib, in_b = member(int(index_b[best]), partner_b, current_b)
    elite = dict(elite_a=genes_a[index_a[best]].copy(), elite_b=genes_b[index_b[best]].copy(),
                 elite_fitness=float(scores[best]), elite_id_a=ia, elite_id_b=ib,
                 elite_in_population_a=in_a, elite_in_population_b=in_b)
    return scores, elite


class Scheme:
    """Base: a scheme with per-generation partners and no memory."""

    name = ''
    robots_per_chromosome = 1

    def __init__(self, config):
        self.period = config['pal.period']
        self.credit = config['pal.credit']
        self.sample_size = config['pal.sample_size']

    def evaluate(self, evaluator, rng, generation, genes_a, genes_b):
        raise NotImplementedError

    def state(self):
        return {}

    def restore(self, state):
        pass

    @staticmethod
    def _random_partners(evaluator, rng, genes_a, genes_b):
        """Each individual meets one uniformly random individual of the other side: 2k."""
        k = genes_a.shape[0]
        partner_of_a = rng.integers(0, k, size=k)
        partner_of_b = rng.integers(0, k, size=k)
        ar = np.arange(k)
        scores, elite = _evaluate_pairs(evaluator, genes_a, genes_b,
                                        np.concatenate([ar, partner_of_b]),
                                        np.concatenate([partner_of_a, ar]), k)
        return scores[:k], scores[k:], elite

    @staticmethod
    def _with_partners(evaluator, genes_a, genes_b, partner_a, partner_b):
        """Each A_i with partner_b, each B_j with partner_a: 2k trials in one call.

        The partners are appended as row k, so the pairs are index arrays (no copies).
        """
        k = genes_a.shape[0]
        all_a = np.concatenate([genes_a, partner_a.genes[None]])
        all_b = np.concatenate([genes_b, partner_b.genes[None]])
        ar, last = np.arange(k), np.full(k, k)
        current_a, current_b = partner_a.current_index(genes_a), partner_b.current_index(genes_b)
        scores, elite = _evaluate_pairs(evaluator, all_a, all_b,
                                        np.concatenate([ar, last]), np.concatenate([last, ar]),
                                        k, partner_a, partner_b, current_a, current_b)
        return scores[:k], scores[k:], elite, current_a, current_b


def _partners_state(prefix, a, b):
    if a is None:
        return {}
    return {f'{prefix}_a': a.genes, f'{prefix}_b': b.genes,
            f'{prefix}_index': np.array([a.index, b.index], dtype=np.int64)}


def _partners_restore(prefix, state):
    if f'{prefix}_a' not in state:
        return None, None
    ia, ib = (int(i) for i in state[f'{prefix}_index'])
    return (_Partner(np.array(state[f'{prefix}_a'], dtype=np.uint8), ia),
            _Partner(np.array(state[f'{prefix}_b'], dtype=np.uint8), ib))


class _AlphaScheme(Scheme):
    """Shared by pal and pal-sampled: alphas from punctuated generations, 2k trials between."""

    def __init__(self, config):
        super().__init__(config)
        self.alpha_a = self.alpha_b = None

    def is_punctuated(self, generation):
        return self.alpha_a is None or generation % self.period == 0

    def evaluate(self, evaluator, rng, generation, genes_a, genes_b):
        k = genes_a.shape[0]
        if self.is_punctuated(generation):
            fa, fb, elite, trials = self._punctuated(evaluator, rng, genes_a, genes_b)
            ia, ib = int(np.argmax(fa)), int(np.argmax(fb))
            self.alpha_a = _Partner(genes_a[ia].copy(), ia)
            self.alpha_b = _Partner(genes_b[ib].copy(), ib)
            return Evaluation(fa, fb, trials=trials, punctuated=True, alpha_a=ia, alpha_b=ib,
                              **elite)
        fa, fb, elite, ia, ib = self._with_partners(evaluator, genes_a, genes_b,
                                                    self.alpha_a, self.alpha_b)
        return Evaluation(fa, fb, trials=2 * k, alpha_a=ia, alpha_b=ib, **elite)

    def state(self):
        return _partners_state('alpha', self.alpha_a, self.alpha_b)

    def restore(self, state):
        self.alpha_a, self.alpha_b = _partners_restore('alpha', state)


class PAL(_AlphaScheme):
    name = 'pal'

    def _punctuated(self, evaluator, rng, genes_a, genes_b):
        k = genes_a.shape[0]
        scores, elite = _evaluate_pairs(evaluator, genes_a, genes_b,
                                        np.repeat(np.arange(k), k), np.tile(np.arange(k), k), k)
        matrix = scores.reshape(k, k)   # matrix[i, j] = team (A_i, B_j)
        return (_credit(matrix, 1, self.credit), _credit(matrix, 0, self.credit),
                elite, k * k)


class PALSampled(_AlphaScheme):
    name = 'pal-sampled'

    def _punctuated(self, evaluator, rng, genes_a, genes_b):
        k, s = genes_a.shape[0], self.sample_size
        sample_b = rng.choice(k, size=s, replace=False)
        sample_a = rng.choice(k, size=s, replace=False)
        # Every A_i with every sampled B, then every sampled A with every B_j.
        index_a = np.concatenate([np.repeat(np.arange(k), s), np.repeat(sample_a, k)])
        index_b = np.concatenate([np.tile(sample_b, k), np.tile(np.arange(k), s)])
        scores, elite = _evaluate_pairs(evaluator, genes_a, genes_b, index_a, index_b, k)
        rows = scores[:k * s].reshape(k, s)     # rows[i, m] = (A_i, B_sample_b[m])
        cols = scores[k * s:].reshape(s, k)     # cols[m, j] = (A_sample_a[m], B_j)
        return (_credit(rows, 1, self.credit), _credit(cols, 0, self.credit),
                elite, 2 * k * s)


class CCA(Scheme):
    name = 'cca'

    def __init__(self, config):
        super().__init__(config)
        self.best_a = self.best_b = None

    def evaluate(self, evaluator, rng, generation, genes_a, genes_b):
        k = genes_a.shape[0]
        if self.best_a is None:
            # No previous generation yet: random partners, as Potter & De Jong start.
            fa, fb, elite = self._random_partners(evaluator, rng, genes_a, genes_b)
            ia = ib = -1
        else:
            fa, fb, elite, ia, ib = self._with_partners(evaluator, genes_a, genes_b,
                                                        self.best_a, self.best_b)
        best_a, best_b = int(np.argmax(fa)), int(np.argmax(fb))
        self.best_a = _Partner(genes_a[best_a].copy(), best_a)
        self.best_b = _Partner(genes_b[best_b].copy(), best_b)
        return Evaluation(fa, fb, trials=2 * k, alpha_a=ia, alpha_b=ib, **elite)

    def state(self):
        return _partners_state('best', self.best_a, self.best_b)

    def restore(self, state):
        self.best_a, self.best_b = _partners_restore('best', state)


class Random(Scheme):
    name = 'random'

    def evaluate(self, evaluator, rng, generation, genes_a, genes_b):
        k = genes_a.shape[0]
        fa, fb, elite = self._random_partners(evaluator, rng, genes_a, genes_b)
        return Evaluation(fa, fb, trials=2 * k, **elite)


class Single(Scheme):
    name = 'single'
    robots_per_chromosome = 2

    def evaluate(self, evaluator, rng, generation, genes_a, genes_b):
        k = genes_a.shape[0]
        ar = np.arange(k)
        scores, elite = _evaluate_pairs(evaluator, genes_a, genes_b, ar, ar, k)
        return Evaluation(scores, scores, trials=k, **elite)


_CLASSES = {cls.name: cls for cls in (PAL, PALSampled, CCA, Single, Random)}
assert tuple(_CLASSES) == SCHEMES


def make_scheme(config):
    """The scheme named by config['scheme'], configured from the flat config."""
    name = config['scheme']
    if name not in _CLASSES:
        raise ValueError(f'scheme = {name!r} is not one of {", ".join(SCHEMES)}')
    return _CLASSES[name](config)

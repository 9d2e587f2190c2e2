"""Shared test helpers: a stand-in evaluator for the GA-only unit tests (never shipped)."""
import pytest

from pal_evolver import cga
from servobot_sim.genes import validate_genes


class FakeEvaluator:
    """Same interface as servobot_sim.batch.BatchEvaluator, with a cheap smooth fitness.

    Solo: 250 x the share of 1 bits in the approach cycle. Team: 15625 x (share of 1 bits in
    A's push cycle) x (share of 0 bits in B's push cycle). Counts trials like the real one.
    """

    def __init__(self):
        self.trials = 0
        self.calls = []

    @staticmethod
    def _share(genes, cycle):
        bits = cga.encode(genes)[:, cycle * 90:(cycle + 1) * 90]
        return bits.mean(axis=1)

    def evaluate_team(self, genes_a, genes_b, index_a=None, index_b=None):
        genes_a, genes_b = validate_genes(genes_a), validate_genes(genes_b)
        if index_a is not None:
            genes_a, genes_b = genes_a[index_a], genes_b[index_b]
        assert genes_a.shape == genes_b.shape
        self.trials += genes_a.shape[0]
        self.calls.append(('team', genes_a.shape[0]))
        return 15625.0 * self._share(genes_a, 1) * (1.0 - self._share(genes_b, 1))

    def evaluate_solo(self, genes, robot='a'):
        genes = validate_genes(genes)
        assert robot in ('a', 'b')
        self.trials += genes.shape[0]
        self.calls.append(('solo', genes.shape[0]))
        return 250.0 * self._share(genes, 0)



@pytest.fixture
def fake_evaluator():
    return FakeEvaluator()

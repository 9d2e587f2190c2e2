"""make model-check: the path comparison on a small protocol, its pieces, and its refusals."""
import numpy as np
import pytest

from pal_evolver import model_check
from servobot_sim import gait_tables, genes
from servobot_testing.genes import chromosome


def test_an_approach_cycle_repeats_as_the_cga_runs_it():
    c = chromosome([(16, 2), (1, 0), (8, 1)])
    assert model_check.approach_gaits(c, 7) == [16, 16, 8, 16, 16, 8, 16]
    assert model_check.approach_gaits(chromosome([]), 3) == [0, 0, 0]
    assert model_check.runs_of([16, 16, 8, 16]) == [(16, 2), (8, 1), (16, 1)]


def test_the_models_free_path_follows_its_table():
    table = gait_tables.load_gait_table('ideal')
    path = model_check.model_path(table, [genes.TURN_STRAIGHT] * 3, (10.0, 5.0, 0.0))
    assert path == pytest.approx(np.array([[10.0, 5.0], [15.0, 5.0], [20.0, 5.0],
                                           [25.0, 5.0]]))
    down = model_check.model_path(table, [genes.TURN_STRAIGHT] * 2, (5.0, 5.0, -np.pi / 2))
    assert down[-1] == pytest.approx((5.0, -5.0), abs=1e-9)    # past the lab's edge: free


def test_a_small_check_compares_every_table_form_with_the_labs_scatter(capsys):
    tables, paths = model_check.check(seeds=(3,), repeats=2, random_n=1, evolve_seeds=(1,),
                                      progress=lambda *_: None)
    assert set(tables) == {3} and tables[3].terms == gait_tables.TERMS
    assert len(paths) == 3 * 4          # 2 elites and 1 random, from 4 starts
    assert all(p.lab.shape == (2, model_check.CYCLES + 1, 2) for p in paths)
    med, scatter, counted = model_check.summarise(tables, paths)
    assert set(med) == set(model_check.FORMS) and counted[12] > 0
    assert med['full'][12] < med['paper'][12]      # the terms predict the robot better
    model_check.report(med, scatter, counted)
    out = capsys.readouterr().out
    for name in ('model_path_error_12', 'model_path_error_30', 'lab_path_scatter_12',
                 'lab_path_scatter_30'):
        assert f'BENCH {name} ' in out


@pytest.mark.parametrize('args, message', [(['--seeds', '1,3'], 'not 1'),
                                           (['--seeds', 'x'], "--seeds = 'x' must be"),
                                           (['--repeats', '1'], '--repeats must be 2..50')])
def test_bad_options_exit_2_naming_them(args, message, capsys):
    assert model_check.main(args) == 2
    err = capsys.readouterr().err
    assert message in err and len(err.strip().splitlines()) == 1

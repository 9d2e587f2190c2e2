"""replicate and compare end to end on tiny configs, and bench's figures."""
import os
import pathlib
import subprocess

import pytest
import yaml

from pal_evolver import bench, compare, replicate

ROOT = pathlib.Path(__file__).resolve().parents[4]
LIB = ROOT / 'ros2_ws' / 'install' / 'pal_evolver' / 'lib' / 'pal_evolver'
TINY = ['--population', '6', '--stage1-generations', '3', '--generations', '60',
        '--period', '5', '--sample-size', '3', '--quiet']


def test_replicate_writes_table_figure_and_verdict(tmp_path, capsys):
    out = tmp_path / 'rep'
    assert replicate.main([*TINY, '--runs', '2', '--output', str(out)]) == 0
    printed = capsys.readouterr().out
    for name in ('BENCH replicate_wall_s', 'BENCH replicate_trials_per_s',
                 'BENCH replicate_runs_ge_14000', '| gen 0 | gen 50 | gen 60 |'):
        assert name in printed
    results = yaml.safe_load((out / 'results.yaml').read_text())
    assert results['generations'] == [0, 50, 60] and results['runs_total'] == 2
    assert results['paper_result_reproduced'] is False       # 2 runs of 60 generations
    assert "not the paper's 5 x 5000" in results['verdict']
    assert (out / 'figure5.png').stat().st_size > 0 and (out / 'results.md').exists()
    seeds = [r['seed'] for r in results['runs']]
    assert seeds == [1, 2]
    for run, seed in zip(results['runs'], seeds):
        rows = (out / f'{run["name"]}-seed{seed}' / 'generations.csv').read_text().splitlines()
        last = rows[-1].split(',')
        assert last[:2] == ['2', '60'] and float(last[3]) == run['elite_team_fitness'][-1]
    # A finished replicate resumes to the same table without running anything again.
    assert replicate.main(['--resume', str(out), '--quiet']) == 0
    again = yaml.safe_load((out / 'results.yaml').read_text())
    assert again['runs'] == results['runs']
    assert replicate.main([*TINY, '--output', str(out)]) == 2


def test_compare_runs_every_scheme_on_the_same_seeds(tmp_path, capsys):
    out = tmp_path / 'cmp'
    assert compare.main([*TINY, '--seeds', '2', '--output', str(out), '--jobs', '2']) == 0
    printed = capsys.readouterr().out
    summary = yaml.safe_load((out / 'results.yaml').read_text())['summary']
    assert list(summary) == ['pal', 'pal-sampled', 'cca', 'single', 'random']
    for scheme, s in summary.items():
        assert s['runs'] == 2 and f'| {scheme} | 2 |' in printed
        assert s['iqr'][0] <= s['median_final'] <= s['iqr'][1]
    # single evaluates k trials a generation, the others 2k or more
    assert summary['single']['median_trials'] < summary['cca']['median_trials']
    assert summary['pal']['median_trials'] > summary['cca']['median_trials']
    assert (out / 'compare.png').stat().st_size > 0
    for scheme in summary:
        assert (out / 'runs' / f'{scheme}-seed1' / 'result.yaml').exists()


def test_compare_without_ray_says_how_to_get_it(tmp_path):
    try:
        import ray  # noqa: F401
        pytest.skip('ray is installed here')
    except ImportError:
        pass
    result = subprocess.run([str(LIB / 'compare'), *TINY, '--seeds', '1', '--ray', 'auto',
                             '--output', str(tmp_path / 'c')], capture_output=True, text=True,
                            timeout=60, env=os.environ.copy())
    assert result.returncode == 2 and 'pip install ray' in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1
    assert not (tmp_path / 'c').exists()            # refused before anything ran


@pytest.mark.parametrize('args, match', [
    (['--schemes', 'pal,ccaa'], "'ccaa' is not one of"),
    (['--set', 'ga.elitism=-1'], 'ga.elitism = -1 is out of range'),
    (['--population', '6'], 'scheme pal-sampled: pal.sample_size = 10 is out of range 1..6'),
])
def test_compare_bad_arguments_exit_2(tmp_path, args, match, capsys):
    assert compare.main([*args, '--output', str(tmp_path / 'c')]) == 2
    assert match in capsys.readouterr().err


def test_bench_prints_its_figures(capsys):
    assert bench.main(['--bench-generations', '20']) == 0
    out = capsys.readouterr().out
    for name in ('evolve_trials_per_s', 'evolve_generations_per_s', 'evolve_evaluator_share'):
        assert f'BENCH {name} ' in out

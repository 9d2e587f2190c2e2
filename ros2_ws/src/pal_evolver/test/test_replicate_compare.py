"""replicate, compare and fidelity end to end on tiny configs and grids, and bench's figures."""
import os
import pathlib
import re
import subprocess

import pytest
import yaml

from pal_evolver import bench, compare, fidelity, replicate
from servobot_sim import arena_config, gait_tables
from servobot_testing.fake_ray import FakeRay

ROOT = pathlib.Path(__file__).resolve().parents[4]
LIB = ROOT / 'ros2_ws' / 'install' / 'pal_evolver' / 'lib' / 'pal_evolver'
TINY = ['--population', '6', '--stage1-generations', '3', '--generations', '60',
        '--period', '5', '--sample-size', '3', '--quiet']


def test_replicate_writes_table_figure_and_verdict(tmp_path, capsys):
    out = tmp_path / 'rep'
    assert replicate.main([*TINY, '--runs', '2', '--output', str(out)]) == 0
    printed = capsys.readouterr().out
    for name in ('BENCH replicate_wall_s', 'BENCH replicate_trials_per_s',
                 'BENCH replicate_runs_ge_14000', 'BENCH replicate_joint_push_share',
                 'BENCH replicate_circling_teams', '| gen 0 | gen 50 | gen 60 |',
                 '- run-1 (seed 1): ', 'makes a circle and regains timing'):
        assert name in printed
    results = yaml.safe_load((out / 'results.yaml').read_text())
    assert results['generations'] == [0, 50, 60] and results['runs_total'] == 2
    assert results['paper_result_reproduced'] is False       # 2 runs of 60 generations
    assert "not the paper's 5 x 5000" in results['verdict']
    assert (out / 'figure5.png').stat().st_size > 0 and (out / 'results.md').exists()
    assert results['behaviour']['teams'] == 2 and len(results['behaviour']['runs']) == 2
    assert 'What the robots do' in (out / 'results.md').read_text()
    saved = yaml.safe_load((out / 'replicate.yaml').read_text())
    assert saved['resolved']['arena'] == arena_config.preset_options(arena_config.DEFAULT_ARENA)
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
        assert s['runs'] == 2 and f'| {arena_config.DEFAULT_ARENA} | {scheme} | 2 |' in printed
        assert s['iqr'][0] <= s['median_final'] <= s['iqr'][1]
        assert s['last_elite_iqr'][0] <= s['median_last_elite'] <= s['last_elite_iqr'][1]
    # single evaluates k trials a generation, the others 2k or more
    assert summary['single']['median_trials'] < summary['cca']['median_trials']
    assert summary['pal']['median_trials'] > summary['cca']['median_trials']
    assert (out / 'compare.png').stat().st_size > 0
    for scheme in summary:
        assert (out / 'runs' / f'{scheme}-seed1' / 'result.yaml').exists()


def test_compare_runs_the_schemes_on_each_arena(tmp_path, capsys):
    out = tmp_path / 'cmp'
    heavy = tmp_path / 'heavy.yaml'
    heavy.write_text('preset: classic\nbox_load: 0.5\npusher_pace: held\n')
    assert compare.main([*TINY, '--seeds', '2', '--schemes', 'pal,single', '--arena',
                         f'classic,default,{arena_config.DEFAULT_ARENA},{heavy}', '--output',
                         str(out)]) == 0
    printed = capsys.readouterr().out
    results = yaml.safe_load((out / 'results.yaml').read_text())
    # default is named as its preset: the default and its preset are the same arena, once
    arenas = list(dict.fromkeys(['classic', arena_config.DEFAULT_ARENA, 'heavy']))
    assert list(results['arenas']) == arenas
    for arena in arenas:
        for scheme in ('pal', 'single'):
            assert f'| {arena} | {scheme} | 2 |' in printed
            assert (out / 'runs' / arena / f'{scheme}-seed1' / 'result.yaml').exists()
    saved = yaml.safe_load((out / 'runs' / 'heavy' / 'pal-seed1' / 'config.yaml').read_text())
    assert saved['resolved']['arena']['box_load'] == 0.5
    assert compare.main([*TINY, '--arena', 'classic,nope', '--output', str(tmp_path / 'x')]) == 2
    assert re.search(r"evaluator\.arena = '\S*nope' is neither a preset", capsys.readouterr().err)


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
    (['--scheme', 'cca'], '--scheme: compare runs every scheme in --schemes'),
])
def test_compare_bad_arguments_exit_2(tmp_path, args, match, capsys):
    assert compare.main([*args, '--output', str(tmp_path / 'c')]) == 2
    assert match in capsys.readouterr().err


@pytest.mark.parametrize('args, match', [
    (['--schemes', ','], "--schemes = ',' names no scheme"),
    (['--schemes', 'pal,cca,pal'], "--schemes: 'pal' is given twice"),
    (['--jobs', '0'], '--jobs = 0 is out of range 1..'),
    (['--ray', ''], "--ray = '' names no cluster"),   # it ran here, silently
    (['--arena', ',,'], "--arena = ',,' names no arena"),
])
def test_compare_refuses_no_scheme_a_scheme_twice_and_no_jobs(tmp_path, args, match, capsys,
                                                              monkeypatch):
    monkeypatch.setattr(compare, 'run_local', lambda *a, **k: pytest.fail('it ran'))
    assert compare.main([*TINY, '--seeds', '1', *args, '--output', str(tmp_path / 'c')]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and match in err[0], err
    assert not (tmp_path / 'c').exists()


@pytest.mark.parametrize('args, match', [
    (['--runs', '1001'], '--runs = 1001 is out of range 1..1000'),
    (['--jobs', '-1'], '--jobs = -1 is out of range 1..'),
])
def test_replicate_bad_arguments_exit_2(tmp_path, args, match, capsys, monkeypatch):
    monkeypatch.setattr(replicate, 'run_local', lambda *a, **k: pytest.fail('it ran'))
    assert replicate.main([*TINY, *args, '--output', str(tmp_path / 'r')]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and match in err[0], err
    assert not (tmp_path / 'r').exists()


def test_replicate_folders_name_the_seed_each_run_has():
    jobs = replicate.jobs_for({'seed': 4294967295}, 2, pathlib.Path('out'))
    assert [(pathlib.Path(j['output']).name, j['config']['seed']) for j in jobs] == [
        ('run-1-seed4294967295', 4294967295), ('run-2-seed0', 0)]


def test_bench_prints_its_figures(capsys):
    assert bench.main(['--bench-generations', '20']) == 0
    out = capsys.readouterr().out
    for name in ('evolve_trials_per_s', 'evolve_generations_per_s', 'evolve_evaluator_share'):
        assert f'BENCH {name} ' in out


TINY_GRID = """\
description: tiny grid for the tests
runs: 2
config:
  population_size: 6
  stage1: {generations: 3}
  stage2: {generations: 60}
  pal: {period: 5, sample_size: 3}
bench_cell: heavy
cells:
  - name: classic
    arena: classic
    gait_table: ideal
  - name: heavy
    note: a loaded box, held strides
    arena: {preset: classic, box_load: 0.5, pusher_pace: held}
  - name: noisy
    arena: {preset: classic, execution_noise: 1.0}
    gait_table: servobot
    gait_table_b: ideal
"""


def test_fidelity_runs_a_tiny_grid_cell_by_cell_and_resumes(tmp_path, capsys):
    grid, out = tmp_path / 'grid.yaml', tmp_path / 'fid'
    grid.write_text(TINY_GRID)
    assert fidelity.main(['--grid', str(grid), '--output', str(out), '--quiet',
                          '--cells', 'classic,heavy']) == 0
    printed = capsys.readouterr().out
    assert '| classic | classic | ideal | ' in printed
    assert '| heavy | pusher_pace held, box_load 0.5 | ' in printed
    assert 'not run yet: noisy' in printed
    for line in ('BENCH fidelity_runs_ge_14000 ', 'BENCH fidelity_first_generation_avg_14000 ',
                 'BENCH fidelity_joint_push_share ', 'BENCH fidelity_teams_circling ',
                 '# bench cell: heavy', 'BENCH fidelity_cells_done 2'):
        assert line in printed
    heavy = yaml.safe_load((out / 'results' / 'heavy.yaml').read_text())
    assert heavy['generations'] == [0, 50, 60] and heavy['runs_total'] == 2
    assert heavy['spec']['arena']['box_load'] == 0.5
    assert [r['seed'] for r in heavy['runs']] == [1, 2]
    assert heavy['average'][-1] == sum(r['elite_team_fitness'][-1] for r in heavy['runs']) / 2
    assert (out / 'runs' / 'heavy' / 'run-1-seed1' / 'result.yaml').exists()
    mtime = (out / 'results' / 'heavy.yaml').stat().st_mtime_ns
    # The rest of the grid: finished cells are read back, not run again.
    assert fidelity.main(['--grid', str(grid), '--output', str(out), '--quiet']) == 0
    printed = capsys.readouterr().out
    assert (out / 'results' / 'heavy.yaml').stat().st_mtime_ns == mtime
    assert '| noisy | execution_noise 1 | A servobot, B ideal | ' in printed
    # The checkpoint cadence cannot change results: finished cells are still read back.
    assert fidelity.main(['--grid', str(grid), '--output', str(out), '--quiet',
                          '--checkpoint-every', '7']) == 0
    printed = capsys.readouterr().out
    assert 'BENCH fidelity_cells_done 3' in printed
    # the grid's wall time: every cell's, timed when it ran, not this invocation's
    walls = [yaml.safe_load((out / 'results' / f'{c}.yaml').read_text())['wall_time_s']
             for c in ('classic', 'heavy', 'noisy')]
    assert f'BENCH fidelity_wall_s {sum(walls):.1f}\n' in printed
    assert (out / 'results' / 'heavy.yaml').stat().st_mtime_ns == mtime
    noisy = yaml.safe_load((out / 'results' / 'noisy.yaml').read_text())
    assert noisy['spec']['gait_tables']['a']['name'] == 'servobot'
    assert (out / 'fidelity.png').stat().st_size > 0
    assert '| cell | gen 0 | gen 50 | gen 60 |' in (out / 'fidelity.md').read_text()
    # A changed spec is refused, naming the field that differs.
    assert fidelity.main(['--grid', str(grid), '--output', str(out), '--quiet',
                          '--set', 'ga.mutation_rate=0.05']) == 2
    err = capsys.readouterr().err
    assert 'classic.yaml was made with another spec (config.ga.mutation_rate differs)' in err


@pytest.mark.parametrize('text, match', [
    ('cells: []\n', 'cells must be a non-empty list'),
    ('cells:\n  - {name: a, arena: {box_load: 2}}\n', r'cells\[a\]\.arena\.box_load = 2 is out'),
    ('cells:\n  - {name: a}\n  - {name: a}\n', "name = 'a' is used twice"),
    ('cells:\n  - {name: a b}\n', "name = 'a b' must be"),
    ('cells:\n  - {name: a, colour: red}\n', r'cells\[0\]\.colour is not a known key'),
    ('cells:\n  - {name: a, config: {ga: {mutation_rat: 1}}}\n', "unknown key 'ga.mutation_rat'"),
    ('cells:\n  - {name: a, config: {ga: {mutation_rate: 2.0}}}\n',
     r'cells\[a\]\.config\.ga\.mutation_rate = 2\.0 is out of range'),
    ('cells:\n  - {name: a, config: {ga: {elitism: 80}}}\n',
     r'cells\[a\]\.config: ga\.elitism = 80 is out of range'),
    ('runs: 0\ncells:\n  - {name: a}\n', r'runs = 0 is out of range 1\.\.1000'),
    ('bench_cell: b\ncells:\n  - {name: a}\n', "bench_cell = 'b' is not a cell"),
    ('cells:\n  - {name: a, arena: nope}\n', r"evaluator\.arena = '\S*nope' is neither a preset"),
])
def test_fidelity_refuses_a_bad_grid_naming_the_field(tmp_path, capsys, text, match):
    grid = tmp_path / 'grid.yaml'
    grid.write_text(text)
    assert fidelity.main(['--grid', str(grid), '--output', str(tmp_path / 'out')]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and re.search(match, err[0]), err


def test_fidelity_refuses_a_blank_ray_address(tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(fidelity, 'run_local', lambda *a, **k: pytest.fail('it ran'))
    grid = tmp_path / 'grid.yaml'
    grid.write_text('cells:\n  - {name: a}\n')
    assert fidelity.main(['--grid', str(grid), '--output', str(tmp_path / 'out'), '--ray',
                          ' ']) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--ray = ' ' names no cluster" in err[0], err


def test_the_default_grid_is_valid_and_names_its_cells():
    from servobot_sim.resources import config_file
    grid = fidelity.load_grid(config_file('pal_evolver', 'fidelity.yaml'))
    names = [c.name for c in grid.cells]
    assert grid.runs == 5 and grid.bench_cell in names and len(names) == len(set(names))
    assert 'classic-ideal' in names
    # the bench cell is the default arena and table (it moves with the default)
    bench = grid.cells[names.index(grid.bench_cell)]
    options = (arena_config.arena_options_from_dict(bench.arena) if isinstance(bench.arena, dict)
               else arena_config.arena_options(bench.arena))
    assert options == arena_config.preset_options(arena_config.DEFAULT_ARENA)
    assert bench.gait_table == gait_tables.DEFAULT_GAIT_TABLE and bench.gait_table_b == ''


def test_a_replicate_from_before_the_arena_options_resumes(tmp_path, capsys):
    out = tmp_path / 'rep'
    assert replicate.main([*TINY, '--runs', '2', '--output', str(out)]) == 0
    first = yaml.safe_load((out / 'results.yaml').read_text())
    # as the version before named tables and arena options wrote it
    record = yaml.safe_load((out / 'replicate.yaml').read_text())
    del record['resolved']
    for key in ('gait_table_b', 'arena', 'rescore_trials'):
        del record['config']['evaluator'][key]
    record['config']['evaluator']['gait_table'] = ''
    (out / 'replicate.yaml').write_text(yaml.safe_dump(record))
    for run in out.glob('run-*'):
        (run / 'elite_team.yaml').unlink()
        saved = yaml.safe_load((run / 'config.yaml').read_text())
        del saved['resolved']
        (run / 'config.yaml').write_text(yaml.safe_dump(saved))
    capsys.readouterr()
    assert replicate.main(['--resume', str(out), '--quiet']) == 0
    printed = capsys.readouterr().out
    assert 'its best team: the folder predates elite_team.yaml' in printed
    again = yaml.safe_load((out / 'results.yaml').read_text())
    assert again['runs'] == first['runs']
    assert again['config']['evaluator']['arena'] == 'classic'
    assert again['config']['evaluator']['gait_table'] == 'ideal'


def test_fidelity_on_ray_writes_each_cell_as_its_runs_return(tmp_path, capsys, monkeypatch):
    import sys

    from pal_evolver import runner
    fake = FakeRay()   # returns the runs as they were submitted
    monkeypatch.setitem(sys.modules, 'ray', fake)
    monkeypatch.setattr(runner, '_init_worker', lambda *args: None)   # keeps our SIGINT
    grid, out = tmp_path / 'grid.yaml', tmp_path / 'fid'
    grid.write_text(TINY_GRID)
    assert fidelity.main(['--grid', str(grid), '--output', str(out), '--quiet', '--ray',
                          'auto', '--cells', 'classic,heavy']) == 0
    assert fake.address == 'auto' and fake.waited == 4          # 2 cells x 2 runs
    for cell in ('classic', 'heavy'):
        saved = yaml.safe_load((out / 'results' / f'{cell}.yaml').read_text())
        assert saved['runs_total'] == 2 and len(saved['runs']) == 2
    assert not (out / 'runs').exists()          # on Ray the runs stay in memory
    assert '| heavy | pusher_pace held, box_load 0.5 | ' in capsys.readouterr().out

"""fidelity --ray's bookkeeping without Ray: a fake ray module returns the runs out of order.

Each run is a real (tiny) run, done in this process when the fake's get() asks for it, so a
run that _run_ray drops, gives to the wrong cell or puts in the wrong place changes a cell's
results against the same grid run on the local cores.
"""
import socket
import sys

import pytest
import yaml

from pal_evolver import fidelity, runner
from servobot_testing.fake_ray import FakeRay

GRID = """\
description: fidelity --ray bookkeeping
runs: 3
config:
  population_size: 6
  stage1: {generations: 3}
  stage2: {generations: 40}
  pal: {period: 5, sample_size: 3}
bench_cell: loaded
cells:
  - name: classic
    arena: classic
    gait_table: ideal
  - name: loaded
    arena: {preset: classic, box_load: 0.5, pusher_pace: held}
    gait_table: servobot
"""
# jobs 0..2 are classic's runs, 3..5 loaded's: loaded finishes first, the cells interleave
# and each cell's runs come back out of order
ORDER = [4, 1, 5, 3, 2, 0]


def _results(out):
    """Each cell's results file, without its wall time (the one field a run may change)."""
    found = {}
    for path in sorted((out / 'results').glob('*.yaml')):
        data = yaml.safe_load(path.read_text())
        data.pop('wall_time_s')
        found[path.stem] = data
    return found


@pytest.fixture(scope='module')
def local(tmp_path_factory):
    """The grid's results on the local cores, once for every test here."""
    tmp = tmp_path_factory.mktemp('local')
    (tmp / 'grid.yaml').write_text(GRID)
    assert fidelity.main(['--grid', str(tmp / 'grid.yaml'), '--output', str(tmp / 'out'),
                          '--quiet']) == 0
    return _results(tmp / 'out')


@pytest.fixture
def grid(tmp_path, monkeypatch):
    monkeypatch.setattr(runner, '_init_worker', lambda *args: None)   # keeps our SIGINT
    (tmp_path / 'grid.yaml').write_text(GRID)
    return tmp_path / 'grid.yaml'


def _fake(monkeypatch, out, order=ORDER, **kwargs):
    """A fake ray module, installed, returning runs in `order`; it notes the cells written
    under `out` at each result."""
    (out / 'results').mkdir(parents=True, exist_ok=True)
    fake = FakeRay(order=order, results_dir=out / 'results', **kwargs)
    monkeypatch.setitem(sys.modules, 'ray', fake)
    return fake


def _main(grid, out, address='auto'):
    return fidelity.main(['--grid', str(grid), '--output', str(out), '--quiet', '--ray',
                          address])


def test_runs_returning_out_of_order_give_the_local_results(grid, tmp_path, monkeypatch,
                                                              capsys, local):
    out = tmp_path / 'ray'
    fake = _fake(monkeypatch, out)
    assert _main(grid, out) == 0
    assert fake.address == 'auto'
    assert [(j['cell'], j['name'], j['config']['seed']) for j in fake.submitted] == [
        (c, f'run-{i}', i) for c in ('classic', 'loaded') for i in (1, 2, 3)]
    assert all(j['output'] is None for j in fake.submitted)      # runs stay on the workers
    assert sorted(fake.returned) == list(range(6)) and fake.cancelled == []
    assert _results(out) == local
    # each cell is written as soon as its last run is back: loaded's before classic's last
    assert fake.files_at_get[3] == [] and fake.files_at_get[2] == ['loaded']
    err = capsys.readouterr().err
    assert err.index('cell loaded: ') < err.index('cell classic: ')
    assert not (out / 'runs').exists()


def test_ctrl_c_keeps_finished_cells_and_a_rerun_finishes_the_rest(grid, tmp_path, monkeypatch,
                                                                   capsys, local):
    out = tmp_path / 'ray'
    fake = _fake(monkeypatch, out, interrupt_after=4)   # loaded done, classic has 1 of 3
    assert _main(grid, out) == 130
    err = capsys.readouterr().err
    assert 'Traceback' not in err
    assert 'stopping: the runs of classic are dropped' in err
    assert f'fidelity: stopped; finished cells are in {out}/results/' in err
    assert sorted(fake.cancelled) == [0, 2]        # the runs still out are cancelled
    assert _results(out) == {'loaded': local['loaded']}
    mtime = (out / 'results' / 'loaded.yaml').stat().st_mtime_ns
    # the same command again runs only classic's runs
    fake = _fake(monkeypatch, out, order=[2, 0, 1])
    assert _main(grid, out) == 0
    assert [(j['cell'], j['name']) for j in fake.submitted] == [
        ('classic', 'run-1'), ('classic', 'run-2'), ('classic', 'run-3')]
    assert _results(out) == local
    assert (out / 'results' / 'loaded.yaml').stat().st_mtime_ns == mtime
    assert '| loaded | ' in capsys.readouterr().out
    # nothing left to run: the report needs no cluster
    fake = _fake(monkeypatch, out)
    fake.init = None            # calling it would fail
    assert _main(grid, out) == 0 and fake.submitted == []


def test_a_failed_task_is_one_line_and_cancels_the_rest(grid, tmp_path, monkeypatch, capsys):
    out = tmp_path / 'ray'
    fake = _fake(monkeypatch, out, fail=5)    # the third result back
    assert _main(grid, out) == 2
    err = capsys.readouterr().err
    assert 'fidelity: error: a Ray task failed: FakeRayError: ray::_ray_job() (pid=1)\n' in err
    assert 'Traceback' not in err
    assert sorted(fake.cancelled) == [0, 2, 3]
    assert _results(out) == {}


def test_an_address_where_nothing_listens_is_refused_at_once(grid, tmp_path, monkeypatch,
                                                             capsys):
    with socket.socket() as s:
        s.bind(('127.0.0.1', 0))
        port = s.getsockname()[1]      # closed when the block ends: nothing listens there
    out = tmp_path / 'ray'
    fake = _fake(monkeypatch, out)
    for address in (f'127.0.0.1:{port}', f'ray://127.0.0.1:{port}'):
        assert _main(grid, out, address) == 2
        err = capsys.readouterr().err
        assert f'fidelity: error: --ray {address}: no Ray cluster answers there' in err
        assert err.count('\n') == 1
    assert fake.address is None and fake.submitted == []


def test_an_error_from_ray_init_names_the_address(grid, tmp_path, monkeypatch, capsys):
    out = tmp_path / 'ray'
    fake = _fake(monkeypatch, out)

    def init(address=None, **kwargs):
        raise ConnectionError('Could not find any running Ray instance.\nmore detail')
    fake.init = init
    assert _main(grid, out) == 2
    err = capsys.readouterr().err
    assert err == ('fidelity: error: --ray auto: ConnectionError: Could not find any running '
                   'Ray instance.\n')


def test_ctrl_c_in_compare_on_ray_stops_without_a_traceback(grid, tmp_path, monkeypatch,
                                                             capsys):
    from pal_evolver import compare
    out = tmp_path / 'compare'
    fake = _fake(monkeypatch, out, order=list(range(4)), interrupt_after=1)
    code = compare.main(['--schemes', 'pal,cca', '--seeds', '2', '--generations', '20',
                         '--stage1-generations', '3', '--population', '6', '--output',
                         str(out), '--quiet', '--ray', 'auto'])
    err = capsys.readouterr().err
    assert code == 130 and 'Traceback' not in err, err
    assert 'stopped; the Ray runs are dropped' in err
    assert sorted(fake.cancelled) == [1, 2, 3]

"""Whole runs with the real batch evaluator: every scheme end to end, the output folder,
stage 2 keeping the approach cycles, and resume giving exactly the uninterrupted result."""
import csv
import io
import os
import pathlib
import signal
import subprocess
import threading
import time

import numpy as np
import pytest
import yaml

from pal_evolver import config, schemes
from pal_evolver.errors import RunError
from pal_evolver.evaluator import make_evaluator, model_from_resolved
from pal_evolver.evolution import Evolution
from pal_evolver.run_files import read_csv, team_genes
from servobot_sim import arena_config, gait_tables, model, team_io
from servobot_sim.genes import APPROACH, REGAIN

ROOT = pathlib.Path(__file__).resolve().parents[4]
EVOLVE = ROOT / 'ros2_ws' / 'install' / 'pal_evolver' / 'lib' / 'pal_evolver' / 'evolve'


def small(**over):
    cfg = config.default_config()
    cfg.update({'population_size': 8, 'stage1.generations': 4, 'stage2.generations': 14,
                'pal.period': 5, 'pal.sample_size': 3, 'output.checkpoint_every': 4})
    cfg.update(over)
    return config.validate(cfg)


@pytest.mark.parametrize('scheme', schemes.SCHEMES)
def test_each_scheme_runs_end_to_end(tmp_path, scheme):
    cfg = small(scheme=scheme)
    evaluator = make_evaluator(cfg)
    run = Evolution(cfg, evaluator, tmp_path)
    run.start()
    assert run.run() is True and run.finished
    for name in ('config.yaml', 'generations.csv', 'timing.csv', 'best_team.yaml',
                 'checkpoint.npz', 'fitness.png', 'result.yaml'):
        assert (tmp_path / name).stat().st_size > 0, name
    rows = read_csv(tmp_path / 'generations.csv')
    assert [(r['stage'], r['generation']) for r in rows] == \
        [(1, g) for g in range(5)] + [(2, g) for g in range(15)]
    assert rows[-1]['trials'] == run.trials == evaluator.trials
    # best-so-far never decreases and is the max of the elite teams
    best = [r['best_so_far_team_fitness'] for r in rows if r['stage'] == 2]
    elite = [r['elite_team_fitness'] for r in rows if r['stage'] == 2]
    assert best == list(np.maximum.accumulate(elite))
    # best_team.yaml is servobot_sim's team file, and the scalar reference agrees on it
    team = team_io.load_team_yaml(tmp_path / 'best_team.yaml')
    assert team.partner_scheme == scheme and team.fitness == best[-1]
    assert model.run_trial(team.genes_a, team.genes_b).fitness == team.fitness
    saved = config.validate(config.flatten(yaml.safe_load((tmp_path / 'config.yaml')
                                                          .read_text())))
    assert saved == config.absolute_paths(dict(cfg)) == run.config
    result = yaml.safe_load((tmp_path / 'result.yaml').read_text())
    assert result['trials'] == run.trials and result['best_team_fitness'] == best[-1]


def test_pal_trial_counts_with_the_real_evaluator():
    k, period = 6, 4
    cfg = small(population_size=k, **{'pal.period': period, 'stage1.generations': 2})
    run = Evolution(cfg, make_evaluator(cfg))
    run.run()
    rows = run.records
    per_generation = np.diff([0] + [r['trials'] for r in rows])
    for r, n in zip(rows, per_generation):
        if r['stage'] == 1:
            assert n == 2 * k
        else:
            assert n == (k * k if r['generation'] % period == 0 else 2 * k)
            assert r['punctuated'] == (r['generation'] % period == 0)
    assert run.evaluator.trials == rows[-1]['trials']


@pytest.mark.parametrize('scheme', ['pal', 'single'])
def test_stage2_keeps_every_approach_cycle_from_stage1(scheme):
    cfg = small(scheme=scheme, **{'ga.mutation_rate': 0.2, 'ga.crossover': 'uniform',
                                  'stage2.generations': 30})
    seen = {}

    def watch(run, record, changed):
        genes_a, genes_b = run.genes()
        if record['stage'] == 1 and record['generation'] == cfg['stage1.generations']:
            seen['stage1_a'] = {g[APPROACH].tobytes() for g in genes_a}
            seen['stage1_b'] = {g[APPROACH].tobytes() for g in genes_b}
        elif record['stage'] == 2:
            assert {g[APPROACH].tobytes() for g in genes_a} <= seen['stage1_a']
            assert {g[APPROACH].tobytes() for g in genes_b} <= seen['stage1_b']
    run = Evolution(cfg, make_evaluator(cfg), on_generation=watch)
    run.run()
    assert run.finished and 'stage1_a' in seen


def test_same_seed_same_run_and_another_seed_differs():
    def rows(seed):
        cfg = small(seed=seed)
        run = Evolution(cfg, make_evaluator(cfg))
        run.run()
        return run.records, run.bits_a.tobytes(), run.bits_b.tobytes()
    assert rows(3) == rows(3)
    assert rows(3)[1:] != rows(4)[1:]


def _read(path):
    return pathlib.Path(path).read_bytes()


def test_resume_after_a_clean_stop_is_identical(tmp_path):
    cfg = small(**{'stage2.generations': 40, 'output.checkpoint_every': 7})
    ref = tmp_path / 'ref'
    r = Evolution(cfg, make_evaluator(cfg), ref)
    r.start()
    r.run()
    stop = threading.Event()
    part = tmp_path / 'part'

    def stop_at(run, record, changed):
        if record['stage'] == 2 and record['generation'] == 17:
            stop.set()
    run = Evolution(cfg, make_evaluator(cfg), part, stop_at)
    run.start()
    assert run.run(stop) is False
    assert read_csv(part / 'generations.csv')[-1]['generation'] == 17
    resumed = Evolution.resume(part)
    assert (resumed.stage, resumed.generation) == (2, 18)
    assert resumed.run() is True
    for name in ('generations.csv', 'best_team.yaml', 'config.yaml'):
        assert _read(part / name) == _read(ref / name), name
    # A finished run resumes to nothing new.
    again = Evolution.resume(part)
    assert again.finished and again.run() is True
    assert _read(part / 'generations.csv') == _read(ref / 'generations.csv')


@pytest.mark.parametrize('scheme', ['pal', 'single'])
def test_resume_after_kill_9_is_byte_identical(tmp_path, scheme):
    """Kill -9 a run mid-way after a checkpoint, resume it, compare with an uninterrupted run."""
    (tmp_path / 'cfg.yaml').write_text(yaml.safe_dump(config.nest({
        'scheme': scheme, 'population_size': 16, 'stage1.generations': 30,
        'stage2.generations': 3000, 'pal.period': 10, 'output.checkpoint_every': 100})))
    cfg_file = str(tmp_path / 'cfg.yaml')
    env = os.environ.copy()
    ref, part = tmp_path / 'ref', tmp_path / 'part'
    done = subprocess.run([str(EVOLVE), '--no-ros', '--quiet', '--config', cfg_file,
                           '--output', str(ref)], capture_output=True, text=True, timeout=300,
                          env=env)
    assert done.returncode == 0, done.stderr
    proc = subprocess.Popen([str(EVOLVE), '--no-ros', '--quiet', '--config', cfg_file,
                             '--output', str(part)], stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE, env=env)
    try:
        deadline = time.monotonic() + 120
        size_at_checkpoint = None
        while time.monotonic() < deadline and proc.poll() is None:
            ckpt = part / 'checkpoint.npz'
            if size_at_checkpoint is None and ckpt.exists():
                with np.load(ckpt) as data:
                    meta = yaml.safe_load(str(data['meta']))
                if meta['stage'] == 2:
                    size_at_checkpoint = meta['csv_offset']
            if size_at_checkpoint is not None and \
                    (part / 'generations.csv').stat().st_size > size_at_checkpoint + 500:
                break
            time.sleep(0.005)
        assert proc.poll() is None, 'the run finished before it could be killed'
        proc.send_signal(signal.SIGKILL)
        proc.wait(10)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert not (part / 'result.yaml').exists()
    # The killed run wrote rows past its checkpoint: resume must cut them and redo them.
    assert (part / 'generations.csv').stat().st_size > size_at_checkpoint
    resumed = subprocess.run([str(EVOLVE), '--no-ros', '--quiet', '--resume', str(part)],
                             capture_output=True, text=True, timeout=300, env=env)
    assert resumed.returncode == 0, resumed.stderr
    for name in ('generations.csv', 'best_team.yaml'):
        assert _read(part / name) == _read(ref / name), name
    rows = list(csv.DictReader(io.StringIO((part / 'generations.csv').read_text())))
    keys = [(r['stage'], r['generation']) for r in rows]
    assert len(keys) == len(set(keys)) == 31 + 3001      # no generation repeated or lost


def test_ctrl_c_stops_cleanly_and_keeps_the_work(tmp_path):
    (tmp_path / 'cfg.yaml').write_text(yaml.safe_dump(config.nest({
        'population_size': 16, 'stage1.generations': 10, 'stage2.generations': 100000,
        'output.checkpoint_every': 0})))
    out = tmp_path / 'run'
    proc = subprocess.Popen([str(EVOLVE), '--no-ros', '--quiet', '--config',
                             str(tmp_path / 'cfg.yaml'), '--output', str(out)],
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                            env=os.environ.copy())
    try:
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline and not (
                (out / 'generations.csv').exists()
                and (out / 'generations.csv').stat().st_size > 20000):
            time.sleep(0.01)
        proc.send_signal(signal.SIGINT)
        _, err = proc.communicate(timeout=30)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert proc.returncode == 130, err
    assert 'Traceback' not in err and '--resume' in err
    rows = read_csv(out / 'generations.csv')
    run = Evolution.resume(out)
    assert (run.stage, run.generation) == (rows[-1]['stage'], rows[-1]['generation'] + 1)
    assert (out / 'fitness.png').exists() and (out / 'best_team.yaml').exists()
    genes_a, genes_b = team_genes(run.best_team)
    assert model.run_trial(genes_a, genes_b).fitness == run.best_team['fitness']


def test_ctrl_c_while_the_run_opens_stops_without_a_traceback(tmp_path, monkeypatch, capsys):
    from pal_evolver import cli

    def interrupted(*args, **kwargs):   # a Ctrl-C while a checkpoint loads or the kernel compiles
        raise KeyboardInterrupt
    monkeypatch.setattr(cli, 'open_run', interrupted)
    args = cli.evolve_parser().parse_args(['--no-ros', '--output', str(tmp_path / 'run')])
    assert cli.run_plain(args) == cli.EXIT_STOPPED
    assert capsys.readouterr().err == 'evolve: stopped before the first generation\n'


def test_output_folder_holding_a_run_is_refused(tmp_path):
    cfg = small()
    run = Evolution(cfg, make_evaluator(cfg), tmp_path)
    run.start()
    run.close()
    with pytest.raises(ValueError, match='already holds a run'):
        Evolution(cfg, make_evaluator(cfg), tmp_path).start()


def test_checkpoint_write_is_atomic(tmp_path, monkeypatch):
    """A failure while writing a checkpoint leaves the previous one intact."""
    cfg = small()
    run = Evolution(cfg, make_evaluator(cfg), tmp_path)
    run.start()
    run.step()
    run.checkpoint()
    before = _read(tmp_path / 'checkpoint.npz')
    run.step()

    def broken(*a, **k):
        raise OSError('disk full')
    monkeypatch.setattr(np, 'savez', broken)
    with pytest.raises(OSError):
        run.checkpoint()
    assert _read(tmp_path / 'checkpoint.npz') == before
    run.close()


@pytest.mark.parametrize('scheme', schemes.SCHEMES)
def test_the_cga_climbs_a_smooth_fitness(fake_evaluator, scheme):
    """On the stand-in evaluator's smooth fitness (share of 1 bits in A's push cycle, of 0
    bits in B's), every scheme's elite team improves far beyond the random start."""
    cfg = small(scheme=scheme, population_size=20, **{'stage1.generations': 30,
                                                       'stage2.generations': 60,
                                                       'ga.mutation_rate': 0.01})
    run = Evolution(cfg, fake_evaluator)
    run.run()
    stage1 = [r for r in run.records if r['stage'] == 1]
    stage2 = [r for r in run.records if r['stage'] == 2]
    assert stage1[-1]['mean_fitness_a'] > stage1[0]['mean_fitness_a'] + 20   # of 250
    assert stage2[-1]['best_so_far_team_fitness'] > 1.4 * stage2[0]['elite_team_fitness']
    assert run.trials == fake_evaluator.trials


# ---------------------------------------------------------------- the model a run stores

def _table_file(path, turn_bias=0.0, spread=None):
    table = gait_tables.load_gait_table('ideal')
    rows = []
    for g in range(1, 32):
        row = {'gait': g, 'distance': float(table.distance[g]),
               'turn': float(table.turn[g]) + turn_bias}
        if spread:
            row.update(distance_sd=spread[0], turn_sd=spread[1])
        rows.append(row)
    path.write_text(yaml.safe_dump({'description': 'test', 'gaits': rows}))
    return path


def test_config_yaml_stores_the_concrete_tables_and_arena(tmp_path):
    cfg = small(**{'evaluator.gait_table_b': str(_table_file(tmp_path / 'b.yaml', 0.5))})
    run = Evolution(cfg, make_evaluator(cfg), tmp_path / 'out')
    run.start()
    run.close()
    data = yaml.safe_load((tmp_path / 'out' / 'config.yaml').read_text())
    assert data['evaluator']['gait_table'] == gait_tables.DEFAULT_GAIT_TABLE    # '' named
    assert data['evaluator']['arena'] == arena_config.DEFAULT_ARENA
    resolved = data['resolved']
    assert resolved['arena'] == arena_config.preset_options(arena_config.DEFAULT_ARENA)
    a, b = resolved['gait_tables']['a'], resolved['gait_tables']['b']
    assert a['name'] == gait_tables.DEFAULT_GAIT_TABLE
    assert a['sha256'] == gait_tables.load_gait_table(gait_tables.DEFAULT_GAIT_TABLE).sha256
    assert b['name'] == str(tmp_path / 'b.yaml') and b['table']['gaits'][15]['turn'] == 0.5
    assert gait_tables.GaitTable.from_dict(b['table']).sha256 == b['sha256']
    # the config.yaml of a run can be given as --config (its resolved section is not config)
    assert config.load(tmp_path / 'out' / 'config.yaml')['population_size'] == 8


def run_and_stop(cfg, tmp_path, generation):
    """An uninterrupted run in tmp_path/ref, and the same run stopped after stage-2
    `generation` in tmp_path/part; returns the stopped folder."""
    ref = Evolution(cfg, make_evaluator(cfg), tmp_path / 'ref')
    ref.start()
    ref.run()
    stop = threading.Event()

    def stop_at(run, record, changed):
        if record['stage'] == 2 and record['generation'] == generation:
            stop.set()
    run = Evolution(cfg, make_evaluator(cfg), tmp_path / 'part', stop_at)
    run.start()
    run.run(stop)
    return tmp_path / 'part'


def test_resume_keeps_the_stored_table_when_the_file_changes(tmp_path):
    table = _table_file(tmp_path / 'mine.yaml', 1.0)
    cfg = small(**{'stage2.generations': 30, 'evaluator.gait_table': str(table)})
    part = run_and_stop(cfg, tmp_path, 11)
    _table_file(table, -3.0)                     # the file is edited after the run started
    resumed = Evolution.resume(part)
    assert resumed.run() is True
    assert _read(part / 'generations.csv') == _read(tmp_path / 'ref' / 'generations.csv')


def _legacy(folder):
    """Rewrite a run folder's checkpoint as the version before tables had names and the
    arena options existed wrote it."""
    import json
    with np.load(folder / 'checkpoint.npz') as data:
        arrays = {name: data[name] for name in data.files}
    meta = json.loads(str(arrays['meta']))
    for key in ('resolved', 'elite_team'):
        meta.pop(key)
    for key in ('evaluator.gait_table_b', 'evaluator.arena', 'evaluator.rescore_trials'):
        meta['config'].pop(key)
    meta['config']['evaluator.gait_table'] = ''
    arrays['meta'] = np.array(json.dumps(meta))
    buffer = io.BytesIO()
    np.savez(buffer, **arrays)
    (folder / 'checkpoint.npz').write_bytes(buffer.getvalue())


def test_an_old_run_folder_resumes_on_the_ideal_table_and_classic_arena(tmp_path):
    cfg = small(**{'stage2.generations': 20, 'evaluator.gait_table': 'ideal',
                   'evaluator.arena': 'classic'})
    part = run_and_stop(cfg, tmp_path, 7)
    _legacy(part)
    resumed = Evolution.resume(part)
    assert resumed.config['evaluator.gait_table'] == 'ideal'
    assert resumed.config['evaluator.arena'] == 'classic'
    assert resumed.resolved['arena'] == arena_config.ARENA_PRESETS['classic']
    assert resumed.run() is True
    assert _read(part / 'generations.csv') == _read(tmp_path / 'ref' / 'generations.csv')


def test_a_checkpoint_with_an_edited_table_is_refused(tmp_path):
    import json
    cfg = small()
    run = Evolution(cfg, make_evaluator(cfg), tmp_path / 'out')
    run.start()
    run.step()
    run.checkpoint()
    run.close()
    with np.load(tmp_path / 'out' / 'checkpoint.npz') as data:
        arrays = {name: data[name] for name in data.files}
    meta = json.loads(str(arrays['meta']))
    meta['resolved']['gait_tables']['b']['table']['gaits'][3]['turn'] = 1.0
    arrays['meta'] = np.array(json.dumps(meta))
    buffer = io.BytesIO()
    np.savez(buffer, **arrays)
    (tmp_path / 'out' / 'checkpoint.npz').write_bytes(buffer.getvalue())
    with pytest.raises(RunError, match=r'gait_tables\.b: its content does not match its '
                                       r'sha256'):
        Evolution.resume(tmp_path / 'out')


# ---------------------------------------------------------------- execution noise

def noisy(tmp_path, **over):
    arena = tmp_path / 'noisy_arena.yaml'
    arena.write_text('preset: classic\nexecution_noise: 1.0\n')
    table = _table_file(tmp_path / 'spread.yaml', 0.0, spread=(0.3, 2.0))
    return small(**{'evaluator.arena': str(arena), 'evaluator.gait_table': str(table),
                    'evaluator.rescore_trials': 7, **over})


def test_a_noisy_run_rescores_its_elite_team_and_is_reproducible(tmp_path):
    cfg = noisy(tmp_path, **{'population_size': 16, 'stage1.generations': 30,
                             'stage2.generations': 30})
    evaluator = make_evaluator(cfg)
    assert evaluator.noisy
    run = Evolution(cfg, evaluator)
    elites = []
    run.on_generation = lambda r, record, changed: (elites.append(r.elite_team)
                                                     if record['stage'] == 2 else None)
    run.run()
    k, period = cfg['population_size'], cfg['pal.period']
    per_generation = np.diff([0] + [r['trials'] for r in run.records])
    for r, n in zip(run.records, per_generation):
        if r['stage'] == 2:    # the scheme's trials and 7 re-scoring trials
            assert n == (k * k if r['generation'] % period == 0 else 2 * k) + 7
    # the recorded elite fitness is the mean of its 7 trials keyed (seed, 3, generation, t)
    arena, tables = model_from_resolved(run.resolved)
    checked = 0
    for record, elite in zip([r for r in run.records if r['stage'] == 2], elites):
        genes_a, genes_b = team_genes(elite)
        scores = [model.run_trial(genes_a, genes_b, config=arena, table=tables,
                                  noise_key=(cfg['seed'], 3, record['generation'], t)).fitness
                  for t in range(7)]
        assert record['elite_team_fitness'] == pytest.approx(np.mean(scores), abs=1e-9)
        checked += any(scores)
    assert checked > 0
    again = Evolution(cfg, make_evaluator(cfg))
    again.run()
    assert again.records == run.records
    other = Evolution(dict(cfg, seed=2), make_evaluator(cfg))
    other.run()
    assert other.records != run.records


def test_a_noisy_run_resumes_byte_identically(tmp_path):
    cfg = noisy(tmp_path, **{'stage2.generations': 25, 'output.checkpoint_every': 5})
    part = run_and_stop(cfg, tmp_path, 12)
    Evolution.resume(part).run()
    for name in ('generations.csv', 'best_team.yaml', 'elite_team.yaml'):
        assert _read(part / name) == _read(tmp_path / 'ref' / name), name


def _stopped_and_resumed(cfg, part, generation):
    """The run stopped after stage-2 `generation` in `part`, resumed (not yet run on)."""
    stop = threading.Event()

    def stop_at(run, record, changed):
        if record['stage'] == 2 and record['generation'] == generation:
            stop.set()
    run = Evolution(cfg, make_evaluator(cfg), part, stop_at)
    run.start()
    assert run.run(stop) is False
    return Evolution.resume(part)


@pytest.mark.parametrize('scheme', ['pal', 'single'])
def test_the_speed_layout_evolves_resumes_and_writes_its_team(tmp_path, scheme):
    cfg = small(scheme=scheme, layout='speed', **{'evaluator.gait_table': 'servobot_speed',
                                                  'stage2.generations': 20,
                                                  'output.checkpoint_every': 5})
    ref = tmp_path / 'ref'
    r = Evolution(cfg, make_evaluator(cfg), ref)
    r.start()
    r.run()
    team = team_io.load_team_yaml(ref / 'best_team.yaml')
    assert team.layout.name == 'speed' and team.genes_a.shape == (2, 9, 3)
    assert yaml.safe_load((ref / 'config.yaml').read_text())['layout'] == 'speed'
    part = tmp_path / 'part'
    resumed = _stopped_and_resumed(cfg, part, 9)
    assert resumed.layout.name == 'speed' and resumed.run() is True
    for name in ('generations.csv', 'best_team.yaml'):
        assert _read(part / name) == _read(ref / name), name


def test_the_speed_layout_needs_a_table_with_a_speed_axis():
    with pytest.raises(ValueError, match=r"evaluator\.gait_table = 'servobot' has no speed "
                                         'axis, which layout speed needs'):
        make_evaluator(small(layout='speed'))
    with pytest.raises(ValueError, match=r"evaluator\.gait_table_b = 'ideal' has no speed"):
        make_evaluator(small(layout='speed', **{'evaluator.gait_table': 'servobot_speed',
                                                'evaluator.gait_table_b': 'ideal'}))
    with pytest.raises(ValueError, match="layout = 'fast' is not one of 'paper', 'speed'"):
        small(layout='fast')


def test_the_speed_regain_layout_needs_a_speed_table_and_takes_the_model_update():
    small(layout='speed_regain', **{'anytime.robots': 'lab', 'anytime.update': 'model'})
    small(layout='regain', **{'anytime.robots': 'lab', 'anytime.update': 'model'})
    with pytest.raises(ValueError, match=r'has no speed axis, which layout speed_regain needs'):
        make_evaluator(small(layout='speed_regain'))


@pytest.mark.parametrize('scheme', ['pal', 'single'])
def test_the_regain_layout_evolves_its_regain_cycle_in_stage_2_and_resumes(tmp_path, scheme):
    """Stage 1 evolves the approach cycle only; stage 2 the push and the regain cycles, its
    approach cycles kept. The team file holds the regain cycles; a resume is byte-identical."""
    cfg = small(scheme=scheme, layout='regain', **{'stage2.generations': 12,
                                                   'output.checkpoint_every': 4})
    ref = tmp_path / 'ref'
    run = Evolution(cfg, make_evaluator(cfg), ref)
    run.start()
    assert run.layout.name == 'regain'
    def cycles(population, which):   # the set of a population's cycles (selection reorders)
        return {population[j, which].tobytes() for j in range(len(population))}
    start_a, _ = run.genes()
    while run.stage == 1:
        run.step()
        if run.stage == 1:   # push and regain cycles: only those drawn at the start
            assert cycles(run.genes()[0], slice(1, None)) <= cycles(start_a, slice(1, None))
    stage2, _ = run.genes()
    assert cycles(stage2, 0) - cycles(start_a, 0)            # the approach evolved
    assert run.run() is True
    final, _ = run.genes()
    assert cycles(final, 0) <= cycles(stage2, 0)               # approach kept in stage 2
    assert cycles(final, REGAIN) - cycles(stage2, REGAIN)      # the regain cycle evolved
    team = team_io.load_team_yaml(ref / 'best_team.yaml')
    assert team.layout.name == 'regain' and team.genes_a.shape == (3, 9, 2)
    assert team_genes(yaml.safe_load((ref / 'best_team.yaml').read_text()))[0].shape == (3, 9, 2)
    part = tmp_path / 'part'
    resumed = _stopped_and_resumed(cfg, part, 6)
    assert resumed.layout.name == 'regain' and resumed.run() is True
    for name in ('generations.csv', 'best_team.yaml', 'elite_team.yaml'):
        assert _read(part / name) == _read(ref / name), name

"""File and folder errors, malformed records and misspelt ROS parameters: one stderr line and
exit code 2 from evolve (both modes), replicate and compare; never a traceback."""
import io
import json
import os
import pathlib
import shutil
import subprocess

import numpy as np
import pytest
import yaml

from pal_evolver import cli, config, replicate
from pal_evolver.errors import RunError
from pal_evolver.evaluator import make_evaluator
from pal_evolver.evolution import Evolution
from servobot_sim.resources import config_file
from servobot_testing.cli import assert_one_line_error
from servobot_testing.graph import destroyed_when_construction_fails

ROOT = pathlib.Path(__file__).resolve().parents[4]
LIB = ROOT / 'ros2_ws' / 'install' / 'pal_evolver' / 'lib' / 'pal_evolver'
TINY = ['--population', '4', '--stage1-generations', '1', '--generations', '3',
        '--sample-size', '2', '--quiet']
MODES = [['--no-ros'], []]


def run_tool(exe, *args, cwd=None, timeout=120):
    return subprocess.run([str(LIB / exe), *args], capture_output=True, text=True,
                          timeout=timeout, env=os.environ.copy(), cwd=cwd)


def small():
    cfg = config.default_config()
    cfg.update({'population_size': 4, 'stage1.generations': 1, 'stage2.generations': 6,
                'output.checkpoint_every': 2})
    return config.validate(cfg)


@pytest.fixture(scope='module')
def checkpointed(tmp_path_factory):
    """A run folder stopped with a real checkpoint."""
    out = tmp_path_factory.mktemp('ckpt') / 'run'
    cfg = small()
    run = Evolution(cfg, make_evaluator(cfg), out)
    run.start()
    for _ in range(3):
        run.step()
    run.checkpoint()
    run.close()
    return out


def _broken_folder(tmp_path, checkpointed, size):
    folder = tmp_path / 'broken'
    shutil.copytree(checkpointed, folder)
    data = (folder / 'checkpoint.npz').read_bytes()
    (folder / 'checkpoint.npz').write_bytes(data[:size(len(data))])
    return folder


@pytest.mark.parametrize('mode', MODES, ids=['no-ros', 'ros'])
@pytest.mark.parametrize('case', ['gait_table', 'output_is_file', 'output_under_file',
                                  'empty_checkpoint', 'truncated_checkpoint'])
def test_evolve_file_errors_are_one_line_exit_2(tmp_path, checkpointed, mode, case):
    blocker = tmp_path / 'file'
    blocker.write_text('not a folder\n')
    if case == 'gait_table':
        args, words = (['--set', f'evaluator.gait_table={tmp_path}/missing.yaml',
                        '--output', str(tmp_path / 'out')],
                       ['evaluator.gait_table', 'No such file'])
    elif case == 'output_is_file':
        args, words = ['--output', str(blocker)], [f'--output {blocker}', 'File exists']
    elif case == 'output_under_file':
        args, words = ['--output', str(blocker / 'sub')], ['--output', 'Not a directory']
    elif case == 'empty_checkpoint':
        folder = _broken_folder(tmp_path, checkpointed, lambda n: 0)
        args, words = ['--resume', str(folder)], ['checkpoint.npz', 'not a readable']
    else:
        folder = _broken_folder(tmp_path, checkpointed, lambda n: n // 2)
        args, words = ['--resume', str(folder)], ['checkpoint.npz', 'not a readable']
    flags = ['--quiet'] if '--resume' in args else TINY   # --resume refuses config flags
    proc = run_tool('evolve', *mode, *flags, *args)
    assert_one_line_error(proc, words)
    assert not (tmp_path / 'out').exists()


@pytest.mark.parametrize('flag', ['--config', '--gait-table', '--arena'])
def test_a_file_that_is_not_utf8_is_named(tmp_path, flag):
    bad = tmp_path / 'garbled.yaml'
    bad.write_bytes(b'\x00\x01\xff\xfe')
    proc = run_tool('evolve', '--no-ros', *TINY, flag, str(bad), '--output',
                    str(tmp_path / 'out'))
    assert_one_line_error(proc, ['garbled.yaml', 'not valid YAML'])


def _edited_folder(tmp_path, checkpointed, edit):
    """A copy of the checkpointed folder, its checkpoint.npz edited by `edit(meta, arrays)`."""
    folder = tmp_path / 'edited'
    shutil.copytree(checkpointed, folder)
    with np.load(folder / 'checkpoint.npz') as data:
        arrays = {name: data[name] for name in data.files}
    meta = json.loads(str(arrays['meta']))
    edit(meta, arrays)
    arrays['meta'] = np.array(json.dumps(meta))
    buffer = io.BytesIO()
    np.savez(buffer, **arrays)
    (folder / 'checkpoint.npz').write_bytes(buffer.getvalue())
    return folder


def _set(key, value):
    return lambda meta, arrays: meta.update({key: value})


HAND_EDITS = {
    'stage': (_set('stage', 5), 'stage = 5 must be 1 or 2'),
    'generation': (_set('generation', 'a'), "generation = 'a' must be an integer in 0..7"),
    'negative_generation': (_set('generation', -5), 'generation = -5'),
    'finished': (_set('finished', 'no'), "finished = 'no' must be False"),
    'trials': (_set('trials', 'x'), "trials = 'x' must be an integer >= 0"),
    'wall_time': (_set('wall_time', None), 'wall_time = None must be a finite number'),
    'csv_offset': (_set('csv_offset', -1), 'csv_offset = -1'),
    'rng': (_set('rng', None), 'rng: state must be a dict'),
    'best_team': (_set('best_team', 5), 'best_team: must be a mapping'),
    'best_team_gene': (lambda meta, arrays: meta['best_team']['robot_a'].update(
        push_cycle=[[99, 1]] * 9), 'best_team: robot_a.push_cycle[0].turn = 99'),
    'config': (_set('config', 5), 'config must be a mapping'),
    'population_size': (lambda meta, arrays: meta['config'].update(population_size=8),
                        'bits_a must be uint8 bits 0 or 1 of shape (8, 180)'),
    'scheme': (lambda meta, arrays: meta['config'].update(scheme='single'),
               'bits_a must not be there'),
    'bits_rows': (lambda meta, arrays: arrays.update(bits_a=arrays['bits_a'][:2]),
                  'bits_a must be uint8 bits 0 or 1 of shape (4, 180)'),
    'bits_values': (lambda meta, arrays: arrays.update(bits_b=arrays['bits_b'] * 7),
                    'bits_b must be uint8 bits 0 or 1'),
    'no_bits': (lambda meta, arrays: arrays.pop('bits_a'), 'no bits_a in it'),
    'alpha_missing': (lambda meta, arrays: arrays.pop('scheme_alpha_a'),
                      'no scheme_alpha_a beside'),
    'alpha_index': (lambda meta, arrays: arrays.update(
        scheme_alpha_index=np.array([99, 99])), 'scheme_alpha_index = [99, 99] must be in'),
}


@pytest.mark.parametrize('case', sorted(HAND_EDITS))
def test_resume_refuses_a_hand_edited_checkpoint_naming_the_field(tmp_path, checkpointed,
                                                                  case):
    edit, words = HAND_EDITS[case]
    folder = _edited_folder(tmp_path, checkpointed, edit)
    with pytest.raises(RunError, match='is not a readable checkpoint') as info:
        Evolution.resume(folder)
    assert words in str(info.value)


def test_resume_of_an_unedited_copy_is_accepted(tmp_path, checkpointed):
    run = Evolution.resume(_edited_folder(tmp_path, checkpointed, lambda meta, arrays: None))
    run.close()
    assert (run.stage, run.generation) == (2, 1)


@pytest.mark.parametrize('mode', MODES, ids=['no-ros', 'ros'])
def test_evolve_hand_edited_checkpoint_is_one_line_exit_2(tmp_path, checkpointed, mode):
    folder = _edited_folder(tmp_path, checkpointed, _set('generation', 'a'))
    proc = run_tool('evolve', *mode, '--quiet', '--resume', str(folder))
    assert_one_line_error(proc, ['checkpoint.npz', "generation = 'a'"])


@pytest.mark.parametrize('param, words', [
    ('nonexistent:=3', ["unknown parameter 'nonexistent'", 'parameters: seed']),
    ('ga.mutation_rat:=0.1', ["'ga.mutation_rat'", "did you mean 'ga.mutation_rate'"]),
])
def test_evolve_refuses_an_undeclared_ros_parameter(tmp_path, param, words):
    out = tmp_path / 'out'
    proc = run_tool('evolve', *TINY, '--output', str(out), '--ros-args', '-p', param)
    assert_one_line_error(proc, words)
    assert not out.exists()


@pytest.mark.parametrize('param, words', [
    ('population_size:=abc', ['parameter population_size', 'must be int in 2..']),
    ('population_size:=1', ['parameter population_size = 1 is out of range 2..']),
    ('population_size:=4.0', ['parameter population_size', 'must be int in 2..']),
])
def test_evolve_checks_a_ros_parameter_a_flag_overrides(tmp_path, param, words):
    out = tmp_path / 'out'
    proc = run_tool('evolve', *TINY, '--output', str(out), '--ros-args', '-p', param)
    assert_one_line_error(proc, words)
    assert not out.exists()


def test_evolve_warns_that_a_flag_overrides_a_ros_parameter(tmp_path):
    out = tmp_path / 'out'
    proc = run_tool('evolve', *TINY, '--output', str(out), '--ros-args',
                    '-p', 'population_size:=8')
    assert proc.returncode == 0, proc.stderr
    assert 'parameter population_size = 8 is overridden by --population: 4' in proc.stderr
    assert yaml.safe_load((out / 'config.yaml').read_text())['population_size'] == 4


def test_evolve_accepts_use_sim_time_and_a_declared_parameter(tmp_path):
    out = tmp_path / 'out'
    proc = run_tool('evolve', *TINY, '--output', str(out), '--ros-args',
                    '-p', 'use_sim_time:=false', '-p', 'pal.period:=2')
    assert proc.returncode == 0, proc.stderr
    assert yaml.safe_load((out / 'config.yaml').read_text())['pal']['period'] == 2


def test_gait_table_is_stored_absolute_and_resumes_from_another_directory(
        tmp_path, monkeypatch):
    start, elsewhere = tmp_path / 'start', tmp_path / 'elsewhere'
    start.mkdir()
    elsewhere.mkdir()
    shutil.copy(config_file('servobot_sim', 'gait_table_ideal.yaml'), start / 'table.yaml')
    monkeypatch.chdir(start)
    cfg = config.load(overrides={'population_size': 4, 'stage1.generations': 1,
                                 'stage2.generations': 4, 'evaluator.gait_table': 'table.yaml'})
    assert cfg['evaluator.gait_table'] == str(start / 'table.yaml')
    run = Evolution(cfg, make_evaluator(cfg), tmp_path / 'out')
    run.start()
    run.step()
    run.checkpoint()
    run.close()
    monkeypatch.chdir(elsewhere)
    resumed = Evolution.resume(tmp_path / 'out')
    assert resumed.run() and resumed.finished


def test_start_turns_folder_errors_into_run_errors(tmp_path):
    (tmp_path / 'file').write_text('')
    cfg = small()
    with pytest.raises(RunError, match='--output .*: Not a directory'):
        Evolution(cfg, make_evaluator(cfg), tmp_path / 'file' / 'run').start()


def test_checkpoint_fsyncs_the_logs_before_recording_their_offsets(tmp_path, monkeypatch):
    cfg = small()
    run = Evolution(cfg, make_evaluator(cfg), tmp_path)
    run.start()
    run.step()
    synced = []
    real = os.fsync

    def record(fd):
        synced.append(os.path.basename(os.readlink(f'/proc/self/fd/{fd}')))
        real(fd)
    monkeypatch.setattr(os, 'fsync', record)
    run.checkpoint()
    run.close()
    assert synced.index('generations.csv') < synced.index('.checkpoint.npz.tmp')
    assert synced.index('timing.csv') < synced.index('.checkpoint.npz.tmp')


@pytest.mark.parametrize('text', ['', 'runs: 2\n', '[1, 2]\n', 'config: {}\nruns: 0\n',
                                  'config: [\n'])
def test_replicate_resume_refuses_a_malformed_record(tmp_path, capsys, text):
    (tmp_path / 'replicate.yaml').write_text(text)
    assert replicate.main(['--resume', str(tmp_path), '--quiet']) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and 'replicate.yaml' in err[0], err


@pytest.mark.parametrize('flag', [['--seed', '3'], ['--set', 'ga.elitism=1'], ['--runs', '2'],
                                  ['--output', 'x']])
def test_replicate_resume_refuses_config_flags(tmp_path, capsys, flag):
    assert replicate.main(['--resume', str(tmp_path), '--quiet', *flag]) == 2
    err = capsys.readouterr().err
    assert f'{flag[0]} cannot be given with it' in err


def test_resume_refusal_is_shared_with_evolve():
    args = cli.evolve_parser().parse_args(['--resume', 'x', '--seed', '3'])
    assert cli.resume_refusal(args) == ('--resume continues a run with its own config.yaml; '
                                        '--seed cannot be given with it')


@pytest.mark.parametrize('exe, extra', [('replicate', ['--runs', '1']),
                                        ('compare', ['--seeds', '1', '--schemes', 'pal'])])
def test_worker_errors_are_one_line_exit_2(tmp_path, exe, extra):
    proc = run_tool(exe, *TINY, *extra, '--set', f'evaluator.gait_table={tmp_path}/none.yaml',
                    '--output', str(tmp_path / 'out'))
    assert_one_line_error(proc, ['evaluator.gait_table', 'No such file'])


@pytest.mark.parametrize('exe', ['replicate', 'compare'])
def test_output_naming_a_file_is_one_line_exit_2(tmp_path, exe):
    (tmp_path / 'file').write_text('')
    proc = run_tool(exe, *TINY, '--output', str(tmp_path / 'file'))
    assert_one_line_error(proc, ['--output', 'File exists'])


def test_a_node_that_fails_in_its_constructor_is_destroyed(tmp_path):
    from pal_evolver.evolve_node import ConfigError, EvolveNode
    (tmp_path / 'file').write_text('')
    args = cli.evolve_parser().parse_args([*TINY, '--output', str(tmp_path / 'file')])
    assert destroyed_when_construction_fails(EvolveNode, ConfigError, args) == 1

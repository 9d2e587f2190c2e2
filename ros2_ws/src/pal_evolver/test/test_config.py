"""Config validation: every key typed and ranged; bad configs exit 2 naming the key."""
import os
import pathlib
import subprocess
import sys

import pytest
import yaml

from pal_evolver import config
from servobot_testing.cli import assert_one_line_error

ROOT = pathlib.Path(__file__).resolve().parents[4]
EVOLVE = ROOT / 'ros2_ws' / 'install' / 'pal_evolver' / 'lib' / 'pal_evolver' / 'evolve'


def test_default_yaml_holds_every_key_and_is_valid():
    cfg = config.default_config()
    assert set(cfg) == set(config.SCHEMA)
    assert cfg['scheme'] == 'pal' and cfg['stage2.generations'] == 5000
    # dump -> load is the identity
    again = config.validate(config.flatten(yaml.safe_load(config.dump(cfg))))
    assert again == cfg


def test_partial_file_is_laid_over_the_defaults(tmp_path):
    path = tmp_path / 'mine.yaml'
    path.write_text('population_size: 12\nga:\n  mutation_rate: 0.02\n')
    cfg = config.load(path, {'seed': 7})
    assert cfg['population_size'] == 12 and cfg['ga.mutation_rate'] == 0.02
    assert cfg['seed'] == 7 and cfg['ga.selection'] == config.default_config()['ga.selection']


@pytest.mark.parametrize('text, match', [
    ('population_size: 1\n', r'population_size = 1 is out of range 2\.\.4096'),
    ('pal:\n  period: -3\n', r'pal\.period = -3 is out of range 1\.\.'),
    ('scheme: pals\n', r"scheme = 'pals' is not one of 'pal', 'pal-sampled'"),
    ('ga:\n  mutaton_rate: 0.1\n', r"unknown key 'ga\.mutaton_rate' \(did you mean "
                                   r"'ga\.mutation_rate'\?\)"),
    ('popsize: 10\n', r"unknown key 'popsize'"),
    ('ga:\n  crossover_rate: 1.5\n', r'ga\.crossover_rate = 1\.5 is out of range 0\.0\.\.1\.0'),
    ('ga:\n  elitism: 64\n', r'ga\.elitism = 64 is out of range 0\.\.63'),
    ('seed: 1.5\n', r'seed must be int in 0\.\.'),
    ('stage1:\n  generations: ten\n', r"stage1\.generations must be int in 0\.\..*'ten'"),
    ('ga: 3\n', r"unknown key 'ga'"),
    ('scheme: pal-sampled\npopulation_size: 4\npal:\n  sample_size: 5\n',
     r'pal\.sample_size = 5 is out of range 1\.\.4'),
    ('- 1\n', 'must be a mapping'),
    # a key given twice would silently drop the first (PyYAML keeps the last)
    ('ga:\n  mutation_rate: 0.01\nga:\n  crossover_rate: 0.5\n',
     r"not valid YAML \(.*key 'ga' is given twice \(first on line 1\).*line 3"),
    ('ga:\n  mutation_rate: 0.01\n  mutation_rate: 0.02\n',
     r"key 'mutation_rate' is given twice"),
    ('ga.mutation_rate: 0.02\nga:\n  mutation_rate: 0.01\n', r'ga\.mutation_rate is given twice'),
])
def test_bad_config_raises_naming_the_key(tmp_path, text, match):
    path = tmp_path / 'bad.yaml'
    path.write_text(text)
    with pytest.raises(ValueError, match=match):
        config.load(path)


def test_set_assignments_are_typed_by_the_schema():
    assert config.parse_assignment('ga.mutation_rate=0.05') == ('ga.mutation_rate', 0.05)
    assert config.parse_assignment('scheme=cca') == ('scheme', 'cca')
    with pytest.raises(ValueError, match="unknown key 'ga.mutation'"):
        config.parse_assignment('ga.mutation=1')
    with pytest.raises(ValueError, match='expected KEY=VALUE'):
        config.parse_assignment('seed')


def _run(args, **kw):
    return subprocess.run([str(EVOLVE), *args], capture_output=True, text=True, timeout=60,
                          env=os.environ.copy(), **kw)


@pytest.mark.parametrize('text, key', [
    ('population_size: 1\n', 'population_size'),
    ('pal:\n  period: -1\n', 'pal.period'),
    ('scheme: coevolution\n', 'scheme'),
    ('ga:\n  selecton: sus\n', 'ga.selecton'),
])
@pytest.mark.parametrize('mode', [['--no-ros'], []])
def test_cli_bad_config_exits_2_with_one_line(tmp_path, text, key, mode):
    path = tmp_path / 'bad.yaml'
    path.write_text(text)
    out = tmp_path / 'out'
    result = _run([*mode, '--config', str(path), '--output', str(out), '--quiet'])
    assert_one_line_error(result, key)
    assert not (out / 'generations.csv').exists()


@pytest.mark.parametrize('args, key', [
    (['--no-ros', '--population', '1'], 'population_size'),
    (['--no-ros', '--set', 'pal.perod=3'], 'pal.perod'),
    (['--ros-args', '-p', 'population_size:=1'], 'population_size'),
    (['--ros-args', '-p', 'scheme:=pals'], 'scheme'),
])
def test_cli_bad_flags_and_parameters_exit_2(tmp_path, args, key):
    result = _run([*args, '--output', str(tmp_path / 'o')] if '--ros-args' not in args
                  else ['--output', str(tmp_path / 'o'), *args])
    assert_one_line_error(result, key)


def test_help_needs_no_ros_graph():
    env = dict(os.environ, ROS_DOMAIN_ID='250')   # an invalid domain: any graph use would fail
    for exe in ('evolve', 'replicate', 'compare'):
        result = subprocess.run([str(EVOLVE.parent / exe), '--help'], capture_output=True,
                                text=True, timeout=60, env=env)
        assert result.returncode == 0 and 'usage:' in result.stdout, result.stderr


def test_resume_refuses_config_flags(tmp_path):
    result = _run(['--no-ros', '--resume', str(tmp_path), '--seed', '3'])
    assert_one_line_error(result, '--seed cannot be given with it')
    result = _run(['--no-ros', '--resume', str(tmp_path / 'none')])
    assert_one_line_error(result, 'nothing to resume')


if __name__ == '__main__':
    sys.exit(pytest.main([__file__]))


def test_tables_and_arena_are_named_when_loaded(tmp_path, monkeypatch):
    from servobot_sim import arena_config, gait_tables
    cfg = config.load()
    assert cfg['evaluator.gait_table'] == gait_tables.DEFAULT_GAIT_TABLE
    assert cfg['evaluator.arena'] == arena_config.DEFAULT_ARENA
    assert cfg['evaluator.gait_table_b'] == ''                  # the same table as A's
    monkeypatch.chdir(tmp_path)
    cfg = config.load(overrides={'evaluator.gait_table': 'servobot',
                                 'evaluator.gait_table_b': 'mine.yaml',
                                 'evaluator.arena': 'classic'})
    assert cfg['evaluator.gait_table'] == 'servobot' and cfg['evaluator.arena'] == 'classic'
    assert cfg['evaluator.gait_table_b'] == str(tmp_path / 'mine.yaml')
    with pytest.raises(ValueError, match=r"evaluator\.arena = '.*heavy' is neither a preset"):
        config.load(overrides={'evaluator.arena': 'heavy'})
    (tmp_path / 'heavy.yaml').write_text('box_load: 0.5\n')
    assert config.load(overrides={'evaluator.arena': 'heavy.yaml'})['evaluator.arena'] == \
        str(tmp_path / 'heavy.yaml')


def test_a_config_from_before_the_arena_options_is_upgraded_to_how_it_ran():
    old = {k: v for k, v in config.default_config().items()
           if k not in ('evaluator.gait_table_b', 'evaluator.arena', 'evaluator.rescore_trials')}
    old['evaluator.gait_table'] = ''
    new = config.upgrade(old)
    assert new['evaluator.gait_table'] == 'ideal' and new['evaluator.arena'] == 'classic'
    assert new['evaluator.gait_table_b'] == '' and set(new) == set(config.SCHEMA)
    kept = config.upgrade(dict(old, **{'evaluator.gait_table': '/my/table.yaml'}))
    assert kept['evaluator.gait_table'] == '/my/table.yaml'
    with pytest.raises(ValueError, match='config is missing keys seed'):
        config.upgrade({k: v for k, v in old.items() if k != 'seed'})


def test_arena_and_table_flags_set_their_keys(tmp_path):
    from pal_evolver import cli
    args = cli.evolve_parser().parse_args(['--arena', 'classic', '--gait-table', 'servobot',
                                           '--gait-table-b', 'ideal'])
    cfg = cli.config_from(args)
    assert (cfg['evaluator.arena'], cfg['evaluator.gait_table'],
            cfg['evaluator.gait_table_b']) == ('classic', 'servobot', 'ideal')
    resumed = cli.evolve_parser().parse_args(['--resume', str(tmp_path), '--arena', 'classic'])
    assert '--arena cannot be given with it' in cli.resume_refusal(resumed)


def test_a_resume_may_change_only_when_the_run_pauses(tmp_path):
    from pal_evolver import cli
    parse = cli.evolve_parser().parse_args
    allowed = config.RESUME_KEYS
    args = parse(['--resume', str(tmp_path), '--set', 'anytime.server_timeout=60',
                  '--set', 'anytime.trial_timeout=100'])
    assert cli.resume_refusal(args, allow_set=allowed) is None
    assert cli.overrides_from(args) == {'anytime.server_timeout': 60.0,
                                        'anytime.trial_timeout': 100.0}
    refused = cli.resume_refusal(parse(['--resume', str(tmp_path), '--set', 'ga.elitism=1']),
                                 allow_set=allowed)
    assert '--set ga.elitism cannot be given with it' in refused
    assert 'anytime.server_timeout, anytime.trial_timeout' in refused
    bad = cli.resume_refusal(parse(['--resume', str(tmp_path), '--set',
                                    'anytime.server_timeout=0']), allow_set=allowed)
    assert 'anytime.server_timeout' in bad and '0.1' in bad


def test_config_robots_is_the_shipped_recipe_with_its_arena_beside_it(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)     # no file named robots here: the shipped recipe
    cfg = config.load('robots')
    assert cfg['evaluator.noise_trials'] == 8 and cfg['evaluator.robust'] == 'mean'
    assert cfg['evaluator.arena'].endswith('/config/robots_arena.yaml')
    from servobot_sim import arena_config
    assert arena_config.arena_options(cfg['evaluator.arena'])['execution_noise'] == 1.0
    (tmp_path / 'robots').write_text('seed: 7\n')     # a file of that name wins
    assert config.load('robots')['seed'] == 7
    with pytest.raises(ValueError, match='config file cooking: No such file'):
        config.load('cooking')

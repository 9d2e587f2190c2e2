"""`make anytime` on a tiny protocol: its figures, BENCH lines and plot, the default arena and
table recorded, a rerun that reads its results back, and bad options refused."""
import pathlib

import pytest
import yaml

from pal_evolver import anytime_experiment
from servobot_sim import arena_config, gait_tables

TINY = ['--runs', '1', '--generations', '4', '--stage1-generations', '2', '--population', '8',
        '--set', 'pal.period=2', '--set', 'anytime.every=1', '--set', 'anytime.stage1_every=2',
        '--deploy-trials', '2', '--jobs', '2', '--quiet', '--robot-seed', '3',
        '--conditions', 'ideal,calibrated,calibrated-speed,calibrated-robust,anytime,'
        'anytime-robust,anytime-bias,robots,calibrated-robust-anytime']


def test_the_experiment_reports_each_condition_and_resumes(tmp_path, capsys):
    out = tmp_path / 'exp'
    assert anytime_experiment.main(TINY + ['--output', str(out)]) == 0
    printed = capsys.readouterr().out
    for name in ('anytime_measured_fitness_ideal', 'anytime_measured_fitness_calibrated',
                 'anytime_measured_fitness_anytime', 'anytime_measured_fitness_anytime_bias',
                 'anytime_reality_gap_anytime', 'anytime_robot_trials'):
        assert f'BENCH {name} ' in printed, name
    assert (f'arena {arena_config.DEFAULT_ARENA}, default table '
            f'{gait_tables.DEFAULT_GAIT_TABLE}') in printed
    assert (out / 'anytime.png').stat().st_size > 10000
    record = yaml.safe_load((out / 'anytime.yaml').read_text())
    assert record['model']['arena'] == arena_config.DEFAULT_ARENA
    summary = record['summary']
    assert summary['calibrated']['robot_trials_median'] == 2 * 32 * 3   # the calibration runs
    # and at every speed level too (stand-still once): 1 + 31 x 4 gaits
    assert summary['calibrated-speed']['robot_trials_median'] == 2 * 125 * 3
    speed = yaml.safe_load((out / 'results' / 'run-1-calibrated-speed.yaml').read_text())
    assert speed['finished'] and len(speed['deploy_fitness']) == 2
    evolved = yaml.safe_load((out / 'runs' / 'run-1' / 'calibrated-speed' / 'evolve' /
                              'config.yaml').read_text())
    assert evolved['layout'] == 'speed'
    assert 'BENCH anytime_measured_fitness_calibrated_speed ' in printed
    # robust: every term calibrated (the transition runs too), evolved in a noisy arena, K = 8
    from servobot_lab import calibrate
    _, placements, _ = calibrate.robot_time(calibrate.GAITS, calibrate.REPETITIONS,
                                            calibrate.CYCLES, 'nodes')
    assert summary['calibrated-robust']['robot_trials_median'] == 2 * placements > 2 * 32 * 3
    robust = yaml.safe_load((out / 'runs' / 'run-1' / 'calibrated-robust' / 'evolve' /
                             'config.yaml').read_text())
    assert robust['evaluator']['noise_trials'] == 8 and robust['evaluator']['robust'] == 'mean'
    assert robust['resolved']['arena']['execution_noise'] == 1.0
    assert 'lateral' in robust['resolved']['gait_tables']['a']['table']['gaits'][0]
    assert yaml.safe_load((out / 'runs' / 'run-1' / 'anytime-robust' / 'evolve' /
                           'config.yaml').read_text())['evaluator']['gait_table'] == \
        'servobot_full'
    # the honest prediction is on the model the run ended on: anytime's last version
    import csv
    folder = out / 'runs' / 'run-1' / 'anytime' / 'evolve'
    with open(folder / 'models.csv', newline='') as f:
        last = list(csv.DictReader(f))[-1]
    assert int(last['version']) > 0
    _, tables = anytime_experiment.final_model(folder)
    assert [t.sha256 for t in tables] == [last['sha256_a'], last['sha256_b']]
    for name in ('ideal', 'calibrated-robust', 'anytime'):
        done = yaml.safe_load((out / 'results' / f'run-1-{name}.yaml').read_text())
        assert done['predicted_noisy'] >= 0.0 and 'reality_gap_noisy' in done
        assert [e[0] for e in done['deploy_ends']] == \
            [e[0] for e in done['deploy_ends'] if e[0] in ('left_arena', 'max_steps')]
        assert len(done['deploy_ends']) == 2 and sum(summary[name]['deploy_ends'].values()) == 2
    assert 'How the deployment trials ended: ideal ' in printed
    recipe = yaml.safe_load((out / 'runs' / 'run-1' / 'robots' / 'evolve' /
                             'config.yaml').read_text())
    assert recipe['evaluator']['noise_trials'] == 8
    assert recipe['resolved']['arena']['execution_noise'] == 1.0
    for c in ('ideal', 'calibrated_robust', 'anytime_robust', 'robots'):
        assert f'BENCH anytime_runs_above_1000_{c} ' in printed
    # anytime: stage 1 at 0 and 2, stage 2 at 2 and 4; two teams each
    assert summary['anytime']['robot_trials_median'] == 8
    # a calibration, then robot tests: both counted
    assert summary['calibrated-robust-anytime']['robot_trials_median'] == 2 * placements + 8
    assert summary['anytime-bias']['robot_trials_median'] == 4          # stage 2 only
    result = yaml.safe_load((out / 'results' / 'run-1-anytime.yaml').read_text())
    assert len(result['deploy_fitness']) == 2 and result['robot_seeds'] == [3, 4]
    assert [r[0] for r in result['curve']] == [1, 3, 5, 7]
    again = tmp_path / 'again.txt'
    assert anytime_experiment.main(TINY + ['--output', str(out)]) == 0
    again.write_text(capsys.readouterr().out)
    assert again.read_text().split('BENCH anytime_wall_s')[0] == \
        printed.split('BENCH anytime_wall_s')[0]
    # the jobs' own times, stored with their results, count the jobs done earlier too
    jobs_wall = sum(yaml.safe_load(p.read_text())['wall_s']
                    for p in (out / 'results').glob('*.yaml'))
    assert f'BENCH anytime_jobs_wall_s {jobs_wall:.1f}\n' in again.read_text()


BAD_CONDITIONS = [
    ({'name': 'x', 'table': 'calibrated', 'recipe': 'cooking'}, "recipe = 'cooking' is not"),
    ({'name': 'x', 'table': 'calibrated', 'recipe': 'robots', 'execution_noise': 1.0},
     'a recipe brings its own arena'),
    ({'name': 'x', 'table': 'magic'}, "table = 'magic' is not one of"),
    ({'name': 'x', 'table': 'ideal', 'form': 'full'}, 'form and speeds are for table calibrated'),
    ({'name': 'x', 'table': 'calibrated', 'form': 'half'}, "form = 'half' is not one of"),
    ({'name': 'x', 'table': 'calibrated', 'speeds': 5}, 'speeds = 5 is out of range 1..4'),
    ({'name': 'x', 'table': 'ideal', 'execution_noise': 11}, 'execution_noise = 11 is out of'),
    ({'name': 'x', 'table': 'ideal', 'anytime': 'always'}, "anytime = 'always' is not one of"),
    ({'name': 'x', 'table': 'ideal', 'config': {'evaluator': {'arena': 'paper'}}},
     r'config\.evaluator\.arena: the condition sets it'),
    ({'name': 'x', 'table': 'ideal', 'config': {'evaluator': {'noise_trials': 0}}},
     'noise_trials = 0 is out of range'),
    ({'name': 'x', 'table': 'ideal', 'colour': 'red'}, 'colour is not a known key'),
    ({'name': 'X y', 'table': 'ideal'}, "name = 'X y' must be lower-case"),
]


@pytest.mark.parametrize('condition, message', BAD_CONDITIONS)
def test_a_bad_condition_is_refused_naming_its_field(tmp_path, condition, message):
    path = tmp_path / 'conditions.yaml'
    path.write_text(yaml.safe_dump({'default': ['x'], 'conditions': [condition]}))
    with pytest.raises(ValueError, match=message):
        anytime_experiment.load_conditions(path)


def test_the_shipped_conditions_load_and_all_of_them_can_be_asked_for():
    conditions, default = anytime_experiment.load_conditions()
    assert default == ['ideal', 'calibrated', 'robots']
    assert {'calibrated-robust', 'anytime-robust', 'calibrated-speed'} <= set(conditions)
    args = anytime_experiment.parser().parse_args(['--conditions', 'all'])
    assert [c['name'] for c in anytime_experiment.check_options(args)] == \
        [name for name in conditions if name != 'robots']
    assert anytime_experiment.parser().parse_args([]).robot_seed == 23    # held out
    # the recipe is laid as a user runs it: its arena by content, its keys
    robots = conditions['robots']
    assert robots['recipe'] == 'robots' and robots['arena']['execution_noise'] == 1.0
    assert robots['config']['evaluator.noise_trials'] == 8
    assert 'evaluator.arena' not in robots['config']


def test_changed_settings_and_bad_options_are_refused(tmp_path, capsys):
    out = tmp_path / 'exp'
    base = ['--runs', '1', '--generations', '2', '--stage1-generations', '0', '--population',
            '4', '--set', 'pal.period=2', '--deploy-trials', '1', '--jobs', '1', '--quiet',
            '--conditions', 'ideal', '--output', str(out)]
    assert anytime_experiment.main(base) == 0
    capsys.readouterr()
    assert anytime_experiment.main(base[:-2] + ['--deploy-trials', '2', '--output',
                                                str(out)]) == 2
    assert 'deploy_trials differs' in capsys.readouterr().err
    for bad, field in ((['--robot-seed', '1'], '--robot-seed'), (['--runs', '0'], '--runs'),
                       (['--conditions', 'ideal,magic'], '--conditions'),
                       (['--set', 'anytime.robots=lab'], 'anytime.robots')):
        assert anytime_experiment.main(base + bad) == 2
        assert field in capsys.readouterr().err
    assert pathlib.Path(out / 'results' / 'run-1-ideal.yaml').exists()


def test_an_interrupted_experiment_continues_where_it_stopped(tmp_path):
    import signal
    import subprocess
    import time
    exe = (pathlib.Path(__file__).resolve().parents[4] / 'ros2_ws' / 'install' / 'pal_evolver'
           / 'lib' / 'pal_evolver' / 'anytime')
    out = tmp_path / 'exp'
    args = [str(exe), '--runs', '1', '--generations', '3000', '--stage1-generations', '10',
            '--population', '16', '--conditions', 'anytime', '--deploy-trials', '1',
            '--jobs', '1', '--quiet', '--output', str(out)]
    proc = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    csv_path = out / 'runs' / 'run-1' / 'anytime' / 'evolve' / 'generations.csv'
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and proc.poll() is None and \
            (not csv_path.exists() or csv_path.stat().st_size < 4000):
        time.sleep(0.05)
    assert proc.poll() is None, 'the experiment finished before it could be interrupted'
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 130, err
    assert 'run the same command again to continue' in err
    assert (csv_path.parent / 'checkpoint.npz').exists()
    assert not (out / 'results' / 'run-1-anytime.yaml').exists()
    done = subprocess.run(args, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    assert 'BENCH anytime_measured_fitness_anytime' in done.stdout

"""`make speed` on a small protocol: both layouts on the same seeds, the report beside the
paper's words, its BENCH lines, and a resume that reuses every finished part."""
import yaml

from pal_evolver import speed_experiment


def test_both_layouts_run_on_the_same_seeds_and_resume(tmp_path, capsys):
    out = tmp_path / 'speed'
    argv = ['--output', str(out), '--runs', '2', '--generations', '20', '--compare-seeds', '1',
            '--quiet']
    assert speed_experiment.main(argv) == 0
    first = capsys.readouterr().out
    for name in ('speed_joint_push_share_paper', 'speed_joint_push_share_speed',
                 'speed_runs_ge_14000_paper', 'speed_runs_ge_14000_speed'):
        assert f'BENCH {name} ' in first
    report = (out / 'results.md').read_text()
    assert speed_experiment.PAPER['joint'] in report and 'Partner schemes, speed layout' in report
    for layout, table in (('paper', 'servobot'), ('speed', 'servobot_speed')):
        saved = yaml.safe_load((out / f'replicate-{layout}' / 'replicate.yaml').read_text())
        assert saved['config']['layout'] == layout
        assert saved['config']['evaluator']['gait_table'] == table
        runs = sorted(p.name for p in (out / f'replicate-{layout}').iterdir() if p.is_dir())
        assert runs == ['run-1-seed1', 'run-2-seed2']   # the same seeds for both
    rows = yaml.safe_load((out / 'results.yaml').read_text())['layouts']
    assert set(rows) == {'paper', 'speed'} and rows['speed']['runs'] == 2
    before = {p: p.stat().st_mtime_ns for p in out.rglob('generations.csv')}
    assert speed_experiment.main(argv) == 0
    again = capsys.readouterr().out
    assert {p: p.stat().st_mtime_ns for p in out.rglob('generations.csv')} == before
    def own(text):   # the experiment's report and BENCH lines, not its parts' output
        lines = text.splitlines()
        lines = lines[lines.index("# Speed variation: the paper's cure, in the simulator"):]
        return [line for line in lines if not line.startswith('BENCH speed_wall_s')]
    assert own(again) == own(first)


def test_bad_arguments_exit_2(capsys):
    assert speed_experiment.main(['--runs', '0']) == 2
    assert '--runs = 0 is out of range 1..100' in capsys.readouterr().err

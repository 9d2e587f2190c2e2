""".ci/run is `make test`, and a failing test makes it fail."""
import os
import pathlib
import subprocess

ROOT = pathlib.Path(__file__).resolve().parents[1]


def ci_run(tmp_path, body):
    # PYTEST_ADDOPTS narrows the inner run to one file, so the suite does not recurse into itself
    test_file = tmp_path / 'test_probe.py'
    test_file.write_text(f'def test_probe():\n    {body}\n')
    env = dict(os.environ, PYTEST_ADDOPTS=f'{test_file} -p no:randomly')
    return subprocess.run(['bash', str(ROOT / '.ci' / 'run')], capture_output=True, text=True,
                          timeout=900, env=env, cwd=tmp_path)


def test_ci_runs_make_test():
    assert 'make test' in (ROOT / '.ci' / 'run').read_text()


def test_ci_passes_when_tests_pass(tmp_path):
    proc = ci_run(tmp_path, 'assert True')
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert '1 passed' in proc.stdout


def test_ci_fails_when_a_test_is_broken(tmp_path):
    proc = ci_run(tmp_path, 'assert 1 == 2, "broken on purpose"')
    assert proc.returncode != 0
    assert '1 failed' in proc.stdout

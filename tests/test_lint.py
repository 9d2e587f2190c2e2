"""The whole workspace passes the one configured linter (ruff.toml: ament_flake8's conventions)."""
import pathlib
import shutil
import subprocess

ROOT = pathlib.Path(__file__).resolve().parents[1]


def test_ruff_is_clean():
    ruff = shutil.which('ruff')
    assert ruff, 'ruff (from requirements.txt) is not installed'
    proc = subprocess.run([ruff, 'check', '--no-cache', '.'], cwd=ROOT, capture_output=True,
                          text=True)
    assert proc.returncode == 0, proc.stdout + proc.stderr

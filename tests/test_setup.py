"""tools/setup.sh: idempotent, fast when there is nothing to do, and clear about prerequisites."""
import os
import pathlib
import shutil
import subprocess

ROOT = pathlib.Path(__file__).resolve().parents[1]
SETUP = ROOT / 'tools' / 'setup.sh'


def run_setup(env=None):
    return subprocess.run(['bash', str(SETUP)], capture_output=True, text=True, timeout=900,
                          env=env or dict(os.environ))


def test_second_run_does_nothing():
    # make test has just run set-up; a further run must neither install nor build
    stamps = ROOT / '.venv' / '.servobot'
    before = {p.name: p.stat().st_mtime_ns for p in stamps.iterdir()}
    proc = run_setup()
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout == '' and proc.stderr == '', (proc.stdout, proc.stderr)
    assert {p.name: p.stat().st_mtime_ns for p in stamps.iterdir()} == before


def test_wheel_paths_are_rewritten():
    hits = subprocess.run(['grep', '-rl', '/opt/python/cp311-cp311/include',
                           str(ROOT / '.venv' / 'share'), '--include=*.cmake'],
                          capture_output=True, text=True)
    assert hits.stdout == ''


def fake_path(tmp_path, leave_out):
    """A PATH holding only the tools set-up's checks use, less those in `leave_out`."""
    bin_dir = tmp_path / 'bin'
    bin_dir.mkdir()
    for tool in ('bash', 'uname', 'dirname', 'cmake', 'cc', 'c++', 'python3', 'env'):
        if tool not in leave_out and shutil.which(tool):
            (bin_dir / tool).symlink_to(shutil.which(tool))
    return str(bin_dir)


def missing(tmp_path, leave_out=(), **extra):
    env = {'PATH': fake_path(tmp_path, leave_out), 'HOME': str(tmp_path), **extra}
    proc = subprocess.run([shutil.which('bash'), str(SETUP)], capture_output=True, text=True,
                          timeout=60, env=env)
    assert proc.returncode != 0
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1, proc.stderr
    return lines[0]


def test_missing_cmake_is_one_line(tmp_path):
    line = missing(tmp_path, leave_out=('cmake',))
    assert line.startswith('setup: missing: cmake') and 'apt-get install cmake' in line


def test_missing_compiler_is_one_line(tmp_path):
    line = missing(tmp_path, leave_out=('cc', 'c++'))
    assert 'missing: a C compiler' in line


def test_missing_python_is_one_line(tmp_path):
    line = missing(tmp_path, PYTHON=str(tmp_path / 'no-python'))
    assert 'missing:' in line and 'Python 3.10 to 3.13' in line


def test_wrong_python_version_is_one_line(tmp_path):
    fake = tmp_path / 'python3.9'
    fake.write_text('#!/bin/sh\necho 3.9\n')
    fake.chmod(0o755)
    line = missing(tmp_path, PYTHON=str(fake))
    assert 'Python 3.10 to 3.13' in line and '3.9' in line


def test_a_failed_install_stops_setup_and_marks_nothing_done(tmp_path):
    # a copy of the set-up inputs, and a package index that refuses at once (loopback)
    (tmp_path / 'tools').mkdir()
    for name in ('setup.sh', 'fix_wheel_paths.py'):
        shutil.copy(ROOT / 'tools' / name, tmp_path / 'tools' / name)
    shutil.copy(ROOT / 'requirements.txt', tmp_path / 'requirements.txt')
    env = dict(os.environ, PIP_INDEX_URL='http://127.0.0.1:9/simple', PIP_RETRIES='0',
               PIP_TIMEOUT='1', PIP_FIND_LINKS='', PIP_NO_CACHE_DIR='1')
    proc = subprocess.run(['bash', str(tmp_path / 'tools' / 'setup.sh')], capture_output=True,
                          text=True, timeout=600, env=env)
    assert proc.returncode != 0
    assert proc.stderr.strip().splitlines()[-1].startswith('setup: pip install')
    assert not (tmp_path / '.venv' / '.servobot' / 'requirements').exists()
    assert not (tmp_path / 'ros2_ws' / 'install').exists()


def test_missing_python_headers_is_one_line(tmp_path):
    fake = tmp_path / 'python3.11'
    fake.write_text('#!/bin/sh\ncase "$*" in\n  *Python.h*) exit 1 ;;\n'
                    '  *"import venv"*) exit 0 ;;\n  *) echo 3.11 ;;\nesac\n')
    fake.chmod(0o755)
    line = missing(tmp_path, PYTHON=str(fake))
    assert 'missing: the C headers of Python 3.11' in line and 'python3.11-dev' in line

"""The workspace as `ros2 run` sees it: the ament index, and every executable in lib/<pkg>."""
import os
import pathlib
import re
import subprocess

from ament_index_python.packages import get_packages_with_prefixes
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
SRC = ROOT / 'ros2_ws' / 'src'
INSTALL = ROOT / 'ros2_ws' / 'install'
PACKAGES = ('servobot_msgs', 'servobot_sim', 'pal_evolver', 'servobot_bridge', 'servobot_lab',
            'servobot_inspect')


def declared_executables():
    """(package, executable) for every console script the packages' setup.py declare."""
    out = []
    for setup_py in sorted(SRC.glob('*/setup.py')):
        for exe in re.findall(r"'([\w-]+) = [\w.]+:\w+'", setup_py.read_text()):
            out.append((setup_py.parent.name, exe))
    return out


def test_ament_index_lists_all_packages():
    packages = get_packages_with_prefixes()
    for package in PACKAGES:
        assert package in packages, f'{package} is not in the ament index'
        assert pathlib.Path(packages[package]).resolve() == (INSTALL / package).resolve()


def test_every_package_follows_the_ament_python_layout():
    for package in PACKAGES[1:]:
        root = SRC / package
        assert (root / 'resource' / package).is_file()
        assert 'format="3"' in (root / 'package.xml').read_text()
        assert f'install_scripts=$base/lib/{package}' in (root / 'setup.cfg').read_text()
        assert (root / 'README.md').stat().st_size > 200, f'{package} README.md is a stub'


def test_executables_are_declared():
    assert len(declared_executables()) >= 7


@pytest.mark.parametrize('package,exe', declared_executables())
def test_executable_is_installed_and_answers_help(package, exe):
    path = INSTALL / package / 'lib' / package / exe
    assert path.is_file() and os.access(path, os.X_OK), f'{path} is not an executable'
    proc = subprocess.run([str(path), '--help'], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert 'usage' in proc.stdout.lower()
    assert 'Traceback' not in proc.stderr


def test_run_script_reaches_every_executable():
    proc = subprocess.run([str(ROOT / 'run'), 'servobot_sim', 'no_such_exe'],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2
    assert "no executable 'no_such_exe' in package 'servobot_sim'" in proc.stderr
    proc = subprocess.run([str(ROOT / 'run'), 'servobot_sim', 'sim', '--help'],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0 and 'usage' in proc.stdout.lower(), proc.stderr


def test_nothing_named_ros2_is_installed():
    for directory in (ROOT / '.venv' / 'bin', ROOT, INSTALL):
        assert not (directory / 'ros2').exists(), f'{directory}/ros2 would shadow the real CLI'

"""The driver is installed on a robot's laptop: its nodes load neither the lab (a robot
simulator) nor the JIT compiler."""
import ast
import pathlib
import subprocess
import sys

import pytest

HEAVY = ('numba', 'llvmlite', 'servobot_lab', 'servobot_sim.batch', 'pal_evolver')


@pytest.mark.parametrize('module', ['servobot_bridge.deploy_node', 'servobot_bridge.bridge_node',
                                    'servobot_bridge.emulator', 'servobot_bridge.deploy'])
def test_importing_a_driver_module_loads_no_simulator_of_the_robot(module):
    code = (f'import sys, {module}\n'
            f'print(sorted(m for m in sys.modules if m.split(".")[0] in {HEAVY!r} '
            f'or m in {HEAVY!r}))')
    out = subprocess.run([sys.executable, '-c', code], capture_output=True, text=True,
                         timeout=120)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == '[]', f'{module} loads {out.stdout.strip()}'


def test_the_driver_package_declares_no_lab():
    """No dependency on the lab in package.xml, and no import of it in any module (anywhere in
    it, function-local too); a docstring may still tell the user how to launch the lab."""
    root = pathlib.Path(__file__).resolve().parents[1]
    assert 'servobot_lab' not in (root / 'package.xml').read_text()
    for path in (root / 'servobot_bridge').glob('*.py'):
        for node in ast.walk(ast.parse(path.read_text(), str(path))):
            names = [a.name for a in node.names] if isinstance(node, ast.Import) else \
                [node.module or ''] if isinstance(node, ast.ImportFrom) else []
            assert not any(n.split('.')[0] == 'servobot_lab' for n in names), \
                f'{path.name}:{node.lineno} imports the lab'

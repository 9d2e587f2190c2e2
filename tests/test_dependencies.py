"""Dependencies as rosdep sees them: imports against package.xml, keys against rosdistro.

tools/deps.py is the checker; these tests run it on the workspace (it must be clean) and on
copies with a fault planted, which it must name.
"""
import pathlib
import shutil
import subprocess
import sys

import deps  # tools/deps.py (tools/ is on pytest's pythonpath)
import pytest
import yaml

ROOT = pathlib.Path(__file__).resolve().parents[1]

ROSDISTRO_MIRROR = pathlib.Path('/work/.mirror/ros+rosdistro/repo')


def test_every_import_of_the_workspace_is_declared():
    assert deps.run_check() == []


def test_the_cli_exits_0_on_the_workspace():
    proc = subprocess.run([sys.executable, str(ROOT / 'tools' / 'deps.py'), 'check'],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert 'is declared' in proc.stdout


@pytest.fixture
def tree(tmp_path):
    """A copy of two packages' package.xml, setup.py, modules and tests, to plant faults in."""
    src = tmp_path / 'src'
    for name in ('servobot_sim', 'servobot_inspect', 'servobot_msgs'):
        shutil.copytree(ROOT / 'ros2_ws' / 'src' / name, src / name,
                        ignore=shutil.ignore_patterns('__pycache__', '*.pyc'))
    return src


def check(src):
    proc = subprocess.run([sys.executable, str(ROOT / 'tools' / 'deps.py'), 'check', '--src',
                           str(src)], capture_output=True, text=True, timeout=120)
    return proc.returncode, proc.stderr


def test_a_planted_undeclared_import_fails_naming_file_import_and_declaration(tree):
    module = tree / 'servobot_sim' / 'servobot_sim' / 'units.py'
    module.write_text(module.read_text() + '\nimport serial  # noqa\n')
    code, err = check(tree)
    assert code == 1
    assert 'servobot_sim/units.py:' in err and "import 'serial' is not declared" in err
    assert '<exec_depend>python3-serial</exec_depend> to servobot_sim/package.xml' in err
    assert 'Traceback' not in err


def test_an_import_in_a_test_needs_a_test_depend(tree):
    path = tree / 'servobot_inspect' / 'test' / 'test_planted.py'
    path.write_text('import matplotlib\n')
    code, err = check(tree)
    assert code == 1 and '<test_depend>python3-matplotlib</test_depend>' in err


def test_an_import_without_a_key_is_named(tree):
    module = tree / 'servobot_sim' / 'servobot_sim' / 'units.py'
    module.write_text(module.read_text() + '\nimport no_such_library  # noqa\n')
    code, err = check(tree)
    assert code == 1 and "import 'no_such_library' has no rosdep key" in err


def test_an_exec_depend_only_the_tests_use_must_be_a_test_depend(tree):
    xml = tree / 'servobot_inspect' / 'package.xml'
    xml.write_text(xml.read_text().replace('<test_depend>servobot_msgs</test_depend>',
                                           '<exec_depend>servobot_msgs</exec_depend>'))
    code, err = check(tree)
    assert code == 1
    assert "exec_depend 'servobot_msgs': only its tests import it: make it a test_depend" in err


def test_a_key_nobody_checked_is_refused(tree):
    xml = tree / 'servobot_msgs' / 'package.xml'
    xml.write_text(xml.read_text().replace('<depend>std_msgs</depend>',
                                           '<depend>std_msgs</depend>\n  <depend>tf2</depend>'))
    code, err = check(tree)
    assert code == 1 and "servobot_msgs/package.xml: key 'tf2' is not in" in err


def test_an_optional_import_at_module_top_level_is_refused(tree):
    module = tree / 'servobot_inspect' / 'servobot_inspect' / 'names.py'
    module.write_text('import foxglove  # noqa\n' + module.read_text())
    code, err = check(tree)
    assert code == 1 and "optional import 'foxglove' at module top level" in err


def test_the_key_list_records_where_and_when_each_key_was_checked():
    data = yaml.safe_load((ROOT / 'ros2_ws' / 'rosdep_keys.yaml').read_text())
    assert len(data['rosdistro']['commit']) == 40 and data['rosdistro']['date']
    for key, entry in data['keys'].items():
        assert entry['file'] in ('kilted/distribution.yaml', 'rosdep/base.yaml',
                                 'rosdep/python.yaml'), key
        assert entry['resolves'], key
        assert entry.get('imports') or entry.get('not_imported'), key
    # every key in use is in the list (and no stale one is)
    used = set()
    for xml in (ROOT / 'ros2_ws' / 'src').glob('*/package.xml'):
        used |= set(deps.package_deps(xml)[1])
    workspace = {p.parent.name for p in (ROOT / 'ros2_ws' / 'src').glob('*/package.xml')}
    assert used - workspace <= set(data['keys'])
    assert set(data['keys']) - used == set(), 'keys listed but used by no package.xml'


def fake_rosdistro(path, python_rules):
    (path / 'rosdep').mkdir(parents=True)
    (path / 'kilted').mkdir()
    (path / 'rosdep' / 'base.yaml').write_text('{}\n')
    (path / 'rosdep' / 'python.yaml').write_text(yaml.safe_dump(python_rules))
    (path / 'kilted' / 'distribution.yaml').write_text(yaml.safe_dump({'repositories': {
        'rclpy': {'release': {'packages': ['rclpy'], 'version': '9.1.2-1'}}}}))
    return deps.Rosdistro(path)


def test_verify_resolves_apt_pip_and_per_release_rules_and_names_a_key_noble_lacks(tmp_path):
    keys = tmp_path / 'keys.yaml'
    keys.write_text(yaml.safe_dump({'keys': {
        'rclpy': {'imports': ['rclpy']},
        'python3-numpy': {'imports': ['numpy']},
        'python3-rosbags-pip': {'imports': ['rosbags']},
        'python3-old': {'imports': ['old']},
        'python3-gone': {'imports': ['gone']}}}))
    rosdistro = fake_rosdistro(tmp_path / 'rosdistro', {
        'python3-numpy': {'ubuntu': ['python3-numpy']},
        'python3-rosbags-pip': {'ubuntu': {'pip': {'packages': ['rosbags']}}},
        'python3-old': {'ubuntu': {'jammy': ['python3-old'], 'noble': None}},
    })
    problems, results = deps.verify(rosdistro, keys, write=True)
    assert 'python3-old: in rosdep/python.yaml, but with no rule for ubuntu noble' in problems
    assert any(p.startswith('python3-gone: not a package of kilted/distribution.yaml')
               for p in problems)
    assert results['python3-numpy'] == ('rosdep/python.yaml', 'apt: python3-numpy')
    assert results['python3-rosbags-pip'] == ('rosdep/python.yaml', 'pip: rosbags')
    assert results['rclpy'][0] == 'kilted/distribution.yaml'
    assert deps.resolve_rule({'ubuntu': {'*': ['a'], 'focal': None}}) == 'apt: a'


@pytest.mark.skipif(not ROSDISTRO_MIRROR.is_dir(),
                    reason='no ros/rosdistro checkout here (the search tool fetches one)')
def test_every_key_resolves_in_the_rosdistro_checkout():
    problems, results = deps.verify(deps.Rosdistro(ROSDISTRO_MIRROR))
    assert problems == [] and len(results) >= 20

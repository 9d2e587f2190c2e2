"""The ROS domain's two rules, through the entry points a user runs: tools/with_env.sh (and
./run, ./launch, make run on it) joins an exported ROS_DOMAIN_ID or takes a free one and says
which; tools/with_test_env.sh (make test, bench, replicate, ...) always takes a private free one
and says so when it leaves an exported one. DDS stays on loopback either way; each test of the
suite has a domain of its own."""
import fcntl
import os
import pathlib
import subprocess

import pytest

from servobot_testing.cli import assert_one_line_error
from servobot_testing.domains import LOCKS, take_domain
from servobot_testing.processes import stop_process

ROOT = pathlib.Path(__file__).resolve().parents[1]
WITH_ENV = str(ROOT / 'tools' / 'with_env.sh')
WITH_TEST_ENV = str(ROOT / 'tools' / 'with_test_env.sh')
ECHO_DOMAIN = ['sh', '-c', 'echo $ROS_DOMAIN_ID $ROS_AUTOMATIC_DISCOVERY_RANGE']
_seen_domains = []


def clean_env(**extra):
    """The environment of a user's shell: no domain of the suite's."""
    env = {k: v for k, v in os.environ.items()
           if k not in ('ROS_DOMAIN_ID', 'SERVOBOT_DOMAIN_HELD', 'SERVOBOT_DOMAIN_AVOID')}
    env.update(extra)
    return env


def run(entry, command, **env):
    proc = subprocess.run([entry, *command], capture_output=True, text=True, timeout=120,
                          env=clean_env(**env))
    assert proc.returncode == 0, proc.stderr
    domain, discovery = proc.stdout.split()[-2:]
    assert discovery == 'LOCALHOST'
    return int(domain), proc.stderr


@pytest.mark.parametrize('entry', [WITH_ENV, WITH_TEST_ENV])
def test_concurrent_private_runs_hold_different_domains(entry):
    script = 'echo $ROS_DOMAIN_ID $ROS_AUTOMATIC_DISCOVERY_RANGE; read _'
    procs = [subprocess.Popen([entry, 'sh', '-c', script], stdin=subprocess.PIPE,
                              stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True,
                              env=clean_env()) for _ in range(4)]
    try:
        outputs = [p.stdout.readline().split() for p in procs]   # all four hold theirs now
    finally:
        for p in procs:
            p.communicate('\n', timeout=60)
    assert all(p.returncode == 0 for p in procs)
    ids = [int(out[0]) for out in outputs]
    assert len(set(ids)) == 4 and all(1 <= i <= 101 for i in ids), ids
    assert all(out[1] == 'LOCALHOST' for out in outputs)


def test_user_commands_join_an_exported_domain():
    # a free id, as a user picks one: a test run elsewhere on the machine may hold 42
    domain = free_domain()
    proc = subprocess.run([WITH_ENV, 'env'], capture_output=True, text=True, timeout=60,
                          env=clean_env(ROS_DOMAIN_ID=domain))
    assert proc.returncode == 0 and proc.stderr == ''
    assert f'ROS_DOMAIN_ID={domain}' in proc.stdout.splitlines()


def free_domain():
    """A domain no run holds now, as a user would pick for `export ROS_DOMAIN_ID`."""
    domain, fd = take_domain()
    os.close(fd)
    return str(domain)


@pytest.mark.slow
def test_run_and_launch_share_an_exported_domain_and_tests_leave_it(tmp_path):
    # the story: a bridge started in one shell, the e-stop pressed from another
    domain = free_domain()
    launch_file = tmp_path / 'bridge.launch.xml'
    launch_file.write_text('<launch><node pkg="servobot_bridge" exec="stamp_bridge" '
                           'args="--dry-run --robot a"/></launch>')
    bridges = [subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                                env=clean_env(ROS_DOMAIN_ID=domain), start_new_session=True)
               for command in ([str(ROOT / 'run'), 'servobot_bridge', 'stamp_bridge',
                                '--dry-run', '--robot', 'b'],
                               [str(ROOT / 'launch'), str(launch_file)])]
    try:
        status = [str(ROOT / 'run'), 'servobot_bridge', 'estop', 'status', '--bridges', '2',
                  '--timeout', '60']
        proc = subprocess.run(status, capture_output=True, text=True, timeout=120,
                              env=clean_env(ROS_DOMAIN_ID=domain))
        assert proc.returncode == 0 and proc.stderr == '', proc.stdout + proc.stderr
        assert len(proc.stdout.splitlines()) == 2, proc.stdout
        # the same command as a test runs it: in a domain of its own, and it says so
        proc = subprocess.run([WITH_TEST_ENV, 'python', '-m', 'servobot_bridge.estop_node',
                               'status', '--timeout', '2'],
                              capture_output=True, text=True, timeout=120,
                              env=clean_env(ROS_DOMAIN_ID=domain))
        assert proc.returncode == 1, proc.stdout + proc.stderr
        assert f'not the exported {domain}' in proc.stderr.splitlines()[0]
    finally:
        for bridge in bridges:
            stop_process(bridge)


def test_user_commands_take_a_free_domain_and_say_which():
    domain, err = run(WITH_ENV, ECHO_DOMAIN)
    assert 1 <= domain <= 101
    assert err == f'servobot: ROS_DOMAIN_ID={domain} on loopback (export it in another shell ' \
        'to join this graph)\n'


def test_tests_leave_an_exported_domain_and_say_so():
    domain, err = run(WITH_TEST_ENV, ECHO_DOMAIN, ROS_DOMAIN_ID='42')
    assert domain != 42 and 1 <= domain <= 101
    assert err == f'servobot: running in a private ROS_DOMAIN_ID={domain}, not the exported 42 ' \
        '(tests, benchmarks and experiments never join a graph)\n'


def test_tests_take_a_private_domain_quietly():
    domain, err = run(WITH_TEST_ENV, ECHO_DOMAIN)
    assert 1 <= domain <= 101 and err == ''


def test_a_test_run_never_takes_a_domain_a_shell_has_joined():
    joined = free_domain()
    user = subprocess.Popen([WITH_ENV, 'sh', '-c', 'echo joined; read _'], stdin=subprocess.PIPE,
                            stdout=subprocess.PIPE, text=True,
                            env=clean_env(ROS_DOMAIN_ID=joined))
    try:
        assert user.stdout.readline() == 'joined\n'
        # what a private run tries on each candidate (with_env.sh, domains.take_domain)
        fd = os.open(f'{LOCKS}/{joined}.lock', os.O_RDWR)
        try:
            with pytest.raises(BlockingIOError):
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        finally:
            os.close(fd)
    finally:
        user.communicate('\n', timeout=60)


def test_a_shell_joining_a_test_runs_domain_is_told():
    held, fd = take_domain()
    try:
        proc = subprocess.run([WITH_ENV, 'true'], capture_output=True, text=True, timeout=60,
                              env=clean_env(ROS_DOMAIN_ID=str(held)))
    finally:
        os.close(fd)
    assert proc.returncode == 0
    assert f'ROS_DOMAIN_ID={held} is held by a test run on this machine' in proc.stderr


@pytest.mark.parametrize('entry', [WITH_ENV, WITH_TEST_ENV])
@pytest.mark.parametrize('value', ['abc', '-1', '233', '1e3'])
def test_a_bad_exported_domain_is_refused(entry, value):
    proc = subprocess.run([entry, 'true'], capture_output=True, text=True, timeout=60,
                          env=clean_env(ROS_DOMAIN_ID=value))
    assert_one_line_error(proc, f'ROS_DOMAIN_ID={value}: must be an integer in 0..232')


@pytest.mark.parametrize('round_', [1, 2])
def test_each_test_has_a_domain_of_its_own(round_):
    domain = int(os.environ['ROS_DOMAIN_ID'])
    assert domain not in _seen_domains and 1 <= domain <= 101
    _seen_domains.append(domain)
    # and its programs join it without a word
    assert run(WITH_ENV, ECHO_DOMAIN, ROS_DOMAIN_ID=str(domain),
               SERVOBOT_DOMAIN_HELD=str(domain)) == (domain, '')


@pytest.mark.slow
def test_make_test_leaves_an_exported_domain_and_its_tests_never_take_it(tmp_path):
    # PYTEST_ADDOPTS narrows the inner run to one file, so the suite does not recurse into itself
    probe = tmp_path / 'test_probe.py'
    probe.write_text('import os\n\n\ndef test_probe():\n'
                     "    assert os.environ['ROS_DOMAIN_ID'] != '42'\n"
                     "    assert os.environ['SERVOBOT_DOMAIN_AVOID'] == '42'\n")
    env = clean_env(ROS_DOMAIN_ID='42', PYTEST_ADDOPTS=f'{probe} -p no:randomly')
    proc = subprocess.run(['make', '-s', '-C', str(ROOT), 'test'], capture_output=True,
                          text=True, timeout=600, env=env)
    assert proc.returncode == 0 and '1 passed' in proc.stdout, proc.stdout + proc.stderr
    assert 'not the exported 42' in proc.stderr


def test_only_make_run_joins_a_domain():
    recipes = {}
    target = None
    for line in (ROOT / 'Makefile').read_text().splitlines():
        if line and not line.startswith(('\t', '#', ' ')) and ':' in line and ':=' not in line:
            target = line.split(':')[0]
        elif line.startswith('\t') and '$(' in line and 'ENV)' in line:
            recipes.setdefault(target, set()).add(line.split(')')[0].split('$(')[1])
    assert recipes.pop('run') == {'ENV'}
    assert set(recipes) >= {'test', 'bench', 'replicate', 'compare', 'fidelity', 'anytime',
                            'model-check', 'speed'}
    assert all(envs == {'TEST_ENV'} for envs in recipes.values()), recipes


def test_commands_keep_their_stderr():
    proc = subprocess.run([WITH_ENV, 'sh', '-c', 'echo to-stderr >&2'], capture_output=True,
                          text=True, env=clean_env(ROS_DOMAIN_ID=free_domain()), timeout=60)
    assert proc.returncode == 0 and proc.stderr == 'to-stderr\n'

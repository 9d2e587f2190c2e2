"""tools/with_env.sh: DDS on loopback, and a ROS_DOMAIN_ID that no concurrent run holds."""
import os
import pathlib
import subprocess

ROOT = pathlib.Path(__file__).resolve().parents[1]
WITH_ENV = str(ROOT / 'tools' / 'with_env.sh')


def clean_env(**extra):
    env = {k: v for k, v in os.environ.items()
           if k not in ('ROS_DOMAIN_ID', 'SERVOBOT_DOMAIN_HELD', 'SERVOBOT_JOIN_DOMAIN')}
    env.update(extra)
    return env


def test_concurrent_runs_hold_different_domains():
    script = 'echo $ROS_DOMAIN_ID $ROS_AUTOMATIC_DISCOVERY_RANGE; sleep 3'
    procs = [subprocess.Popen([WITH_ENV, 'sh', '-c', script], stdout=subprocess.PIPE, text=True,
                              env=clean_env()) for _ in range(4)]
    outputs = [p.communicate(timeout=60)[0].split() for p in procs]
    assert all(p.returncode == 0 for p in procs)
    ids = [int(out[0]) for out in outputs]
    assert len(set(ids)) == 4 and all(1 <= i <= 101 for i in ids), ids
    assert all(out[1] == 'LOCALHOST' for out in outputs)


def test_tests_ignore_an_exported_domain():
    out = subprocess.run([WITH_ENV, 'sh', '-c', 'echo $ROS_DOMAIN_ID'], capture_output=True,
                         text=True, env=clean_env(ROS_DOMAIN_ID='0'), timeout=60).stdout
    assert int(out) != 0


def test_interactive_commands_join_an_exported_domain():
    proc = subprocess.run([WITH_ENV, 'sh', '-c', 'echo $ROS_DOMAIN_ID'], capture_output=True,
                          text=True, env=clean_env(ROS_DOMAIN_ID='55', SERVOBOT_JOIN_DOMAIN='1'),
                          timeout=60)
    assert proc.stdout.strip() == '55' and proc.stderr == ''


def test_interactive_commands_announce_a_private_domain():
    proc = subprocess.run([WITH_ENV, 'sh', '-c', 'echo $ROS_DOMAIN_ID'], capture_output=True,
                          text=True, env=clean_env(SERVOBOT_JOIN_DOMAIN='1'), timeout=60)
    assert f'ROS_DOMAIN_ID={proc.stdout.strip()} on loopback' in proc.stderr


def test_commands_keep_their_stderr():
    proc = subprocess.run([WITH_ENV, 'sh', '-c', 'echo to-stderr >&2'], capture_output=True,
                          text=True, env=clean_env(), timeout=60)
    assert proc.returncode == 0 and proc.stderr == 'to-stderr\n'


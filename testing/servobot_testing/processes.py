"""Processes of a test: the lab and the bridge as their own programs, each logging to its own
file, all stopped at the end (fixtures `processes` and `module_processes`); stop_process, the
one way to end a child (Ctrl-C first); and helper programs of this package run as modules.
"""
import os
import pathlib
import signal
import subprocess
import sys

import pytest

from .waiting import wait_until

LAB = [sys.executable, '-m', 'servobot_lab.lab_node']
BRIDGE = [sys.executable, '-m', 'servobot_bridge.bridge_node']
TESTING = pathlib.Path(__file__).resolve().parents[1]   # testing/: this package's folder


def stop_process(proc, timeout=10.0):
    """SIGINT (Ctrl-C, so it cleans up as a user's would), then a kill after `timeout` s;
    its return code."""
    if proc.poll() is None:
        proc.send_signal(signal.SIGINT)
        try:
            proc.wait(timeout)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
    return proc.returncode


def helper_env(env=None):
    """`env` (default os.environ) with testing/ on PYTHONPATH: a child process can import
    servobot_testing as the suite does (pytest's pythonpath is the suite's process only)."""
    env = dict(os.environ if env is None else env)
    paths = [str(TESTING)] + [p for p in env.get('PYTHONPATH', '').split(os.pathsep) if p]
    env['PYTHONPATH'] = os.pathsep.join(paths)
    return env


def helper_command(module, *args):
    """The command line of a helper program of this package: python -m servobot_testing.X
    (run it with env=helper_env())."""
    return [sys.executable, '-m', f'servobot_testing.{module}', *map(str, args)]


class Processes:
    """Processes of one test (or module), each logging to its own file; all stopped at the end
    (SIGINT, as Ctrl-C, then a kill after 10 s)."""

    def __init__(self, folder):
        self.folder = folder
        self.running = []

    def start(self, cmd, name):
        log = open(os.path.join(self.folder, f'{name}.log'), 'w')
        proc = subprocess.Popen(cmd, stdout=log, stderr=log,
                                env=dict(os.environ, PYTHONUNBUFFERED='1'))
        self.running.append((proc, log))
        return proc

    def log(self, name):
        with open(os.path.join(self.folder, f'{name}.log')) as stream:
            return stream.read()

    def lab_with_bridge(self, *lab_args):
        """virtual_lab with robot a on a pty, and a stamp_bridge process on that pty."""
        link = os.path.join(self.folder, 'stamp-a')
        lab = self.start(LAB + ['--link-a', link, *lab_args], 'lab')
        wait_until(lambda: os.path.islink(link) or lab.poll() is not None, 30.0,
                   f"the lab's pty {link}")
        assert os.path.islink(link), self.log('lab')
        self.start(BRIDGE + ['--port', link, '--robot', 'a'], 'bridge')
        return link

    def stop_all(self):
        for proc, log in reversed(self.running):
            stop_process(proc)
            log.close()
        self.running = []


@pytest.fixture()
def processes(tmp_path):
    group = Processes(str(tmp_path))
    yield group
    group.stop_all()


@pytest.fixture(scope='module')
def module_processes(tmp_path_factory, module_domain):
    group = Processes(str(tmp_path_factory.mktemp('processes')))
    yield group
    group.stop_all()

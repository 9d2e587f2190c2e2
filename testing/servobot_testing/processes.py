"""Processes of a test: the lab and the bridge as their own programs, each logging to its own
file, all stopped at the end (fixtures `processes` and `module_processes`)."""
import os
import signal
import subprocess
import sys
import time

import pytest

LAB = [sys.executable, '-m', 'servobot_lab.lab_node']
BRIDGE = [sys.executable, '-m', 'servobot_bridge.bridge_node']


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
        deadline = time.monotonic() + 30
        while not os.path.islink(link) and time.monotonic() < deadline and lab.poll() is None:
            time.sleep(0.1)
        assert os.path.islink(link), self.log('lab')
        self.start(BRIDGE + ['--port', link, '--robot', 'a'], 'bridge')
        return link

    def stop_all(self):
        for proc, log in reversed(self.running):
            if proc.poll() is None:
                proc.send_signal(signal.SIGINT)
                try:
                    proc.wait(10)
                except subprocess.TimeoutExpired:
                    proc.kill()
                    proc.wait()
            log.close()
        self.running = []


@pytest.fixture()
def processes(tmp_path):
    group = Processes(str(tmp_path))
    yield group
    group.stop_all()


@pytest.fixture(scope='module')
def module_processes(tmp_path_factory):
    group = Processes(str(tmp_path_factory.mktemp('processes')))
    yield group
    group.stop_all()

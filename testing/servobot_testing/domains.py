"""A ROS domain of its own for each graph-level test: a leftover node of one test never meets
the next. The fixture `ros_domain` (autouse) gives every test a free ROS_DOMAIN_ID, held for the
test, unless it uses a graph its module shares: such a rig requests `module_domain`, and its
tests then share that one. A domain is free when no run on this machine holds its lock, the
scheme of tools/with_env.sh (a private domain locked exclusively, a joined one shared)."""
import contextlib
import fcntl
import os
import random

import pytest

LOCKS = '/tmp/servobot-domains'
SAFE = range(1, 102)   # the ids free of port clashes on Linux
# the domain the suite was started in, and the one the user exported if with_env.sh moved it
# away: never taken
_AVOID = {os.environ.get('ROS_DOMAIN_ID', ''), os.environ.get('SERVOBOT_DOMAIN_AVOID', '')}
# where this process looks next: round the ids, so the next test never gets the one just freed
# (a slow-dying node of the last test would meet it there)
_cursor = random.randrange(len(SAFE))


def take_domain():
    """(id, fd): a free ROS_DOMAIN_ID and the open lock file that holds it (close to free it)."""
    if not os.path.isdir(LOCKS):
        old = os.umask(0)
        try:
            os.makedirs(LOCKS, mode=0o1777, exist_ok=True)
        finally:
            os.umask(old)
    global _cursor
    for i in range(len(SAFE)):
        index = (_cursor + i) % len(SAFE)
        domain = SAFE[index]
        if str(domain) in _AVOID or str(domain) == os.environ.get('ROS_DOMAIN_ID'):
            continue
        old = os.umask(0)
        try:
            fd = os.open(os.path.join(LOCKS, f'{domain}.lock'), os.O_RDWR | os.O_CREAT, 0o666)
        except OSError:
            continue
        finally:
            os.umask(old)
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            os.close(fd)
            continue
        _cursor = index + 1
        return domain, fd
    raise RuntimeError(f'no free ROS_DOMAIN_ID in {SAFE.start}..{SAFE.stop - 1} on this machine')


@contextlib.contextmanager
def private_domain():
    """ROS_DOMAIN_ID (for this process's next rclpy contexts and every child) set to a free
    domain while inside; SERVOBOT_DOMAIN_HELD says it is the run's own, so the children that
    go through tools/with_env.sh join it without a word."""
    saved = {k: os.environ.get(k) for k in ('ROS_DOMAIN_ID', 'SERVOBOT_DOMAIN_HELD')}
    domain, fd = take_domain()
    os.environ['ROS_DOMAIN_ID'] = os.environ['SERVOBOT_DOMAIN_HELD'] = str(domain)
    try:
        yield domain
    finally:
        for key, value in saved.items():
            if value is None:
                os.environ.pop(key, None)
            else:
                os.environ[key] = value
        os.close(fd)


@pytest.fixture(scope='module')
def module_domain():
    """A domain for the module's shared graph (request it in a module-scoped rig)."""
    with private_domain() as domain:
        yield domain


@pytest.fixture(autouse=True)
def ros_domain(request):
    """The test's ROS_DOMAIN_ID: its own, or its module's when it uses the module's graph."""
    if 'module_domain' in request.fixturenames:
        yield request.getfixturevalue('module_domain')
        return
    with private_domain() as domain:
        yield domain

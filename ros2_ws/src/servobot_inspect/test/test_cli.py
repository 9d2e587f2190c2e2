"""The command line: --help without a graph; bad input is one line on stderr and exit 2."""
import subprocess

import pytest

from servobot_testing.cli import assert_one_line_error
from servobot_testing.inspect_samples import INSPECT


def run(*args, timeout=60):
    return subprocess.run([str(INSPECT), *map(str, args)], capture_output=True, text=True,
                          timeout=timeout)


@pytest.mark.parametrize('verb', [None, 'list', 'echo', 'record', 'play'])
def test_help_needs_no_graph(verb):
    proc = run(*([verb] if verb else []), '--help')
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.startswith('usage: inspect')
    assert proc.stderr == ''


def bad_input(tmp_path):
    (tmp_path / 'exists').mkdir(exist_ok=True)
    (tmp_path / 'not_a_bag').mkdir(exist_ok=True)
    (tmp_path / 'broken').mkdir(exist_ok=True)
    (tmp_path / 'broken' / 'metadata.yaml').write_text('rosbag2_bagfile_information: {}\n')
    return [
        (['play', tmp_path / 'missing'], 'no bag at'),
        (['play', tmp_path / 'not_a_bag'], 'is not a rosbag2 bag (it has no metadata.yaml)'),
        (['play', tmp_path / 'broken'], 'cannot read the bag'),
        (['play', tmp_path / 'missing', '--rate', '0'], "--rate: must be a number > 0, got '0'"),
        (['play', tmp_path / 'missing', '--rate', 'fast'], '--rate: must be a number > 0'),
        (['play', tmp_path / 'missing', '--rate', 'inf'], '--rate: must be a number > 0'),
        (['play', tmp_path / 'missing', '--remap', 'a'], "--remap 'a' is not FROM:=TO"),
        (['record', '-o', tmp_path / 'exists', '/x'], 'exists already'),
        (['record', '-o', tmp_path / 'new'], 'nothing to record'),
        (['record', '-o', tmp_path / 'new', '--all', '/x'], 'give topics or --all, not both'),
        (['record', '-o', tmp_path / 'new', '--all', '--exclude', '('], 'not a regular expr'),
        (['record', '-o', tmp_path / 'new', '/x', '--flush', '0'], '--flush: must be'),
        (['record', '/x'], 'the following arguments are required: -o/--output'),
        (['echo', '1bad'], "'1bad' is not a valid topic name"),
        (['echo', '//bad'], "'//bad' is not a valid topic name: Invalid topic name: topic name "
                            "must not contain repeated '/'"),
        (['record', '-o', tmp_path / 'new', '/a//b', '--duration', '3'],
         "'/a//b' is not a valid topic name"),
        (['echo', '/no_such_topic', '--timeout', '0.5'], 'no publisher on /no_such_topic'),
        (['echo', '/x', '--count', '0'], "--count: must be an integer >= 1, got '0'"),
        (['list', '--wait', '-1'], '--wait: must be a number >= 0'),
        (['frobnicate'], 'invalid choice'),
    ]


def test_bad_input_is_one_line_and_exit_2(tmp_path):
    for args, message in bad_input(tmp_path):
        proc = run(*args)
        where = f'inspect {" ".join(map(str, args))}'
        assert_one_line_error(proc, message, where)
        assert proc.stdout == ''
    assert not (tmp_path / 'new').exists()


def test_play_refuses_topics_that_are_not_in_the_bag(tmp_path):
    from servobot_inspect.bag import BagWriter, Topic
    from servobot_inspect.msgdefs import DefinitionStore
    with BagWriter(tmp_path / 'bag') as writer:
        writer.add_topic(Topic('/a', DefinitionStore().get('std_msgs/msg/String')))
        writer.write('/a', 1, b'\x00\x01\x00\x00\x01\x00\x00\x00\x00')
    proc = run('play', tmp_path / 'bag', '--topics', '/b')
    assert proc.returncode == 2 and proc.stderr.strip() == (
        'inspect play: not in the bag: /b (it has /a)')
    proc = run('play', tmp_path / 'bag', '--wait-for', '/c', '--delay', '0')
    assert proc.returncode == 2 and proc.stderr.strip() == (
        'inspect play: --wait-for /c: not played (playing /a)')

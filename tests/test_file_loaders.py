"""Every YAML file a user names (config, arena, gait tables, team, leg model, servo config, grid,
a replicate record) is refused naming the file when it is a FIFO or a device: open() of a FIFO
with no writer blocks for good, even against SIGTERM (servobot_sim.yaml_files.read_bytes)."""
import os
import pathlib
import threading

import pytest

from pal_evolver import config, fidelity, replicate
from servobot_bridge import frames, servo_config
from servobot_lab import lab_config, leg_model
from servobot_sim import arena_config, gait_tables, team_io

LOADERS = {
    'evolve --config': config.load,
    'arena file': arena_config.arena_options,
    'sim gait table': gait_tables.load_gait_table,
    'team file': team_io.load_team_yaml,
    'lab --model': leg_model.load_model_config,
    "the lab's world": lab_config.load_lab_config,
    'tripod gait table': frames.load_gait_table,
    'servo config': servo_config.load_servo_config,
    'fidelity --grid': fidelity.load_grid,
    'replicate record': lambda path: replicate.load_saved(pathlib.Path(path).parent),
}


@pytest.mark.parametrize('what', LOADERS)
def test_a_fifo_is_refused_naming_the_file_not_waited_on(tmp_path, what):
    # the replicate record has a fixed name in its folder
    fifo = tmp_path / ('replicate.yaml' if what == 'replicate record' else 'file.yaml')
    os.mkfifo(fifo)
    errors = []

    def load():
        try:
            LOADERS[what](str(fifo))
        except ValueError as exc:
            errors.append(str(exc))
    thread = threading.Thread(target=load, daemon=True)
    thread.start()
    thread.join(10.0)
    if thread.is_alive():   # blocked in open(): a writer lets it go, so the test ends
        os.close(os.open(fifo, os.O_WRONLY | os.O_NONBLOCK))
        thread.join(10.0)
        pytest.fail(f'{what}: open() of a FIFO blocked')
    assert errors, f'{what}: a FIFO was accepted'
    assert str(fifo) in errors[0] or fifo.name in errors[0], errors[0]
    assert 'not a regular file' in errors[0] or 'neither a preset' in errors[0], errors[0]


def test_a_device_is_refused_not_read_forever():
    with pytest.raises(ValueError, match='/dev/zero: cannot read team file: not a regular file'):
        team_io.load_team_yaml('/dev/zero')
    with pytest.raises(ValueError, match='/dev/zero: not a regular file'):
        gait_tables.load_gait_table('/dev/zero')


@pytest.mark.parametrize('content', [b'\x00\x01\xff\xfe', b'invert: [\n', b'a: 1\na: 2\n'])
def test_a_garbled_yaml_file_is_one_line_naming_the_file(tmp_path, content):
    bad = tmp_path / 'garbled.yaml'
    bad.write_bytes(content)
    for load in (servo_config.load_servo_config, leg_model.load_model_config,
                 frames.load_gait_table, lab_config.load_lab_config):
        with pytest.raises(ValueError) as info:
            load(bad)
        message = str(info.value)
        assert type(info.value) is ValueError, load   # not UnicodeDecodeError's own text
        assert message.startswith('garbled.yaml: not valid YAML: ') and '\n' not in message

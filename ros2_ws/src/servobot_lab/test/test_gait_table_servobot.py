"""The shipped measured tables are the virtual lab's calibration of its robot A: `servobot`
(servobot_sim/config/gait_table_servobot.yaml), the paper's two columns, and `servobot_full`
(gait_table_servobot_full.yaml), every term. This test measures them again and holds the files
to it.

It regenerates through the in-process path (calibrate.calibrate_lab), which runs the same
procedure and measurement logic as a calibration through a stamp_bridge (calibrate.
run_calibration: put back at rest, several runs, first cycle dropped, steady-cycle statistics,
the same table writer); only the source of the poses differs, the lab's own poses at the cycle
boundaries instead of the tracker's interpolated at the bridge's frame stamps, and
test_lab_bridge.py holds those two paths equal within their stated tolerances. The lab is
deterministic in-process (seeded deviations and foot slip), so the regenerated table must equal
the file to within its rounding.
"""
import pathlib

import pytest
import yaml

from servobot_lab import calibrate, leg_model
from servobot_sim import gait_tables, genes

CONFIG = pathlib.Path(__file__).resolve().parents[2] / 'servobot_sim' / 'config'
TABLE = CONFIG / 'gait_table_servobot.yaml'
FULL = CONFIG / 'gait_table_servobot_full.yaml'


@pytest.fixture(scope='module')
def shipped():
    return yaml.safe_load(TABLE.read_text())


def test_the_shipped_table_says_where_it_comes_from(shipped):
    text = TABLE.read_text()
    assert 'virtual lab' in shipped['description'] and "virtual lab's leg model" in text
    assert '# Command: calibrate --in-process --robot a --form paper' in text
    cal = shipped['calibration']
    # measured before calibrate moved to servobot_lab: its content (and sha256, which runs
    # record) stays as measured
    assert cal['robot'] == 'a' and cal['tool'] in (calibrate.TOOL, 'servobot_bridge calibrate')
    assert cal['deviation_seed'] == leg_model.load_model_config().seeds['a']
    assert cal['model'] == leg_model.CONFIG_FILE
    table = gait_tables.load_gait_table(TABLE)
    assert len(table.rows()) == genes.TURN_MAX


def test_regenerating_the_table_reproduces_the_file(shipped):
    cal = shipped['calibration']
    again = calibrate.calibrate_lab(cal['robot'], cal['repetitions'],
                                    cal['cycles_per_repetition'], form='paper').table()
    assert 'transitions' not in again and set(again['gaits'][0]) == set(shipped['gaits'][0])
    assert again['calibration']['pulse_s'] == cal['pulse_s']
    tolerance = calibrate.REGENERATE_TOLERANCE
    for old, new in zip(shipped['gaits'], again['gaits']):
        assert old['gait'] == new['gait'] and old['cycles'] == new['cycles']
        for key in ('distance', 'turn', 'distance_sd', 'turn_sd'):
            assert abs(old[key] - new[key]) <= tolerance, (
                f'gait {old["gait"]} {key}: file {old[key]}, measured now {new[key]}: the lab '
                'changed; regenerate the table with the command in its header')


def test_the_full_table_is_the_same_robot_with_every_term():
    """servobot_full regenerates within the rounding, every term and transition, and its two
    columns are servobot's: the same robot, the same steady cycles."""
    text = FULL.read_text()
    doc = yaml.safe_load(text)
    assert '# Command: calibrate --in-process --robot a -o' in text
    cal = doc['calibration']
    assert cal['transitions'] == 'nodes' and cal['deviation_seed'] == 1
    full = gait_tables.load_gait_table('servobot_full')
    assert full.terms == gait_tables.TERMS
    two = gait_tables.load_gait_table('servobot')
    assert (full.distance == two.distance).all() and (full.turn == two.turn).all()
    again = calibrate.calibrate_lab(cal['robot'], cal['repetitions'],
                                    cal['cycles_per_repetition']).table()
    tolerance = calibrate.REGENERATE_TOLERANCE
    for key in ('gaits', 'transitions'):
        assert len(doc[key]) == len(again[key])
        for old, new in zip(doc[key], again[key]):
            assert set(old) == set(new)
            for field, value in old.items():
                assert abs(value - new[field]) <= tolerance, (key, old, field, new[field])


def test_the_speed_table_is_the_same_robot_at_every_speed_level():
    """servobot_speed regenerates within the rounding at every level, and its speed 0 is
    servobot's."""
    path = CONFIG / 'gait_table_servobot_speed.yaml'
    doc = yaml.safe_load(path.read_text())
    assert '--form paper --speeds 0..3 -o' in path.read_text()
    assert doc['gaits'] == yaml.safe_load(TABLE.read_text())['gaits']
    cal = doc['calibration']
    again = calibrate.calibrate_lab(
        cal['robot'], cal['repetitions'], cal['cycles_per_repetition'], form='paper',
        gaits=calibrate.speed_codes(calibrate.GAITS, range(genes.SPEED_LEVELS))).table()
    assert [s['speed'] for s in again['speeds']] == [1, 2, 3]
    tolerance = calibrate.REGENERATE_TOLERANCE
    for old_level, new_level in zip(doc['speeds'], again['speeds']):
        for old, new in zip(old_level['gaits'], new_level['gaits']):
            for key in ('distance', 'turn', 'distance_sd', 'turn_sd'):
                assert abs(old[key] - new[key]) <= tolerance, (old_level['speed'], old, new)

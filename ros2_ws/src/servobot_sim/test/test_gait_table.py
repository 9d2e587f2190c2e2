"""Gait tables: the shipped `ideal` table is the pulse-count model's output, tables are chosen
by name or path, and files (with a calibration's optional keys) are checked."""
import math

import numpy as np
import pytest
import yaml

from servobot_sim import arena_config, execution_noise, gait_model, gait_tables, genes
from servobot_sim.resources import config_file

SOURCE_TABLE = config_file('servobot_sim', 'gait_table_ideal.yaml')


def test_shipped_yaml_is_the_generators_output():
    assert SOURCE_TABLE.read_text(encoding='utf-8') == gait_model.gait_table_yaml()


def test_tables_are_chosen_by_name_or_path(tmp_path):
    ideal = gait_tables.load_gait_table('ideal')
    assert gait_tables.DEFAULT_GAIT_TABLE in gait_tables.GAIT_TABLES
    load = gait_tables.load_gait_table
    assert load() == load('') == load('default') == load(gait_tables.DEFAULT_GAIT_TABLE)
    assert gait_tables.gait_table_path('ideal').name == 'gait_table_ideal.yaml'
    copy = tmp_path / 'mine.yaml'
    copy.write_text(SOURCE_TABLE.read_text())
    assert load(str(copy)) == ideal and load(copy) == ideal
    with pytest.raises(OSError):
        gait_tables.load_gait_table(str(tmp_path / 'missing.yaml'))


def test_the_servobot_table_loads_once_the_lab_has_written_it(monkeypatch):
    # H2's calibration writes config/gait_table_servobot.yaml; until then the name says so.
    try:
        path = config_file('servobot_sim', 'gait_table_servobot.yaml')
    except FileNotFoundError:
        with pytest.raises(ValueError, match=r"gait_table = 'servobot': servobot_sim/config/"
                                             r'gait_table_servobot\.yaml does not exist yet'):
            gait_tables.load_gait_table('servobot')
    else:
        assert gait_tables.load_gait_table('servobot').source == str(path)
    monkeypatch.setitem(gait_tables.GAIT_TABLES, 'servobot', 'gait_table_not_here.yaml')
    with pytest.raises(ValueError, match=r'evaluator\.gait_table = .servobot.: .*'
                                         r'gait_table_not_here\.yaml does not exist yet'):
        gait_tables.gait_table_path('servobot', field='evaluator.gait_table')


def test_a_calibrated_table_keeps_its_spread_cycles_and_provenance(tmp_path):
    rows = [f'{{gait: {g}, distance: 4.0, turn: {16.0 - g}, distance_sd: 0.{g % 9}, '
            f'turn_sd: 1.5, cycles: 4}}' for g in range(1, 32)]
    path = write_table(tmp_path, rows, extra='description: lab robot A\ncalibration:\n'
                       '  robot: lab robot A\n  date: 2024-06-11\n  repetitions: 5\n'
                       '  pulse_s: 0.025\n')
    table = gait_tables.load_gait_table(path)
    assert table.has_spread and table.distance_sd[3] == 0.3 and table.turn_sd[31] == 1.5
    assert table.cycles[1:] == [4] * 31 and table.cycles[0] is None
    assert table.calibration == {'robot': 'lab robot A', 'date': '2024-06-11',
                                 'repetitions': 5, 'pulse_s': 0.025}
    again = gait_tables.GaitTable.from_dict(yaml.safe_load(yaml.safe_dump(table.to_dict())))
    assert again == table and again.sha256 == table.sha256 and again.cycles == table.cycles
    assert not gait_tables.load_gait_table('ideal').has_spread
    assert gait_tables.load_gait_table('ideal').sha256 != table.sha256


@pytest.mark.parametrize('override, message', [
    ({3: {'distance_sd': -0.1}}, r'gaits\[2\]\.distance_sd = -0\.1 is out of range: >= 0'),
    ({3: {'turn_sd': '.nan'}}, r'gaits\[2\]\.turn_sd must be a finite number'),
    ({3: {'turn_sd': 200}}, r'gaits\[2\]\.turn_sd = 200\.0 is out of range 0\.\.180'),
    ({5: {'cycles': 0}}, r'gaits\[4\]\.cycles must be an integer >= 1'),
    ({5: {'cycles': 2.5}}, r'gaits\[4\]\.cycles must be an integer >= 1'),
])
def test_bad_spread_or_cycles_are_refused_naming_the_field(tmp_path, override, message):
    with pytest.raises(ValueError, match=message):
        gait_tables.load_gait_table(write_table(tmp_path, rows_of(override=override)))


@pytest.mark.parametrize('calibration, message', [
    ('calibration: 3\n', r'calibration must be a mapping'),
    ('calibration:\n  steps: [1, 2]\n', r'calibration\.steps must be a string or a finite'),
    ('calibration:\n  drift: .inf\n', r'calibration\.drift must be a string or a finite'),
])
def test_bad_calibration_is_refused_naming_the_key(tmp_path, calibration, message):
    with pytest.raises(ValueError, match=message):
        gait_tables.load_gait_table(write_table(tmp_path, rows_of(), extra=calibration))


def test_motion_levels_are_the_table_without_noise(table):
    distance, cos_half, sin_half, lateral = table.motion_levels(0.0)
    assert distance.shape == (32, 1)
    assert np.array_equal(distance[:, 0], table.distance)
    assert np.array_equal(cos_half[:, 0], table.cos_half)
    assert np.array_equal(sin_half[:, 0], table.sin_half)
    assert not lateral.any()
    z = execution_noise.normal_levels()
    assert z.shape == (execution_noise.NOISE_LEVELS,)
    assert np.mean(z * z) == pytest.approx(1.0, abs=1e-12)
    assert np.array_equal(z, -z[::-1]) and 2.8 < z.max() < 3.0


def test_loaded_ideal_table_equals_the_derived_rows(table):
    rows = gait_model.derive_gait_rows()
    assert [r['gait'] for r in rows] == list(range(1, 32))
    assert table.rows() == [(r['distance'], r['turn']) for r in rows]
    assert (table.distance[0], table.turn[0]) == (0.0, 0.0)


def test_ideal_table_is_physically_plausible(table):
    straight = genes.TURN_STRAIGHT
    assert table.distance[straight] == 5.0 and table.turn[straight] == 0.0
    assert 30.0 <= table.turn[1] <= 45.0 and table.turn[31] == -table.turn[1]
    left = table.turn[1:straight]
    assert all(a > b > 0 for a, b in zip(left, left[1:]))    # sharpest (1) to gentlest (15)
    right = table.turn[straight + 1:]
    assert all(0 > a > b for a, b in zip(right, right[1:]))  # gentlest (17) to sharpest (31)
    assert all(2.0 < d <= 5.0 for d in table.distance[1:])   # a few units, not tens
    for gait in range(1, 32):                                # left/right mirror images
        assert table.distance[gait] == table.distance[32 - gait]


def test_cli_writes_the_table_and_refuses_bad_parameters(tmp_path, capsys):
    out = tmp_path / 'table.yaml'
    assert gait_model.main(['--stride', '4', '-o', str(out)]) == 0
    table = gait_tables.load_gait_table(out)
    assert table.distance[genes.TURN_STRAIGHT] == 4.0
    assert gait_model.main(['--drag', '5']) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and 'drag' in err[0]


def write_table(tmp_path, rows, extra=''):
    text = extra + 'gaits:\n' + ''.join(f'  - {row}\n' for row in rows)
    path = tmp_path / 'gaits.yaml'
    path.write_text(text)
    return path


def rows_of(n=31, override=None):
    rows = []
    for g in range(1, n + 1):
        fields = {'gait': g, 'distance': 4.0, 'turn': float(genes.TURN_STRAIGHT - g)}
        fields.update((override or {}).get(g, {}))
        rows.append('{' + ', '.join(f'{k}: {v}' for k, v in fields.items()) + '}')
    return rows


def test_a_table_with_30_rows_is_refused_naming_the_field_and_count(tmp_path):
    with pytest.raises(ValueError, match=r'gaits must list exactly 31 gaits .*got 30'):
        gait_tables.load_gait_table(write_table(tmp_path, rows_of(30)))
    with pytest.raises(ValueError, match=r'gaits must list exactly 31 gaits .*got 30'):
        gait_tables.GaitTable.from_rows([(1.0, 0.0)] * 30)


@pytest.mark.parametrize('override, message', [
    ({4: {'turn': 200}}, r'gaits\[3\]\.turn = 200\.0 is out of range -180\.\.180'),
    ({4: {'turn': '.nan'}}, r'gaits\[3\]\.turn must be a finite number'),
    ({9: {'distance': -1}}, r'gaits\[8\]\.distance = -1\.0 is out of range'),
    ({9: {'distance': 'fast'}}, r'gaits\[8\]\.distance must be a finite number'),
    ({2: {'colour': 3}}, r'gaits\[1\]\.colour is not a known key; allowed: gait, distance, '
                         r'turn, lateral, distance_sd, turn_sd, lateral_sd, cycles, '
                         r'first_distance, first_turn, first_lateral'),
    ({2: {'gait': 7}}, r'gaits\[1\]\.gait = 7.*expected 2'),
])
def test_bad_rows_are_refused_naming_the_field(tmp_path, override, message):
    with pytest.raises(ValueError, match=message):
        gait_tables.load_gait_table(write_table(tmp_path, rows_of(override=override)))


def test_unknown_top_level_keys_and_bad_yaml_are_refused(tmp_path):
    with pytest.raises(ValueError, match=r'units is not a known key'):
        gait_tables.load_gait_table(write_table(tmp_path, rows_of(), extra='units: cm\n'))
    path = tmp_path / 'broken.yaml'
    path.write_text('gaits: [\n')
    with pytest.raises(ValueError, match='not valid YAML'):
        gait_tables.load_gait_table(path)
    path.write_text('- 1\n- 2\n')
    with pytest.raises(ValueError, match='must be a mapping'):
        gait_tables.load_gait_table(path)


def test_from_rows_accepts_pairs_and_precomputes_half_turns():
    table = gait_tables.GaitTable.from_rows([(3.0, 60.0)] * 31, source='test')
    assert table.distance[5] == 3.0
    assert table.cos_half[5] == math.cos(math.radians(60.0) / 2)
    assert (table.cos_half[0], table.sin_half[0]) == (1.0, 0.0)


def test_a_file_that_is_not_utf8_is_refused_naming_it(tmp_path):
    from servobot_sim import team_io
    bad = tmp_path / 'garbled.yaml'
    bad.write_bytes(b'\x00\x01\xff\xfe')
    for load, words in ((gait_tables.load_gait_table, f'gait table {bad}: not valid YAML'),
                        (lambda p: arena_config.arena_options(str(p)),
                         f"arena = '{bad}': not valid YAML"),
                        (team_io.load_team_yaml, f'{bad}: not valid YAML')):
        with pytest.raises(ValueError) as info:
            load(bad)
        assert type(info.value) is ValueError and str(info.value).startswith(words)

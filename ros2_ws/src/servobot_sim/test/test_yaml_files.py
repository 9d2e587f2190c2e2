"""The strict YAML reader of the files users write: a key given twice is an error, not lost."""
import pytest
import yaml

from servobot_sim import gait_tables, team_io, yaml_files


@pytest.mark.parametrize('text, key, first, line', [
    ('ga:\n  x: 1\nga:\n  y: 2\n', 'ga', 1, 3),
    ('a:\n  b: 1\n  c: 2\n  b: 3\n', 'b', 2, 4),
    ('{a: 1, a: 2}\n', 'a', 1, 1),
    ('- {k: 1}\n- {k: 1, k: 2}\n', 'k', 2, 2),
    ('1: x\n1: y\n', 1, 1, 2),
])
def test_a_key_given_twice_is_an_error_naming_it_and_both_lines(text, key, first, line):
    with pytest.raises(yaml.YAMLError) as info:
        yaml_files.load(text)
    assert f'key {key!r} is given twice (first on line {first})' in str(info.value)
    assert info.value.problem_mark.line + 1 == line


def test_everything_else_reads_as_safe_load_does():
    text = ('a: 1\nb: {c: [1, 2.5, x]}\nd: &base {e: 1, f: 2}\ng:\n  <<: *base\n  e: 3\n'
            'h: ~\n"1": one\n1: int one\n')
    assert yaml_files.load(text) == yaml.safe_load(text)
    assert yaml_files.load(text)['g'] == {'e': 3, 'f': 2}   # a merge, then an override
    assert yaml_files.load(text.encode()) == yaml.safe_load(text)
    with pytest.raises(yaml.YAMLError):
        yaml_files.load('!!python/object:os.system {}\n')   # still safe


def test_the_team_and_gait_table_loaders_refuse_a_repeated_key(tmp_path):
    team = tmp_path / 'team.yaml'
    team.write_text('robot_a:\n  approach_cycle: [[16, 1]]\nrobot_a:\n  push_cycle: [[16, 1]]\n')
    with pytest.raises(ValueError, match=r"team\.yaml: not valid YAML \(line 3\): key "
                                         r"'robot_a' is given twice"):
        team_io.load_team_yaml(team)
    table = tmp_path / 'table.yaml'
    table.write_text('name: t\nname: u\n')
    with pytest.raises(ValueError, match=r"not valid YAML: .*key 'name' is given twice"):
        gait_tables.load_gait_table(table)

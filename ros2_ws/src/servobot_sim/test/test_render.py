"""Trial pictures (PNG, animated GIF) and the team YAML file they are drawn from. No ROS graph."""
import dataclasses
import math
import os
import pathlib
import subprocess
import sys

import numpy as np
from PIL import Image
import pytest

from servobot_msgs.msg import Gene
from servobot_sim import arena_config, gait_tables, model, render, team_io
from servobot_sim.genes import GENOME_SHAPE
from servobot_testing.cli import assert_one_line_error
from servobot_testing.genes import chromosome

ROOT = pathlib.Path(__file__).resolve().parents[4]
RENDER = ROOT / 'ros2_ws' / 'install' / 'servobot_sim' / 'lib' / 'servobot_sim' / 'render'


def render_command(*args):
    if RENDER.exists():
        return [str(RENDER), *args]
    return [sys.executable, '-m', 'servobot_sim.render', *args]


# Robot A walks under the box, turns left and pushes its lower face up; robot B mirrors it on
# the left face; in the push cycle each veers gently away from the other so they do not meet
# at the box's corner. Built by hand from the start poses (gait 16 = straight, 1 / 9 = sharp /
# medium left, 31 / 23 = sharp / medium right, 15 / 17 = gentlest left / right) for the classic
# arena on the ideal table, where the pictures below are drawn.
TEAM = team_io.TeamSpec(
    genes_a=chromosome([(16, 24), (1, 2), (9, 1), (16, 31)], [(17, 31)]),
    genes_b=chromosome([(16, 24), (31, 2), (23, 1), (16, 31)], [(15, 31)]),
    stage=2)
CLASSIC = arena_config.ArenaConfig(**arena_config.preset_options('classic'))
IDEAL = gait_tables.load_gait_table('ideal')


@pytest.fixture(scope='module')
def result():
    return model.run_trial(TEAM.genes_a, TEAM.genes_b, config=CLASSIC, table=IDEAL, record=True)


# ------------------------------------------------------------------------------------------
# Team files

def test_team_yaml_round_trip(tmp_path):
    rng = np.random.default_rng(3)
    team = team_io.TeamSpec(rng.integers(0, 32, GENOME_SHAPE), rng.integers(0, 32, GENOME_SHAPE),
                            2, fitness=1234.5, generation=4999, partner_scheme='pal')
    path = team_io.save_team_yaml(team, tmp_path / 'best_team.yaml')
    text = path.read_text()
    assert 'approach_cycle:' in text and 'push_cycle:' in text
    assert oct(path.stat().st_mode & 0o777) != oct(0o600)   # not mkstemp's private mode
    loaded = team_io.load_team_yaml(path)
    assert np.array_equal(loaded.genes_a, team.genes_a)
    assert np.array_equal(loaded.genes_b, team.genes_b)
    assert (loaded.stage, loaded.fitness, loaded.generation, loaded.partner_scheme) == \
        (2, 1234.5, 4999, 'pal')
    assert not list(tmp_path.glob('.best_team.yaml.*')), 'temporary file left behind'


def test_stage_1_team_file_has_one_robot(tmp_path):
    path = tmp_path / 'solo.yaml'
    team_io.save_team_yaml(team_io.TeamSpec(None, TEAM.genes_b, 1), path)
    loaded = team_io.load_team_yaml(path)
    assert loaded.genes_a is None and np.array_equal(loaded.genes_b, TEAM.genes_b)
    assert 'robot_a' not in path.read_text()


GENES9 = '[' + ', '.join(['[16, 1]'] * 9) + ']'
ROBOT = f'{{approach_cycle: {GENES9}, push_cycle: {GENES9}}}'


@pytest.mark.parametrize('text,words', [
    (f'stage: 2\nrobot_a: {ROBOT}\nrobot_b: {ROBOT}\ncolour: red\n', ["'colour'"]),
    (f'stage: 3\nrobot_a: {ROBOT}\nrobot_b: {ROBOT}\n', ['stage']),
    (f'stage: 2\nrobot_a: {ROBOT}\n', ['robot_b', 'stage 2']),
    (f'stage: 1\nrobot_a: {ROBOT}\nrobot_b: {ROBOT}\n', ['stage 1', 'exactly one']),
    (f'robot_a: {ROBOT.replace("[16, 1]", "[40, 1]", 1)}\nrobot_b: {ROBOT}\n',
     ['robot_a.approach_cycle[0].turn', '0..31']),
    (f'robot_a: {ROBOT}\nrobot_b: {ROBOT.replace("[16, 1]", "[16, 3.5]", 1)}\n',
     ['robot_b.approach_cycle[0].repetitions', 'integer']),
    (f'robot_a: {{approach_cycle: {GENES9[:-1]}, [1, 1]], push_cycle: {GENES9}}}\n'
     f'robot_b: {ROBOT}\n', ['robot_a.approach_cycle', '9 genes']),
    (f'robot_a: {{approach_cycle: {GENES9}}}\nrobot_b: {ROBOT}\n', ['robot_a.push_cycle']),
    (f'robot_a: {{approach_cycle: {GENES9}, push_cycle: {GENES9}, pull_cycle: []}}\n'
     f'robot_b: {ROBOT}\n', ["'pull_cycle'"]),
    (f'robot_a: {ROBOT}\nrobot_b: {ROBOT}\nfitness: lots\n', ['fitness']),
    ('- just\n- a list\n', ['mapping']),
    ('robot_a: [unclosed\n', ['not valid YAML']),
])
def test_bad_team_files_are_refused_naming_the_key(tmp_path, text, words):
    path = tmp_path / 'team.yaml'
    path.write_text(text)
    with pytest.raises(ValueError) as info:
        team_io.load_team_yaml(path)
    message = str(info.value)
    assert str(path) in message
    for word in words:
        assert word in message, message


def test_missing_team_file(tmp_path):
    with pytest.raises(ValueError, match='cannot read team file'):
        team_io.load_team_yaml(tmp_path / 'nope.yaml')


def test_team_messages_convert_both_ways():
    msg = team_io.team_to_msg(TEAM)
    assert msg.robot_a.robot == 0 and msg.robot_b.robot == 1 and msg.stage == 2
    assert len(msg.robot_a.approach_cycle) == 9 and len(msg.robot_b.push_cycle) == 9
    back = team_io.team_from_msg(msg)
    assert np.array_equal(back.genes_a, TEAM.genes_a)
    assert np.array_equal(back.genes_b, TEAM.genes_b)
    solo = team_io.team_to_msg(team_io.TeamSpec(TEAM.genes_a, None, 1))
    assert solo.robot_b.approach_cycle == [] and solo.robot_b.push_cycle == []
    assert team_io.team_from_msg(solo).genes_b is None
    msg.robot_a.approach_cycle[8] = Gene(turn=16, repetitions=40)
    with pytest.raises(ValueError, match=r'team\.robot_a\.approach_cycle\[8\]\.repetitions'):
        team_io.team_from_msg(msg)


# ------------------------------------------------------------------------------------------
# Pictures

def test_hand_built_team_scores(result):
    # if this fails the pictures below show a team that does nothing: fix TEAM, not the test
    assert result.fitness > 100.0
    assert result.trajectory.steps == result.steps


def colour_pixels(image, hex_colour, tolerance=40):
    rgb = np.asarray(image.convert('RGB')).astype(int)
    target = np.array([int(hex_colour[i:i + 2], 16) for i in (1, 3, 5)])
    return int((np.abs(rgb - target).sum(axis=2) < tolerance).sum())


def test_png_shows_the_arena_box_and_both_paths(tmp_path, result):
    path = tmp_path / 'trial.png'
    track = render.render_trial(result, path_png=path)
    with Image.open(path) as image:
        assert image.format == 'PNG'
        assert image.size[0] >= 600 and image.size[1] >= 400
        image.load()
        for colour in (render.ROBOT_COLOURS['a'], render.ROBOT_COLOURS['b'], render.BOX_COLOUR):
            assert colour_pixels(image, colour) > 200, f'{colour} (a path) is missing'
    assert set(track.robots) == {'a', 'b'}
    assert len(track.box) == result.steps + 1
    assert tuple(track.box[0]) == (125.0, 125.0)
    assert tuple(track.box[-1]) == (result.final.box_x, result.final.box_y)


def test_a_team_renders_like_its_recorded_trial(tmp_path, result):
    from_team = render.render_trial(TEAM, path_png=tmp_path / 'a.png', config=CLASSIC,
                                    table=IDEAL)
    from_result = render.track_of(result)
    assert np.array_equal(from_team.box, from_result.box)
    for name in 'ab':
        assert np.array_equal(from_team.robots[name], from_result.robots[name])
    assert from_team.fitness == result.fitness


def test_gif_has_one_frame_per_step(tmp_path):
    # a short trial: robot A walks straight out of the arena in 49 steps (ideal table)
    genes_a = chromosome([(16, 31)], [(16, 31)])
    short = model.run_trial(genes_a, None, stage=1, config=CLASSIC, table=IDEAL, record=True)
    assert short.steps < 60
    path = tmp_path / 'trial.gif'
    track = render.render_trial(short, path_gif=path, fps=25)
    assert set(track.robots) == {'a'}     # stage 1: the absent partner is not drawn
    with Image.open(path) as image:
        assert image.format == 'GIF' and image.is_animated
        assert image.n_frames == short.steps + 1
        assert image.info['duration'] == 40
        image.seek(0)
        first = np.asarray(image.convert('RGB'))
        image.seek(image.n_frames - 1)
        last = np.asarray(image.convert('RGB'))
    assert (first != last).any(), 'the robot does not move in the animation'


def test_gif_every_n_steps_keeps_the_last(tmp_path, result):
    path = tmp_path / 'every.gif'
    render.render_trial(result, path_gif=path, every=50)
    with Image.open(path) as image:
        assert image.n_frames == len(range(0, result.steps + 1, 50)) + \
            (result.steps % 50 != 0)


def test_bad_render_arguments():
    with pytest.raises(ValueError, match='path_png or path_gif'):
        render.render_trial(TEAM)
    with pytest.raises(ValueError, match='fps'):
        render.render_trial(TEAM, path_gif='x.gif', fps=0)
    with pytest.raises(ValueError, match='record=True'):
        render.render_trial(model.run_trial(TEAM.genes_a, TEAM.genes_b), path_png='x.png')


# ------------------------------------------------------------------------------------------
# The command line

def test_cli_writes_png_and_gif(tmp_path):
    team = tmp_path / 'best_team.yaml'
    team_io.save_team_yaml(TEAM, team)
    proc = subprocess.run(render_command(str(team), '--png', str(tmp_path / 'out.png'),
                                         '--gif', str(tmp_path / 'out.gif'), '--every', '20',
                                         '--fps', '5', '--arena', 'classic',
                                         '--gait-table', 'ideal'),
                          capture_output=True, text=True, timeout=300, cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert Image.open(tmp_path / 'out.png').format == 'PNG'
    with Image.open(tmp_path / 'out.gif') as image:
        assert image.n_frames > 5 and image.info['duration'] == 200
    fitness = model.run_trial(TEAM.genes_a, TEAM.genes_b, config=CLASSIC, table=IDEAL).fitness
    assert f'fitness {fitness:.3f}' in proc.stdout


def test_cli_default_png_beside_the_run(tmp_path):
    team = tmp_path / 'teams' / 'best_team.yaml'
    team.parent.mkdir()
    team_io.save_team_yaml(TEAM, team)
    proc = subprocess.run(render_command(str(team)), capture_output=True, text=True,
                          timeout=300, cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert (tmp_path / 'best_team.png').is_file()
    # without --arena and --gait-table: the model's default arena and table
    default = model.run_trial(TEAM.genes_a, TEAM.genes_b)
    assert f'fitness {default.fitness:.3f} steps {default.steps}' in proc.stdout


@pytest.mark.parametrize('content,args,word', [
    ('stage: 2\nrobot_a: {approach_cycle: [[40, 1]]}\n', [], 'robot_a'),
    (None, [], 'cannot read'),
    ('VALID', ['--gait-table', 'TABLE30'], 'gait table'),
    ('VALID', ['--fps', '0'], 'fps'),
    ('VALID', ['--gif', '/no/such/dir/x.gif'], 'x.gif'),
    ('VALID', ['--arena', 'heavyish'], "--arena = 'heavyish' is neither a preset"),
    ('VALID', ['--gait-table-b', '/no/table.yaml'], '--gait-table-b /no/table.yaml: cannot'),
])
def test_cli_bad_input_is_one_line_and_exit_2(tmp_path, content, args, word):
    team = tmp_path / 'team.yaml'
    if content == 'VALID':
        team_io.save_team_yaml(TEAM, team)
    elif content is not None:
        team.write_text(content)
    table = tmp_path / 'table30.yaml'
    rows = '\n'.join(f'  - {{gait: {g}, distance: 1.0, turn: 0.0}}' for g in range(1, 31))
    table.write_text(f'gaits:\n{rows}\n')
    args = [str(table) if a == 'TABLE30' else a for a in args]
    proc = subprocess.run(render_command(str(team), '--png', str(tmp_path / 'o.png'), *args),
                          capture_output=True, text=True, timeout=300, cwd=tmp_path)
    assert_one_line_error(proc, word)


def test_cli_help():
    env = {k: v for k, v in os.environ.items() if not k.startswith('ROS_')}
    proc = subprocess.run(render_command('--help'), capture_output=True, text=True, timeout=60,
                          env=env)
    assert proc.returncode == 0 and 'usage' in proc.stdout.lower()
    for option in ('--png', '--gif', '--fps', '--gait-table', '--gait-table-b', '--arena'):
        assert option in proc.stdout


def test_cli_draws_a_team_with_named_tables_and_an_arena(tmp_path):
    team = tmp_path / 'best_team.yaml'
    team_io.save_team_yaml(TEAM, team)
    arena_file = tmp_path / 'arena.yaml'
    arena_file.write_text('preset: classic\nbox_load: 0.5\n')
    proc = subprocess.run(render_command(str(team), '--png', str(tmp_path / 'o.png'),
                                         '--gait-table', 'ideal', '--gait-table-b', 'servobot',
                                         '--arena', str(arena_file)),
                          capture_output=True, text=True, timeout=300, cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    config = dataclasses.replace(CLASSIC, box_load=0.5)      # the file's preset and option
    tables = (gait_tables.load_gait_table('ideal'), gait_tables.load_gait_table('servobot'))
    fitness = model.run_trial(TEAM.genes_a, TEAM.genes_b, config=config, table=tables).fitness
    assert f'fitness {fitness:.3f}' in proc.stdout


def test_heading_of_the_nose_points_along_the_robot():
    xs, ys = render._nose((10.0, 5.0, math.pi / 2), 6.0)
    assert xs[0] == pytest.approx(xs[1]) and ys[1] > ys[0]


def write_run_folder(folder, team, config, tables):
    """An evolve run folder: the team file beside a config.yaml whose `resolved` section holds
    the model it ran on (as pal_evolver writes it)."""
    import yaml
    folder.mkdir(parents=True, exist_ok=True)
    resolved = {'arena': {name: getattr(config, name) for name in arena_config.OPTIONS},
                'gait_tables': {r: {'name': 'ideal', 'source': t.source, 'sha256': t.sha256,
                                    'table': t.to_dict()} for r, t in zip('ab', tables)}}
    (folder / 'config.yaml').write_text(yaml.safe_dump({'seed': 1, 'resolved': resolved}))
    team_io.save_team_yaml(team, folder / 'best_team.yaml')
    return folder / 'best_team.yaml'


def test_cli_renders_a_run_folders_team_on_the_model_it_evolved_on(tmp_path, capsys):
    fitness = model.run_trial(TEAM.genes_a, TEAM.genes_b, config=CLASSIC, table=IDEAL).fitness
    default = model.run_trial(TEAM.genes_a, TEAM.genes_b).fitness
    assert abs(fitness - default) > 1.0          # the defaults would score it otherwise
    team = write_run_folder(tmp_path / 'run', dataclasses.replace(TEAM, fitness=fitness),
                            CLASSIC, (IDEAL, IDEAL))
    assert render.main([str(team), '--png', str(tmp_path / 'o.png')]) == 0
    out, err = capsys.readouterr()
    assert f'fitness {fitness:.3f}' in out and 'warning' not in err, err
    assert f'model: arena classic ({team.parent / "config.yaml"}), gait tables A ideal' in out
    # an explicit flag wins, and a fitness other than the file's is said, with the model
    assert render.main([str(team), '--png', str(tmp_path / 'o.png'), '--arena', 'paper']) == 0
    out, err = capsys.readouterr()
    rescored = model.run_trial(TEAM.genes_a, TEAM.genes_b, config=arena_config.ArenaConfig(
        **arena_config.preset_options('paper')), table=IDEAL).fitness
    assert f'fitness {rescored:.3f}' in out
    assert (f'render: warning: re-simulated fitness {rescored:.3f} differs from the '
            f"file's {fitness:.3f}") in err and 'arena --arena paper' in err


def test_cli_warns_when_a_loose_team_file_scores_otherwise(tmp_path, capsys):
    team = tmp_path / 'best_team.yaml'
    team_io.save_team_yaml(dataclasses.replace(TEAM, fitness=15385.0), team)
    assert render.main([str(team), '--png', str(tmp_path / 'o.png')]) == 0
    err = capsys.readouterr().err
    assert "differs from the file's 15385.000" in err
    assert f'arena {arena_config.DEFAULT_ARENA} (default)' in err


def test_cli_refuses_a_run_folders_edited_model(tmp_path, capsys):
    team = write_run_folder(tmp_path / 'run', TEAM, CLASSIC, (IDEAL, IDEAL))
    text = (team.parent / 'config.yaml').read_text()
    (team.parent / 'config.yaml').write_text(text.replace('sha256: ', 'sha256: 0', 1))
    assert render.main([str(team), '--png', str(tmp_path / 'o.png')]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and 'config.yaml' in err[0] and 'sha256' in err[0], err

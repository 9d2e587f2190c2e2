"""Pictures of a trial, as the paper's Figure 3: the arena, the box, the box's and robots' paths.

`render_trial(team_or_result, path_png=..., path_gif=...)` from Python; `render TEAM.yaml
--png out.png --gif out.gif` from the command line (`ros2 run servobot_sim render`).
No rclpy here.
"""
import argparse
import dataclasses
import math
import pathlib
import sys
from typing import Optional

import numpy as np
import yaml

from servobot_sim import arena_config, gait_tables, model
from servobot_sim.team_io import TeamSpec, load_team_yaml

ROBOT_COLOURS = {'a': '#1f5fbf', 'b': '#c8371e'}
BOX_COLOUR = '#8c6d3f'
ROBOT_LABELS = {'a': 'robot A', 'b': 'robot B'}


@dataclasses.dataclass
class Track:
    """Everything a picture needs, one row per step from the start (row 0) to the end."""

    box: np.ndarray                 # (n, 2) box centre x, y
    robots: dict                    # 'a'/'b' -> (n, 3) x, y, heading (rad); absent robots left out
    arena_size: float
    box_size: float
    robot_diameter: float
    stage: int
    fitness: float
    steps: int

    def __post_init__(self):
        self.box = np.asarray(self.box, dtype=float).reshape(-1, 2)
        self.robots = {k: np.asarray(v, dtype=float).reshape(-1, 3)
                       for k, v in self.robots.items()}
        for name, path in self.robots.items():
            if len(path) != len(self.box):
                raise ValueError(f'robot {name} path has {len(path)} rows, box path '
                                 f'{len(self.box)}')


def track_of(team_or_result, config=None, table=None) -> Track:
    """A Track from a TeamSpec (simulated here), a recorded run_trial result, or a Track."""
    if isinstance(team_or_result, Track):
        return team_or_result
    if isinstance(team_or_result, TeamSpec):
        team = team_or_result
        result = model.run_trial(team.genes_a, team.genes_b, stage=team.stage,
                                 config=config, table=table, record=True)
    else:
        result = team_or_result
    return _track_from_result(result, config)


def _track_from_result(result, config):
    trajectory = getattr(result, 'trajectory', None)
    if trajectory is None:
        raise ValueError('the trial result has no trajectory: run it with record=True')
    config = arena_config.ArenaConfig() if config is None else config
    box = np.column_stack([trajectory.box_x, trajectory.box_y])
    robots = {name: np.column_stack([path.x, path.y, path.heading])
              for name, path in trajectory.robots.items() if path.present}
    return Track(box=box, robots=robots, arena_size=config.arena_size,
                 box_size=config.box_size, robot_diameter=config.robot_diameter,
                 stage=int(result.stage), fitness=float(result.fitness), steps=int(result.steps))


def _figure(track: Track, title: Optional[str]):
    # a bare Figure (no pyplot) renders off-screen and leaves the caller's backend alone
    from matplotlib.figure import Figure
    from matplotlib.patches import Rectangle

    fig = Figure(figsize=(8.4, 6.0), dpi=100)
    ax = fig.add_axes((0.08, 0.09, 0.62, 0.84))
    size = track.arena_size
    margin = 0.04 * size
    ax.set_xlim(-margin, size + margin)
    ax.set_ylim(-margin, size + margin)
    ax.set_aspect('equal')
    ax.set_xlabel('x (units, about 1 cm)')
    ax.set_ylabel('y (units)')
    ax.add_patch(Rectangle((0, 0), size, size, fill=False, lw=2.0, ec='black', zorder=1))
    if track.stage == 2:
        # the team's target corner, opposite the robots' start corner
        ax.plot([size], [size], ls='none', marker='*', ms=14, color='#d4a017', mec='black',
                zorder=2, clip_on=False, label='target corner')
    half = track.box_size / 2
    x0, y0 = track.box[0]
    ax.add_patch(Rectangle((x0 - half, y0 - half), track.box_size, track.box_size, fill=False,
                           ls='--', lw=1.2, ec=BOX_COLOUR, zorder=2, label='box, start'))
    ax.set_title(title or _default_title(track), fontsize=11)
    return fig, ax


def _default_title(track):
    kind = 'team' if track.stage == 2 else 'stage 1, robot alone'
    return (f'{kind}: fitness {track.fitness:.1f} after {track.steps} steps '
            f'(box at {track.box[-1][0]:.1f}, {track.box[-1][1]:.1f})')


def _robot_artists(ax, name, pose, diameter):
    from matplotlib.patches import Circle  # lazy: matplotlib is heavy, only a picture needs it
    colour = ROBOT_COLOURS[name]
    body = Circle(pose[:2], diameter / 2, fc=colour, ec='black', lw=0.6, zorder=6)
    ax.add_patch(body)
    (nose,) = ax.plot(*_nose(pose, diameter), color='black', lw=1.4, zorder=7)
    return body, nose


def _nose(pose, diameter):
    x, y, heading = pose
    reach = 1.6 * diameter
    return [x, x + reach * math.cos(heading)], [y, y + reach * math.sin(heading)]


def _legend(ax):
    ax.legend(loc='upper left', bbox_to_anchor=(1.03, 1.0), fontsize=9, frameon=False)


def draw_png(track: Track, path, title: Optional[str] = None) -> pathlib.Path:
    """The whole trial on one picture: start and final box, every path, start markers."""
    from matplotlib.patches import Rectangle  # lazy: matplotlib is heavy

    fig, ax = _figure(track, title)
    half = track.box_size / 2
    ax.plot(track.box[:, 0], track.box[:, 1], color=BOX_COLOUR, lw=1.8, zorder=3,
            label='box path')
    xf, yf = track.box[-1]
    ax.add_patch(Rectangle((xf - half, yf - half), track.box_size, track.box_size,
                           fc=BOX_COLOUR, alpha=0.55, ec='black', lw=1.0, zorder=4,
                           label='box, final'))
    for name, poses in track.robots.items():
        colour = ROBOT_COLOURS[name]
        ax.plot(poses[:, 0], poses[:, 1], color=colour, lw=1.0, zorder=5,
                label=f'{ROBOT_LABELS[name]} path')
        ax.plot(*poses[0, :2], marker='o', ms=9, mfc='white', mec=colour, mew=2, zorder=6,
                label=f'{ROBOT_LABELS[name]} start')
        _robot_artists(ax, name, poses[-1], track.robot_diameter)
    _legend(ax)
    path = pathlib.Path(path)
    fig.savefig(path, format='png')
    return path


def draw_gif(track: Track, path, fps: float = 20.0, title: Optional[str] = None,
             every: int = 1) -> pathlib.Path:
    """An animation of the trial, one frame per `every` steps, ending on the final step."""
    # lazy: matplotlib is heavy, only a picture needs it
    from matplotlib.animation import FuncAnimation, PillowWriter
    from matplotlib.patches import Rectangle

    if not (math.isfinite(fps) and 0.1 <= fps <= 100):
        raise ValueError(f'fps = {fps} is out of range 0.1..100')
    if every < 1:
        raise ValueError(f'every = {every} must be 1 or more')
    fig, ax = _figure(track, title)
    half = track.box_size / 2
    (box_path,) = ax.plot([], [], color=BOX_COLOUR, lw=1.8, zorder=3, label='box path')
    box = Rectangle((0, 0), track.box_size, track.box_size, fc=BOX_COLOUR, alpha=0.55,
                    ec='black', lw=1.0, zorder=4, label='box')
    ax.add_patch(box)
    robots = {}
    for name, poses in track.robots.items():
        (line,) = ax.plot([], [], color=ROBOT_COLOURS[name], lw=1.0, zorder=5,
                          label=f'{ROBOT_LABELS[name]} path')
        ax.plot(*poses[0, :2], marker='o', ms=9, mfc='white', mec=ROBOT_COLOURS[name], mew=2,
                zorder=6)
        robots[name] = (line,) + _robot_artists(ax, name, poses[0], track.robot_diameter)
    step_text = ax.text(1.03, 0.0, '', transform=ax.transAxes, ha='left', va='bottom',
                        fontsize=10)
    _legend(ax)
    frames = list(range(0, len(track.box), every))
    if frames[-1] != len(track.box) - 1:
        frames.append(len(track.box) - 1)

    def update(i):
        box_path.set_data(track.box[:i + 1, 0], track.box[:i + 1, 1])
        box.set_xy((track.box[i, 0] - half, track.box[i, 1] - half))
        for name, (line, body, nose) in robots.items():
            poses = track.robots[name]
            line.set_data(poses[:i + 1, 0], poses[:i + 1, 1])
            body.center = tuple(poses[i, :2])
            nose.set_data(*_nose(poses[i], track.robot_diameter))
        step_text.set_text(f'step {i}/{len(track.box) - 1}')
        return []

    animation = FuncAnimation(fig, update, frames=frames, blit=False)
    path = pathlib.Path(path)
    animation.save(str(path), writer=PillowWriter(fps=fps), dpi=72)
    return path


def render_trial(team_or_result, path_png=None, path_gif=None, fps: float = 20.0,
                 config=None, table=None, title: Optional[str] = None, every: int = 1):
    """Draw a trial as a PNG and/or an animated GIF; returns its Track.

    `team_or_result`: a team_io.TeamSpec (run here with `config` and `table`), the result of
    model.run_trial(..., record=True), or a Track.
    """
    if path_png is None and path_gif is None:
        raise ValueError('render_trial needs path_png or path_gif')
    track = track_of(team_or_result, config=config, table=table)
    if path_png is not None:
        draw_png(track, path_png, title=title)
    if path_gif is not None:
        draw_gif(track, path_gif, fps=fps, title=title, every=every)
    return track


def build_parser():
    parser = argparse.ArgumentParser(
        prog='render',
        description="Draw a team's trial like the paper's Figure 3: the arena, the box's "
                    "start, path and final place, and both robots' paths. Input: a team YAML "
                    'file (schema: doc/team-files.md).')
    parser.add_argument('team', help='team YAML file (as the evolver writes its best team)')
    parser.add_argument('--png', help='PNG to write (default: TEAM.png when no --gif)')
    parser.add_argument('--gif', help='animated GIF to write')
    parser.add_argument('--fps', type=float, default=20.0,
                        help='GIF frames per second, 0.1..100 (default 20)')
    parser.add_argument('--every', type=int, default=1,
                        help='GIF: one frame every N steps, 1 or more (default 1)')
    parser.add_argument('--gait-table', metavar='NAME|FILE',
                        help="robot A's (and B's) gait table: ideal, servobot, servobot_full or a "
                        "YAML file "
                        "(default: servobot_sim's default table)")
    parser.add_argument('--gait-table-b', metavar='NAME|FILE',
                        help="robot B's gait table (default: the same as robot A's)")
    parser.add_argument('--arena', metavar='PRESET|FILE',
                        help='arena model options: a preset (classic, paper) or an arena YAML '
                        "file (default: servobot_sim's default arena)")
    parser.add_argument('--title', help='picture title (default: fitness and final box)')
    return parser


def _check_options(args):
    # before any work: a bad option must not cost a whole render
    if not (math.isfinite(args.fps) and 0.1 <= args.fps <= 100):
        raise ValueError(f'--fps {args.fps} is out of range 0.1..100')
    if args.every < 1:
        raise ValueError(f'--every {args.every} must be 1 or more')
    for option, out in (('--png', args.png), ('--gif', args.gif)):
        if out and not pathlib.Path(out).resolve().parent.is_dir():
            raise ValueError(f'{option} {out}: directory {pathlib.Path(out).parent} '
                             f'does not exist')


def main(argv=None):
    args = build_parser().parse_args(sys.argv[1:] if argv is None else argv)
    try:

        _check_options(args)
        team = load_team_yaml(args.team)
        config, table, used = _model(args)
        png = args.png
        if png is None and args.gif is None:
            png = pathlib.Path(args.team).with_suffix('.png').name
        track = render_trial(team, path_png=png, path_gif=args.gif, fps=args.fps,
                             config=config, table=table, title=args.title, every=args.every)
    except (ValueError, OSError) as error:
        print(f'render: {error}', file=sys.stderr)
        return 2
    for out in (png, args.gif):
        if out:
            print(f'wrote {out}')
    print(f'model: {used}')
    print(f'fitness {track.fitness:.3f} steps {track.steps}')
    if team.fitness is not None and not math.isclose(track.fitness, team.fitness,
                                                     rel_tol=1e-6, abs_tol=5e-4):
        print(f"render: warning: re-simulated fitness {track.fitness:.3f} differs from the "
              f"file's {team.fitness:.3f}; model: {used}", file=sys.stderr)
    return 0


def _model(args):
    """(ArenaConfig, (table_a, table_b), description) to re-simulate the team on: the flags,
    else the model recorded in the evolve run folder that holds the team file, else the
    defaults."""
    run = _run_model(args.team)
    if args.arena is not None:
        config = arena_config.ArenaConfig(**arena_config.arena_options(args.arena, '--arena'))
        arena_label = f'--arena {args.arena}'
    elif run is not None:
        config = run[0]
        preset = next((n for n, o in arena_config.ARENA_PRESETS.items() if o == run[3]['arena']),
                      'custom options')
        arena_label = f'{preset} ({run[2]})'
    else:
        config = arena_config.ArenaConfig(**arena_config.arena_options('', '--arena'))
        arena_label = f'{arena_config.DEFAULT_ARENA} (default)'
    tables, labels = [], []
    b_flag = '--gait-table-b' if args.gait_table_b else '--gait-table'
    for i, (flag, spec) in enumerate((('--gait-table', args.gait_table),
                                      (b_flag, args.gait_table_b or args.gait_table))):
        if spec:
            tables.append(_table(spec, flag))
            labels.append(f'{flag} {spec}')
        elif run is not None:
            tables.append(run[1][i])
            name = str(run[3]['gait_tables'][arena_config.ROBOTS[i]].get('name', ''))
            labels.append(f'{pathlib.Path(name).name} ({run[2]})')
        else:
            tables.append(_table(None, flag))
            labels.append(f'{gait_tables.DEFAULT_GAIT_TABLE} (default)')
    return (config, gait_tables.robot_tables(tuple(tables)),
            f'arena {arena_label}, gait tables A {labels[0]}, B {labels[1]}')


def _run_model(team_path):
    """(ArenaConfig, tables, config.yaml path, record) of the model an evolve run folder
    records beside the team file (config.yaml's `resolved` section), or None."""
    path = pathlib.Path(team_path).parent / 'config.yaml'
    if not path.is_file():
        return None
    try:
        data = yaml.safe_load(path.read_text())
    except OSError as error:
        raise ValueError(f'{path}: cannot read: {error.strerror or error}') from None
    except yaml.YAMLError:
        raise ValueError(f"{path}: not valid YAML (the run folder's config)") from None
    if not isinstance(data, dict) or 'resolved' not in data:
        return None
    config, tables = model.model_from_record(data['resolved'], f'{path}: resolved')
    return config, tables, path, data['resolved']


def _table(spec, option):
    try:
        return gait_tables.load_gait_table(gait_tables.gait_table_path(spec, option))
    except OSError as error:
        raise ValueError(f'{option} {spec}: cannot read: {error.strerror or error}') from None


if __name__ == '__main__':
    sys.exit(main())

"""Contact gaps: how many gait cycles a robot goes without its bumper closing, after its first
contact, on lab robots and in the model. The measure behind the regain trigger's N
(doc/evolution.md, "The regain cycle").

    tools/with_env.sh python tools/contact_gaps.py RUN_FOLDER... [--trials 5] [--stream 7]

Each RUN_FOLDER is an evolve output (best_team.yaml, config.yaml); folder i (from 0) runs on
lab robots of deviation seeds 3 + 2i and 4 + 2i, as `make anytime` pairs them. A gap that ends
with a contact is "closed"; one that lasts to the trial's end (the robot left the arena, or the
trial ended) is "open". In the model (the run's own tables, deterministic) the contact is the
bumper's rule of the regain layouts.
"""
import argparse
import collections
import pathlib
import statistics

import yaml

from servobot_lab import lab_robots
from servobot_sim import arena_config, kernel_helpers, model, team_io


def gaps(contact):
    """[(length, closed)] of the runs without contact after the first contact."""
    out, run, seen = [], 0, False
    for c in contact:
        if c:
            if seen and run:
                out.append((run, True))
            seen, run = True, 0
        elif seen:
            run += 1
    if seen and run:
        out.append((run, False))
    return out


def model_contact(folder, team):
    cfg, tables = model.model_from_record(
        yaml.safe_load((folder / 'config.yaml').read_text())['resolved'])
    trial = model.run_trial(team.genes_a, team.genes_b, config=cfg, table=tables, record=True)
    t, reach = trial.trajectory, cfg.half_box + arena_config.BUMPER_REACH
    return {name: [bool(p.box_contact[i]) or kernel_helpers.bumper_closed(
        p.x[i], p.y[i], t.box_x[i], t.box_y[i], reach) for i in range(1, len(p.x))]
        for name, p in t.robots.items()}


def report(label, found):
    closed = collections.Counter(n for n, c in found if c)
    open_ = [n for n, c in found if not c]
    print(f'{label}: closed gaps {sorted(closed.items())}; open gaps {len(open_)}'
          + (f', median {statistics.median(open_)}, {sorted(open_)}' if open_ else ''))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    parser.add_argument('folders', nargs='+', type=pathlib.Path)
    parser.add_argument('--trials', type=int, default=5)
    parser.add_argument('--stream', type=int, default=7)
    args = parser.parse_args()
    lab, sim, cycles = [], [], 0
    for i, folder in enumerate(args.folders):
        team = team_io.load_team_yaml(folder / 'best_team.yaml')
        robots = lab_robots.LabRobots((3 + 2 * i, 4 + 2 * i), stream=args.stream)
        for k in range(args.trials):
            trial = robots.run_team(team.genes_a, team.genes_b, 200, (i, k))
            for name in 'ab':
                lab += gaps(trial.contact[name])
                cycles += sum(map(bool, trial.contact[name]))
        sim += [g for contact in model_contact(folder, team).values() for g in gaps(contact)]
    print(f'{len(args.folders)} teams, {args.trials} lab trials each; {cycles} robot gait '
          'cycles with the bumper closed on the lab')
    report('lab', lab)
    report('model', sim)


if __name__ == '__main__':
    main()

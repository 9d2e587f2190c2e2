"""The RunTeam action's shared rules (servobot_sim.team_trial): goal checks, prediction, the
reality gap's sign, the simulated trial, and the result in metres."""
import dataclasses
import math
import pathlib

import numpy as np
import pytest

from servobot_msgs.action import RunTeam
from servobot_msgs.msg import Chromosome, Gene, Team
from servobot_sim import arena_config, genes, model, poses, team_io, team_trial
from servobot_testing.genes import WALK, chromosome_msg, team_msg


def goal(a=WALK, b=WALK, robot_a=Chromosome.ROBOT_A, robot_b=Chromosome.ROBOT_B,
         max_steps=0, stage=Team.STAGE_TEAM):
    """A RunTeam goal from the start poses: both walk straight, and push straight."""
    team = team_msg(chromosome_msg(a, WALK, robot=robot_a),
                    chromosome_msg(b, WALK, robot=robot_b), stage=stage)
    return RunTeam.Goal(team=team, max_steps=max_steps, from_start_poses=True)


# an evolved team that pushes the box into the corner on the ideal table and classic arena
TEAM = team_io.load_team_yaml(pathlib.Path(__file__).parent / 'data' / 'team_ideal_seed3.yaml')
CLASSIC = arena_config.ArenaConfig(**arena_config.preset_options('classic'))


def pushers():
    return RunTeam.Goal(team=team_io.team_to_msg(TEAM), max_steps=0, from_start_poses=True)


def test_end_reasons_are_the_actions_constants():
    for name in ('MAX_STEPS', 'LEFT_ARENA', 'CANCELLED', 'STOPPED', 'LINK_LOST',
                 'TRACKER_SILENT', 'REJECTED'):
        assert getattr(team_trial, f'END_{name}') == getattr(RunTeam.Result, f'END_{name}')


def test_goal_checks_name_the_field_and_the_range():
    team, steps = team_trial.check_goal(goal())
    assert steps == 200 and team.stage == 2
    assert team_trial.check_goal(goal(max_steps=7))[1] == 7
    with pytest.raises(ValueError, match=r'team.robot_a.robot = 1 must be 0 '
                                         r'\(Chromosome.ROBOT_A\)'):
        team_trial.check_goal(goal(robot_a=Chromosome.ROBOT_B))
    with pytest.raises(ValueError, match='team.robot_b.robot = 0 must be 1'):
        team_trial.check_goal(goal(robot_b=Chromosome.ROBOT_A))
    with pytest.raises(ValueError, match=r'max_steps = 100001 is out of range 0..100000 '
                                         r"\(gait cycles; 0 = 200, the paper's trial\)"):
        team_trial.check_goal(goal(max_steps=100001))
    bad = goal()
    bad.team.robot_a.push_cycle[3] = Gene(turn=40, repetitions=1)
    with pytest.raises(ValueError, match=r'team.robot_a.push_cycle\[3\].turn = 40 is out of '
                                         r'range 0..31'):
        team_trial.check_goal(bad)
    solo = goal()
    solo.team.stage = Team.STAGE_APPROACH
    solo.team.robot_b = Chromosome(robot=Chromosome.ROBOT_B)
    assert team_trial.check_goal(solo)[0].genes_b is None
    with pytest.raises(ValueError, match='team.stage = 1: this server runs stage 2 only'):
        team_trial.check_goal(solo, stages=(2,))


def test_the_reality_gap_is_measured_minus_predicted_over_predicted():
    assert team_trial.reality_gap(8000.0, 10000.0) == pytest.approx(-0.2)
    assert team_trial.reality_gap(12000.0, 10000.0) == pytest.approx(0.2)
    for measured, predicted in ((5.0, 0.0), (math.nan, 5.0), (5.0, math.nan)):
        assert math.isnan(team_trial.reality_gap(measured, predicted))
    record = team_trial.TeamTrial('max_steps', fitness=90.0, predicted_fitness=100.0)
    assert record.reality_gap == pytest.approx(-0.1) and record.success


def test_the_prediction_is_the_reference_models_trial():
    team, _ = team_trial.check_goal(pushers())
    for steps in (30, 200):
        config = dataclasses.replace(CLASSIC, max_steps=steps)
        expected = model.run_trial(team.genes_a, team.genes_b, config=config,
                                   table='ideal').fitness
        assert team_trial.predicted_fitness(team, steps, CLASSIC, 'ideal') == expected
    assert team_trial.predicted_fitness(team, 200, CLASSIC, 'ideal') == 15625.0
    default = team_trial.predicted_fitness(team, 200)   # the default arena and table
    assert default == model.run_trial(team.genes_a, team.genes_b).fitness


def test_the_simulated_trial_equals_run_trial_row_for_row():
    team, _ = team_trial.check_goal(pushers())
    seen = []
    record = team_trial.run_model_trial(team, 200, CLASSIC, 'ideal', t0=100.0,
                                        on_cycle=lambda k, p, c, t: seen.append((k, c, t)))
    reference = model.run_trial(team.genes_a, team.genes_b, config=CLASSIC, table='ideal',
                                record=True)
    assert record.fitness == 15625.0
    assert record.fitness == reference.fitness == record.predicted_fitness
    assert record.reality_gap == 0.0 and record.success
    assert record.steps == reference.steps == len(record.rows) - 1 == len(seen)
    path = reference.trajectory
    for k, row in enumerate(record.rows):
        assert row['a'] == (path.robots['a'].x[k], path.robots['a'].y[k],
                            path.robots['a'].heading[k])
        assert row['box'] == (path.box_x[k], path.box_y[k])
    assert [k for k, _, _ in seen] == list(range(1, record.steps + 1))
    assert seen[0][2] == pytest.approx(100.0 + team_trial.CYCLE_S)
    contacts = [c['a'] for _, c, _ in seen]
    assert contacts == list(path.robots['a'].box_contact[1:])
    assert record.end_reason == ('max_steps' if record.steps == 200 else 'left_arena')


def test_a_trial_from_given_poses_and_a_cancelled_one():
    team, _ = team_trial.check_goal(goal())    # both walk straight: at the box's faces
    start = {'a': (128.0, 100.0, math.pi / 2), 'b': (100.0, 128.0, 0.0), 'box': (125.0, 125.0)}
    record = team_trial.run_model_trial(team, 10, CLASSIC, 'ideal', start=start)
    assert record.rows[0] == {'a': start['a'], 'b': start['b'], 'box': start['box']}
    # predicted from the poses it started at (issue 19), not from the paper's start poses
    assert record.predicted_fitness == record.fitness > 0.0
    assert record.predicted_fitness == team_trial.predicted_fitness(team, 10, CLASSIC, 'ideal',
                                                                    start)
    assert record.predicted_fitness != team_trial.predicted_fitness(team, 10, CLASSIC, 'ideal')
    predicted, why = team_trial.prediction_from(team, 10, dict(start, a=(125.0, 125.0, 0.0)))
    assert math.isnan(predicted) and 'lies inside the box' in why
    with pytest.raises(ValueError, match='lies inside the box'):
        team_trial.run_model_trial(team, 10, start=dict(start, a=(125.0, 125.0, 0.0)))
    polls = []
    stopped = team_trial.run_model_trial(team, 50, should_stop=lambda: polls.append(1) or
                                         len(polls) > 3)
    assert stopped.end_reason == 'cancelled' and stopped.steps == 3 and not stopped.success


def test_the_result_is_in_metres_and_radians():
    team, _ = team_trial.check_goal(pushers())
    record = team_trial.run_model_trial(team, 5, t0=10.25)
    result = team_trial.result_msg(RunTeam.Result, record)
    assert len(result.robot_a_path) == len(result.box_path) == 6
    first = result.robot_b_path[0]
    assert first.header.frame_id == 'arena'
    assert (first.pose.position.x, first.pose.position.y) == (0.05, 0.1)
    assert math.isclose(poses.yaw_of(first.pose.orientation), math.pi / 2)
    assert (first.header.stamp.sec, first.header.stamp.nanosec) == (10, 250_000_000)
    assert result.worst_offset_pulses == -1 and result.success
    feedback = team_trial.feedback_msg(RunTeam.Feedback, 3, record.rows[3], 11.0,
                                       {'a': True})
    assert feedback.step == 3 and feedback.contact_a and not feedback.contact_b
    assert feedback.box.pose.position.x == pytest.approx(record.rows[3]['box'][0] / 100)
    refused = team_trial.result_msg(RunTeam.Result, team_trial.refused('no'))
    assert not refused.success and refused.end_reason == 'rejected'
    assert math.isnan(refused.fitness) and math.isnan(refused.reality_gap)


def test_box_fitness_is_the_models_rule():
    assert team_trial.box_fitness(135.0, 145.0, 2, 0) == 200.0
    assert team_trial.box_fitness(300.0, 145.0, 2, 0) == 125.0 * 20.0   # held to the arena
    assert team_trial.box_fitness(120.0, 145.0, 2, 0) == 0.0
    assert team_trial.box_fitness(120.0, 145.0, 1, 0) == 145.0


def test_team_io_round_trip_goal():
    spec = team_io.TeamSpec(genes.genes_from_cycles([(16, 3)] * 9, [(0, 1)] * 9),
                            genes.genes_from_cycles([(16, 3)] * 9, [(0, 1)] * 9))
    msg = RunTeam.Goal(team=team_io.team_to_msg(spec), max_steps=3)
    team, steps = team_trial.check_goal(msg)
    assert np.array_equal(team.genes_a, spec.genes_a) and steps == 3


def test_a_start_outside_the_arena_or_at_its_edge_is_refused_naming_the_entity():
    config = arena_config.ArenaConfig()
    team_trial.check_start({'a': config.start_a, 'b': config.start_b,
                            'box': config.box_start})   # the paper's start poses: fine
    for where, words in (
            ({'a': (-4.0, 100.0, 0.0)}, 'robot_a stands at (-0.040, 1.000) m, outside the arena'),
            ({'b': (100.0, 249.0, 0.0)}, 'robot_b stands at (1.000, 2.490) m, too close to its '
                                         'edge to take a step'),
            ({'box': (245.0, 125.0)}, 'the box stands at (2.450, 1.250) m, too close'),
            ({'box': (125.0, 260.0)}, 'the box stands at (1.250, 2.600) m, outside')):
        with pytest.raises(ValueError) as info:
            team_trial.check_start(where, config)
        assert words in str(info.value)
        assert 'on both axes' in str(info.value)

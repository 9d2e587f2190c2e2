"""The evolve node: GenerationStats every generation, a transient-local best Team that a late
subscriber still receives, parameters with descriptors, Ctrl-C from another process."""
import os
import pathlib
import signal
import subprocess

import pytest
from rclpy.parameter import Parameter
import yaml

from pal_evolver import cli, config
from pal_evolver.run_files import read_csv, team_genes
from servobot_msgs.msg import GenerationStats, Team
from servobot_testing.graph import TestGraph, latched
from servobot_testing.processes import stop_process

ROOT = pathlib.Path(__file__).resolve().parents[4]
EVOLVE = ROOT / 'ros2_ws' / 'install' / 'pal_evolver' / 'lib' / 'pal_evolver' / 'evolve'


@pytest.fixture
def graph():
    """The test's node, 'listener', on a context of its own."""
    graph = TestGraph('listener')
    yield graph
    graph.close()


def write_config(path, **values):
    path.write_text(yaml.safe_dump(config.nest(values)))
    return str(path)


def test_node_publishes_stats_and_a_latched_best_team(tmp_path, graph):
    from pal_evolver.evolve_node import EvolveNode
    cfg = write_config(tmp_path / 'cfg.yaml', **{
        'population_size': 8, 'stage1.generations': 3, 'stage2.generations': 20,
        'pal.period': 5})
    args = cli.evolve_parser().parse_args(['--config', cfg, '--output',
                                           str(tmp_path / 'out'), '--quiet', '--seed', '5'])
    node = EvolveNode(args, context=graph.context)
    graph.executor.add_node(node)
    stats = []
    graph.node.create_subscription(GenerationStats, 'generation_stats', stats.append, 100)
    try:
        assert node.get_parameter('seed').value == 5             # the flag reached the param
        assert node.get_parameter('population_size').value == 8
        descriptor = node.describe_parameter('pal.period')
        assert descriptor.integer_range[0].from_value == 1 and descriptor.description
        assert descriptor.read_only   # every set after start is refused: the descriptor says so
        # wait until the subscription is matched, so no generation is missed
        graph.spin_until(lambda: node.stats_pub.get_subscription_count() > 0, 30.0,
                         'generation_stats matched to the listener')
        node.start()
        result = node.set_parameters([Parameter('population_size', value=16)])[0]
        assert not result.successful and 'read-only' in result.reason
        graph.spin_until(lambda: not node.worker.is_alive() and len(stats) >= 25, 30.0,
                         'the run to end and its 25 GenerationStats')
        assert node.error is None and node.evolution.finished
        assert [(s.stage, s.generation) for s in stats] == \
            [(1, g) for g in range(4)] + [(2, g) for g in range(21)]
        rows = read_csv(tmp_path / 'out' / 'generations.csv')
        for s, r in zip(stats, rows):
            assert s.trials == r['trials'] and s.elite_team_fitness == r['elite_team_fitness']
            assert s.punctuated == bool(r['punctuated']) and s.alpha_a == r['alpha_a']
            assert s.partner_scheme == ('pal' if s.stage == 2 else '')
        # A subscriber that joins after the run still gets the best team.
        late = []
        graph.node.create_subscription(Team, 'best_team', late.append, latched())
        graph.spin_until(lambda: late, 30.0, 'the latched best_team')
        team = late[-1]
        best = node.evolution.best_team
        assert team.fitness == best['fitness'] == stats[-1].best_so_far_team_fitness
        genes_a, genes_b = team_genes(best)
        assert [(g.turn, g.repetitions) for g in team.robot_a.push_cycle] == \
            [tuple(int(v) for v in gene) for gene in genes_a[1]]
        assert [(g.turn, g.repetitions) for g in team.robot_b.approach_cycle] == \
            [tuple(int(v) for v in gene) for gene in genes_b[0]]
        assert team.robot_a.robot == 0 and team.robot_b.robot == 1
        assert team.stage == 2 and team.partner_scheme == 'pal'
    finally:
        node.stop()
        graph.executor.remove_node(node)
        node.destroy_node()


def test_ctrl_c_stops_the_ros_node_and_it_resumes(tmp_path, graph):
    cfg = write_config(tmp_path / 'cfg.yaml', **{
        'population_size': 16, 'stage1.generations': 5, 'stage2.generations': 200000,
        'output.checkpoint_every': 50})
    out = tmp_path / 'out'
    proc = subprocess.Popen([str(EVOLVE), '--config', cfg, '--output', str(out), '--quiet'],
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                            env=os.environ.copy())
    stats, teams = [], []
    graph.node.create_subscription(GenerationStats, 'generation_stats', stats.append, 10)
    try:
        graph.spin_until(lambda: len(stats) > 20 and stats[-1].stage == 2, 60.0,
                         'GenerationStats of stage 2 from the evolve process')
        graph.node.create_subscription(Team, 'best_team', teams.append, latched())
        graph.spin_until(lambda: teams, 30.0, 'the latched best_team of the evolve process')
        proc.send_signal(signal.SIGINT)
        _, err = proc.communicate(timeout=30)
    finally:
        stop_process(proc)   # ended already, unless the test failed before it did
    assert proc.returncode == 130, err
    assert 'Traceback' not in err and '--resume' in err
    rows = read_csv(out / 'generations.csv')
    assert rows[-1]['stage'] == 2 and (out / 'checkpoint.npz').exists()
    assert teams[-1].fitness <= rows[-1]['best_so_far_team_fitness']

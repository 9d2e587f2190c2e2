"""The sim node's live trial (servobot_sim.sim_live) with a fake clock and a fake logger: which
steps run when, which gaits the robots walk, and which commands are ignored. Plain pytest, no
ROS and no waiting; the node's process tests (test_sim_node.py) see the same from outside."""
import dataclasses

import numpy as np
import pytest

from servobot_sim import arena_config, genes, model, sim_live, team_io
from servobot_sim.sim_clock import CYCLE_SECONDS, MAX_STEPS_PER_TICK
from servobot_sim.sim_settings import DEFAULTS, build_settings
from servobot_testing.fake_log import FakeLog

STRAIGHT = genes.TURN_STRAIGHT
STAND = genes.TURN_STAND_STILL


class Live:
    """A LiveArena on a clock that moves only when told, recording what it publishes."""

    def __init__(self, settings, team=None):
        self.settings = settings
        self.t = 1000.0
        self.log = FakeLog()
        self.states, self.scenes = [], []
        self.arena = sim_live.LiveArena(self.log, self.states.append, self.scenes.append,
                                        lambda: self.t)
        self.arena.start(settings, team)

    def tick_after(self, cycles):
        """Let `cycles` gait cycles' time pass at the settings' rate, then tick once."""
        self.t += cycles * CYCLE_SECONDS / self.settings.rate
        before = len(self.states)
        self.arena.tick(self.settings)
        return len(self.states) - before

    @property
    def steps(self):
        return self.states[-1].step


def settings_of(**values):
    # the ideal table: robot A's straight gait keeps it in the arena for 48 gait cycles
    return build_settings({**DEFAULTS, 'gait_table': 'ideal', **values})


@pytest.fixture
def live():
    return Live(settings_of())


def expected_after(settings, gaits):
    arena = model.ArenaModel(settings.config, settings.tables, stage=settings.stage,
                             present=arena_config.ROBOTS)
    snapshot = arena.snapshot()
    for step in gaits:
        snapshot = arena.step(step)
    return snapshot


def standing_team():
    stand = genes.genes_from_cycles([(STAND, 1)] * genes.GENES_PER_CYCLE,
                                    [(0, 0)] * genes.GENES_PER_CYCLE)
    return team_io.TeamSpec(stand, stand.copy(), arena_config.STAGE_TEAM)


def test_start_publishes_the_start_and_an_idle_arena_does_not_age(live):
    assert [s.step for s in live.states] == [0] and len(live.scenes) == 1
    assert live.arena.box_path == [arena_config.ArenaConfig().box_start]
    assert live.tick_after(100) == 0       # no command: nothing runs, the clock restarts
    live.arena.command('a', STRAIGHT, 3)
    assert live.tick_after(0) == 0         # due one gait cycle after the command, not before
    assert live.tick_after(1) == 1
    assert live.tick_after(10) == 2        # its last two, then it stands: no more steps
    assert live.tick_after(10) == 0
    assert [s.step for s in live.states] == [0, 1, 2, 3]
    assert len(live.scenes) == 3           # the start, then once per tick that stepped
    want = expected_after(live.settings, [{'a': STRAIGHT, 'b': STAND}] * 3)
    assert live.scenes[-1].robots['a'].x == want.robots['a'].x
    assert len(live.arena.box_path) == 4


def test_a_resent_command_keeps_its_place_and_zero_repetitions_stop(live):
    live.arena.command('a', STRAIGHT, 2)
    assert live.tick_after(1) == 1
    live.arena.command('a', STRAIGHT, 2)   # re-sent: the count restarts, the robot walks on
    assert live.tick_after(5) == 2
    assert live.tick_after(5) == 0
    live.arena.command('b', STRAIGHT, 5)
    assert live.tick_after(1) == 1
    live.arena.command('b', STRAIGHT, 0)   # cancels: the robot stands, the arena is idle
    assert live.tick_after(5) == 0
    assert live.steps == 4


def test_a_command_times_out_and_its_robot_stands():
    live = Live(dataclasses.replace(settings_of(rate=10.0), command_timeout=0.3))
    live.arena.command('a', STRAIGHT, 31)
    assert live.tick_after(2) == 2          # 0.145 s after it arrived
    x = live.states[-1].robots['a'].x
    assert live.tick_after(3) == 1          # 0.36 s: the step that finds it timed out stands
    assert live.states[-1].robots['a'].x == x
    assert live.log.lines == [('info', 'robot_a: gait command timed out after 0.3 s; standing')]
    assert live.tick_after(10) == 0


def test_no_timeout_when_it_is_0():
    live = Live(dataclasses.replace(settings_of(rate=10.0), command_timeout=0.0))
    live.arena.command('a', STRAIGHT, 31)
    assert live.tick_after(40) == 31
    assert live.log.lines == []


def test_bad_commands_are_ignored_with_a_throttled_warning(live):
    for _ in range(3):
        live.arena.command('b', 41, 1)
    assert live.log.lines == [('warning', 'robot_b/gait_command turn = 41 is out of range '
                                          '0..31; command ignored')]
    live.t += 6.0
    live.arena.command('b', 41, 1)
    assert live.log.count('(2 more like it since the last line)') == 1
    live.arena.command('a', STRAIGHT, 32)
    assert live.log.count('robot_a/gait_command repetitions = 32') == 1
    assert live.tick_after(5) == 0


def test_a_team_runs_like_the_model_and_ignores_commands():
    settings = settings_of(rate=1000.0)
    team = team_io.TeamSpec(*np.random.default_rng(3).integers(
        0, 32, (2,) + genes.GENOME_SHAPE).astype(np.uint8))
    live = Live(settings, team)
    want = model.run_trial(team.genes_a, team.genes_b, config=settings.config,
                           table=settings.tables)
    for _ in range(2):
        live.arena.command('a', STRAIGHT, 3)
    assert live.log.count('a team is running; call clear_team') == 1   # once per trial
    assert live.tick_after(10 * want.steps) == want.steps   # a team needs no commands
    assert live.states[-1].finished and live.states[-1].fitness == want.fitness
    assert live.tick_after(10) == 0
    assert live.log.count(f'team trial finished after {want.steps} steps') == 1
    live.arena.start(settings, team)       # a reset replays it, and warns again
    live.arena.command('a', STRAIGHT, 3)
    assert live.log.count('a team is running') == 2


def test_no_more_than_max_steps_per_tick():
    live = Live(settings_of(rate=1000.0, max_steps=2000), standing_team())
    assert live.tick_after(10 * MAX_STEPS_PER_TICK) == MAX_STEPS_PER_TICK
    assert live.tick_after(0) == 0          # the rest was dropped: the sim slowed down
    assert live.tick_after(3) == 3


def test_restart_clock_counts_a_new_rate_from_now(live):
    live.arena.command('a', STRAIGHT, 5)
    live.t += 0.9 * CYCLE_SECONDS           # nearly one gait cycle at rate 1
    live.arena.restart_clock()
    assert live.tick_after(0.5) == 0        # counted from the restart: not yet due
    assert live.tick_after(0.5) == 1


def test_commands_that_cannot_run_are_named_once():
    live = Live(settings_of(stage=1, solo_robot='b'))
    for _ in range(2):
        live.arena.command('a', STRAIGHT, 3)
    assert live.log.count('robot_a/gait_command ignored: robot a is absent in this stage-1 '
                          'trial (solo_robot)') == 1
    assert live.tick_after(5) == 0
    finished = Live(settings_of(max_steps=2))
    finished.arena.command('a', STRAIGHT, 5)
    assert finished.tick_after(5) == 2 and finished.states[-1].finished
    assert finished.log.count('gait-command trial finished after 2 steps') == 1
    finished.arena.command('b', STRAIGHT, 1)
    assert finished.log.count('ignored: the trial has finished; call reset') == 1


def test_recorded_fitness_warning():
    settings = settings_of()
    team = team_io.TeamSpec(*np.random.default_rng(5).integers(
        0, 32, (2,) + genes.GENOME_SHAPE).astype(np.uint8))
    real = float(model.run_trial(team.genes_a, team.genes_b, config=settings.config,
                                 table=settings.tables).fitness)
    assert sim_live.recorded_fitness_warning(team, settings) is None   # no fitness recorded
    team.fitness = real
    assert sim_live.recorded_fitness_warning(team, settings) is None
    team.fitness = real + 1000.0
    warning = sim_live.recorded_fitness_warning(team, settings, 'classic')
    assert f'scores {real:.1f}' in warning and f'but records {real + 1000.0:.1f}' in warning
    assert "arena 'classic'" in warning and "gait_table 'ideal'" in warning
    assert "arena 'paper'" in sim_live.recorded_fitness_warning(team, settings)

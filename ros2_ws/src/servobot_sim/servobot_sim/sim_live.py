"""The sim node's live trial (no rclpy): the arena model stepped in real time, driven by a team
or by each robot's GaitCommands.

The rules of the arena live in model.py and the rule of a GaitCommand in gait_command.py; this
is what the sim adds: when steps are due (sim_clock), which gait each robot walks meanwhile, a
command's timeout, and which commands it ignores (a team runs, an absent robot, a finished
trial). The node holds its lock around every call and publishes what it is handed:
on_state(snapshot) after each step, on_scene(snapshot) after a tick's last step. `log` is the
node's logger (info, warning).
"""
import dataclasses
import math
import time

from servobot_sim import arena_config, gait_command, genes, model, sim_clock


@dataclasses.dataclass
class Command:
    """A robot's GaitCommand, by the rule it shares with stamp_bridge (gait_command.py)."""

    rule: gait_command.GaitCommandRule
    received: float  # the clock's time at the last arrival


class LiveArena:
    """The live trial: a team's, or the gait commands' (team None)."""

    def __init__(self, log, on_state, on_scene, clock=time.monotonic):
        self._log = log
        self._on_state = on_state
        self._on_scene = on_scene
        self.clock = sim_clock.StepClock(clock)
        self.team = None
        self.model = None
        self.box_path = []
        self._commands = {'a': None, 'b': None}
        self._warned = set()
        self._bad_commands = gait_command.ResendLog()
        self._finish_logged = False

    def start(self, settings, team=None):
        """A new live trial from the start poses, with `settings`: `team`'s, or gait commands'
        (settings.stage, and in stage 1 settings.solo_robot alone)."""
        s = settings
        self.team = team
        self._commands = {'a': None, 'b': None}
        self._warned = set()  # warn again about ignored commands in each new trial
        if team is not None:
            self.model = model.ArenaModel(s.config, s.tables, team.genes_a, team.genes_b,
                                          team.stage)
        else:
            both = s.stage == arena_config.STAGE_TEAM
            present = arena_config.ROBOTS if both else (s.solo_robot,)
            self.model = model.ArenaModel(s.config, s.tables, stage=s.stage, present=present)
        self.box_path = [(self.model.box_x, self.model.box_y)]
        self._finish_logged = False
        self.clock.restart(0)
        snapshot = self.model.snapshot()
        self._on_state(snapshot)
        self._on_scene(snapshot)

    def restart_clock(self):
        """Count the steps due from now (a new rate counts from the moment it is set)."""
        self.clock.restart(self.model.steps)

    # ---------------------------------------------------------------- a timer tick

    def tick(self, settings):
        """Run the steps due now at settings.rate; an idle gait-command arena does not age."""
        arena = self.model
        if arena.finished:
            return
        now = self.clock.now()
        if self.team is None and not self._any_command():
            self.clock.restart(arena.steps)  # an idle arena does not age
            return
        due = self.clock.due(arena.steps, settings.rate, now)
        snapshot = None
        for _ in range(due):
            gaits = None
            if self.team is None:
                if not self._any_command():
                    break
                gaits = self._next_gaits(now, settings.command_timeout)
            snapshot = arena.step(gaits)
            self.box_path.append((snapshot.box_x, snapshot.box_y))
            self._on_state(snapshot)
            if snapshot.finished:
                self._log_finish(snapshot)
                break
        if snapshot is not None:
            self._on_scene(snapshot)

    def _any_command(self):
        return any(c is not None for c in self._commands.values())

    def _next_gaits(self, now, timeout):
        """Gait per present robot for one gait cycle; ends commands done or timed out."""
        gaits = {}
        for name, robot in self.model.robots.items():
            if not robot.present:
                continue
            command = self._commands[name]
            if command is not None and timeout > 0.0 and now - command.received >= timeout:
                self._log.info(f'robot_{name}: gait command timed out after {timeout:g} s; '
                               'standing')
                command = self._commands[name] = None
            gait = None if command is None else command.rule.next_cycle()
            gaits[name] = genes.TURN_STAND_STILL if gait is None else gait
            if command is not None and not command.rule.active:
                self._commands[name] = None
        return gaits

    def _log_finish(self, snapshot):
        if self._finish_logged:
            return
        self._finish_logged = True
        what = 'team' if self.team is not None else 'gait-command'
        self._log.info(f'{what} trial finished after {snapshot.step} steps: '
                       f'fitness {snapshot.fitness:.4f}, box at '
                       f'({snapshot.box_x:.3f}, {snapshot.box_y:.3f})')

    # ---------------------------------------------------------------- a GaitCommand

    def command(self, name, turn, repetitions, speed=0):
        """Robot `name`'s GaitCommand arrived: taken by the rule of gait_command.py, or ignored
        with a warning (a bad turn or repetitions, throttled; a reason it cannot run, once per
        trial)."""
        try:
            turn = genes.check_turn(turn, f'robot_{name}/gait_command turn')
            repetitions = genes.check_repetitions(repetitions,
                                                  f'robot_{name}/gait_command repetitions')
            gait = genes.gait_code(turn, genes.check_speed(speed,
                                                           f'robot_{name}/gait_command speed'))
            if gait >= self.model.tables[arena_config.ROBOTS.index(name)].codes:
                raise ValueError(f'robot_{name}/gait_command speed = {speed}: the gait table '
                                 'has no speed axis (gait_table: a table with one, such as '
                                 'servobot_speed)')
        except ValueError as error:   # one line per distinct error, then every 5 s at most
            repeats = self._bad_commands.line((name, str(error)), self.clock.now())
            if repeats is not None:
                self._log.warning(f'{error}; command ignored'
                                  f'{gait_command.resend_suffix(repeats)}')
            return
        reason = None
        if self.team is not None:
            reason = 'a team is running; call clear_team to drive the robots by gait commands'
        elif not self.model.robots[name].present:
            reason = f'robot {name} is absent in this stage-1 trial (solo_robot)'
        elif self.model.finished:
            reason = 'the trial has finished; call reset'
        if reason is not None:
            self._warn_once(f'cmd-{name}-{reason}', f'robot_{name}/gait_command ignored: {reason}')
            return
        command = self._commands[name]
        if command is None:
            command = Command(gait_command.GaitCommandRule(), 0.0)
        running = command.rule.gait if self._commands[name] is not None else None
        if command.rule.command(turn, repetitions, running, speed=speed) == gait_command.STOP:
            self._commands[name] = None  # cancels: the robot stands
            return
        if not self._any_command():
            self.clock.restart(self.model.steps)
        command.received = self.clock.now()   # a re-sent command renews the timeout
        self._commands[name] = command

    def _warn_once(self, key, text):
        if key not in self._warned:
            self._warned.add(key)
            self._log.warning(text)


def recorded_fitness_warning(team, settings, arena=''):
    """A warning when `settings`' model scores `team` otherwise than its recorded fitness (it
    was evolved on another arena or gait table, and will not do here what it did there), else
    None. `arena`: the arena parameter, named in the warning."""
    s = settings
    if team.fitness is None or not math.isfinite(team.fitness) or s.config.execution_noise:
        return None   # with noise one trial is not the recorded mean over re-scoring trials
    fitness = model.run_trial(team.genes_a, team.genes_b, stage=team.stage,
                              config=s.config, table=s.tables).fitness
    if math.isclose(fitness, team.fitness, rel_tol=1e-6, abs_tol=5e-4):
        return None
    name = arena or arena_config.DEFAULT_ARENA
    return (f"this team scores {fitness:.1f} on this node's model (arena {name!r}, "
            f'gait_table {s.gait_table!r}) but records {team.fitness:.1f}: it was evolved '
            "on another model; set the arena and gait_table parameters to the run's")

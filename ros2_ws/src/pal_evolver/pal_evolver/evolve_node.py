"""`ros2 run pal_evolver evolve`: the evolve node, a thin rclpy layer over pal_evolver.evolution.

The run goes on in a worker thread, so the executor stays responsive (parameter services,
shutdown). It publishes servobot_msgs/GenerationStats on `generation_stats` every generation,
and the best team so far as servobot_msgs/Team on `best_team` whenever it improves
(transient-local, so a late subscriber gets the latest): servobot_sim.ros_layer's names and QoS.

With --anytime lab|robots (anytime.robots) the robot tests go to a RunTeam action server
(action_robots.ActionRobots: virtual_lab's lab/run_team or deploy's run_team). If the server is
absent, or vanishes, or a trial is aborted (link or tracker lost, e-stop, refused), the run
pauses: it says why, keeps its checkpoint (taken just before the test) and exits with 75;
`--resume DIR` continues it, reusing every robot trial already in its log.

ROS only: the `evolve` executable (evolve.py) imports it once `--help` and `--no-ros` are ruled
out, and calls run().
"""
import math
import sys
import threading

from rcl_interfaces.msg import ParameterDescriptor, ParameterType, SetParametersResult
import rclpy
from rclpy.exceptions import InvalidParameterTypeException, InvalidParameterValueException
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from rclpy.node import Node
from rclpy.parameter import Parameter

from pal_evolver import cli
from pal_evolver import config as config_mod
from pal_evolver.action_robots import ActionRobots
from pal_evolver.anytime import LOG
from pal_evolver.errors import RunError
from pal_evolver.evaluator import make_evaluator
from pal_evolver.evolution import Evolution
from pal_evolver.robots import RobotsUnavailableError, TrialInterruptedError
from pal_evolver.run_files import team_genes
from servobot_msgs.msg import Chromosome, GenerationStats, Team
from servobot_sim.ros_layer import LATCHED, float_range, integer_range
from servobot_sim.ros_names import BEST_TEAM_TOPIC, GENERATION_STATS_TOPIC
from servobot_sim.ros_params import unknown_parameter_error
from servobot_sim.team_io import chromosome_to_msg


class ConfigError(ValueError):
    """The node cannot start: its config, a parameter or the run folder is refused (the
    message is printed already); `evolve` exits 2."""


def _descriptor(name, key):
    kinds = {int: ParameterType.PARAMETER_INTEGER, float: ParameterType.PARAMETER_DOUBLE,
             str: ParameterType.PARAMETER_STRING, bool: ParameterType.PARAMETER_BOOL}
    # read-only: the config is read once, when the run starts; every later set is refused
    d = ParameterDescriptor(name=name, type=kinds[key.kind],
                            description=f'{key.description} (read-only: set it at start with '
                                        '--ros-args -p or a --params-file)',
                            read_only=True)
    if key.kind is int:
        d.integer_range = integer_range(key.low, key.high)
    elif key.kind is float:
        d.floating_point_range = float_range(key.low, key.high)
    elif key.choices:
        d.additional_constraints = key.allowed()
    return d


class EvolveNode(Node):
    """Declares every config key as a parameter, then runs the evolution in a thread."""

    def __init__(self, args, context=None, progress=None):
        super().__init__('evolve', context=context)
        try:
            self._setup(args, progress)
        except BaseException:
            # a half-built node must not outlive its error, nor keep the logs open
            if getattr(self, 'evolution', None) is not None:
                self.evolution.close()
            self.destroy_node()
            raise

    def _setup(self, args, progress):
        self._running = False
        self.add_on_set_parameters_callback(self._on_set_parameters)
        self.stop_event = threading.Event()
        self.robots = ActionRobots(self, self.stop_event)
        self.evolution = self._open(args)
        self.config = self.evolution.config
        if self.evolution.anytime is not None:
            self.robots.configure(self.config)
            self.evolution.anytime.on_message = self.get_logger().info
        self.stats_pub = self.create_publisher(GenerationStats, GENERATION_STATS_TOPIC, 10)
        self.team_pub = self.create_publisher(Team, BEST_TEAM_TOPIC, LATCHED)
        self.progress = progress or cli.Progress(enabled=False)
        self.evolution.on_generation = self._on_generation
        self.error = None
        self.worker = threading.Thread(target=self._work, name='evolve', daemon=True)

    # --- configuration: defaults < --config < ROS parameters < flags
    def _open(self, args):
        if args.resume:
            evolution, code = cli.open_run(args, 'evolve', robots=self.robots)
            if evolution is None:
                raise ConfigError('')
            try:
                self._declare(evolution.config, must_match=True)
            except ConfigError:
                evolution.close()
                raise
            return evolution
        try:
            base = config_mod.absolute_paths(config_mod.load(args.config))
            # flags outrank ROS parameters: declared with their values, since a read-only
            # parameter cannot be set after its declaration
            flags = config_mod.absolute_paths(cli.overrides_from(args))
            given = {key: '--' + flag.replace('_', '-') for flag, key in cli.FLAG_KEYS.items()
                     if getattr(args, flag, None) is not None}
            values = self._declare(base, fixed=flags, given=given)
            config = config_mod.absolute_paths(config_mod.validate(values))
            output = args.output or cli.default_output(config)
            evolution = Evolution(config, make_evaluator(config), output,
                                  robots=self.robots)
            evolution.start()
        except ConfigError:
            raise
        except (RunError, ValueError, OSError) as exc:
            cli.fail('evolve', exc)
            raise ConfigError(str(exc)) from None
        return evolution

    def _declare(self, config, must_match=False, fixed=None, given=None):
        values = {}
        for name, key in config_mod.SCHEMA.items():
            try:
                if fixed and name in fixed:
                    self._check_overridden(name, key, fixed[name],
                                           (given or {}).get(name, '--set'))
                    value = self.declare_parameter(name, fixed[name], _descriptor(name, key),
                                                   ignore_override=True).value
                else:
                    value = self.declare_parameter(name, config[name],
                                                   _descriptor(name, key)).value
            except (InvalidParameterTypeException, InvalidParameterValueException,
                    TypeError) as exc:
                msg = f'parameter {name} must be {key.allowed()}: {exc}'.replace('\n', ' ')
                cli.fail('evolve', msg)
                raise ConfigError(msg) from None
            if must_match and value != config[name]:
                msg = (f'parameter {name} = {value!r}: --resume continues a run with its '
                       f'own config.yaml ({name} = {config[name]!r})')
                cli.fail('evolve', msg)
                raise ConfigError(msg)
            values[name] = value
        # a misspelt -p NAME:=VALUE must not be ignored silently
        msg = unknown_parameter_error(self, config_mod.SCHEMA)
        if msg:
            cli.fail('evolve', msg)
            raise ConfigError(msg)
        return values

    def _check_overridden(self, name, key, flag_value, flag):
        """A -p override that a flag outranks: still type- and range-checked, and the
        override named in a warning rather than dropped silently."""
        override = (getattr(self, '_parameter_overrides', None) or {}).get(name)
        if override is None:
            return
        value = override.value
        kinds = {int: Parameter.Type.INTEGER, float: Parameter.Type.DOUBLE,
                 bool: Parameter.Type.BOOL}   # a string key's own check reads `off`
        try:
            if key.kind in kinds and override.type_ != kinds[key.kind]:
                raise ValueError(f'{name} must be {key.allowed()}, got {value!r}')
            key.check(name, value)
        except ValueError as exc:
            msg = f'parameter {exc}'
            cli.fail('evolve', msg)
            raise ConfigError(msg) from None
        if value != flag_value:
            self.get_logger().warning(f'parameter {name} = {value!r} is overridden by '
                                      f'{flag}: {flag_value!r} (flags outrank ROS '
                                      'parameters)')

    def _on_set_parameters(self, params):
        for p in params:
            key = config_mod.SCHEMA.get(p.name)
            if key is None:
                continue
            if self._running:
                return SetParametersResult(
                    successful=False, reason=f'{p.name}: the config is read when the run '
                    'starts; restart the node with --ros-args -p to change it')
            try:
                key.check(p.name, p.value)
            except ValueError as exc:
                return SetParametersResult(successful=False, reason=str(exc))
        return SetParametersResult(successful=True)

    # --- the run
    def start(self):
        self._running = True
        if self.evolution.best_team is not None:
            self._publish_team(self.evolution.best_team)
        self.worker.start()

    def stop(self):
        self.stop_event.set()
        if self.worker.is_alive():
            self.worker.join()

    def _work(self):
        try:
            self.evolution.run(self.stop_event)
        except Exception as exc:  # noqa: BLE001 - reported by main, not lost in a thread
            self.error = exc

    def _on_generation(self, evolution, record, best_changed):
        self.progress.update(evolution, record)
        if not self.context.ok():
            return
        try:
            self.stats_pub.publish(self._stats_msg(evolution, record))
            if best_changed:
                self._publish_team(evolution.best_team)
        except Exception:  # noqa: BLE001 - the context went down under us: stop publishing
            if self.context.ok():
                raise

    def _stats_msg(self, evolution, r):
        msg = GenerationStats()
        msg.header.stamp = self.get_clock().now().to_msg()
        msg.stage, msg.generation = r['stage'], r['generation']
        msg.punctuated = bool(r['punctuated'])
        msg.partner_scheme = self.config['scheme'] if r['stage'] == 2 else ''
        for field in ('elite_team_fitness', 'best_so_far_team_fitness', 'elite_fitness_a',
                      'elite_fitness_b', 'best_so_far_fitness_a', 'best_so_far_fitness_b',
                      'mean_fitness_a', 'mean_fitness_b'):
            setattr(msg, field, float(r[field]))
        msg.alpha_a, msg.alpha_b = r['alpha_a'], r['alpha_b']
        msg.trials, msg.wall_time = r['trials'], float(evolution.wall_time)
        return msg

    def _publish_team(self, team):
        msg = Team()
        genes = team_genes(team)
        for robot, name, g in ((Chromosome.ROBOT_A, 'robot_a', genes[0]),
                               (Chromosome.ROBOT_B, 'robot_b', genes[1])):
            own = team[name]['fitness']
            setattr(msg, name, chromosome_to_msg(g, robot, max(0, int(team[name]['id'])),
                                                 float(own) if own is not None else math.nan))
        msg.fitness, msg.stage = float(team['fitness']), int(team['stage'])
        msg.generation, msg.partner_scheme = int(team['generation']), team['partner_scheme']
        self.team_pub.publish(msg)


def run(args, argv):
    """`evolve` on ROS: the node spun until its run ends, is stopped (Ctrl-C) or pauses; every
    outcome one summary on stderr and its exit status (0, 2, 75 paused, 130 stopped, 1)."""
    rclpy.init(args=argv)
    node = None
    code = cli.EXIT_OK
    try:
        try:
            node = EvolveNode(args, progress=cli.Progress(enabled=False if args.quiet else None))
        except ConfigError:
            return cli.EXIT_CONFIG
        executor = SingleThreadedExecutor()
        executor.add_node(node)
        node.start()
        while node.worker.is_alive() and rclpy.ok():
            executor.spin_once(timeout_sec=0.1)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        if node is not None:
            code = _finish(node)
        rclpy.try_shutdown()
    return code


def _finish(node):
    """Stop the node's run, say how it ended, destroy the node; the exit status."""
    node.stop()
    node.progress.close()
    ev = node.evolution
    code = cli.EXIT_OK
    if isinstance(node.error, RobotsUnavailableError):
        cli.fail('evolve', f'paused at stage {ev.stage} generation {ev.generation}: '
                 f'{node.error}. The run is saved (robot trials made so far are in '
                 f'{ev.output}/{LOG}); when the robots are back: evolve '
                 f'--resume {ev.output}')
        code = cli.EXIT_PAUSED
    elif isinstance(node.error, TrialInterruptedError):
        print(cli.summary(ev), file=sys.stderr)
        print(f'evolve: stopped during a robot trial (cancelled, not used); resume '
              f'with --resume {ev.output}', file=sys.stderr)
        code = cli.EXIT_STOPPED
    elif node.error is not None:
        cli.fail('evolve', node.error)
        code = 1
    else:
        print(cli.summary(ev), file=sys.stderr)
        if not ev.finished:
            print(f'evolve: resume with --resume {ev.output}', file=sys.stderr)
            code = cli.EXIT_STOPPED
    node.robots.destroy()
    node.destroy_node()
    return code

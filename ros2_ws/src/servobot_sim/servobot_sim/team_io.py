"""A team of two chromosomes as YAML (the evolver's best team) and from a servobot_msgs/Team.

The one reader and writer of team files; the sim node, `render` and the evolver all use it.
No rclpy here: messages are read by attribute, so the module works without a ROS install.

Schema (every key except the robots' is optional; no other key is allowed)::

    stage: 2                  # 1 (approach cycles, one robot alone) or 2 (the team)
    robot_a:                  # robot A, starts at (10, 5) facing +x
      approach_cycle: [[16, 5], [20, 3], ...]   # 9 [turn 0..31, repetitions 0..31] genes
      push_cycle: [[16, 31], ...]               # 9 genes
    robot_b:                  # robot B, starts at (5, 10) facing +y; same keys
      approach_cycle: [...]
      push_cycle: [...]
    fitness: 15210.5          # as evaluated when written, informational
    generation: 4999          # informational
    partner_scheme: pal       # informational (Team.SCHEME_*)
    layout: paper             # the chromosomes' layout (genes.LAYOUTS); absent: paper. In
                              # layouts speed and speed_regain each gene is [turn,
                              # repetitions, speed 0..3]; layouts regain and speed_regain
                              # give each robot a third key, regain_cycle (9 genes), and fix
                              # the regain trigger's N (genes.Layout.regain_after)

In stage 1 exactly one robot is given (the other key omitted or null): the partner is absent.
In stage 2 both are required, in one layout.
"""
import dataclasses
import math
import os
import pathlib
import tempfile
from typing import Optional

import numpy as np
import yaml

from servobot_sim import yaml_files
from servobot_sim.genes import (
    APPROACH,
    LAYOUTS,
    PAPER,
    PUSH,
    REGAIN,
    genes_from_cycles,
    layout_named,
    layout_of,
    validate_genes,
)

STAGE_APPROACH = 1
STAGE_TEAM = 2
STAGES = (STAGE_APPROACH, STAGE_TEAM)
ROBOTS = ('robot_a', 'robot_b')
ROBOT_IDS = {'robot_a': 0, 'robot_b': 1}  # Chromosome.ROBOT_A / ROBOT_B
CYCLE_KEYS = ('approach_cycle', 'push_cycle')
REGAIN_KEY = 'regain_cycle'     # the regain layouts' third cycle
TOP_KEYS = ('stage',) + ROBOTS + ('fitness', 'generation', 'partner_scheme', 'layout')


@dataclasses.dataclass
class TeamSpec:
    """Two chromosomes (uint8 (cycles, 9, fields) arrays of one layout, None = robot absent)
    and the trial's stage."""

    genes_a: Optional[np.ndarray]
    genes_b: Optional[np.ndarray]
    stage: int = STAGE_TEAM
    fitness: Optional[float] = None
    generation: Optional[int] = None
    partner_scheme: Optional[str] = None

    def __post_init__(self):
        check_team(self.genes_a, self.genes_b, self.stage)
        self.genes_a = None if self.genes_a is None else validate_genes(self.genes_a, 'robot_a')
        self.genes_b = None if self.genes_b is None else validate_genes(
            self.genes_b, 'robot_b', None if self.genes_a is None else layout_of(self.genes_a))

    @property
    def layout(self):
        """The chromosomes' genes.Layout."""
        return layout_of(self.genes_a if self.genes_a is not None else self.genes_b)


def check_team(genes_a, genes_b, stage, field: str = 'team') -> None:
    """Raise ValueError unless the stage is 1 or 2 and the robots present fit it."""
    if isinstance(stage, bool) or stage not in STAGES:
        raise ValueError(f'{field}.stage = {stage!r} must be 1 (approach, one robot alone) '
                         f'or 2 (team)')
    present = [name for name, genes in zip(ROBOTS, (genes_a, genes_b)) if genes is not None]
    if stage == STAGE_APPROACH and len(present) != 1:
        raise ValueError(f'{field}: stage 1 needs exactly one robot (robot_a or robot_b) with '
                         f'cycles, the other absent; got {len(present)}')
    if stage == STAGE_TEAM and len(present) != 2:
        missing = [name for name in ROBOTS if name not in present]
        raise ValueError(f"{field}.{missing[0]}: stage 2 needs both robots' cycles")


def load_team_yaml(path) -> TeamSpec:
    """Read a team file (schema above); ValueError naming the key on any defect."""
    path = pathlib.Path(path)
    try:
        text = yaml_files.read_bytes(path)
    except OSError as error:
        raise ValueError(f'{path}: cannot read team file: {error.strerror or error}') from None
    try:
        data = yaml_files.load(text)
    except yaml.YAMLError as error:
        mark = getattr(error, 'problem_mark', None)
        where = f' (line {mark.line + 1})' if mark is not None else ''
        problem = getattr(error, 'problem', None)
        raise ValueError(f'{path}: not valid YAML{where}{": " + problem if problem else ""}') \
            from None
    try:
        return team_from_dict(data)
    except ValueError as error:
        raise ValueError(f'{path}: {error}') from None


def team_from_dict(data) -> TeamSpec:
    if not isinstance(data, dict):
        raise ValueError(f'a team file must be a mapping with keys {", ".join(TOP_KEYS)}; '
                         f'got {type(data).__name__}')
    unknown = sorted(str(k) for k in data if k not in TOP_KEYS)
    if unknown:
        raise ValueError(f'unknown key {unknown[0]!r} (allowed: {", ".join(TOP_KEYS)})')
    stage = data.get('stage', STAGE_TEAM)
    if isinstance(stage, bool) or stage not in STAGES:
        raise ValueError(f'stage = {stage!r} must be 1 or 2')
    layout = data.get('layout', '')
    if not isinstance(layout, str):
        raise ValueError(f'layout must be a string (one of {", ".join(LAYOUTS)}), got '
                         f'{layout!r}')
    genes = {name: _robot_from_dict(data.get(name), name, layout_named(layout, 'layout'))
             for name in ROBOTS}
    fitness = data.get('fitness')
    if fitness is not None:
        if isinstance(fitness, bool) or not isinstance(fitness, (int, float)):
            raise ValueError(f'fitness must be a number, got {fitness!r}')
        fitness = float(fitness)
    generation = data.get('generation')
    if generation is not None and (isinstance(generation, bool)
                                   or not isinstance(generation, int) or generation < 0):
        raise ValueError(f'generation must be an integer >= 0, got {generation!r}')
    scheme = data.get('partner_scheme')
    if scheme is not None and not isinstance(scheme, str):
        raise ValueError(f'partner_scheme must be a string, got {scheme!r}')
    check_team(genes['robot_a'], genes['robot_b'], stage, field='team')
    layout = layout_named(data.get('layout', ''), 'layout')
    for name in ROBOTS:
        if genes[name] is not None and genes[name].shape[-1] != len(layout.fields):
            raise ValueError(f'{name}: genes of {genes[name].shape[-1]} fields, but layout = '
                             f'{layout.name} has {len(layout.fields)} '
                             f'({", ".join(layout.field_names)})')
    return TeamSpec(genes['robot_a'], genes['robot_b'], stage, fitness, generation, scheme)


def _robot_from_dict(entry, name, layout=PAPER):
    if entry is None:
        return None
    if not isinstance(entry, dict):
        raise ValueError(f'{name} must be a mapping with keys approach_cycle and push_cycle, '
                         f'got {type(entry).__name__}')
    keys = _cycle_keys(layout)
    unknown = sorted(str(k) for k in entry if k not in keys)
    if unknown:
        need = '' if layout.regain else ' (a regain_cycle needs a regain layout)'
        raise ValueError(f'{name}: unknown key {unknown[0]!r} '
                         f'(allowed: {", ".join(keys)}){need}')
    cycles = []
    shape = f'[{", ".join(layout.field_names)}]'
    for key in keys:
        if key not in entry:
            raise ValueError(f'{name}.{key} is missing (9 {shape} genes)')
        cycle = entry[key]
        if not isinstance(cycle, list):
            raise ValueError(f'{name}.{key} must be a list of 9 {shape} genes, '
                             f'got {type(cycle).__name__}')
        for i, gene in enumerate(cycle):
            if not isinstance(gene, (list, tuple)) or len(gene) != len(layout.fields):
                raise ValueError(f'{name}.{key}[{i}] must be a {shape} gene (layout '
                                 f'{layout.name}), got {gene!r}')
            for (part, bits), value in zip(layout.fields, gene):
                # YAML gives 3.0 for "3.0": only true integers are genes
                if isinstance(value, bool) or not isinstance(value, int):
                    raise ValueError(f'{name}.{key}[{i}].{part} must be an integer '
                                     f'0..{(1 << bits) - 1}, got {value!r}')
        cycles.append(cycle)
    return genes_from_cycles(*cycles[:2], field=name, layout=layout,
                             regain_cycle=cycles[2] if layout.regain else None)


def _cycle_keys(layout):
    return CYCLE_KEYS + ((REGAIN_KEY,) if layout.regain else ())


def team_to_dict(team: TeamSpec) -> dict:
    out = {'stage': int(team.stage)}
    for name, genes in zip(ROBOTS, (team.genes_a, team.genes_b)):
        if genes is not None:
            out[name] = {key: [[int(v) for v in gene] for gene in genes[cycle]]
                         for key, cycle in zip(_cycle_keys(team.layout),
                                               (APPROACH, PUSH, REGAIN))}
    if team.fitness is not None and math.isfinite(team.fitness):
        out['fitness'] = float(team.fitness)
    if team.generation is not None:
        out['generation'] = int(team.generation)
    if team.partner_scheme:
        out['partner_scheme'] = str(team.partner_scheme)
    if team.layout != PAPER:   # a paper team's file is as before layouts
        out['layout'] = team.layout.name
    return out


class _FlowGenes(yaml.SafeDumper):
    """Writes each gene as a flow pair [turn, repetitions], one gene per line."""


def _represent_list(dumper, data):
    flow = all(isinstance(v, int) for v in data)
    return dumper.represent_sequence('tag:yaml.org,2002:seq', data, flow_style=flow)


_FlowGenes.add_representer(list, _represent_list)


def team_to_yaml(team: TeamSpec) -> str:
    return yaml.dump(team_to_dict(team), Dumper=_FlowGenes, sort_keys=False)


def save_team_yaml(team: TeamSpec, path) -> pathlib.Path:
    """Write atomically (temp file + rename): a reader never sees half a team."""
    path = pathlib.Path(path)
    text = team_to_yaml(team)
    fd, tmp = tempfile.mkstemp(prefix=f'.{path.name}.', dir=path.parent or '.')
    try:
        umask = os.umask(0)
        os.umask(umask)
        os.fchmod(fd, 0o666 & ~umask)  # mkstemp makes 0600; a team file is for sharing
        with os.fdopen(fd, 'w') as handle:
            handle.write(text)
            handle.flush()
            os.fsync(handle.fileno())
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
    return path


def team_from_msg(msg, field: str = 'team') -> TeamSpec:
    """Convert a servobot_msgs/Team (read by attribute); ValueError naming the field.

    A robot whose cycles are both empty is absent (stage 1 only). A present robot's
    Chromosome.robot must say which robot it is, and its Chromosome.layout ('' = paper) how
    to read its genes; both robots have one layout.
    """
    stage = int(msg.stage)
    if stage not in STAGES:
        raise ValueError(f'{field}.stage = {stage} must be 1 (STAGE_APPROACH) or 2 (STAGE_TEAM)')
    genes = []
    for name in ROBOTS:
        chromosome = getattr(msg, name)
        approach, push = list(chromosome.approach_cycle), list(chromosome.push_cycle)
        regain = list(getattr(chromosome, 'regain_cycle', ()))   # absent before regain layouts
        if not approach and not push and not regain:
            genes.append(None)
            continue
        if int(chromosome.robot) != ROBOT_IDS[name]:
            raise ValueError(f'{field}.{name}.robot = {int(chromosome.robot)} must be '
                             f'{ROBOT_IDS[name]} (Chromosome.ROBOT_{name[-1].upper()})')
        layout = layout_named(getattr(chromosome, 'layout', ''), f'{field}.{name}.layout')
        genes.append(genes_from_cycles(approach, push, field=f'{field}.{name}', layout=layout,
                                       regain_cycle=regain))
    if genes[0] is not None and genes[1] is not None \
            and layout_of(genes[0]) != layout_of(genes[1]):
        raise ValueError(f'{field}.robot_b.layout = {layout_of(genes[1]).name!r}: a team has '
                         f'one layout, robot_a has {layout_of(genes[0]).name!r}')
    check_team(genes[0], genes[1], stage, field=field)
    fitness = float(msg.fitness) if math.isfinite(msg.fitness) else None
    return TeamSpec(genes[0], genes[1], stage, fitness, int(msg.generation),
                    msg.partner_scheme or None)


def team_to_msg(team: TeamSpec):
    """A servobot_msgs/Team of `team`; an absent robot gets empty cycles (imports the msgs)."""
    # lazy: the messages need a ROS install, the rest of this module does not
    from servobot_msgs.msg import Team

    msg = Team()
    msg.stage = int(team.stage)
    msg.fitness = math.nan if team.fitness is None else float(team.fitness)
    msg.generation = int(team.generation or 0)
    msg.partner_scheme = team.partner_scheme or ''
    for name, genes in zip(ROBOTS, (team.genes_a, team.genes_b)):
        setattr(msg, name, chromosome_to_msg(genes, ROBOT_IDS[name]))
    return msg


def chromosome_to_msg(genes, robot, index=0, fitness=math.nan):
    """A servobot_msgs/Chromosome of `genes` (None: empty cycles, an absent robot)."""
    from servobot_msgs.msg import Chromosome, Gene  # lazy, as team_to_msg

    chromosome = Chromosome(robot=int(robot), id=int(index), fitness=float(fitness))
    if genes is not None:
        layout = layout_of(genes)
        chromosome.layout = layout.name
        cycles = []
        for cycle in range(len(layout.cycles)):
            cycles.append([Gene(turn=int(g[0]), repetitions=int(g[1]),
                                speed=int(g[2]) if layout.speed else 0) for g in genes[cycle]])
        chromosome.approach_cycle, chromosome.push_cycle = cycles[:2]
        if layout.regain:
            chromosome.regain_cycle = cycles[REGAIN]
    return chromosome

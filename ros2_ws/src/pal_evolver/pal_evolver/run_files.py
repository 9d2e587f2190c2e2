"""The files of a run folder: their names and fields, how each is written, read and checked.

  config.yaml        the resolved config (config.dump), written atomically
  generations.csv    one row per generation (CSV_FIELDS), no wall-clock values
  timing.csv         wall time and trials per generation (TIMING_FIELDS)
  best_team.yaml, elite_team.yaml   teams in servobot_sim's team file format (team_dict's
                     fields: sim, render and bridge read them)
  checkpoint.npz     the whole state: a JSON `meta` entry and the bit arrays (atomic replace)
  result.yaml        the summary of a finished run

Anytime learning's files (robot_tests.jsonl, anytime.csv, models.csv, models/) are anytime.py's.
No rclpy here.
"""
import csv
import io
import json
import math
import os
import pathlib
import zipfile

import numpy as np

from pal_evolver.errors import RunError, os_reason
from servobot_sim.genes import (
    APPROACH,
    DEFAULT_LAYOUT,
    PUSH,
    REGAIN,
    layout_named,
    layout_of,
    validate_genes,
)
from servobot_sim.team_io import (
    STAGE_APPROACH,
    STAGE_TEAM,
    TeamSpec,
    save_team_yaml,
    team_from_dict,
)

CSV_FIELDS = ('stage', 'generation', 'punctuated', 'elite_team_fitness',
              'best_so_far_team_fitness', 'elite_fitness_a', 'elite_fitness_b',
              'best_so_far_fitness_a', 'best_so_far_fitness_b', 'mean_fitness_a',
              'mean_fitness_b', 'alpha_a', 'alpha_b', 'trials')
TIMING_FIELDS = ('stage', 'generation', 'wall_time', 'trials')
GENERATIONS_CSV = 'generations.csv'
TIMING_CSV = 'timing.csv'
CHECKPOINT = 'checkpoint.npz'
CHECKPOINT_VERSION = 1
# what a checkpoint's meta must hold (besides its version)
CHECKPOINT_KEYS = ('config', 'stage', 'generation', 'finished', 'trials', 'wall_time', 'best_a',
                   'best_b', 'best_team', 'last', 'rng', 'csv_offset', 'timing_offset')


def atomic_write(path, data, mode='w', encoding=None, newline=None):
    """Write a file whole or not at all: a temp file beside it, fsync, os.replace."""
    path = pathlib.Path(path)
    tmp = path.with_name(f'.{path.name}.tmp')
    with open(tmp, mode, encoding=encoding, newline=newline) as f:
        f.write(data)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


# ---------------------------------------------------------------------------- the CSV logs
def open_logs(output, truncate_at=None):
    """(generations.csv, timing.csv) of a run folder, opened to append: new files with their
    headers, or (truncate_at = their checkpoint's offsets) cut back to the checkpoint."""
    files = []
    for name, fields, offset in ((GENERATIONS_CSV, CSV_FIELDS, truncate_at and truncate_at[0]),
                                 (TIMING_CSV, TIMING_FIELDS, truncate_at and truncate_at[1])):
        path = output / name
        if offset is None:
            with open(path, 'w', newline='') as f:
                f.write(','.join(fields) + '\n')
        else:
            if not path.exists() or path.stat().st_size < offset:
                raise RunError(f'{path} is shorter than its checkpoint says '
                               f'({offset} bytes): the folder was changed after the run')
            os.truncate(path, offset)
        files.append(path)
    return tuple(open(path, 'a', newline='') for path in files)


def csv_line(record):
    """A generation's record as its generations.csv line (floats as repr: exact)."""
    return ','.join(str(record[f]) if isinstance(record[f], int) else repr(float(record[f]))
                    for f in CSV_FIELDS) + '\n'


def timing_line(record, wall_time, trials):
    return f'{record["stage"]},{record["generation"]},{wall_time:.6f},{trials}\n'


def read_csv(path):
    """generations.csv as a list of dicts with typed values."""
    with open(path, newline='') as f:
        rows = list(csv.DictReader(f))
    ints = {'stage', 'generation', 'punctuated', 'alpha_a', 'alpha_b', 'trials'}
    return [{k: (int(v) if k in ints else float(v)) for k, v in row.items()} for row in rows]


def fitness_at(rows, generations, stage=STAGE_TEAM, field='elite_team_fitness'):
    """{generation: value} of `field` at the given generations of `stage` (NaN if absent)."""
    by_gen = {r['generation']: r[field] for r in rows if r['stage'] == stage}
    return {g: by_gen.get(g, math.nan) for g in generations}


# ---------------------------------------------------------------------------- teams
def team_dict(genes_a, genes_b, fitness, stage, generation, scheme,
              ids=(0, 0), member_fitness=(math.nan, math.nan)):
    """A team as plain data (the Team message's fields), for YAML."""
    def robot(genes, index, own):
        out = {'id': int(index), 'fitness': float(own),
               'approach_cycle': [[int(v) for v in gene] for gene in genes[APPROACH]],
               'push_cycle': [[int(v) for v in gene] for gene in genes[PUSH]]}
        if layout_of(genes).regain:
            out['regain_cycle'] = [[int(v) for v in gene] for gene in genes[REGAIN]]
        return out
    out = {'fitness': float(fitness), 'stage': int(stage), 'generation': int(generation),
           'partner_scheme': scheme, 'robot_a': robot(genes_a, ids[0], member_fitness[0]),
           'robot_b': robot(genes_b, ids[1], member_fitness[1])}
    layout = layout_of(genes_a)
    if layout.name != DEFAULT_LAYOUT:   # a paper team's record is as before layouts
        out['layout'] = layout.name
    return out


def write_team(team, path):
    """A team dict as a servobot_sim team file (sim, render and bridge read it)."""
    genes_a, genes_b = team_genes(team)
    save_team_yaml(TeamSpec(genes_a, genes_b, team['stage'], team['fitness'],
                            team['generation'], team['partner_scheme']), path)


def team_genes(team):
    """(genes_a, genes_b) uint8 (cycles, 9, fields) of a team dict (a regain layout's has
    regain_cycle too)."""
    keys = ('approach_cycle', 'push_cycle', 'regain_cycle')
    return tuple(np.array([team[r][k] for k in keys if k in team[r]], dtype=np.uint8)
                 for r in ('robot_a', 'robot_b'))


# ---------------------------------------------------------------------------- the checkpoint
def write_checkpoint(path, meta, arrays):
    """meta (JSON-able) and the named arrays as a checkpoint, atomically."""
    buffer = io.BytesIO()
    np.savez(buffer, meta=np.array(json.dumps(meta)), **arrays)
    atomic_write(path, buffer.getvalue(), mode='wb')


def read_checkpoint(output):
    """(meta, arrays) of a run folder's checkpoint; RunError (one line, with what to do) if
    there is none, or it cannot be read, or it is of another version or lacks a key."""
    output = pathlib.Path(output)
    path = output / CHECKPOINT
    if not path.exists():
        hint = (' (it stopped before its first checkpoint: start it again with another '
                '--output)' if (output / GENERATIONS_CSV).exists() else '')
        raise RunError(f'{output} has no {CHECKPOINT}: nothing to resume{hint}')
    try:
        with np.load(path) as data:
            arrays = {name: data[name] for name in data.files}
        meta = json.loads(str(arrays.pop('meta')))
        if not isinstance(meta, dict):
            raise ValueError('its metadata is not a mapping')
    except (OSError, ValueError, KeyError, EOFError, zipfile.BadZipFile) as exc:
        reason = os_reason(exc) if isinstance(exc, OSError) else (
            str(exc) or type(exc).__name__)
        raise RunError(f'{path} is not a readable checkpoint ({reason}); it may be '
                       'truncated: start the run again with another --output') from None
    if meta.get('version') != CHECKPOINT_VERSION:
        raise RunError(f'{path}: checkpoint version {meta.get("version")} is not '
                       f'{CHECKPOINT_VERSION}')
    missing = [k for k in CHECKPOINT_KEYS if k not in meta]
    if missing:
        raise RunError(f'{path} is not a readable checkpoint (no {missing[0]} in it)')
    if not isinstance(meta['config'], dict):
        raise RunError(f'{path} is not a readable checkpoint (config must be a mapping, '
                       f'got {type(meta["config"]).__name__})')
    return meta, arrays


def _is_int(x):
    return isinstance(x, int) and not isinstance(x, bool)


def _is_number(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool)


def check_checkpoint(meta, arrays, config):
    """ValueError naming the field unless a checkpoint's state fits its (validated) config:
    a hand-edited value must not surface later as a traceback or a silently different run."""
    stage = meta['stage']
    if not _is_int(stage) or stage not in (STAGE_APPROACH, STAGE_TEAM):
        raise ValueError(f'stage = {stage!r} must be {STAGE_APPROACH} or {STAGE_TEAM}')
    last = config['stage1.generations' if stage == STAGE_APPROACH else 'stage2.generations']
    top = last + 1 if stage == STAGE_TEAM else last
    generation, finished = meta['generation'], meta['finished']
    if not _is_int(generation) or not 0 <= generation <= top:
        raise ValueError(f'generation = {generation!r} must be an integer in 0..{top}')
    if not isinstance(finished, bool) or finished != (generation > last):
        raise ValueError(f'finished = {finished!r} must be {generation > last} at stage '
                         f'{stage}, generation {generation}')
    for name in ('trials', 'csv_offset', 'timing_offset'):
        if not _is_int(meta[name]) or meta[name] < 0:
            raise ValueError(f'{name} = {meta[name]!r} must be an integer >= 0')
    for name in ('wall_time', 'best_a', 'best_b'):
        if not _is_number(meta[name]) or not math.isfinite(meta[name]):
            raise ValueError(f'{name} = {meta[name]!r} must be a finite number')
    for name in ('best_team', 'elite_team'):
        team = meta.get(name)
        if team is None:
            continue
        try:
            _check_team(team)
        except ValueError as exc:
            raise ValueError(f'{name}: {exc}') from None
    if meta['last'] is not None and not isinstance(meta['last'], dict):
        raise ValueError(f'last = {meta["last"]!r} must be a mapping')
    k = config['population_size']
    _check_bits(arrays, k, stage, config['scheme'], config.get('layout', ''))
    _check_scheme_state(arrays, k)


def _check_team(team):
    if not isinstance(team, dict):
        raise ValueError(f'must be a mapping, got {type(team).__name__}')
    for robot in ('robot_a', 'robot_b'):
        entry = team.get(robot)
        if not isinstance(entry, dict) or not _is_int(entry.get('id')) \
                or not _is_number(entry.get('fitness')):
            raise ValueError(f'{robot} must be a mapping with an integer id and a fitness')
    if not _is_number(team.get('fitness')):
        raise ValueError(f'fitness = {team.get("fitness")!r} must be a number')
    team_from_dict({key: ({c: value[c] for c in ('approach_cycle', 'push_cycle', 'regain_cycle')
                           if c in value} if key.startswith('robot_') else value)
                    for key, value in team.items()})


def _check_bits(arrays, k, stage, scheme, layout):
    single = scheme == 'single' and stage == STAGE_TEAM
    n = layout_named(layout).bits
    shapes = {'bits': (k, 2 * n)} if single else {'bits_a': (k, n), 'bits_b': (k, n)}
    for name in ('bits_a', 'bits_b', 'bits'):
        value = arrays.get(name)
        if name not in shapes:
            if value is not None:
                raise ValueError(f'{name} must not be there at stage {stage} of scheme '
                                 f'{scheme}')
            continue
        if value is None:
            raise ValueError(f'no {name} in it')
        if value.dtype != np.uint8 or value.shape != shapes[name] or np.any(value > 1):
            raise ValueError(f'{name} must be uint8 bits 0 or 1 of shape {shapes[name]} '
                             f'(population_size = {k}), got {value.dtype} {value.shape}')


def _check_scheme_state(arrays, k):
    scheme = {name[len('scheme_'):]: value for name, value in arrays.items()
              if name.startswith('scheme_')}
    prefixes = {name.rsplit('_', 1)[0] for name in scheme}
    for prefix in prefixes:
        for name in (f'{prefix}_a', f'{prefix}_b', f'{prefix}_index'):
            if name not in scheme:
                raise ValueError(f'no scheme_{name} beside scheme_{prefix}_*')
        for name in (f'{prefix}_a', f'{prefix}_b'):   # one partner chromosome each
            if scheme[name].ndim != 3:
                raise ValueError(f'scheme_{name} must be one chromosome, got shape '
                                 f'{scheme[name].shape}')
            validate_genes(scheme[name], f'scheme_{name}')
        index = scheme[f'{prefix}_index']
        if index.shape != (2,) or index.dtype.kind not in 'iu':
            raise ValueError(f'scheme_{prefix}_index must be 2 integers, got {index.dtype} '
                             f'{index.shape}')
        if index.min() < -1 or index.max() >= k:
            raise ValueError(f'scheme_{prefix}_index = {index.tolist()} must be in '
                             f'-1..{k - 1}')

"""The batch evaluator: many trials at once, compiled with numba, on all cores.

Each trial is a pair of chromosomes (or one, in stage 1) run to its end exactly as the scalar
reference (model.ArenaModel) runs it: the geometry is kernel_helpers.py's float functions compiled
by numba, and the controller is genes.CycleController re-implemented as a lookup into each
cycle's expanded gait sequence (tests hold both equal). Trials are independent and each runs
start to end in one thread, so results are bit-identical for any batch size or thread count.
Execution noise is keyed on (seed, stream, generation, trial id), never on a trial's place in
a batch, so it too is the same however a batch is split.
"""
import dataclasses
import hashlib
import inspect
import types

import numba
import numpy as np

from . import arena_config, execution_noise, gait_tables, genes, kernel_helpers, poses

SEQUENCE_MAX = genes.GENES_PER_CYCLE * genes.REPETITIONS_MAX  # gait cycles in one pass of a cycle
STATE_FIELDS = ('box_x', 'box_y',
                'a_x', 'a_y', 'a_hx', 'a_hy', 'a_endurance', 'a_cycle', 'a_pushes',
                'b_x', 'b_y', 'b_hx', 'b_hy', 'b_endurance', 'b_cycle', 'b_pushes',
                'joint_pushes')
_FIELD = {name: i for i, name in enumerate(STATE_FIELDS)}
NOISE_BITS = execution_noise.NOISE_BITS
SERIAL_BELOW = 8  # smaller batches skip the thread pool: its wake-up costs more than they do

# numba's cache keys a function on its own bytecode and closure values, not on the functions it
# calls, so every compiled function closes over a digest of the code it depends on: an edit to
# kernel_helpers.py or genes.py's constants then recompiles instead of loading a stale kernel.
_SOURCES = [inspect.getsource(f) for f in kernel_helpers.KERNEL_HELPERS + (genes.switch_cycle,)]
_SOURCES.append(repr((genes.GENES_PER_CYCLE, genes.CYCLES, genes.TURN, genes.REPETITIONS,
                      genes.APPROACH, genes.PUSH, genes.REGAIN, genes.REPETITIONS_MAX,
                      genes.SPEED, genes.TURN_MAX,
                      kernel_helpers.AXIS_NONE, arena_config.STAGE_APPROACH,
                      kernel_helpers.MASK32, execution_noise.NOISE_BITS)))
_SALT = int(hashlib.sha256('\0'.join(_SOURCES).encode()).hexdigest()[:15], 16)


def _compile(function, inline=False, **calls):
    """numba.njit of a kernel helper, the helpers it calls bound to their compiled forms (a
    jitted function cannot call the plain ones). inline: numba inlines it into its
    callers (resolve_step: a call with 21 arguments and 14 results per step cost ~25 %)."""
    namespace = dict(function.__globals__, **calls)
    bound = types.FunctionType(function.__code__, namespace, function.__name__,
                               function.__defaults__, function.__closure__)
    return numba.njit(inline='always' if inline else 'never')(bound)


_k = kernel_helpers
_move = _compile(_k.move)
_first_cycle = _compile(_k.first_cycle, inline=True)
_outside = _compile(_k.outside)
_trial_fitness = _compile(_k.trial_fitness)
_resolve_step = _compile(
    _k.resolve_step, inline=True, box_entry=_compile(_k.box_entry),
    push_box=_compile(_k.push_box), place_pusher=_compile(_k.place_pusher),
    contact_slide=_compile(_k.contact_slide),
    turn_to_face=_compile(_k.turn_to_face), _oblique=_compile(_k._oblique),
    put_back=_compile(_k.put_back), robots_collide=_compile(_k.robots_collide))
_mix32 = _compile(_k.mix32, inline=True, _mul32=_compile(_k._mul32, inline=True))
_noise_stream = _compile(_k.noise_stream, mix32=_mix32)
_noise_draw = _compile(_k.noise_draw, inline=True, mix32=_mix32)
_bumper_closed = _compile(_k.bumper_closed, inline=True)
_switch_cycle = _compile(genes.switch_cycle, inline=True)   # the controller's own rule


def _make_expand(salt):
    def expand_cycles(chromosomes):
        """(k, C, 9, F) chromosomes -> each cycle's sequence of gait codes (k, C, 279) and
        length (genes.gait_code: a gene's speed field, if its layout has one)."""
        k = chromosomes.shape[0]
        cycles = chromosomes.shape[1]
        speed = chromosomes.shape[3] > genes.SPEED
        sequence = np.zeros((k, cycles, SEQUENCE_MAX), np.uint8)
        length = np.zeros((k, cycles), np.int64)
        if salt < 0:
            return sequence, length
        for j in range(k):
            for c in range(cycles):
                n = 0
                for g in range(genes.GENES_PER_CYCLE):
                    code = chromosomes[j, c, g, genes.TURN]
                    if speed and code != 0:
                        code += (genes.TURN_MAX + 1) * chromosomes[j, c, g, genes.SPEED]
                    for _ in range(chromosomes[j, c, g, genes.REPETITIONS]):
                        sequence[j, c, n] = code
                        n += 1
                length[j, c] = n
        return sequence, length
    return expand_cycles


expand_cycles = numba.njit(cache=True)(_make_expand(_SALT))


def _make_trial(salt):
    def trial(i, seq_a, len_a, seq_b, len_b, index_a, index_b, present_a, present_b, stage,
              motion, first, transitions, noise_mask, noise_key, trial_ids, rules, geometry,
              regain, max_steps, fitness, steps_out, state):
        distance, cos_half, sin_half, lateral = motion[0], motion[1], motion[2], motion[3]
        first_d, first_l, first_c, first_s = first[0], first[1], first[2], first[3]
        if salt < 0:
            return
        noisy = noise_mask > 0
        k1 = k2 = 0
        if noisy:
            k1, k2 = _noise_stream(noise_key[0], noise_key[1], noise_key[2], trial_ids[i])
        size = geometry[0]
        h = geometry[1]
        min_d2 = geometry[2]
        box0_x = geometry[3]
        box0_y = geometry[4]
        xa, ya, hxa, hya = geometry[5], geometry[6], geometry[7], geometry[8]
        xb, yb, hxb, hyb = geometry[9], geometry[10], geometry[11], geometry[12]
        reach = geometry[13]
        # each robot's layout.regain_after: > 0 senses contact by the bumper's rule
        after_a = regain[0]
        after_b = regain[1]
        ia = index_a[i]
        ib = index_b[i]
        box_x = box0_x
        box_y = box0_y
        # Per robot: endurance E and 2^-E, cycle, position in the cycle's gait sequence, a
        # contact in the last gait cycle, push gait cycles without one, pushes made.
        ea, sa, ca, pos_a, pend_a, gap_a, pushes_a = 0, 1.0, 0, 0, False, 0, 0
        eb, sb, cb, pos_b, pend_b, gap_b, pushes_b = 0, 1.0, 0, 0, False, 0, 0
        prev_a = prev_b = 0     # the gait of the last cycle (0: at rest)
        joints = 0
        steps = 0
        while steps < max_steps:
            dxa = dya = dxb = dyb = 0.0
            level_d = level_t = level_l = 0
            if present_a:
                ca, gap_a, restart = _switch_cycle(ca, pend_a, gap_a, after_a)
                if restart:
                    pos_a = 0
                pend_a = False
                n = len_a[ia, ca]
                g = 0
                if n > 0:
                    g = seq_a[ia, ca, pos_a]
                    pos_a += 1
                    if pos_a == n:
                        pos_a = 0
                if noisy:
                    bits = _noise_draw(k1, k2, 2 * steps)
                    level_d = bits & noise_mask
                    level_t = (bits >> NOISE_BITS) & noise_mask
                    level_l = (bits >> (2 * NOISE_BITS)) & noise_mask
                d, lat, c, s = (distance[0, g, level_d], lateral[0, g, level_l],
                                cos_half[0, g, level_t], sin_half[0, g, level_t])
                if transitions and g != prev_a:
                    d, lat, c, s = _first_cycle(d, lat, c, s, first_d[0, prev_a, g],
                                                first_l[0, prev_a, g], first_c[0, prev_a, g],
                                                first_s[0, prev_a, g])
                prev_a = g
                dxa, dya, hxa, hya = _move(d, lat, c, s, hxa, hya)
            if present_b:
                cb, gap_b, restart = _switch_cycle(cb, pend_b, gap_b, after_b)
                if restart:
                    pos_b = 0
                pend_b = False
                n = len_b[ib, cb]
                g = 0
                if n > 0:
                    g = seq_b[ib, cb, pos_b]
                    pos_b += 1
                    if pos_b == n:
                        pos_b = 0
                if noisy:
                    bits = _noise_draw(k1, k2, 2 * steps + 1)
                    level_d = bits & noise_mask
                    level_t = (bits >> NOISE_BITS) & noise_mask
                    level_l = (bits >> (2 * NOISE_BITS)) & noise_mask
                d, lat, c, s = (distance[1, g, level_d], lateral[1, g, level_l],
                                cos_half[1, g, level_t], sin_half[1, g, level_t])
                if transitions and g != prev_b:
                    d, lat, c, s = _first_cycle(d, lat, c, s, first_d[1, prev_b, g],
                                                first_l[1, prev_b, g], first_c[1, prev_b, g],
                                                first_s[1, prev_b, g])
                prev_b = g
                dxb, dyb, hxb, hyb = _move(d, lat, c, s, hxb, hyb)
            (box_x1, box_y1, xa, ya, hxa, hya, pushed_a, moved_a,
             xb, yb, hxb, hyb, pushed_b, moved_b) = _resolve_step(
                xa, ya, dxa, dya, hxa, hya, sa, present_a, xb, yb, dxb, dyb, hxb, hyb, sb,
                present_b, box_x, box_y, h, min_d2, rules)
            steps += 1
            if after_a > 0 and present_a:
                pend_a = pushed_a or moved_a or _bumper_closed(xa, ya, box_x1, box_y1, reach)
            if after_b > 0 and present_b:
                pend_b = pushed_b or moved_b or _bumper_closed(xb, yb, box_x1, box_y1, reach)
            if not (pushed_a or pushed_b or moved_a or moved_b):
                # No contact (the common case): the box stays, nobody was put back, E is kept.
                if present_a and _outside(xa, ya, size):
                    break
                if present_b and _outside(xb, yb, size):
                    break
                continue
            box_x = box_x1
            box_y = box_y1
            joint = pushed_a and pushed_b
            if joint:
                joints += 1
            if present_a:
                if pushed_a:
                    pushes_a += 1
                    if joint:
                        ea, sa = 0, 1.0
                    else:
                        ea, sa = ea + 1, sa * 0.5
                if after_a == 0:
                    pend_a = moved_a or pushed_a
            if present_b:
                if pushed_b:
                    pushes_b += 1
                    if joint:
                        eb, sb = 0, 1.0
                    else:
                        eb, sb = eb + 1, sb * 0.5
                if after_b == 0:
                    pend_b = moved_b or pushed_b
            if _outside(box_x, box_y, size):
                break
            if present_a and _outside(xa, ya, size):
                break
            if present_b and _outside(xb, yb, size):
                break
        fitness[i] = _trial_fitness(box_x, box_y, stage, 0 if present_a else 1, size,
                                    box0_x, box0_y)
        steps_out[i] = steps
        row = state[i]
        row[0], row[1] = box_x, box_y
        row[2], row[3], row[4], row[5] = xa, ya, hxa, hya
        row[6], row[7], row[8] = ea, ca, pushes_a
        row[9], row[10], row[11], row[12] = xb, yb, hxb, hyb
        row[13], row[14], row[15] = eb, cb, pushes_b
        row[16] = joints
    return trial


_trial = numba.njit(cache=True)(_make_trial(_SALT))


def _make_runners(salt):
    def run_parallel(seq_a, len_a, seq_b, len_b, index_a, index_b, present_a, present_b, stage,
                     motion, first, transitions, noise_mask, noise_key, trial_ids, rules,
                     geometry, regain, max_steps, fitness, steps, state):
        if salt < 0:
            return
        for i in numba.prange(index_a.shape[0]):
            _trial(i, seq_a, len_a, seq_b, len_b, index_a, index_b, present_a, present_b,
                   stage, motion, first, transitions, noise_mask, noise_key, trial_ids, rules,
                   geometry, regain, max_steps, fitness, steps, state)

    def run_serial(seq_a, len_a, seq_b, len_b, index_a, index_b, present_a, present_b, stage,
                   motion, first, transitions, noise_mask, noise_key, trial_ids, rules,
                   geometry, regain, max_steps, fitness, steps, state):
        if salt < 0:
            return
        for i in range(index_a.shape[0]):
            _trial(i, seq_a, len_a, seq_b, len_b, index_a, index_b, present_a, present_b,
                   stage, motion, first, transitions, noise_mask, noise_key, trial_ids, rules,
                   geometry, regain, max_steps, fitness, steps, state)
    return run_parallel, run_serial


_run_parallel, _run_serial = _make_runners(_SALT)
_run_parallel = numba.njit(parallel=True, cache=True)(_run_parallel)
_run_serial = numba.njit(cache=True)(_run_serial)


@dataclasses.dataclass(frozen=True)
class BatchResult:
    """Outcome of N trials: fitness (N,) float64, steps (N,) int64, final state (N, fields)."""

    fitness: np.ndarray
    steps: np.ndarray
    state: np.ndarray

    def field(self, name):
        """Column `name` of the final state (one of STATE_FIELDS), e.g. 'box_x', 'a_pushes'."""
        return self.state[:, _FIELD[name]]


def reference_state(arena):
    """The final state of a reference model.ArenaModel in BatchResult.state's layout."""
    row = [arena.box_x, arena.box_y]
    for name in arena_config.ROBOTS:
        r = arena.robots[name]
        row += [r.x, r.y, r.hx, r.hy, r.endurance, r.cycle, r.pushes]
    row.append(arena.joint_pushes)
    return np.array(row, dtype=np.float64)


class BatchEvaluator:
    """Evaluate many trials at once with the compiled kernel.

    Chromosomes are uint8 arrays (N, C, 9, F) of one layout (genes.Layout; a single (C, 9, F)
    chromosome is broadcast); a speed layout needs tables with a speed axis. A regain layout's
    robot senses contact by the bumper's rule, as model.ArenaModel's does.
    With index arrays, genes are populations and trial i pairs genes_a[index_a[i]] with
    genes_b[index_b[i]], so all k^2 pairs need no copies. `trials` counts trials evaluated.

    table: one GaitTable (or name) for both robots, or one per robot (a pair, or {'a', 'b'});
    None: the default table. `noisy`: execution noise is on (config.execution_noise > 0 and a
    table has a spread); the trials then take a noise key (see run).
    """

    def __init__(self, config=None, table=None):
        self.config = arena_config.ArenaConfig() if config is None else config
        if not isinstance(self.config, arena_config.ArenaConfig):
            raise ValueError(f'config must be an ArenaConfig, got {type(config).__name__}')
        self.tables = gait_tables.robot_tables(table)
        self.table = self.tables[0]
        motion = gait_tables.motion_arrays(self.tables, self.config.execution_noise)
        # one array each for the steady and the first cycles: fewer kernel arguments
        self._motion = np.ascontiguousarray(np.stack(
            [motion.distance, motion.cos_half, motion.sin_half, motion.lateral]))
        self._first = np.ascontiguousarray(np.stack(
            [motion.first_distance, motion.first_lateral, motion.first_cos, motion.first_sin]))
        self._transitions = bool(motion.transitions)
        self._noise_mask = motion.noise_mask
        self.noisy = self._noise_mask > 0
        self._rules = self.config.contact_rules
        cfg = self.config
        geometry = [cfg.arena_size, cfg.half_box, cfg.robot_diameter * cfg.robot_diameter,
                    cfg.box_start[0], cfg.box_start[1]]
        for name in arena_config.ROBOTS:
            x, y, angle = cfg.start(name)
            geometry += [x, y, *poses.heading_vector(angle)]
        geometry.append(cfg.half_box + arena_config.BUMPER_REACH)
        self._geometry = np.array(geometry, dtype=np.float64)
        self._absent = (np.zeros((1, genes.CYCLES, SEQUENCE_MAX), np.uint8),
                        np.zeros((1, genes.CYCLES), np.int64))
        self.trials = 0

    def evaluate_team(self, genes_a, genes_b, index_a=None, index_b=None, noise_key=None,
                      trial_ids=None):
        """Stage-2 team fitness of each trial, float64 (N,)."""
        return self.run(genes_a, genes_b, index_a, index_b, stage=arena_config.STAGE_TEAM,
                        noise_key=noise_key, trial_ids=trial_ids).fitness

    def evaluate_solo(self, genes, robot='a', index=None, noise_key=None, trial_ids=None):
        """Stage-1 fitness of each chromosome run alone as robot 'a' or 'b', float64 (N,)."""
        robot = arena_config.robot_name(robot)
        if robot == 'a':
            return self.run(genes, None, index, None, stage=arena_config.STAGE_APPROACH,
                            noise_key=noise_key, trial_ids=trial_ids).fitness
        return self.run(None, genes, None, index, stage=arena_config.STAGE_APPROACH,
                        noise_key=noise_key, trial_ids=trial_ids).fitness

    def run(self, genes_a, genes_b, index_a=None, index_b=None, stage=arena_config.STAGE_TEAM,
            noise_key=None, trial_ids=None):
        """Run the trials and return a BatchResult. Stage 1: exactly one of genes_a, genes_b
        is None (that robot is absent).

        With execution noise, trial i runs with noise key (*noise_key, trial_ids[i]), the same
        key as model.ArenaModel(noise_key=...) takes: noise_key = (seed, stream, generation),
        default (0, 0, 0); trial_ids default 0..N-1. Give trial_ids when a batch is split, so
        every trial keeps its noise.
        """
        if stage not in (arena_config.STAGE_APPROACH, arena_config.STAGE_TEAM):
            raise ValueError(f'stage = {stage!r} is out of range: 1 (robot alone) or 2 (team)')
        if stage == arena_config.STAGE_TEAM and (genes_a is None or genes_b is None):
            raise ValueError('stage 2 needs both genes_a and genes_b')
        if stage == arena_config.STAGE_APPROACH and (genes_a is None) == (genes_b is None):
            raise ValueError('stage 1 runs one robot alone: give exactly one of genes_a, genes_b')
        side_a = _side(genes_a, index_a, 'genes_a', 'index_a', self.tables)
        side_b = _side(genes_b, index_b, 'genes_b', 'index_b', self.tables)
        n = _batch_size(side_a, side_b)
        seq_a, len_a, idx_a = self._prepare(side_a, n)
        seq_b, len_b, idx_b = self._prepare(side_b, n)
        key, ids = _NO_KEY, _NO_IDS     # without noise the kernel reads neither
        if noise_key is not None:
            key = execution_noise.check_noise_key((*noise_key, 0))[:3]
        if self.noisy or trial_ids is not None:
            ids = _trial_ids(trial_ids, n)
        fitness = np.empty(n, np.float64)
        steps = np.empty(n, np.int64)
        state = np.empty((n, len(STATE_FIELDS)), np.float64)
        run = _run_serial if n < SERIAL_BELOW else _run_parallel
        regain = np.array([0 if side is None else genes.layout_of(side[0]).regain_after
                           for side in (side_a, side_b)], np.int64)
        run(seq_a, len_a, seq_b, len_b, idx_a, idx_b, genes_a is not None, genes_b is not None,
            int(stage), self._motion, self._first, self._transitions, self._noise_mask, key,
            ids, self._rules, self._geometry, regain, self.config.max_steps, fitness, steps,
            state)
        self.trials += n
        return BatchResult(fitness, steps, state)

    def _prepare(self, side, n):
        if side is None:
            return (*self._absent, np.zeros(n, np.int64))
        chromosomes, index = side
        sequence, length = expand_cycles(chromosomes)
        if index is None:
            if chromosomes.shape[0] == 1:
                index = np.zeros(n, np.int64)
            else:
                index = np.arange(n, dtype=np.int64)
        return sequence, length, index

    def warmup(self):
        """Compile (or load from numba's cache) every kernel variant now, not on first use."""
        zeros = np.zeros((SERIAL_BELOW,) + genes.GENOME_SHAPE, np.uint8)
        self.run(zeros, zeros)
        self.run(zeros[:1], zeros[:1])
        self.run(zeros, None, stage=arena_config.STAGE_APPROACH)
        self.run(zeros[:1], None, stage=arena_config.STAGE_APPROACH)
        self.trials = 0


_NO_KEY = (0, 0, 0)
_NO_IDS = np.zeros(0, np.int64)


def _trial_ids(trial_ids, n):
    if trial_ids is None:
        return np.arange(n, dtype=np.int64)
    ids = np.asarray(trial_ids)
    if ids.shape != (n,) or ids.dtype.kind not in 'iu':
        raise ValueError(f'trial_ids must be {n} integers (one per trial), got '
                         f'{ids.dtype} of shape {ids.shape}')
    if n and (ids.min() < 0 or ids.max() > kernel_helpers.MASK32):
        raise ValueError(f'trial_ids must lie in 0..{kernel_helpers.MASK32}')
    return np.ascontiguousarray(ids, dtype=np.int64)


def _side(chromosomes, index, field, index_field, tables):
    if chromosomes is None:
        if index is not None:
            raise ValueError(f'{index_field} given without {field}')
        return None
    chromosomes = genes.validate_genes(chromosomes, field)
    layout = genes.layout_of(chromosomes)
    gait_tables.check_tables_run(tables, layout, field)
    if chromosomes.ndim == 3:
        chromosomes = chromosomes[np.newaxis]
    elif chromosomes.ndim != 4:
        raise ValueError(f'{field} must have shape (N, {", ".join(map(str, layout.shape))}) or '
                         f'{layout.shape}, got {chromosomes.shape}')
    chromosomes = np.ascontiguousarray(chromosomes)
    if chromosomes.shape[0] == 0:
        raise ValueError(f'{field} holds no chromosomes')
    if index is not None:
        index = np.asarray(index)
        if index.ndim != 1 or index.dtype.kind not in 'iu':
            raise ValueError(f'{index_field} must be a 1-D integer array, got '
                             f'{index.dtype} of shape {index.shape}')
        k = chromosomes.shape[0]
        if index.size and (index.min() < 0 or index.max() >= k):
            bad = int(index[(index < 0) | (index >= k)][0])
            raise ValueError(f'{index_field} holds {bad}, out of range 0..{k - 1} ({field} '
                             f'has {k})')
        index = np.ascontiguousarray(index, dtype=np.int64)
    return chromosomes, index


def _batch_size(*sides):
    sizes = []
    for side in sides:
        if side is None:
            continue
        chromosomes, index = side
        sizes.append((len(index), True) if index is not None else (chromosomes.shape[0], False))
    indexed = {n for n, has_index in sizes if has_index}
    if len(indexed) > 1:
        raise ValueError(f'index_a and index_b must have the same length, got {sorted(indexed)}')
    if indexed:
        n = indexed.pop()
        for size, has_index in sizes:
            if not has_index and size not in (1, n):
                raise ValueError(f'genes without an index must hold 1 or {n} chromosomes '
                                 f'(the index length), got {size}')
        return n
    plain = {n for n, _ in sizes}
    if len(plain) > 1 and 1 in plain:
        plain.discard(1)
    if len(plain) > 1:
        raise ValueError(f'genes_a and genes_b must hold the same number of chromosomes (or '
                         f'one), got {sorted(plain)}')
    return plain.pop()

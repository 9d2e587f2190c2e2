"""The kernel's helpers: plain float and integer functions of numbers that numba compiles
unchanged in batch.py, and that the reference model (model.py) calls as they are. So the two do
the same float operations in the same order (only + - * /, comparisons and, for the box load,
sqrt, which IEEE 754 rounds exactly; the gaits' cos/sin are computed once, in GaitTable, and
execution noise draws from precomputed levels with an integer hash). This file is the numba
contract: exactly the functions of KERNEL_HELPERS, and the constants they read.
"""
import math

from .arena_config import STAGE_APPROACH

INF = math.inf
AXIS_NONE = -1                # box_entry: the path does not enter the box
MASK32 = 0xFFFFFFFF


# --------------------------------------------------------------------------------------------
# Geometry of one step

def move(distance, lateral, cos_half, sin_half, hx, hy):
    """One gait cycle from heading (hx, hy): turn half, walk `distance` (and `lateral` to the
    left of that heading), turn the other half.

    Returns the displacement (dx, dy) and the new heading vector.
    """
    ux = hx * cos_half - hy * sin_half
    uy = hx * sin_half + hy * cos_half
    return (distance * ux - lateral * uy, distance * uy + lateral * ux,
            ux * cos_half - uy * sin_half, ux * sin_half + uy * cos_half)


def first_cycle(distance, lateral, cos_half, sin_half, d_distance, d_lateral, d_cos, d_sin):
    """A gait's first cycle after another gait (or from rest): its steady cycle's motion with
    the transition's differences added, the turn's half rotated by (d_cos, d_sin)."""
    return (distance + d_distance, lateral + d_lateral,
            cos_half * d_cos - sin_half * d_sin, sin_half * d_cos + cos_half * d_sin)


def robots_collide(xa, ya, xa1, ya1, xb, yb, xb1, yb1, min_d2):
    """True if the step from (xa, ya), (xb, yb) to (xa1, ya1), (xb1, yb1) leaves the two centres
    closer than the diameter (min_d2 = d^2).

    A pair that already overlaps (only if it started or was placed so) may still move apart:
    the step is refused only if it also brings the centres closer.
    """
    ex = xa1 - xb1
    ey = ya1 - yb1
    new2 = ex * ex + ey * ey
    if new2 >= min_d2:
        return False
    ox = xa - xb
    oy = ya - yb
    return new2 < ox * ox + oy * oy


def box_entry(x0, y0, dx, dy, lo_x, hi_x, lo_y, hi_y):
    """Where the straight path (x0, y0) -> (x0 + dx, y0 + dy) enters the box's interior.

    Returns (axis, sign, force): axis 0 (an x face) or 1 (a y face), AXIS_NONE if the path
    does not enter; sign +1/-1 is the push direction along that axis (the face's inward
    normal); force is how far the path's end lies past the face along the normal (the robot's
    would-be full force F). Starting on a face and moving inward enters; moving along a face or
    grazing a corner does not. At a corner entered exactly diagonally, the x face wins.
    """
    if dx == 0.0 and dy == 0.0:
        return AXIS_NONE, 0, 0.0
    x1 = x0 + dx
    y1 = y0 + dy
    if dx >= 0.0:
        x_min, x_max = x0, x1
    else:
        x_min, x_max = x1, x0
    if dy >= 0.0:
        y_min, y_max = y0, y1
    else:
        y_min, y_max = y1, y0
    if x_max <= lo_x or x_min >= hi_x or y_max <= lo_y or y_min >= hi_y:
        return AXIS_NONE, 0, 0.0
    if dx > 0.0:
        tx_in = (lo_x - x0) / dx
        tx_out = (hi_x - x0) / dx
    elif dx < 0.0:
        tx_in = (hi_x - x0) / dx
        tx_out = (lo_x - x0) / dx
    else:
        tx_in = -INF
        tx_out = INF
    if dy > 0.0:
        ty_in = (lo_y - y0) / dy
        ty_out = (hi_y - y0) / dy
    elif dy < 0.0:
        ty_in = (hi_y - y0) / dy
        ty_out = (lo_y - y0) / dy
    else:
        ty_in = -INF
        ty_out = INF
    t_in = tx_in if tx_in >= ty_in else ty_in
    t_out = tx_out if tx_out <= ty_out else ty_out
    if t_in >= t_out or t_out <= 0.0 or t_in >= 1.0:
        return AXIS_NONE, 0, 0.0
    if tx_in >= ty_in:
        if dx > 0.0:
            return 0, 1, x1 - lo_x
        return 0, -1, hi_x - x1
    if dy > 0.0:
        return 1, 1, y1 - lo_y
    return 1, -1, hi_y - y1


def push_box(axis_a, sign_a, force_a, scale_a, axis_b, sign_b, force_b, scale_b, load):
    """The box's move (mx, my) from this step's pushes.

    axis, sign, force: each robot's box_entry (axis AXIS_NONE: it does not push); scale: 2^-E
    of a lone pusher; load: the box's sliding friction as a share of one robot's stall thrust
    (box_load, 0 <= load < 1; 0 = off). doc/model.md gives the rules: joint and lone pushes in
    "Box contact, pushing and endurance", the box load's force-speed formulas in "Model
    options" (`box_load`).
    """
    mx = 0.0
    my = 0.0
    if axis_a != AXIS_NONE and axis_b != AXIS_NONE:
        if axis_a == axis_b and sign_a == sign_b:
            m = force_a if force_a >= force_b else force_b
            if load > 0.0:
                low = force_b if force_a >= force_b else force_a
                m = m * (1.0 - load)
                if m < low:
                    # the slower pusher keeps up with the box: both share its friction
                    m = (2.0 - load) * force_a * force_b / (force_a + force_b)
            m = sign_a * m
            if axis_a == 0:
                mx = m
            else:
                my = m
            return mx, my
        if load > 0.0 and axis_a != axis_b:
            norm = math.sqrt(force_a * force_a + force_b * force_b)
            force_a = force_a * (1.0 - load * force_a / norm)
            force_b = force_b * (1.0 - load * force_b / norm)
        if axis_a == 0:
            mx = sign_a * force_a
        else:
            my = sign_a * force_a
        if axis_b == 0:
            mx = mx + sign_b * force_b
        else:
            my = my + sign_b * force_b
        if load > 0.0 and axis_a == axis_b:
            mx = mx * (1.0 - load)
            my = my * (1.0 - load)
        return mx, my
    if axis_a != AXIS_NONE:
        m = force_a * scale_a
        if load > 0.0:
            m = m * (1.0 - load)
        m = sign_a * m
        if axis_a == 0:
            mx = m
        else:
            my = m
    elif axis_b != AXIS_NONE:
        m = force_b * scale_b
        if load > 0.0:
            m = m * (1.0 - load)
        m = sign_b * m
        if axis_b == 0:
            mx = m
        else:
            my = m
    return mx, my


def place_pusher(x, y, axis, sign, lo_x, hi_x, lo_y, hi_y):
    """Final position of a robot that pushed, from its walked end (x, y) and the moved box.

    It keeps its slid (tangential) coordinate and stops on the pushed face, or short of it if
    the box moved away faster than it walked (a joint push on one face): a robot is never
    carried further than it walked.
    """
    if axis == 0:
        if sign > 0:
            return (lo_x if x > lo_x else x), y
        return (hi_x if x < hi_x else x), y
    if sign > 0:
        return x, (lo_y if y > lo_y else y)
    return x, (hi_y if y < hi_y else y)


def put_back(x, y, lo_x, hi_x, lo_y, hi_y):
    """A robot left strictly inside the moved box goes to its nearest face: (x, y, moved).

    Ties go to the first of left, right, bottom, top.
    """
    if not (lo_x < x and x < hi_x and lo_y < y and y < hi_y):
        return x, y, False
    best = x - lo_x
    face = 0
    if hi_x - x < best:
        best = hi_x - x
        face = 1
    if y - lo_y < best:
        best = y - lo_y
        face = 2
    if hi_y - y < best:
        face = 3
    if face == 0:
        return lo_x, y, True
    if face == 1:
        return hi_x, y, True
    if face == 2:
        return x, lo_y, True
    return x, hi_y, True


def contact_slide(x0, y0, dx, dy, x1, y1, axis, sign, force, pushing, mx, my, friction, held):
    """Where along the face a robot in contact with it ends, from its start (x0, y0), walk
    (dx, dy), its place (x1, y1) on the moved face, its depth `force` past the face and the
    box's move (mx, my).

    axis, sign: the face, as box_entry gives it; pushing: the robot pushed this step; friction:
    face_friction mu (0 = off); held: > 0 for pusher_pace held (it applies to pushers only).
    doc/model.md, "Model options" (`pusher_pace`, `face_friction`), gives the rules of the
    slide. Returns (x1, y1) with the tangential coordinate replaced.
    """
    if axis == 0:
        n0, n1, t0, dn, dt, mt = x0, x1, y0, sign * dx, dy, my
    else:
        n0, n1, t0, dn, dt, mt = y0, y1, x0, sign * dy, dx, mx
    walked = dt * force / dn              # the sideways walk while in contact
    if held > 0.0 and pushing:
        progress = sign * (n1 - n0) - (dn - force)   # normal progress past the entry point
        if progress < force:
            walked = dt * (progress if progress > 0.0 else 0.0) / dn
    if friction > 0.0:
        slip = walked - mt
        limit = friction * force
        if slip > limit:
            slip = slip - limit
        elif slip < -limit:
            slip = slip + limit
        else:
            slip = 0.0
        walked = mt + slip
    t1 = t0 + (dt - dt * force / dn) + walked
    if axis == 0:
        return x1, t1
    return t1, y1


def turn_to_face(hx, hy, axis, sign, cos_turn, sin_turn):
    """Heading of a robot pressing a face, turned toward the face's inward normal by the
    contact turn (cos_turn, sin_turn), or onto the normal when it is closer than that."""
    nx = 0.0
    ny = 0.0
    if axis == 0:
        nx = 1.0 * sign
    else:
        ny = 1.0 * sign
    if hx * nx + hy * ny >= cos_turn:
        return nx, ny
    if hx * ny - hy * nx >= 0.0:       # the normal lies counter-clockwise of the heading
        return hx * cos_turn - hy * sin_turn, hx * sin_turn + hy * cos_turn
    return hx * cos_turn + hy * sin_turn, hy * cos_turn - hx * sin_turn


def _oblique(dx, dy, axis, cos2):
    """True if the walk (dx, dy) into a face of `axis` is more than the oblique threshold
    (cos2 = its cos^2, 0 = off) from the face's normal: the robot then slides instead."""
    if cos2 <= 0.0:
        return False
    dn = dx if axis == 0 else dy
    return dn * dn < cos2 * (dx * dx + dy * dy)


def resolve_step(xa, ya, dxa, dya, hxa, hya, scale_a, present_a,
                 xb, yb, dxb, dyb, hxb, hyb, scale_b, present_b, box_x, box_y, h, min_d2,
                 rules):
    """One step of both robots against the box and each other, from their start positions,
    displacements, headings after the gait cycle and 2^-E; rules = ArenaConfig.contact_rules.

    The step is first resolved as if the robots could not touch each other: box entries (the
    box as it was at the start; a walk more oblique than the threshold slides instead of
    pushing), the push (with the box load), robots in contact placed on the moved faces (their
    slide along the face by the pace and friction rules), robots left inside the box put back,
    the contact turn. The robot-robot rule then judges the final positions (a pusher's walked
    end lies inside the box): if refused, both translations are cancelled, so nobody enters the
    box and it stays. An absent robot neither moves nor blocks.
    Returns (box_x, box_y, xa, ya, hxa, hya, pushed_a, touched_a, xb, ..., touched_b); touched:
    in contact without pushing (slid along a face, or put back by the box).
    """
    cos2, cos_turn, sin_turn, friction, held, load = rules
    lo_x = box_x - h
    hi_x = box_x + h
    lo_y = box_y - h
    hi_y = box_y + h
    axis_a, sign_a, force_a = AXIS_NONE, 0, 0.0
    axis_b, sign_b, force_b = AXIS_NONE, 0, 0.0
    if present_a:
        axis_a, sign_a, force_a = box_entry(xa, ya, dxa, dya, lo_x, hi_x, lo_y, hi_y)
    if present_b:
        axis_b, sign_b, force_b = box_entry(xb, yb, dxb, dyb, lo_x, hi_x, lo_y, hi_y)
    push_a = axis_a != AXIS_NONE and not _oblique(dxa, dya, axis_a, cos2)
    push_b = axis_b != AXIS_NONE and not _oblique(dxb, dyb, axis_b, cos2)
    xa1 = xa + dxa
    ya1 = ya + dya
    xb1 = xb + dxb
    yb1 = yb + dyb
    hxa1 = hxa
    hya1 = hya
    hxb1 = hxb
    hyb1 = hyb
    box_x1 = box_x
    box_y1 = box_y
    moved_a = False
    moved_b = False
    # Only a contact can move the box or place a robot.
    if axis_a != AXIS_NONE or axis_b != AXIS_NONE:
        mx, my = push_box(axis_a if push_a else AXIS_NONE, sign_a, force_a, scale_a,
                          axis_b if push_b else AXIS_NONE, sign_b, force_b, scale_b, load)
        box_x1 = box_x + mx
        box_y1 = box_y + my
        lo_x = box_x1 - h
        hi_x = box_x1 + h
        lo_y = box_y1 - h
        hi_y = box_y1 + h
        slide = held > 0.0 or friction > 0.0
        if present_a:
            if axis_a != AXIS_NONE:
                xa1, ya1 = place_pusher(xa1, ya1, axis_a, sign_a, lo_x, hi_x, lo_y, hi_y)
                if slide:
                    xa1, ya1 = contact_slide(xa, ya, dxa, dya, xa1, ya1, axis_a, sign_a,
                                             force_a, push_a, mx, my, friction, held)
                if sin_turn > 0.0:
                    hxa1, hya1 = turn_to_face(hxa, hya, axis_a, sign_a, cos_turn, sin_turn)
            xa1, ya1, moved_a = put_back(xa1, ya1, lo_x, hi_x, lo_y, hi_y)
        if present_b:
            if axis_b != AXIS_NONE:
                xb1, yb1 = place_pusher(xb1, yb1, axis_b, sign_b, lo_x, hi_x, lo_y, hi_y)
                if slide:
                    xb1, yb1 = contact_slide(xb, yb, dxb, dyb, xb1, yb1, axis_b, sign_b,
                                             force_b, push_b, mx, my, friction, held)
                if sin_turn > 0.0:
                    hxb1, hyb1 = turn_to_face(hxb, hyb, axis_b, sign_b, cos_turn, sin_turn)
            xb1, yb1, moved_b = put_back(xb1, yb1, lo_x, hi_x, lo_y, hi_y)
    if present_a and present_b and robots_collide(xa, ya, xa1, ya1, xb, yb, xb1, yb1, min_d2):
        return (box_x, box_y, xa, ya, hxa, hya, False, False,
                xb, yb, hxb, hyb, False, False)
    touched_a = moved_a or (axis_a != AXIS_NONE and not push_a)
    touched_b = moved_b or (axis_b != AXIS_NONE and not push_b)
    return (box_x1, box_y1, xa1, ya1, hxa1, hya1, push_a, touched_a,
            xb1, yb1, hxb1, hyb1, push_b, touched_b)


def bumper_closed(x, y, box_x, box_y, reach):
    """True if a robot centred at (x, y) is within `reach` (half the box's side plus the
    bumper's reach) of the box's centre along both axes: the lab's bumper rule, at any
    heading. The regain layouts' contact (a contact of the model's own also closes it)."""
    dx = x - box_x
    dy = y - box_y
    if dx < 0.0:
        dx = -dx
    if dy < 0.0:
        dy = -dy
    return (dx if dx >= dy else dy) <= reach


def outside(x, y, size):
    """True if (x, y) has left the arena [0, size]^2."""
    return x < 0.0 or x > size or y < 0.0 or y > size


def trial_fitness(box_x, box_y, stage, scorer, size, start_x, start_y):
    """Fitness of the box's final centre (box_x, box_y), held to [0, size] in each axis.

    stage: STAGE_APPROACH scores one robot alone, scorer 0 (robot A) or 1 (robot B); any other
    stage scores the team. (start_x, start_y): the box's start. doc/model.md, "Fitness", gives
    the formulas.
    """
    cx = 0.0 if box_x < 0.0 else (size if box_x > size else box_x)
    cy = 0.0 if box_y < 0.0 else (size if box_y > size else box_y)
    if stage == STAGE_APPROACH:
        if scorer == 0:
            return cy if cy > start_y else 0.0
        return cx if cx > start_x else 0.0
    if cx > start_x and cy > start_y:
        return (cx - start_x) * (cy - start_y)
    return 0.0


# --------------------------------------------------------------------------------------------
# Execution noise: a counter-based generator of integer operations only

def _mul32(x, c):
    """x * c mod 2^32 for 0 <= x, c < 2^32, in pieces below 2^50, so that numba's int64 and
    Python's ints give the same bits."""
    return (x * (c & 0xFFFF) + (((x * (c >> 16)) & 0xFFFF) << 16)) & MASK32


def mix32(x):
    """A 32-bit integer hash of the low 32 bits of x (Wellons' lowbias32)."""
    x = x & MASK32
    x = x ^ (x >> 16)
    x = _mul32(x, 0x7FEB352D)
    x = x ^ (x >> 15)
    x = _mul32(x, 0x846CA68B)
    return x ^ (x >> 16)


def noise_stream(seed, stream, generation, trial):
    """The two 32-bit keys of one trial's execution noise, from (seed, stream, generation,
    trial), each below 2^32, hashed in two independent chains (a 64-bit key)."""
    k1 = mix32(mix32(mix32(mix32(seed) ^ stream) ^ generation) ^ trial)
    k2 = mix32(mix32(mix32(mix32(seed ^ 0x9E3779B9) ^ stream ^ 0x85EBCA6B)
                     ^ generation ^ 0xC2B2AE35) ^ trial ^ 0x27D4EB2F)
    return k1, k2


def noise_draw(k1, k2, counter):
    """Counter-based draw: 32 random bits (0..2^32 - 1) for draw `counter` (>= 0) of the trial
    keyed (k1, k2), noise_stream's keys. doc/model.md, "Noise, reproducibly", gives the counter
    of each robot and step and the bits that pick its levels (distance, turn, lateral)."""
    return mix32(k1 ^ mix32(k2 ^ counter))



# Functions numba compiles for the kernel; batch.py keys its compiled cache on their source.
KERNEL_HELPERS = (move, first_cycle, robots_collide, box_entry, push_box, place_pusher,
                  contact_slide, turn_to_face, _oblique, put_back, resolve_step, bumper_closed,
                  outside,
                  trial_fitness, _mul32, mix32, noise_stream, noise_draw)

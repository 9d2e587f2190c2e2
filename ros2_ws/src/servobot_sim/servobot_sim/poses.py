"""Pose arithmetic every package shares: heading vectors, angle wrapping, one gait cycle's
motion between two poses, and quaternions about z. Poses are (x, y, heading): arena units and
radians counter-clockwise from +x. No numba, no rclpy.
"""
import math


def heading_vector(angle):
    """Unit heading vector of `angle` radians; exact along the axes, so +y is (0.0, 1.0)."""
    c, s = math.cos(angle), math.sin(angle)
    if abs(c) < 1e-12:
        return 0.0, math.copysign(1.0, s)
    if abs(s) < 1e-12:
        return math.copysign(1.0, c), 0.0
    return c, s


def heading_angle(hx, hy):
    """Heading in (-pi, pi] of a heading vector (for display only; the model keeps vectors)."""
    angle = math.atan2(hy, hx)
    return math.pi if angle == -math.pi else angle


def wrap_angle(angle):
    """An angle in radians wrapped to (-pi, pi]."""
    wrapped = math.atan2(math.sin(angle), math.cos(angle))
    return math.pi if wrapped == -math.pi else wrapped


def cycle_motion(start, end):
    """(distance, turn_deg, lateral) of one gait cycle from pose `start` to pose `end`.

    As servobot_sim moves a robot (half the turn, the distance, the other half): turn is the
    heading change; distance the displacement along the cycle's mean heading (its least-squares
    fit); lateral what that model cannot hold (to the left, units).
    """
    x0, y0, h0 = start
    x1, y1, h1 = end
    turn = wrap_angle(h1 - h0)
    mid = h0 + turn / 2
    dx, dy = x1 - x0, y1 - y0
    distance = dx * math.cos(mid) + dy * math.sin(mid)
    lateral = -dx * math.sin(mid) + dy * math.cos(mid)
    return distance, math.degrees(turn), lateral


def yaw_quaternion(heading):
    """(x, y, z, w) of a rotation by `heading` radians about z."""
    return 0.0, 0.0, math.sin(heading / 2.0), math.cos(heading / 2.0)


def yaw_of(orientation):
    """Heading (rad) of a quaternion rotating about z (other components tolerated)."""
    q = orientation
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))

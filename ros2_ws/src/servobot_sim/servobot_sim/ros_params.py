"""Parameter checks shared by the workspace's nodes (no rclpy import: it only reads a node)."""
import difflib

ROS_PARAMETERS = ('use_sim_time',)


def unknown_parameter_error(node, declared):
    """One line naming a --ros-args -p override that `node` never declared, or None.

    rclpy keeps a node's overrides in Node._parameter_overrides (Jazzy and Kilted); an rclpy
    without it is not checked rather than broken.
    """
    overrides = getattr(node, '_parameter_overrides', None)
    if not isinstance(overrides, dict):
        return None
    declared = list(declared)
    for name in sorted(overrides):
        if name in ROS_PARAMETERS or name in declared or node.has_parameter(name):
            continue
        close = difflib.get_close_matches(name, declared, n=1)
        hint = f' (did you mean {close[0]!r}?)' if close else ''
        return f'unknown parameter {name!r}{hint}; parameters: {", ".join(declared)}'
    return None

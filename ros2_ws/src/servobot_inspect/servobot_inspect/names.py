"""ROS interface type names (no third-party imports: echo and list need no rosbags)."""
import re

from servobot_inspect.errors import DefinitionError

_NAME = r'[A-Za-z][A-Za-z0-9_]*'
_TYPE_NAME = re.compile(rf'^({_NAME})/(?:({_NAME})/)?({_NAME})$')


def normalize_type(msgtype):
    """'pkg/Type' or 'pkg/msg/Type' -> 'pkg/msg/Type'; DefinitionError for anything else."""
    match = _TYPE_NAME.match(msgtype or '')
    if not match:
        raise DefinitionError(
            f"type '{msgtype}' is not a ROS interface name (expected pkg/msg/Type)")
    package, namespace, name = match.groups()
    return f'{package}/{namespace or "msg"}/{name}'

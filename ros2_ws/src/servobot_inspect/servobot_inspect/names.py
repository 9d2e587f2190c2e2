"""ROS interface type names (no third-party imports: echo and list need no rosbags)."""
import re

from servobot_inspect.errors import DefinitionError

_NAME = r'[A-Za-z][A-Za-z0-9_]*'
_TYPE_NAME = re.compile(rf'^({_NAME})/(?:({_NAME})/)?({_NAME})$')


def normalize_type(msgtype, kind=None):
    """'pkg/Type' or 'pkg/NS/Type' -> 'pkg/NS/Type' (NS msg if not given); with kind ('msg',
    'srv' or 'action') NS must be that kind. DefinitionError for anything else."""
    match = _TYPE_NAME.match(msgtype or '')
    if not match or (kind and match.group(2) not in (None, kind)):
        expected = f'pkg/{kind or "msg"}/Type'
        raise DefinitionError(f"type '{msgtype}' is not a ROS interface name (expected "
                              f'{expected})')
    package, namespace, name = match.groups()
    return f'{package}/{namespace or kind or "msg"}/{name}'

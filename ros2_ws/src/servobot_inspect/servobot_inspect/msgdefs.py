"""Complete message definitions, as rosbag2 embeds them in a bag, from the ament index.

A bag must carry, for each topic type, the type's own definition and every type it uses, so
that a reader without the packages installed (Foxglove, rosbags, a laptop without
servobot_msgs) can still decode it. rosbag2 writes them in the 'ros2msg' encoding: the .msg file
text of the type first, then each dependency's .msg text after a two-line delimiter
(80 '=' and 'MSG: pkg/msg/Type'). This module builds that text from the installed
share/<pkg>/msg/*.msg files (falling back to .idl, 'ros2idl', as rosbag2 does) and the RIHS01
hash that a reader recomputes from it. No rclpy here.
"""
import json
import os
import pathlib
import re

from rosbags.interfaces import Nodetype
from rosbags.typesys import Stores, get_types_from_idl, get_types_from_msg, get_typestore

from servobot_inspect.errors import DefinitionError
from servobot_inspect.names import normalize_type

SEPARATOR = '=' * 80
_IDL_INCLUDE = re.compile(r'^#include\s+["<]([A-Za-z0-9_/]+)\.idl[">][ \t]*$', re.MULTILINE)
_MAX_DEPTH = 50


def ament_prefixes():
    """The ament prefixes of this environment, in AMENT_PREFIX_PATH order."""
    return [p for p in os.environ.get('AMENT_PREFIX_PATH', '').split(os.pathsep) if p]


def _nested_types(fields):
    """Names of the message types a parsed field list refers to, in field order."""
    out = []
    for _, (node, args) in fields:
        if node in (Nodetype.ARRAY, Nodetype.SEQUENCE):
            node, args = args[0]
        if node == Nodetype.NAME and args not in out:
            out.append(args)
    return out


class Definition:
    """One topic type's complete definition: what a bag's schema record holds."""

    def __init__(self, msgtype, encoding, text, rihs01, source):
        self.msgtype = msgtype    # 'pkg/msg/Type'
        self.encoding = encoding  # 'ros2msg' or 'ros2idl'
        self.text = text          # the type's definition followed by its dependencies
        self.rihs01 = rihs01      # RIHS01 hash a reader recomputes from `text`
        self.source = source      # where the text came from: a file path, or 'rosbags'

    def __repr__(self):
        return f'Definition({self.msgtype!r}, {self.encoding!r}, from {self.source})'


def parse_definition(msgtype, encoding, text):
    """Parse a complete definition exactly as a bag reader does: {type: (consts, fields)}."""
    if encoding == 'ros2msg':
        return dict(get_types_from_msg(text, msgtype))
    if encoding == 'ros2idl':
        types = {}
        for part in text.split(SEPARATOR + '\n')[1:]:
            header, _, body = part.partition('\n')
            if not header.startswith('IDL: '):
                raise DefinitionError(f'{msgtype}: IDL section without an IDL: header')
            types.update(get_types_from_idl(body))
        return types
    raise DefinitionError(f"{msgtype}: unknown definition encoding '{encoding}'")


def definition_hash(msgtype, encoding, text):
    """The RIHS01 hash of `msgtype` as a reader computes it from the embedded text."""
    store = get_typestore(Stores.EMPTY)
    store.register(parse_definition(msgtype, encoding, text))
    return store.hash_rihs01(msgtype)


class DefinitionStore:
    """Finds and caches complete definitions for the types installed in the ament prefixes."""

    def __init__(self, prefixes=None):
        self.prefixes = list(ament_prefixes() if prefixes is None else prefixes)
        self._cache = {}
        self._files = {}

    def interface_file(self, msgtype, extension):
        """share/<pkg>/<ns>/<Type>.<extension> in the first prefix that has it, or None."""
        package, namespace, name = normalize_type(msgtype).split('/')
        key = (package, namespace, name, extension)
        if key not in self._files:
            self._files[key] = None
            for prefix in self.prefixes:
                path = pathlib.Path(prefix, 'share', package, namespace, f'{name}.{extension}')
                if path.is_file():
                    self._files[key] = path
                    break
        return self._files[key]

    def installed_hash(self, msgtype):
        """The RIHS01 hash that rosidl generated for `msgtype` (share/.../Type.json), or None."""
        path = self.interface_file(msgtype, 'json')
        if path is None:
            return None
        msgtype = normalize_type(msgtype)
        for entry in json.loads(path.read_text()).get('type_hashes', []):
            if entry.get('type_name') == msgtype:
                return entry.get('hash_string')
        return None

    def get(self, msgtype):
        """The complete Definition of `msgtype`; DefinitionError if it cannot be built."""
        msgtype = normalize_type(msgtype)
        if msgtype not in self._cache:
            self._cache[msgtype] = self._build(msgtype)
        return self._cache[msgtype]

    def _build(self, msgtype):
        if self.interface_file(msgtype, 'msg') is not None:
            try:
                text = self._msg_text(msgtype)
                return Definition(msgtype, 'ros2msg', text,
                                  definition_hash(msgtype, 'ros2msg', text),
                                  str(self.interface_file(msgtype, 'msg')))
            except DefinitionError:
                pass  # a dependency has no .msg: rosbag2 then falls back to IDL for the lot
        if self.interface_file(msgtype, 'idl') is not None:
            text = self._idl_text(msgtype)
            return Definition(msgtype, 'ros2idl', text,
                              definition_hash(msgtype, 'ros2idl', text),
                              str(self.interface_file(msgtype, 'idl')))
        # Not installed here: rosbags ships the standard types of each distribution.
        store = get_typestore(Stores.ROS2_KILTED)
        if msgtype in store.fielddefs:
            text, _ = store.generate_msgdef(msgtype, ros_version=2)
            return Definition(msgtype, 'ros2msg', text, store.hash_rihs01(msgtype), 'rosbags')
        raise DefinitionError(
            f"no definition for '{msgtype}': no share/.../{msgtype.split('/')[-1]}.msg or .idl "
            'in the ament prefixes (is its package built and sourced?)')

    def _read(self, msgtype, extension):
        path = self.interface_file(msgtype, extension)
        if path is None:
            raise DefinitionError(f'no {extension} file for {msgtype}')
        return path.read_text()

    def _msg_text(self, root):
        # The type's own text, then each dependency once, depth first, as rosbag2 does.
        seen = {root}
        parts = []

        def visit(msgtype, depth):
            if depth > _MAX_DEPTH:
                raise DefinitionError(f'{root}: definitions nest deeper than {_MAX_DEPTH}')
            text = self._read(msgtype, 'msg')
            try:
                fields = get_types_from_msg(text, msgtype)[msgtype][1]
            except Exception as err:  # rosbags raises its own TypesysError
                raise DefinitionError(f'{msgtype}: cannot parse its .msg: {err}') from None
            parts.append(text if not parts else f'\n{SEPARATOR}\nMSG: {msgtype}\n{text}')
            for dep in _nested_types(fields):
                if dep not in seen:
                    seen.add(dep)
                    visit(dep, depth + 1)

        visit(root, 0)
        return ''.join(parts)

    def _idl_text(self, root):
        seen = {root}
        parts = []

        def visit(msgtype, depth):
            if depth > _MAX_DEPTH:
                raise DefinitionError(f'{root}: definitions nest deeper than {_MAX_DEPTH}')
            text = self._read(msgtype, 'idl')
            # the included files follow in the same text; rosbags' IDL parser rejects #include
            parts.append(f'{SEPARATOR}\nIDL: {msgtype}\n{_IDL_INCLUDE.sub("", text)}')
            for dep in _IDL_INCLUDE.findall(text):
                if dep not in seen:
                    seen.add(dep)
                    visit(dep, depth + 1)

        visit(root, 0)
        return '\n'.join(parts)

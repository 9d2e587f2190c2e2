"""YAML for the files users write (configs, arenas, gait tables, teams, servo configs, grids).

yaml.safe_load, except that a key given twice in one mapping is an error: PyYAML keeps the last
one without a word, so half of a hand-edited section would be lost silently. The error is a
yaml.YAMLError, so every loader's "not valid YAML" message reports it, with its line.
read_bytes reads such a file, refusing a FIFO or a device as an OSError.
"""
import errno
import pathlib

import yaml

MERGE_TAG = 'tag:yaml.org,2002:merge'


class _StrictLoader(yaml.SafeLoader):
    def construct_mapping(self, node, deep=False):
        seen = {}
        for key_node, _ in node.value:
            if key_node.tag == MERGE_TAG:   # '<<:' merges; keys written beside it override
                continue
            key = self.construct_object(key_node, deep=True)
            try:
                first = seen.get(key)
            except TypeError:   # an unhashable key: the base class names it
                continue
            if first is not None:
                raise yaml.constructor.ConstructorError(
                    'while reading a mapping', node.start_mark,
                    f'key {key!r} is given twice (first on line {first.line + 1})',
                    key_node.start_mark)
            seen[key] = key_node.start_mark
        return super().construct_mapping(node, deep)


class NotRegularFileError(OSError):
    """A FIFO or a device where a file is due: open() of a FIFO with no writer blocks for good
    (even against SIGTERM), a device never ends."""


def read_bytes(path):
    """The bytes of the file at `path` (bytes: YAML's reader names bad UTF-8 as a YAML error);
    OSError if it cannot be read, NotRegularFileError for a FIFO or a device, never opened."""
    path = pathlib.Path(path)
    if path.exists() and not (path.is_file() or path.is_dir()):   # a directory: open() says so
        raise NotRegularFileError(errno.EINVAL, 'not a regular file (a FIFO or a device)',
                                  str(path))
    return path.read_bytes()


def load(stream):
    """The document in `stream` (str, bytes or a file); yaml.YAMLError on a fault."""
    return yaml.load(stream, Loader=_StrictLoader)   # noqa: S506 - a SafeLoader subclass


def describe(error):
    """A yaml.YAMLError on one line (PyYAML's own text spans several), for a message."""
    return ' '.join(str(error).split())


def load_file(path):
    """The document in the config file at `path`, for loaders that name the file in their
    errors: ValueError '<name>: not valid YAML: ...' or '<path>: cannot read: ...' (a FIFO or
    a device included)."""
    path = pathlib.Path(path)
    try:
        return load(read_bytes(path))
    except yaml.YAMLError as exc:
        raise ValueError(f'{path.name}: not valid YAML: {describe(exc)}') from None
    except OSError as exc:
        raise ValueError(f'{path}: cannot read: {exc.strerror or exc}') from None

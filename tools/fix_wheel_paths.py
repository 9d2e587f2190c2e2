"""Rewrite the include paths that the ROS 2 wheels' CMake exports carry from their build host.

The wheels were built under /opt/python/cp311-cp311; CMake refuses an imported target whose
include directory does not exist. Running this again changes nothing.
"""
import pathlib
import re
import sys
import sysconfig

import numpy


def main(prefix: str) -> int:
    share = pathlib.Path(prefix) / 'share'
    python_include = sysconfig.get_paths()['include']
    numpy_include = numpy.get_include()
    pattern = re.compile(r'/opt/python/cp3\d+-cp3\d+(/lib/python3\.\d+/site-packages/numpy/_core'
                         r'/include|/include/python3\.\d+)')

    def replace(match):
        return numpy_include if 'numpy' in match.group(1) else python_include

    changed = 0
    for path in share.glob('*/cmake/*.cmake'):
        text = path.read_text()
        new = pattern.sub(replace, text)
        if new != text:
            path.write_text(new)
            changed += 1
    print(f'setup: rewrote build-host include paths in {changed} CMake export files')
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1]))

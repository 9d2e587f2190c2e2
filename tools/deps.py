#!/usr/bin/env python3
"""Dependencies as rosdep sees them: every import declared in package.xml, every key checked.

    tools/deps.py check                     imports of each package against its package.xml
    tools/deps.py verify --rosdistro DIR    every key of ros2_ws/rosdep_keys.yaml against a
                                            rosdistro checkout (a work tree or a git dir)
    tools/deps.py verify --rosdistro DIR --write   ... and record the result in the key list

`check` reads, per ament_python package in ros2_ws/src: the imports of its installed modules
(<pkg>/<pkg>/**.py: exec), of its tests (test/**.py: test) and of setup.py (build), maps each
to a rosdep key through ros2_ws/rosdep_keys.yaml, and compares with the package.xml:
- an import whose key is not declared with a type that covers it is an error;
- an exec_depend (or depend) that only the tests use should be a test_depend: an error;
- a key in a package.xml that the key list does not hold (so nobody checked that it resolves)
  is an error;
- an optional import (the key list's `optional:`, e.g. ray) must not be at module top level.
Exit 0 when clean, 1 with one line per problem (file:line, the import, what to declare).
No ROS needed: it reads files only.
"""
import argparse
import ast
import datetime
import pathlib
import subprocess
import sys
import xml.etree.ElementTree as ET

import yaml

ROOT = pathlib.Path(__file__).resolve().parents[1]
SRC = ROOT / 'ros2_ws' / 'src'
KEYS = ROOT / 'ros2_ws' / 'rosdep_keys.yaml'
DISTRO, OS, RELEASE = 'kilted', 'ubuntu', 'noble'
# which package.xml tags make a key available to which kind of import
COVERS = {
    'exec': {'exec_depend', 'depend'},
    'test': {'test_depend', 'exec_depend', 'depend'},
    'build': {'build_depend', 'buildtool_depend', 'depend'},
}
TAGS = ('depend', 'build_depend', 'buildtool_depend', 'build_export_depend', 'exec_depend',
        'test_depend')


class DepsError(Exception):
    pass


# the suite's shared test helpers (testing/servobot_testing, on pytest's pythonpath), not a package
TEST_HELPERS = 'servobot_testing'


def load_keys(path=KEYS):
    try:
        data = yaml.safe_load(pathlib.Path(path).read_text())
    except (OSError, yaml.YAMLError) as err:
        raise DepsError(f'{path}: cannot read the key list: {err}') from None
    if not isinstance(data, dict) or not isinstance(data.get('keys'), dict):
        raise DepsError(f'{path}: needs a `keys:` mapping')
    return data


def import_map(keys):
    """Python top-level module -> rosdep key, from the key list's `imports:` fields."""
    out = {}
    for key, entry in keys['keys'].items():
        for module in (entry or {}).get('imports', []):
            if module in out:
                raise DepsError(f'import {module!r} is mapped to two keys: {out[module]}, {key}')
            out[module] = key
    return out


def package_deps(package_xml):
    """{key: set of tags} of one package.xml."""
    try:
        root = ET.parse(package_xml).getroot()
    except (OSError, ET.ParseError) as err:
        raise DepsError(f'{package_xml}: {err}') from None
    deps = {}
    for tag in TAGS:
        for element in root.findall(tag):
            deps.setdefault((element.text or '').strip(), set()).add(tag)
    return root.findtext('name', '').strip(), deps


def imports_of(path):
    """[(module, line, top_level)] of one Python file: absolute imports, first name part."""
    try:
        tree = ast.parse(path.read_text(), str(path))
    except (OSError, SyntaxError) as err:
        raise DepsError(f'{path}: cannot parse: {err}') from None
    top = {id(node) for node in tree.body}
    for node in tree.body:   # a try/if at module level still runs at import
        if isinstance(node, (ast.Try, ast.If)):
            top.update(id(child) for child in ast.walk(node))
    out = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out += [(alias.name.split('.')[0], node.lineno, id(node) in top)
                    for alias in node.names]
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            out.append((node.module.split('.')[0], node.lineno, id(node) in top))
    return out


def python_files(directory):
    return sorted(p for p in directory.rglob('*.py') if '__pycache__' not in p.parts)


def check_package(pkg_dir, keys, workspace_packages):
    """Problems (one line each) of one ament_python package."""
    name, deps = package_deps(pkg_dir / 'package.xml')
    problems = []
    modules = import_map(keys)
    optional = keys.get('optional') or {}
    known = keys['keys']
    rel = lambda p: p.relative_to(pkg_dir.parent.parent.parent) \
        if pkg_dir.parent.parent.parent in p.parents else p  # noqa: E731
    stdlib = set(sys.stdlib_module_names)
    test_dir = pkg_dir / 'test'
    local = {p.stem for p in python_files(test_dir)} if test_dir.is_dir() else set()
    sources = [(p, 'exec') for p in python_files(pkg_dir / name)]
    sources += [(p, 'test') for p in python_files(test_dir)] if test_dir.is_dir() else []
    if (pkg_dir / 'setup.py').is_file():
        sources.append((pkg_dir / 'setup.py', 'build'))
    used = {}   # key -> kinds of import that need it
    missing = {}  # (key, kind) -> where it is imported without a declaration
    for path, kind in sources:
        for module, line, top_level in imports_of(path):
            if module in stdlib or module == name or module == '__future__':
                continue
            if kind == 'test' and (module in local or module == TEST_HELPERS):
                continue
            if module in optional:
                if top_level and kind == 'exec':
                    problems.append(f'{rel(path)}:{line}: optional import {module!r} at module '
                                    f'top level: import it where it is used, with a message '
                                    f'saying how to install it ({optional[module]})')
                continue
            key = module if module in workspace_packages else modules.get(module)
            if key is None:
                problems.append(f'{rel(path)}:{line}: import {module!r} has no rosdep key in '
                                f'{KEYS.relative_to(ROOT)} (add one that resolves for '
                                f'{DISTRO} on {OS} {RELEASE}, or list it under optional:)')
                continue
            used.setdefault(key, set()).add(kind)
            if not deps.get(key, set()) & COVERS[kind]:
                missing.setdefault((key, kind), []).append((rel(path), line, module))
    for (key, kind), places in missing.items():
        tag = {'exec': 'exec_depend', 'test': 'test_depend', 'build': 'buildtool_depend'}[kind]
        path, line, module = places[0]
        more = f' (and {len(places) - 1} more)' if len(places) > 1 else ''
        problems.append(f'{path}:{line}: import {module!r}{more} is not declared: add '
                        f'<{tag}>{key}</{tag}> to {name}/package.xml')
    for key, tags in sorted(deps.items()):
        if key not in known and key not in workspace_packages:
            problems.append(f'{name}/package.xml: key {key!r} is not in '
                            f'{KEYS.relative_to(ROOT)}: check that it resolves for {DISTRO} '
                            f'on {OS} {RELEASE} and add it')
            continue
        reason = (known.get(key) or {}).get('not_imported')
        kinds = used.get(key, set())
        if tags & {'exec_depend', 'depend'} and 'exec' not in kinds and not reason:
            where = 'only its tests import it: make it a test_depend' if kinds == {'test'} \
                else 'nothing in the package imports it'
            problems.append(f'{name}/package.xml: exec_depend {key!r}: {where}')
        elif 'test_depend' in tags and not kinds and not reason:
            problems.append(f'{name}/package.xml: test_depend {key!r}: no test imports it')
    return problems


def workspace(src=SRC):
    """{name: dir} of the packages in src, and the ament_python ones to check."""
    packages, python = {}, []
    for xml in sorted(src.glob('*/package.xml')):
        name, _ = package_deps(xml)
        packages[name] = xml.parent
        if (xml.parent / 'setup.py').is_file():
            python.append(xml.parent)
    return packages, python


def run_check(src=SRC, keys_path=KEYS):
    keys = load_keys(keys_path)
    packages, python = workspace(src)
    problems = []
    for pkg_dir in python:
        problems += check_package(pkg_dir, keys, set(packages))
    for name, pkg_dir in packages.items():   # ament_cmake ones too: every key was checked
        if pkg_dir in python:
            continue
        for key in package_deps(pkg_dir / 'package.xml')[1]:
            if key not in keys['keys'] and key not in packages:
                problems.append(f'{name}/package.xml: key {key!r} is not in '
                                f'{KEYS.relative_to(ROOT)}: check that it resolves for '
                                f'{DISTRO} on {OS} {RELEASE} and add it')
    return problems


# ------------------------------------------------------------------------------------------
# verify: the key list against rosdistro

class Rosdistro:
    """Files of a rosdistro checkout: a work tree, or a git dir read at HEAD."""

    def __init__(self, path):
        self.path = pathlib.Path(path)
        self.tree = (self.path / 'rosdep' / 'base.yaml').is_file()
        try:
            log = self._git('log', '-1', '--format=%H %cI')
        except (OSError, subprocess.CalledProcessError):
            if not self.tree:
                raise DepsError(f'{path}: neither a rosdistro work tree (rosdep/base.yaml) nor '
                                'a git dir of one') from None
            log = 'unknown unknown'
        self.commit, date = log.split()
        self.date = date[:10]
        self._cache = {}

    def _git(self, *args):
        flag = [] if self.tree else ['--git-dir', str(self.path)]
        cwd = str(self.path) if self.tree else None
        return subprocess.run(['git', *flag, *args], capture_output=True, text=True, check=True,
                              cwd=cwd).stdout.strip()

    def load(self, name):
        if name not in self._cache:
            if self.tree:
                text = (self.path / name).read_text()
            else:
                text = self._git('show', f'HEAD:{name}')
            self._cache[name] = yaml.safe_load(text)
        return self._cache[name]


def _installer(value):
    """'apt: a b' / 'pip: a' from a resolved rosdep value, or None."""
    if value is None:
        return None
    if isinstance(value, list):
        return 'apt: ' + ' '.join(value) if value else None
    if isinstance(value, dict):
        for installer in ('apt', 'pip', 'source'):
            if installer in value:
                packages = value[installer]
                if isinstance(packages, dict):
                    packages = packages.get('packages', [])
                return f'{installer}: ' + ' '.join(packages)
    return None


def resolve_rule(rule, os_name=OS, release=RELEASE):
    """What one rosdep rule installs on os_name/release, or None (the key is not there)."""
    if not isinstance(rule, dict) or os_name not in rule:
        return None
    value = rule[os_name]
    if isinstance(value, dict) and not ({'apt', 'pip', 'source'} & set(value)):
        value = value.get(release, value.get('*'))   # per release, '*' for the others
    return _installer(value)


def released_packages(distribution):
    """{package: repository} released in a distribution.yaml."""
    out = {}
    for repo, entry in (distribution.get('repositories') or {}).items():
        release = (entry or {}).get('release') or {}
        if not release.get('version'):
            continue
        for package in release.get('packages') or [repo]:
            out[package] = repo
    return out


def verify(rosdistro, keys_path=KEYS, write=False):
    data = load_keys(keys_path)
    problems, results = [], {}
    distribution = released_packages(rosdistro.load(f'{DISTRO}/distribution.yaml'))
    rosdep_files = {f: rosdistro.load(f) for f in ('rosdep/base.yaml', 'rosdep/python.yaml')}
    for key, entry in data['keys'].items():
        entry = entry or {}
        found = None
        if key in distribution:
            found = (f'{DISTRO}/distribution.yaml',
                     f'ros-{DISTRO}-{key.replace("_", "-")} (repository {distribution[key]})')
        for name, rules in rosdep_files.items():
            if found is None and key in (rules or {}):
                resolved = resolve_rule(rules[key])
                if resolved is None:
                    problems.append(f'{key}: in {name}, but with no rule for {OS} {RELEASE}')
                    found = (name, None)
                else:
                    found = (name, resolved)
        if found is None:
            problems.append(f'{key}: not a package of {DISTRO}/distribution.yaml nor a key of '
                            'rosdep/base.yaml or rosdep/python.yaml')
            continue
        results[key] = found
        recorded = (entry.get('file'), entry.get('resolves'))
        if found[1] is not None and recorded != found and not write:
            problems.append(f'{key}: the key list says {recorded[0]}: {recorded[1]!r}; '
                            f'rosdistro {rosdistro.commit[:12]} says {found[0]}: {found[1]!r}')
    if write and not problems:
        text = pathlib.Path(keys_path).read_text()
        data['rosdistro'] = {'commit': rosdistro.commit, 'date': rosdistro.date,
                             'checked': datetime.date.today().isoformat()}
        for key, (name, resolved) in results.items():
            data['keys'][key]['file'] = name
            data['keys'][key]['resolves'] = resolved
        header = ''.join(line for line in text.splitlines(True) if line.startswith('#'))
        body = yaml.safe_dump(data, sort_keys=False, width=99)
        pathlib.Path(keys_path).write_text(header.split('\n\n')[0] + body)
    return problems, results


def main(argv=None):
    parser = argparse.ArgumentParser(prog='tools/deps.py', description=__doc__.split('\n')[0])
    verbs = parser.add_subparsers(dest='verb', required=True)
    c = verbs.add_parser('check', help='imports against package.xml')
    c.add_argument('--src', type=pathlib.Path, default=SRC, help=argparse.SUPPRESS)
    c.add_argument('--keys', type=pathlib.Path, default=KEYS, help=argparse.SUPPRESS)
    p = verbs.add_parser('verify', help='the key list against a rosdistro checkout')
    p.add_argument('--rosdistro', required=True, metavar='DIR',
                   help='a ros/rosdistro work tree or git dir')
    p.add_argument('--write', action='store_true', help='record the results in the key list')
    args = parser.parse_args(argv)
    try:
        if args.verb == 'check':
            problems = run_check(args.src, args.keys)
            ok = f'deps: every import of {len(workspace(args.src)[1])} packages is declared'
        else:
            rosdistro = Rosdistro(args.rosdistro)
            problems, results = verify(rosdistro, write=args.write)
            ok = (f'deps: {len(results)} keys resolve for {DISTRO} on {OS} {RELEASE} at '
                  f'rosdistro {rosdistro.commit[:12]} ({rosdistro.date})')
    except DepsError as err:
        print(f'deps: {err}', file=sys.stderr)
        return 2
    for line in problems:
        print(line, file=sys.stderr)
    if problems:
        print(f'deps: {len(problems)} problem{"s" * (len(problems) != 1)}', file=sys.stderr)
        return 1
    print(ok)
    return 0


if __name__ == '__main__':
    sys.exit(main())

"""The import graph of the workspace's product code, read from the source (ast): no circle
between modules, imports that run one way between packages, and no node importing another
node. Function-local imports count too: a lazy import may keep a heavy dependency lazy, never
hide a circle."""
import ast
import pathlib

ROOT = pathlib.Path(__file__).resolve().parents[1]
SRC = ROOT / 'ros2_ws' / 'src'
PACKAGES = ('servobot_sim', 'servobot_bridge', 'servobot_lab', 'pal_evolver', 'servobot_inspect')
# package -> the workspace packages it may import (servobot_msgs, the interfaces, is free)
MAY_IMPORT = {
    'servobot_sim': set(),
    'servobot_bridge': {'servobot_sim'},
    'servobot_lab': {'servobot_sim', 'servobot_bridge'},
    'pal_evolver': {'servobot_sim', 'servobot_lab'},
    'servobot_inspect': set(),
}
# the one place the learner may import the lab: the experiment that runs it in-process
LAB_IN_PROCESS = {'pal_evolver.anytime_experiment', 'pal_evolver.model_check'}
# a module that starts a node may import it (the executable's main), no node another node
NODE_MAINS = {'pal_evolver.evolve': 'pal_evolver.evolve_node',
              'servobot_lab.calibrate_cli': 'servobot_lab.calibrate_node',
              'servobot_lab.virtual_lab': 'servobot_lab.lab_node'}


def modules():
    """{dotted module name: path} of every product module."""
    out = {}
    for package in PACKAGES:
        for path in sorted((SRC / package / package).glob('*.py')):
            name = package if path.stem == '__init__' else f'{package}.{path.stem}'
            out[name] = path
    return out


def imports_of(name, path, known):
    """The workspace modules `name` imports (each `from X import y` counts X.y when that is a
    module, else X)."""
    package = name.split('.')[0]
    found = set()
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            targets = [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ''
            if node.level:
                base = package + ('.' + base if base else '')
            targets = [f'{base}.{alias.name}' if f'{base}.{alias.name}' in known else base
                       for alias in node.names]
        else:
            continue
        found.update(t for t in targets if t in known and t != name)
    return found


def graph():
    known = modules()
    return {name: imports_of(name, path, known) for name, path in known.items()}


def circles(edges):
    """Strongly connected components of more than one module (Tarjan)."""
    index, low, stack, on_stack, out = {}, {}, [], set(), []

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in sorted(edges.get(v, ())):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = set()
            while True:
                w = stack.pop()
                on_stack.discard(w)
                component.add(w)
                if w == v:
                    break
            if len(component) > 1:
                out.append(sorted(component))
    for v in sorted(edges):
        if v not in index:
            visit(v)
    return out


def test_no_module_imports_itself_round_a_circle():
    assert circles(graph()) == []


def test_the_circle_finder_finds_one():
    assert circles({'a': {'b'}, 'b': {'c'}, 'c': {'a'}, 'd': {'a'}}) == [['a', 'b', 'c']]


def test_imports_run_one_way_between_packages():
    wrong = []
    for name, targets in graph().items():
        package = name.split('.')[0]
        for target in targets:
            other = target.split('.')[0]
            if other == package:
                continue
            if other not in MAY_IMPORT[package]:
                wrong.append(f'{name} imports {target}')
            elif other == 'servobot_lab' and name not in LAB_IN_PROCESS:
                wrong.append(f'{name} imports {target} (only {LAB_IN_PROCESS} may)')
    assert wrong == []


def test_no_node_imports_another_node():
    wrong = []
    for name, targets in graph().items():
        for target in targets:
            if target.endswith('_node') and NODE_MAINS.get(name) != target:
                wrong.append(f'{name} imports {target}')
    assert wrong == []

"""The workspace's floor plan: every package depends only on packages below it, and no
module imports itself back through others.

The layers are the paper's block diagram (README, "Architecture"): messages; what every
node shares and the robot's description, as peers; perception, planning and walking
control as peers; the simulator; the experiment harnesses and the bringup; the `szn`
command on top. Imports are read from the sources (every ``import``, also those inside
functions and under ``TYPE_CHECKING``, and the modules named in ``import_module('...')``
calls), so a lazy import that dodges a cycle at run time still counts.
"""
from __future__ import annotations

import ast
import re
from collections import defaultdict
from pathlib import Path

import pytest
from catkin_pkg.package import parse_package

ROOT = Path(__file__).resolve().parents[1]
LAYERS = (
    ('szn_msgs',),
    ('szn_util', 'szn_description'),
    ('szn_perception', 'szn_planner', 'szn_lowlevel'),
    ('szn_sim',),
    ('szn_bench', 'szn_bringup'),
    ('szn_cli',),
)
LAYER = {pkg: i for i, layer in enumerate(LAYERS) for pkg in layer}
PACKAGES = sorted(p.parent.name for p in ROOT.glob('*/package.xml'))
PYTHON_PACKAGES = [p for p in PACKAGES if (ROOT / p / 'setup.py').is_file()]


def _imports(path: Path) -> list[tuple[int, str, tuple[str, ...]]]:
    """(line, module, names) of every import in a file; relative imports resolved."""
    tree = ast.parse(path.read_text(), str(path))
    rel = path.relative_to(ROOT)
    package = '.'.join(rel.parts[1:-1])      # e.g. szn_util.bag (the folder's module)
    out = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out += [(node.lineno, a.name, ()) for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split('.')
                base = base[:len(base) - node.level + 1]
                module = '.'.join(base + ([node.module] if node.module else []))
            else:
                module = node.module or ''
            out.append((node.lineno, module, tuple(a.name for a in node.names)))
        elif (isinstance(node, ast.Call) and getattr(node.func, 'id', getattr(
                node.func, 'attr', '')) == 'import_module' and node.args
                and isinstance(node.args[0], ast.Constant)):
            out.append((node.lineno, str(node.args[0].value), ()))
    # modules named as strings in a table handed to import_module (a registry of lazy
    # imports): 'pkg.module' literals of this workspace
    for node in ast.walk(tree):
        if isinstance(node, ast.Constant) and isinstance(node.value, str) and re.fullmatch(
                r'szn_\w+(\.\w+)+', node.value) and node.value.split('.')[0] in LAYER:
            out.append((node.lineno, node.value, ()))
    return out


def _python_files(pkg: str) -> list[Path]:
    return sorted(p for p in (ROOT / pkg).rglob('*.py') if p.name != 'setup.py')


def _declared(pkg: str) -> tuple[set[str], set[str]]:
    """(run dependencies, test dependencies) of a package.xml that are workspace packages."""
    xml = parse_package(str(ROOT / pkg / 'package.xml'))
    run = {d.name for d in xml.exec_depends + xml.build_depends + xml.build_export_depends}
    test = {d.name for d in xml.test_depends}
    return run & set(LAYER), test & set(LAYER)


def test_every_package_has_a_layer() -> None:
    assert sorted(LAYER) == PACKAGES, 'place a new package in LAYERS (and the README)'


@pytest.mark.parametrize('pkg', PACKAGES)
def test_a_package_imports_and_declares_only_packages_below_it(pkg: str) -> None:
    run, test = _declared(pkg)
    upward = sorted(d for d in run | test if LAYER[d] >= LAYER[pkg])
    assert not upward, f'{pkg}/package.xml depends on {upward}, not below it'
    problems = []
    for path in _python_files(pkg):
        in_tests = 'test' in path.relative_to(ROOT / pkg).parts[:1]
        for line, module, _ in _imports(path):
            top = module.split('.')[0]
            if top not in LAYER or top == pkg:
                continue
            where = f'{path.relative_to(ROOT)}:{line} imports {module}'
            if LAYER[top] >= LAYER[pkg]:
                problems.append(f'{where}: {top} is not below {pkg}')
            elif top not in run and not (in_tests and top in test):
                problems.append(f'{where}: {top} is not in {pkg}/package.xml')
    assert not problems, '\n'.join(problems)


@pytest.mark.parametrize('pkg', PYTHON_PACKAGES)
def test_entry_points_name_the_packages_own_modules(pkg: str) -> None:
    setup = (ROOT / pkg / 'setup.py').read_text()
    targets = re.findall(r"'[\w-]+ = ([\w.]+)(?::\w+)?'", setup)
    assert all(t.split('.')[0] == pkg for t in targets), (pkg, targets)


@pytest.mark.parametrize('pkg', PACKAGES)
def test_launch_files_start_nodes_of_packages_at_or_below(pkg: str) -> None:
    files = list((ROOT / pkg).glob('launch/*.launch.yaml')) + list(
        (ROOT / pkg).glob('scenes/*.yaml'))
    for path in files:
        text = path.read_text()
        used = set(re.findall(r'pkg:\s*(szn_\w+)', text))
        used |= set(re.findall(r'package://(szn_\w+)', text))
        used |= set(re.findall(r'find-pkg-share (szn_\w+)', text))
        above = sorted(u for u in used if LAYER[u] > LAYER[pkg])
        assert not above, f'{path.relative_to(ROOT)} starts {above}, above {pkg}'


def _module_of(path: Path) -> str:
    parts = list(path.relative_to(ROOT).parts[1:])
    parts[-1] = parts[-1][:-3]
    if parts[-1] == '__init__':
        parts.pop()
    return '.'.join(parts)


def test_no_module_imports_itself_back() -> None:
    """No cycle in the module graph of the installed code (tests are leaves)."""
    modules: dict[str, Path] = {}
    for pkg in PYTHON_PACKAGES:
        for path in _python_files(pkg):
            if 'test' not in path.relative_to(ROOT / pkg).parts[:1]:
                modules[_module_of(path)] = path
    graph: dict[str, set[str]] = defaultdict(set)
    for name, path in modules.items():
        for _, module, names in _imports(path):
            targets = [f'{module}.{n}' for n in names if f'{module}.{n}' in modules]
            if module in modules and len(targets) < len(names) or not names:
                targets.append(module)
            for target in targets:
                if target in modules and target != name and not name.startswith(
                        target + '.'):    # a package's __init__ is not a cycle of its own
                    graph[name].add(target)
    cycles, state = [], {}

    def visit(node: str, stack: list[str]) -> None:
        state[node] = 1
        stack.append(node)
        for nxt in sorted(graph[node]):
            if state.get(nxt) == 1:
                cycles.append(stack[stack.index(nxt):] + [nxt])
            elif nxt not in state:
                visit(nxt, stack)
        stack.pop()
        state[node] = 2

    for node in sorted(modules):
        if node not in state:
            visit(node, [])
    assert not cycles, '\n'.join(' -> '.join(c) for c in cycles)

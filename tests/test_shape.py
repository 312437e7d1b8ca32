"""The house rules on the code's shape: small modules, short functions, thin scripts, no import circle.

Symptoms, not the goal (the goal is that a newcomer finds the room for a change in minutes), but each
is cheap to check: a module of src/frontpile over 500 lines, a function over 120 lines, a workflow
script over 120 lines, a README over 16,000 characters, more than 12 modules at the package's root,
two frontpile modules importing each other (directly or through others, at the top or inside a
function), or a floor importing one above it (fe/ discretises < operators/ condenses or bands <
engine/ evolves < simulate; none of them imports the trajectory, the analysis or the batch) fails here.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PKG = ROOT / "src" / "frontpile"
MAX_MODULE_LINES = 500
MAX_FUNCTION_LINES = 120
MAX_SCRIPT_LINES = 120
MAX_README_CHARS = 16000
MAX_ROOT_MODULES = 12



def _modules():
    return sorted(PKG.rglob("*.py"))


def _param(path: Path):
    return pytest.param(path, id=path.relative_to(ROOT).as_posix())


MODULES = [_param(f) for f in _modules()]
SCRIPTS = [_param(f) for f in sorted((ROOT / "workflow" / "scripts").rglob("*.py"))]


def _functions(tree):
    for node in ast.walk(tree):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            yield node


@pytest.mark.parametrize("path", MODULES)
def test_module_is_short(path):
    n = len(path.read_text().splitlines())
    assert n <= MAX_MODULE_LINES, f"{path.relative_to(ROOT)}: {n} lines (limit {MAX_MODULE_LINES})"


@pytest.mark.parametrize("path", MODULES)
def test_functions_are_short(path):
    long = [(f.name, f.end_lineno - f.lineno + 1) for f in _functions(ast.parse(path.read_text()))
            if f.end_lineno - f.lineno + 1 > MAX_FUNCTION_LINES]
    assert not long, f"{path.relative_to(ROOT)}: functions over {MAX_FUNCTION_LINES} lines: {long}"


@pytest.mark.parametrize("path", SCRIPTS)
def test_workflow_script_is_thin(path):
    n = len(path.read_text().splitlines())
    assert n <= MAX_SCRIPT_LINES, f"{path.relative_to(ROOT)}: {n} lines (limit {MAX_SCRIPT_LINES})"


def test_readme_is_a_front_door():
    n = len((ROOT / "README.md").read_text())
    assert n <= MAX_README_CHARS, f"README.md: {n} characters (limit {MAX_README_CHARS})"


def test_package_root_is_small():
    # __main__.py is the entry point of `python -m frontpile` (the command line), not a module of code
    root = sorted(f.name for f in PKG.glob("*.py") if f.name != "__main__.py")
    assert len(root) <= MAX_ROOT_MODULES, f"src/frontpile/: {len(root)} modules at the root (limit {MAX_ROOT_MODULES}): {root}"


def _module_name(path: Path) -> str:
    parts = list(path.relative_to(PKG.parent).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts = parts[:-1]
    return ".".join(parts)


def import_graph() -> dict[str, set[str]]:
    """frontpile module -> the frontpile modules it imports (anywhere in its body)."""
    names = {_module_name(f): f for f in _modules()}
    graph: dict[str, set[str]] = {}
    for name, path in names.items():
        package = name if path.name == "__init__.py" else name.rpartition(".")[0]
        deps = set()
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Import):
                targets = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom):
                if node.level:
                    base = package.split(".")
                    base = base[: len(base) - node.level + 1]
                    mod = ".".join(base + ([node.module] if node.module else []))
                else:
                    mod = node.module or ""
                # "from . import x" / "from .pkg import mod" may name modules; "from . import x" loads
                # x, its own package being loaded already (not an edge to the package)
                own = node.level == 1 and not node.module
                targets = ([] if own else [mod]) + [f"{mod}.{a.name}" for a in node.names]
            else:
                continue
            deps |= {t for t in targets if t in names and t != name}
        graph[name] = deps
    return graph


def find_cycle(graph: dict[str, set[str]]) -> list[str] | None:
    """One import circle of the graph as a list of modules (first == last), or None."""
    state: dict[str, int] = {}  # 1: on the stack, 2: done
    stack: list[str] = []

    def visit(v):
        state[v] = 1
        stack.append(v)
        for w in sorted(graph[v]):
            if state.get(w) == 1:
                return stack[stack.index(w):] + [w]
            if w not in state:
                c = visit(w)
                if c:
                    return c
        stack.pop()
        state[v] = 2
        return None

    for v in sorted(graph):
        if v not in state:
            c = visit(v)
            if c:
                return c
    return None


def test_no_import_circle():
    cycle = find_cycle(import_graph())
    assert cycle is None, "import circle: " + " -> ".join(cycle)


def test_the_cycle_finder_sees_a_circle():
    """The checker is not blind: a -> b -> c -> a is found, a tree is not."""
    assert find_cycle({"a": {"b"}, "b": {"c"}, "c": {"a"}}) == ["a", "b", "c", "a"]
    assert find_cycle({"a": {"b", "c"}, "b": {"c"}, "c": set()}) is None
    g = import_graph()
    assert "frontpile.engine.layout" in g["frontpile.trajectory"]  # relative imports are resolved


#: package -> the frontpile modules or packages it must not import (anywhere in its body)
FLOORS = {
    "frontpile.fe": ("frontpile.operators", "frontpile.engine", "frontpile.simulate", "frontpile.analysis"),
    "frontpile.operators": ("frontpile.engine", "frontpile.simulate", "frontpile.trajectory", "frontpile.analysis",
                            "frontpile.batch"),
    "frontpile.engine": ("frontpile.simulate", "frontpile.trajectory", "frontpile.analysis", "frontpile.batch"),
}


@pytest.mark.parametrize("package", sorted(FLOORS))
def test_no_import_runs_up_a_floor(package):
    g = import_graph()
    bad = sorted((m, d) for m, deps in g.items() if m == package or m.startswith(package + ".")
                 for d in deps if any(d == f or d.startswith(f + ".") for f in FLOORS[package]))
    assert not bad, f"{package} imports from a floor above it: {bad}"

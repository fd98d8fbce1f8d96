"""The structure rules of docs/ARCHITECTURE.md that a linter does not check: short functions, one home for the
token vocabulary and for the road graph's file. Each test reads the package source with ``ast``."""

from __future__ import annotations

import ast
from pathlib import Path

import kitti_lang

PACKAGE = Path(kitti_lang.__file__).parent
MAX_FUNCTION_LINES = 80


def _modules():
    for path in sorted(PACKAGE.rglob("*.py")):
        if "resources" not in path.relative_to(PACKAGE).parts:
            yield path, ast.parse(path.read_text(), filename=str(path))


def long_functions(limit: int = MAX_FUNCTION_LINES) -> list[str]:
    """``file:line name (n lines)`` of every function or method longer than ``limit`` lines (decorators and
    docstring included, nested functions counted in their parent too)."""
    out = []
    for path, tree in _modules():
        for node in ast.walk(tree):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                first = min([node.lineno] + [d.lineno for d in node.decorator_list])
                n = node.end_lineno - first + 1
                if n > limit:
                    out.append(f"{path.relative_to(PACKAGE.parent)}:{node.lineno} {node.name} ({n} lines)")
    return out


def test_no_function_is_longer_than_80_lines():
    assert long_functions() == []


def test_the_length_check_sees_a_long_function(tmp_path):
    body = "\n".join(f"    x{i} = {i}" for i in range(MAX_FUNCTION_LINES))
    tree = ast.parse(f"def f():\n{body}\n")
    fn = tree.body[0]
    assert fn.end_lineno - fn.lineno + 1 == MAX_FUNCTION_LINES + 1  # one over: what long_functions() reports
    assert long_functions(limit=10), "the package has functions over 10 lines: the walk must find them"


def _assigned_names(tree) -> set[str]:
    names = set()
    for node in ast.walk(tree):
        targets = node.targets if isinstance(node, ast.Assign) else [node.target] if isinstance(node, ast.AnnAssign) else []
        names |= {t.id for t in targets if isinstance(t, ast.Name)}
    return names


def test_the_token_vocabulary_is_defined_once():
    homes = [str(path.relative_to(PACKAGE)) for path, tree in _modules() if "TOKENS" in _assigned_names(tree)]
    assert homes == ["language/tokens.py"]


def test_only_the_truth_package_names_the_road_graph_file():
    places = []
    for path, tree in _modules():
        for node in ast.walk(tree):
            if isinstance(node, ast.Constant) and node.value == "roadgraph.json":
                places.append(str(path.relative_to(PACKAGE)))
    assert places == ["truth/roadgraph.py"]


def import_cycles(package: str = "kitti_lang") -> list[list[str]]:
    """The strongly connected groups of more than one module in ``package``'s import graph (every import,
    function-level ones included), by Tarjan's algorithm on grimp's graph."""
    import grimp

    graph = grimp.build_graph(package, cache_dir=None)
    mods = sorted(graph.modules)
    edges = {m: sorted(set(graph.find_modules_directly_imported_by(m)) & set(mods)) for m in mods}
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    groups: list[list[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in edges[v]:
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            group = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                group.append(w)
                if w == v:
                    break
            if len(group) > 1:
                groups.append(sorted(group))

    for m in mods:
        if m not in index:
            visit(m)
    return groups


def test_the_package_has_no_import_cycle():
    assert import_cycles() == []


def test_the_cycle_check_sees_a_cycle(tmp_path, monkeypatch):
    pkg = tmp_path / "cyclic_pkg"
    pkg.mkdir()
    (pkg / "__init__.py").write_text("")
    (pkg / "a.py").write_text("def f():\n    from cyclic_pkg import b\n")  # a function-level import counts too
    (pkg / "b.py").write_text("from cyclic_pkg import a\n")
    (pkg / "c.py").write_text("from cyclic_pkg import a\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    assert import_cycles("cyclic_pkg") == [["cyclic_pkg.a", "cyclic_pkg.b"]]

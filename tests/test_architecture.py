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

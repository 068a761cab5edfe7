"""The house's size rules, read from the sources by AST.

Functions outside the compiled core stay short enough to read at once, modules
stay under 500 lines, and the installed package never reaches into the
checkout around it (``Path(__file__).parents[...]``), so that it works from a
wheel.
"""

import ast
from pathlib import Path

import spinup_cli

PACKAGE = Path(spinup_cli.__file__).parent
SOURCES = sorted(PACKAGE.rglob("*.py"))
LONGEST_FUNCTION = 80  # lines, decorators left out, docstring included
LONGEST_MODULE = 500  # lines


def _functions(tree):
    for node in ast.walk(tree):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            yield node


def _too_long(tree):
    """``(name, line, lines)`` of each function of ``tree`` over LONGEST_FUNCTION lines."""
    return [
        (node.name, node.lineno, lines)
        for node in _functions(tree)
        if (lines := node.end_lineno - node.lineno + 1) > LONGEST_FUNCTION
    ]


def test_no_function_outside_core_exceeds_80_lines():
    long = [
        f"{path.relative_to(PACKAGE)}:{line} {name} ({lines} lines)"
        for path in SOURCES
        if "core" not in path.relative_to(PACKAGE).parts
        for name, line, lines in _too_long(ast.parse(path.read_text()))
    ]
    assert not long, long


def test_no_module_exceeds_500_lines():
    long = [
        f"{path.relative_to(PACKAGE)} ({lines} lines)"
        for path in SOURCES
        if (lines := len(path.read_text().splitlines())) > LONGEST_MODULE
    ]
    assert not long, long


def test_nothing_reaches_outside_the_package_by_parents():
    reaching = [
        f"{path.relative_to(PACKAGE)}:{node.lineno}"
        for path in SOURCES
        for node in ast.walk(ast.parse(path.read_text()))
        if isinstance(node, ast.Attribute) and node.attr == "parents"
    ]
    assert not reaching, reaching


def test_the_length_rule_flags_81_lines_and_passes_80():
    def source(lines):  # a def line and its body, ``lines`` in all
        return "def f():\n" + "\n".join(f"    x{i} = {i}" for i in range(lines - 1)) + "\n"

    assert _too_long(ast.parse(source(LONGEST_FUNCTION + 1))) == [("f", 1, LONGEST_FUNCTION + 1)]
    assert _too_long(ast.parse(source(LONGEST_FUNCTION))) == []

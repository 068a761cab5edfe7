"""A distribution kind and a sensitivity method each have one home: their class,
looked up by name in its registry. Nowhere else does the code branch on their
names: no comparison with a kind's or a method's name as a string literal, no
``match`` case on one, no dict keyed by them."""

import ast
import subprocess
import sys
from pathlib import Path

import pytest

import spinup_cli
from spinup_cli.config.distributions import DISTRIBUTIONS
from spinup_cli.config.sensitivity_methods import METHODS

PACKAGE = Path(spinup_cli.__file__).parent

# The registries and their classes: the one place the names are written.
HOMES = ("config/distributions", "config/sensitivity_methods.py")

NAMES = {*DISTRIBUTIONS, *METHODS}

# A campaign's sampler "sobol" is scipy's Sobol' sequence, no sensitivity
# method: a comparison with a variable of this name is about samplers.
SAMPLER = "sampler"


def _named(node):
    """The string literals of a kind's or a method's name in ``node``: itself,
    or the elements of a tuple, list or set of literals."""
    elements = node.elts if isinstance(node, ast.Tuple | ast.List | ast.Set) else [node]
    return [e.value for e in elements if isinstance(e, ast.Constant) and e.value in NAMES]


def _is_sampler(node):
    return (isinstance(node, ast.Name) and node.id == SAMPLER) or (
        isinstance(node, ast.Attribute) and node.attr == SAMPLER
    )


def _patterns(pattern):
    if isinstance(pattern, ast.MatchValue):
        yield pattern.value
    for child in ast.iter_child_nodes(pattern):
        if isinstance(child, ast.pattern):
            yield from _patterns(child)


def dispatches(source):
    """``(line, name, what)`` of each branch on a kind's or a method's name in ``source``."""
    found = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Compare):
            operands = [node.left, *node.comparators]
            if any(map(_is_sampler, operands)):
                continue
            found += [(node.lineno, n, "comparison") for o in operands for n in _named(o)]
        elif isinstance(node, ast.match_case):
            for value in _patterns(node.pattern):
                found += [(node.pattern.lineno, n, "match case") for n in _named(value)]
        elif isinstance(node, ast.Dict):
            keys = [key for key in node.keys if key is not None]
            found += [(key.lineno, n, "dict key") for key in keys for n in _named(key)]
    return found


def _outside_homes():
    for path in sorted(PACKAGE.rglob("*.py")):
        relative = path.relative_to(PACKAGE).as_posix()
        if not relative.startswith(HOMES):
            yield relative, path


def test_no_module_branches_on_a_kind_or_a_method_name_outside_their_homes():
    found = [
        f"{relative}:{line}: {what} on {name!r}"
        for relative, path in _outside_homes()
        for line, name, what in dispatches(path.read_text())
    ]
    assert not found, "branch on the registry instead:\n" + "\n".join(found)


@pytest.mark.parametrize(
    "source",
    [
        'if kind == "choice": pass',
        'if value.kind in ("uniform", "triangular"): pass',
        'x = "morris" != method',
        'match method:\n    case "sobol": pass',
        'match kind:\n    case "normal" | "weibull": pass',
        'NAMES = {"sobol": 1}',
    ],
)
def test_the_rule_sees_each_way_of_branching(source):
    assert dispatches(source)


@pytest.mark.parametrize(
    "source",
    [
        'if sampler == "sobol": pass',  # a campaign's sampler, scipy's sequence
        'Distribution("uniform", ())',  # made by name: a lookup, no branch
        'x = METHODS["sobol"]',
        'if status == "ok": pass',
    ],
)
def test_the_rule_passes_what_is_no_branch_on_a_name(source):
    assert not dispatches(source)


def test_the_methods_import_no_salib_until_they_sample_or_analyse():
    code = (
        "import sys\n"
        "import spinup_cli.config.sensitivity_methods, spinup_cli.analysis.indices\n"
        "import spinup_cli.design.sensitivity, spinup_cli.markdown\n"
        "assert not [m for m in sys.modules if m.split('.')[0] == 'SALib'], 'SALib imported'\n"
    )
    subprocess.run([sys.executable, "-c", code], check=True)

"""How ``make test`` hands tests to its pytest-xdist workers: a module's tests stay together on
one worker only where they share something wider than a test — a fixture of module, package or
session scope, or an ``xdist_group`` mark — and every other test is handed out on its own.

``--dist loadfile`` kept every file on one worker, so one long file (the NETLIB corpora, the
IK solver tables) was a long tail on one core while the other idled. The controller process
sees only node ids, not fixtures, so the decision is read from each module's source (its
syntax tree, once per module). Grouped modules go out first, largest first (xdist's
``--loadscope-reorder``), the single tests after them: the tail is at most one test long.
"""

from __future__ import annotations

import ast
from pathlib import Path

from xdist.scheduler import LoadScopeScheduling

#: fixture scopes whose value is shared by several tests (computed once per worker)
SHARED_SCOPES = frozenset({"module", "package", "session"})


def _is_fixture(func: ast.expr) -> bool:
    """``pytest.fixture`` or a bare ``fixture`` (the callee of a decorator call)."""
    return (isinstance(func, ast.Attribute) and func.attr == "fixture") or \
        (isinstance(func, ast.Name) and func.id == "fixture")


def shares_state(source: str) -> bool:
    """Whether a test module's tests must run on one worker: its source defines a fixture whose
    scope is wider than a test (or not a literal: taken as wide) or names an ``xdist_group``
    mark. Unparsable source is kept together (the safe side)."""
    try:
        tree = ast.parse(source)
    except SyntaxError:
        return True
    for node in ast.walk(tree):
        if isinstance(node, ast.Attribute) and node.attr == "xdist_group":
            return True
        if isinstance(node, ast.Call) and _is_fixture(node.func):
            for kw in node.keywords:
                if kw.arg == "scope" and not (isinstance(kw.value, ast.Constant)
                                              and kw.value.value not in SHARED_SCOPES):
                    return True
    return False


class SharedStateScheduling(LoadScopeScheduling):
    """xdist's scope scheduling with a work unit per module where :func:`shares_state` holds,
    else per test (node id)."""

    def __init__(self, config, log=None) -> None:
        super().__init__(config, log)
        self._root = Path(config.rootpath)
        self._grouped: dict[str, bool] = {}

    def grouped(self, module: str) -> bool:
        """Whether the tests of ``module`` (a node id's path part) form one work unit."""
        if module not in self._grouped:
            path = self._root / module
            self._grouped[module] = not path.is_file() or shares_state(path.read_text())
        return self._grouped[module]

    def _split_scope(self, nodeid: str) -> str:
        module = nodeid.split("::", 1)[0]
        return module if self.grouped(module) else nodeid

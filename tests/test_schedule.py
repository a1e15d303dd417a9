"""``make test``'s xdist scheduling (tests/_schedule.py): modules that share a fixture wider than
a test stay on one worker, all other tests are handed out one by one."""

from __future__ import annotations

import textwrap
from pathlib import Path
from types import SimpleNamespace

import pytest

from ._schedule import SHARED_SCOPES, SharedStateScheduling, shares_state


@pytest.mark.parametrize("source, shared", [
    ("def test_a():\n    pass\n", False),
    ("@pytest.fixture\ndef f():\n    return 1\n", False),
    ("@pytest.fixture()\ndef f():\n    return 1\n", False),
    ("@pytest.fixture(scope='function')\ndef f():\n    return 1\n", False),
    ("@pytest.fixture(scope='class')\ndef f():\n    return 1\n", False),
    ("@pytest.fixture(scope='module')\ndef f():\n    return 1\n", True),
    ("@fixture(scope='session')\ndef f():\n    return 1\n", True),
    ("@pytest.fixture(autouse=True, scope='package')\ndef f():\n    return 1\n", True),
    ("@pytest.fixture(scope=pick)\ndef f():\n    return 1\n", True),   # not a literal: wide
    ("pytestmark = pytest.mark.xdist_group('wheel')\n", True),
    ("def test_a(:\n", True),                                          # unparsable: together
])
def test_shares_state_reads_fixture_scopes_and_groups(source, shared):
    assert shares_state(source) is shared


class _Node:
    """What the scheduler needs of an xdist worker: it records the test indexes it is sent."""

    def __init__(self, name: str) -> None:
        self.gateway = SimpleNamespace(id=name)
        self.shutting_down = False
        self.sent: list[int] = []

    def send_runtest_some(self, indexes: list[int]) -> None:
        self.sent += indexes

    def shutdown(self) -> None:
        self.shutting_down = True


def _run_schedule(root: Path, collection: list[str]) -> dict[str, list[str]]:
    """Drive the scheduler as xdist's controller does, two workers finishing every test they
    are sent in turn; returns worker → node ids it ran."""
    config = SimpleNamespace(rootpath=root, getvalue=lambda key: ["2*popen"],
                             option=SimpleNamespace(loadscopereorder=True))
    sched = SharedStateScheduling(config)
    nodes = [_Node("gw0"), _Node("gw1")]
    for node in nodes:
        sched.add_node(node)
    for node in nodes:
        sched.add_node_collection(node, collection)
    sched.schedule()
    done = {node: 0 for node in nodes}
    while not sched.tests_finished:
        progressed = False
        for node in nodes:
            if done[node] < len(node.sent):
                sched.mark_test_complete(node, node.sent[done[node]])
                done[node] += 1
                progressed = True
        assert progressed, "the scheduler stalled"
    return {node.gateway.id: [collection[i] for i in node.sent] for node in nodes}


def test_a_module_with_a_shared_fixture_runs_on_one_worker_the_rest_on_both(tmp_path):
    (tmp_path / "test_shared.py").write_text(textwrap.dedent("""\
        import pytest

        @pytest.fixture(scope="module")
        def table():
            return [1, 2]
        """))
    (tmp_path / "test_long.py").write_text("def test_x():\n    pass\n")
    shared = [f"test_shared.py::test_{k}" for k in range(6)]
    long = [f"test_long.py::test_{k}[{p}]" for k in range(10) for p in "ab"]
    ran = _run_schedule(tmp_path, long + shared)
    assert sorted(ran["gw0"] + ran["gw1"]) == sorted(long + shared)   # each test once
    holders = [w for w, ids in ran.items() if set(shared) & set(ids)]
    assert len(holders) == 1 and set(shared) <= set(ran[holders[0]])
    assert all(set(ids) & set(long) for ids in ran.values())          # the long file is split


@pytest.fixture(scope="module")
def _module_value() -> int:
    """A fixture of module scope: this module itself must be kept on one worker."""
    return 1


def test_every_collected_module_with_a_wide_fixture_of_its_own_is_grouped(request, _module_value):
    """pytest's own fixture resolution as the oracle, over this session's collected tests (all
    of them in ``make test``): a test that uses a module/package/session fixture defined in its
    own module, or has an ``xdist_group`` mark, is in a module the scheduler keeps together."""
    config = SimpleNamespace(rootpath=request.config.rootpath, getvalue=lambda key: ["2*popen"],
                             option=SimpleNamespace(loadscopereorder=True))
    sched = SharedStateScheduling(config)
    checked = set()
    for item in request.session.items:
        module = item.nodeid.split("::", 1)[0]
        defs = getattr(item, "_fixtureinfo", None)
        own_wide = defs is not None and any(
            d.scope in SHARED_SCOPES and d.baseid == module
            for fixturedefs in defs.name2fixturedefs.values() for d in fixturedefs)
        if own_wide or item.get_closest_marker("xdist_group"):
            assert sched.grouped(module), module
            checked.add(module)
    assert "tests/test_schedule.py" in checked

"""Fuzz the plan check (issue 19): random mistakes in the config and in the shipped structure and
URDF files end in a plan or in ONE ConfigError (the CLI's exit 2) — never another exception
(a traceback), never a hang, and (through the CLI) never a run folder on exit 2.

The config cases are random edits of real composed configs: a key of the real option tree
(dict keys and list items, found by walking the composed config) gets a value of a wrong or
right type, a scaled number, a shortened or lengthened list, or is deleted, or a misspelt
sibling key is added. The file cases edit the shipped ``configs/structure/*.yaml`` trees the same
way, and the shipped URDFs (``tests/data``, example-robot-data's UR5) at the XML level: an element
dropped, an attribute set to a random value, joint limits swapped, a joint's type changed.
The plan check runs in-process (:func:`flexarm.pipeline.plan.make_plan` on the plain config, as
the CLI calls it after composing), derandomized so that CI sees the same cases every run.
"""

from __future__ import annotations

import copy
import signal
import time
import xml.etree.ElementTree as ET
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
import yaml
from hypothesis import HealthCheck, given, note, settings
from hypothesis import strategies as st

from flexarm.pipeline.compose import compose_config
from flexarm.pipeline.errors import ConfigError
from flexarm.pipeline.plan import make_plan
from flexarm.pipeline.robot.urdf import resolve_urdf

from .conftest import HANG_GUARD_S

ROOT = Path(__file__).resolve().parents[1]
#: one plan check longer than this is a hang (they take 0.01-0.5 s): a guard, never a verdict
HANG_S = HANG_GUARD_S
SETTINGS = dict(deadline=None, derandomize=True, database=None,
                suppress_health_check=list(HealthCheck))
#: examples per test: 1400 configs + 400 structure files + 300 URDF files = 2100
N_CONFIGS, N_STRUCTURES, N_URDFS = 1400, 400, 300
#: stage lists the cases plan (all of them, and shorter ones that keep a case fast)
STAGES = [None, ["task"], ["task", "kinematics"], ["modal"], ["reduction"], ["transient"]]
#: base configs: (robot, task[, more]) composed once
BASES = {"t3r3-plate": ["robot=t3r3", "task=plate"],
         "t3r3-guyan": ["robot=t3r3", "task=plate", "reduction=guyan"],
         "puma-shaft": ["robot=puma560", "task=stepped_shaft", "structure=generated"],
         "t3r3-pose": ["robot=t3r3", "task=pose"]}
#: top-level nodes never edited: Hydra's, the provenance choices, and the size budgets (a raised
#: budget makes a large run legitimate — slow, not wrong)
FROZEN = ("hydra", "_choices", "limits")
STRUCTURES = sorted(p.stem for p in (ROOT / "configs" / "structure").glob("*.yaml"))
#: robot of each shipped structure file (generated ones: two robots)
STRUCTURE_ROBOTS = {"generated": ["t3r3", "puma560"], "t3r3": ["t3r3"], "t3r3_fine": ["t3r3"]}
URDF_FILES = {"unaligned_arm": ROOT / "tests" / "data" / "unaligned_arm.urdf",
              "ur5": resolve_urdf("example_robot_data:ur5")}


class Hang(Exception):
    """A plan check that did not end within HANG_S."""


def _alarm(signum, frame):  # noqa: ARG001 - signal handler signature
    raise Hang(f"the plan check ran longer than {HANG_S} s")


@pytest.fixture(scope="module")
def bases() -> dict[str, dict]:
    return {name: compose_config([*o, "progress=false"]) for name, o in BASES.items()}


@pytest.fixture(scope="module")
def structure_bases() -> dict[str, dict]:
    """(structure name, robot) → the composed config with that structure."""
    out = {}
    for name in STRUCTURES:
        for robot in STRUCTURE_ROBOTS.get(name, ["t3r3"]):
            out[f"{name}@{robot}"] = compose_config([f"robot={robot}", "task=plate",
                                                     f"structure={name}", "progress=false"])
    return out


class Outcome:
    """Counts of the verdicts (accepted / refused) for the report of a fuzz test."""

    def __init__(self) -> None:
        self.accepted = self.refused = 0
        self.seconds = 0.0


def plan_verdict(cfg: dict, outcome: Outcome) -> str | None:
    """Plan ``cfg``: None when accepted, the message when refused; any other exception or a
    hang fails the test (with the exception as raised)."""
    start = time.perf_counter()
    previous = signal.signal(signal.SIGALRM, _alarm)
    signal.alarm(HANG_S)
    try:
        make_plan(cfg)
        outcome.accepted += 1
        return None
    except ConfigError as exc:
        message = str(exc)
        assert message.strip() and "Traceback" not in message, message
        outcome.refused += 1
        return message
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, previous)
        outcome.seconds += time.perf_counter() - start


# -- edits of a config tree ---------------------------------------------------------------------

def paths(node: Any, prefix: tuple = ()) -> Iterator[tuple]:
    """Every key path of a plain config tree (dict keys and list indices), containers too."""
    if isinstance(node, dict):
        for k, v in node.items():
            if prefix or k not in FROZEN:
                yield (*prefix, k)
                yield from paths(v, (*prefix, k))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield (*prefix, i)
            yield from paths(v, (*prefix, i))


_PATHS: dict[int, list[tuple]] = {}


def _paths_of(tree: dict) -> list[tuple]:
    """:func:`paths` of a base tree (kept for the module: the bases never change)."""
    if id(tree) not in _PATHS:
        _PATHS[id(tree)] = list(paths(tree))
    return _PATHS[id(tree)]


def _get(node: Any, path: tuple) -> Any:
    for k in path:
        node = node[k]
    return node


scalars = st.one_of(
    st.none(), st.booleans(), st.integers(-10, 10), st.integers(-10**9, 10**9),
    st.floats(allow_nan=False, allow_infinity=False, width=32),
    st.sampled_from([0.0, -1.0, 1e-300, 1e300, 0.5, 1.7, float("nan"), float("inf")]),
    st.text(max_size=6), st.sampled_from(["abc", "R", "all", "stated", "${robot}", "none"]))
values = st.recursive(scalars, lambda inner: st.one_of(
    st.lists(inner, max_size=7), st.dictionaries(st.text(max_size=5), inner, max_size=3)),
    max_leaves=10)


def _number_edit(value: float, draw) -> Any:
    factor = draw(st.sampled_from([0, -1, 2, 1e-9, 1e9, 0.5]))
    out = value * factor
    return int(out) if isinstance(value, int) and float(out).is_integer() and abs(out) < 1e12 \
        else out


class Edited(tuple):
    """(edited tree, edits) shown by its edits only (hypothesis prints the draws)."""

    def __repr__(self) -> str:
        return f"Edited({self[1]})"


@st.composite
def edited(draw, tree: dict) -> tuple[dict, list[str]]:
    """``tree`` with 1-3 random edits; returns (the edited copy, what was done)."""
    cfg = copy.deepcopy(tree)
    done = []
    candidates = _paths_of(tree)
    for _ in range(draw(st.integers(1, 3))):
        path = draw(st.sampled_from(candidates))
        try:  # an earlier edit may have removed or replaced the path
            parent, key = _get(cfg, path[:-1]), path[-1]
            parent[key]
        except (KeyError, IndexError, TypeError):
            continue
        old = parent[key]
        action = draw(st.sampled_from(["value", "value", "number", "list", "delete", "typo"]))
        if action == "number" and isinstance(old, (int, float)) and not isinstance(old, bool):
            parent[key] = _number_edit(old, draw)
        elif action == "list" and isinstance(old, list):
            parent[key] = old[:draw(st.integers(0, len(old)))] if draw(st.booleans()) else \
                old + old[: draw(st.integers(1, 3))]
        elif action == "delete":
            del parent[key]
        elif action == "typo" and isinstance(parent, dict):
            parent[f"{key}x" if draw(st.booleans()) else str(key)[:-1] or "k"] = old
        else:
            parent[key] = draw(values)
        done.append(f"{action} {'.'.join(map(str, path))}")
        new = parent.get(key, "<deleted>") if isinstance(parent, dict) else "…"
        done[-1] += f": {str(old)[:60]} -> {str(new)[:60]}"
    return Edited((cfg, done))


# -- the tests ----------------------------------------------------------------------------------

CONFIG_OUTCOME, STRUCTURE_OUTCOME, URDF_OUTCOME = Outcome(), Outcome(), Outcome()


@settings(max_examples=N_CONFIGS, **SETTINGS)
@given(data=st.data())
def test_random_config_edits_plan_or_refuse(bases, data):
    base = bases[data.draw(st.sampled_from(sorted(bases)), label="base")]
    cfg, _ = data.draw(edited(base), label="edits")
    if "stages" in cfg and cfg["stages"] == base.get("stages"):
        cfg["stages"] = data.draw(st.sampled_from(STAGES), label="stages")
    plan_verdict(cfg, CONFIG_OUTCOME)


@settings(max_examples=N_STRUCTURES, **SETTINGS)
@given(data=st.data())
def test_random_structure_file_edits_plan_or_refuse(structure_bases, data):
    base = structure_bases[data.draw(st.sampled_from(sorted(structure_bases)), label="file")]
    structure, _ = data.draw(edited(base["structure"]), label="edits")
    cfg = {**copy.deepcopy(base), "structure": structure,
           "stages": data.draw(st.sampled_from([["modal"], ["transient"], ["reduction"]]))}
    plan_verdict(cfg, STRUCTURE_OUTCOME)


def _urdf_edit(root: ET.Element, draw) -> str:
    """One random edit of a parsed URDF (in place); returns what was done."""
    elements = [e for e in root.iter() if e is not root]
    e = draw(st.sampled_from(elements))
    action = draw(st.sampled_from(["drop", "attribute", "attribute", "swap", "type", "axis"]))
    if action == "drop":
        parent = next(p for p in root.iter() if e in list(p))
        parent.remove(e)
        return f"drop <{e.tag} {e.attrib.get('name', '')}>"
    if action == "swap":
        limit = draw(st.sampled_from([x for x in root.iter("limit")] or [e]))
        lo, hi = limit.get("lower"), limit.get("upper")
        if lo is not None and hi is not None:
            limit.set("lower", hi)
            limit.set("upper", lo)
        return "swap limits"
    if action == "type":
        joint = draw(st.sampled_from(list(root.iter("joint")) or [e]))
        joint.set("type", draw(st.sampled_from(["revolute", "prismatic", "continuous", "fixed",
                                                "floating", "planar", "bogus"])))
        return f"type of {joint.get('name')} = {joint.get('type')}"
    if action == "axis":
        axis = draw(st.sampled_from(list(root.iter("axis")) or [e]))
        axis.set("xyz", draw(st.sampled_from(["0 0 0", "1 1", "a b c", "1e308 0 0", "0 0 -1"])))
        return f"axis = {axis.get('xyz')}"
    if not e.attrib:
        return "nothing"
    name = draw(st.sampled_from(sorted(e.attrib)))
    e.set(name, draw(st.one_of(st.sampled_from(["", "abc", "-1", "0", "1e9", "nan", "1 2",
                                                "base_link", "0 0 0 0"]),
                               st.text(alphabet="0123456789.- e", max_size=10))))
    return f"<{e.tag}> {name} = {e.get(name)!r}"


@settings(max_examples=N_URDFS, **SETTINGS)
@given(data=st.data())
def test_random_urdf_edits_plan_or_refuse(bases, tmp_path_factory, data):
    name = data.draw(st.sampled_from(sorted(URDF_FILES)), label="urdf")
    root = ET.parse(URDF_FILES[name]).getroot()
    for _ in range(data.draw(st.integers(1, 3))):
        note(_urdf_edit(root, data.draw))
    path = tmp_path_factory.mktemp("urdf") / f"{name}.urdf"
    ET.ElementTree(root).write(path)
    cfg = copy.deepcopy(bases["t3r3-pose"])
    cfg["robot"] = {"kind": "urdf", "name": None, "source": str(path), "tool_frame": None,
                    "seed": None, "workpieces": None}
    cfg["task"] = {**cfg["task"], "position": [0.3, 0.1, 0.3], "rotation": None}
    cfg["structure"] = None
    cfg["stages"] = data.draw(st.sampled_from([["task"], ["task", "kinematics"]]))
    cfg["_choices"] = {**cfg["_choices"], "robot": "urdf", "structure": "urdf"}
    plan_verdict(cfg, URDF_OUTCOME)


def test_fuzz_counts_are_as_declared():
    """The fuzz tests above ran (this module order) their declared numbers of cases, both
    verdicts occurred in each (a fuzz whose every case is refused tests one message)."""
    for outcome, n in ((CONFIG_OUTCOME, N_CONFIGS), (STRUCTURE_OUTCOME, N_STRUCTURES),
                       (URDF_OUTCOME, N_URDFS)):
        if outcome.accepted + outcome.refused == 0:
            pytest.skip("run with the fuzz tests of this module")
        assert outcome.accepted + outcome.refused >= n
        assert outcome.accepted > 0 and outcome.refused > 0
    total = sum(o.accepted + o.refused for o in (CONFIG_OUTCOME, STRUCTURE_OUTCOME, URDF_OUTCOME))
    assert total >= 2000
    for name, o in (("configs", CONFIG_OUTCOME), ("structure files", STRUCTURE_OUTCOME),
                    ("URDF files", URDF_OUTCOME)):
        print(f"fuzz {name}: {o.accepted} planned, {o.refused} refused, {o.seconds:.1f} s in "
              "the plan check")


@pytest.mark.e2e   # the CLI in a subprocess (through test_mistakes): not in make test-fast
def test_random_command_lines_exit_0_2_or_3_and_leave_no_run_folder_on_2(tmp_path, bases):
    """A handful of random ``key=value`` command lines through the real entry point (one
    driver process, a fork per case, tests/test_mistakes.run_cases): exit 0, 2 or 3 only, and
    a refused one (2) prints one message and leaves no run folder."""
    import random

    from tests.test_mistakes import run_cases

    rng = random.Random(19)
    leaves = [p for p in paths(bases["t3r3-plate"]) if not isinstance(
        _get(bases["t3r3-plate"], p), (dict, list)) and p[0] != "stages"]
    cases = {}
    for k in range(6):
        edits = [f"{'.'.join(map(str, rng.choice(leaves)))}="
                 f"{rng.choice(['abc', '-1', '0', '1.7', 'null', '[1,2]', '1e9'])}"
                 for _ in range(rng.randint(1, 2))]
        cases[f"case{k}"] = {"argv": [*edits, "stages=[task]"]}
    outcomes = run_cases(tmp_path, cases)
    codes = {name: res["code"] for name, res in outcomes.items()}
    assert set(codes.values()) <= {0, 2, 3}, {n: (cases[n], outcomes[n]["stderr"][-800:])
                                              for n in codes if codes[n] not in (0, 2, 3)}
    assert 2 in codes.values(), codes
    for name, res in outcomes.items():
        if res["code"] == 2:
            assert not (res["cwd"] / "run").exists(), cases[name]
            errors = [ln for ln in res["stderr"].splitlines() if ln.startswith("flexarm: error:")]
            assert len(errors) == 1 and "Traceback" not in res["stderr"], res["stderr"]

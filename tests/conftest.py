"""Shared fixtures: built-in robots from their configs; the ``e2e`` lane (tests that run the
``flexarm`` CLI in processes of their own) and its one warm numba cache; the xdist scheduling of
``--dist-shared-state`` (tests/_schedule.py)."""

from __future__ import annotations

import fcntl
import json
import os
import resource
import subprocess
import sys
import time
from pathlib import Path

#: BLAS on one thread unless the caller chose (read when numpy loads, so before it; pytest-xdist
#: workers inherit it): the CLI's own default (pipeline/cli.py), and on 2 cores two workers with
#: multithreaded OpenBLAS each burn 5-7x the CPU on the suite's small problems (Karmarkar on
#: recipe/lotfi/share1b/scsd1: 5.5 CPU s vs 0.8). Results that must not depend on the count
#: are checked at 1, 2 and 4 threads in fresh interpreters (tests/test_simplex_threads.py).
BLAS_THREAD_VARIABLES = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")
if "numpy" not in sys.modules:
    for _var in BLAS_THREAD_VARIABLES:
        os.environ.setdefault(_var, "1")

import numpy as np  # noqa: E402
import pytest  # noqa: E402
import yaml  # noqa: E402
from hypothesis import settings  # noqa: E402

from flexarm.pipeline.robot.build import robot_from_config  # noqa: E402

# Property tests draw the same examples on every run (a CI verdict never depends on luck);
# `HYPOTHESIS_PROFILE=explore pytest …` draws new random ones to hunt for counterexamples.
settings.register_profile("reproducible", derandomize=True)
settings.register_profile("explore", derandomize=False)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "reproducible"))

ROOT = Path(__file__).resolve().parents[1]
CONFIGS = ROOT / "configs"
BUILTIN_ROBOTS = ("t3r3", "puma560", "stanford", "cesar7", "stanford7")
#: a subprocess timeout only guards against a hang (a verdict never depends on wall time); one
#: CLI run of 20 CPU s took 790 s at load 28 on 2 cores, so the guard is 30 min
HANG_GUARD_S = 1800


def robot_config(name: str) -> dict:
    """The plain dict of ``configs/robot/<name>.yaml``."""
    return yaml.safe_load((CONFIGS / "robot" / f"{name}.yaml").read_text())


@pytest.fixture(scope="session")
def robots():
    """name → RobotModel of every built-in DH robot."""
    return {n: robot_from_config(robot_config(n)) for n in BUILTIN_ROBOTS}


def random_q(robot, rng: np.random.Generator) -> np.ndarray:
    """A random configuration inside the limits (±π where a limit is infinite)."""
    lo = np.where(np.isfinite(robot.lower), robot.lower, -np.pi)
    hi = np.where(np.isfinite(robot.upper), robot.upper, np.pi)
    return rng.uniform(lo, hi)


def _starts_processes(module) -> bool:
    """Whether a test module starts processes (imports :mod:`subprocess`, the CLI helper of
    ``test_cli`` or the forked entry point of ``_forked_cli``)."""
    from . import test_cli
    from ._forked_cli import FORKED

    return any(v is subprocess or v is test_cli.flexarm or v is FORKED
               for v in vars(module).values())


def pytest_addoption(parser):
    parser.addoption(
        "--dist-shared-state", action="store_true",
        help="with -n: a module's tests on one worker only where they share a module/session "
             "fixture or an xdist_group mark, every other test on its own (tests/_schedule.py)")


@pytest.hookimpl(optionalhook=True)
def pytest_xdist_make_scheduler(config, log):
    """``--dist-shared-state``: :class:`tests._schedule.SharedStateScheduling`."""
    if config.getoption("dist_shared_state"):
        from ._schedule import SharedStateScheduling

        return SharedStateScheduling(config, log)
    return None


def pytest_configure(config):
    config.addinivalue_line(
        "markers", "e2e: runs the flexarm CLI in processes of its own (given to every test of a "
        "module that imports subprocess, test_cli.flexarm or _forked_cli.FORKED; `make test-fast` "
        "leaves them out)")


def pytest_collection_modifyitems(config, items):
    """Mark the tests of subprocess-starting modules ``e2e``."""
    seen: dict[object, bool] = {}
    for item in items:
        module = getattr(item, "module", None)
        if module is None:
            continue
        if module not in seen:
            seen[module] = _starts_processes(module)
        if seen[module]:
            item.add_marker(pytest.mark.e2e)


@pytest.fixture(autouse=True)
def _e2e_share_a_warm_cache(request):
    """Every ``e2e`` test waits for :func:`warm_numba_cache` (once per test run)."""
    if request.node.get_closest_marker("e2e") is not None:
        request.getfixturevalue("warm_numba_cache")


@pytest.fixture(scope="session")
def warm_numba_cache(tmp_path_factory):
    """Compile the default job's kernels once per test run, two processes at a time (a no-op in
    seconds on a warm cache), so that no CLI test pays the compile inside its own hang guard.

    Under pytest-xdist (``make test`` runs ``-n auto``) every worker asks for this fixture: the
    first one warms the cache under a file lock in the run's shared temporary folder, the others
    wait for the lock and reuse its verdict (never two warm-ups writing one cache at once)."""
    from flexarm.pipeline.warmup import warm_up

    shared = tmp_path_factory.getbasetemp()
    if os.environ.get("PYTEST_XDIST_WORKER"):
        shared = shared.parent           # basetemp is <run>/popen-gw<N>: the run's folder
    done = shared / "numba-warm.failed"
    with open(shared / "numba-warm.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        if not done.exists():
            done.write_text(str(warm_up()))
        failed = int(done.read_text())
    assert failed == 0, "the warm-up jobs failed (their stderr is in the first worker's output)"


#: ``FLEXARM_TEST_CPU=<file>``: append one JSON line per test (node id, CPU seconds of the test
#: process and of its finished subprocesses over setup + call + teardown, wall seconds) — how
#: the lanes' idle times in README.md are estimated on a busy machine; off by default
_CPU_LOG = os.environ.get("FLEXARM_TEST_CPU")


def _cpu_s() -> tuple[float, float]:
    """CPU seconds of this process and of its finished children (the forked CLI runs too)."""
    from ._forked_cli import FORKED

    own = resource.getrusage(resource.RUSAGE_SELF)
    kids = resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime, kids.ru_utime + kids.ru_stime + FORKED.cpu_s


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_protocol(item, nextitem):
    """Record the CPU time of each test (with its fixtures) when ``FLEXARM_TEST_CPU`` is set."""
    if not _CPU_LOG:
        yield
        return
    (own0, kids0), wall0 = _cpu_s(), time.perf_counter()
    yield
    (own1, kids1), wall1 = _cpu_s(), time.perf_counter()
    row = {"id": item.nodeid, "own_s": own1 - own0, "children_s": kids1 - kids0,
           "wall_s": wall1 - wall0, "worker": os.environ.get("PYTEST_XDIST_WORKER", "")}
    with open(_CPU_LOG, "a") as log:
        log.write(json.dumps(row) + "\n")


def pytest_sessionfinish(session):
    """With ``FLEXARM_TEST_CPU``: one more line, this process's whole CPU (imports, collection
    and every test; a worker's, under pytest-xdist)."""
    if _CPU_LOG:
        own, kids = _cpu_s()
        row = {"id": "<process>", "own_s": own, "children_s": kids, "wall_s": 0.0,
               "worker": os.environ.get("PYTEST_XDIST_WORKER", "")}
        with open(_CPU_LOG, "a") as log:
            log.write(json.dumps(row) + "\n")

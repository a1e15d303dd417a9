"""Every compiled function of the IK area is cacheable on disk (no recompilation per process).

Numba refuses to cache code that embeds process addresses ("dynamic globals": ctypes pointers,
large or non-contiguous global arrays, object-mode calls); such a function is recompiled by every
``flexarm`` process. After exercising the compiled paths (DH solve, URDF chain solve, compiled
tracking, the simplex), each overload of each dispatcher in these modules must be free of dynamic
globals and loadable from its cache file.
"""

from __future__ import annotations

import importlib
import warnings

import numpy as np
from numba.core.dispatcher import Dispatcher

from flexarm.pipeline.optim.simplex import linprog
from flexarm.pipeline.protocols import PoseTarget
from flexarm.pipeline.robot import kinematics
from flexarm.pipeline.robot.build import robot_from_config
from flexarm.pipeline.tasks.samples import TaskSamples
from flexarm.plugins.ik.sla import SLA

from .conftest import robot_config

MODULES = ("flexarm.pipeline.optim.simplex", "flexarm.pipeline.robot.dh_numba", "flexarm.pipeline.ik.so3",
           "flexarm.pipeline.ik.sla_core", "flexarm.pipeline.ik.chain", "flexarm.pipeline.ik.constraints",
           "flexarm.pipeline.ik.evaluators", "flexarm.pipeline.ik.global_search")


def _exercise(robots) -> None:
    linprog(np.array([-1.0, -1.0]), np.array([[1.0, 2.0]]), np.array([4.0]))
    for robot in (robots["puma560"],
                  robot_from_config({"kind": "urdf", "source": "example_robot_data:panda"})):
        data = kinematics.make_data(robot)
        q = np.clip(0.3 * np.ones(robot.n), robot.lower, robot.upper)
        T = kinematics.tool_pose(robot, data, q)
        res = SLA().solve(robot, PoseTarget(T[:3, 3], T[:3, :3]), q + 0.02)
        assert res.success, res.message
        # the cold-start path (LM first phase, restarts) from a far start
        far = np.clip(q + 1.5, robot.lower, robot.upper)
        res = SLA(restarts=20).solve(robot, PoseTarget(T[:3, 3], T[:3, :3]), far)
        assert res.success, res.message
        line = TaskSamples("pt", np.arange(2.0), np.array([T[:3, 3]] * 2), np.zeros((2, 3)),
                           np.zeros((2, 3)), np.array([T[:3, :3]] * 2), False)
        out = SLA().solve_sequence(robot, line, 0, q + 0.02)
        assert out is not None and all(r.success for r in out)
    robot = robots["t3r3"]
    data = kinematics.make_data(robot)
    q = robot.from_display_units(np.array(robot_config("t3r3")["seed"], float))
    p0 = kinematics.tool_pose(robot, data, q)[:3, 3]
    pos = p0 + np.linspace(0.0, 0.01, 4)[:, None] * np.array([1.0, 0.0, 0.0])
    samples = TaskSamples("line", np.arange(4.0), pos, np.zeros_like(pos), np.zeros_like(pos),
                          None, False)
    out = SLA().solve_sequence(robot, samples, 0, q)
    assert out is not None and all(r.success for r in out)


def test_compiled_ik_functions_are_cached_on_disk(robots):
    with warnings.catch_warnings():
        warnings.filterwarnings("error", message="Cannot cache compiled function")
        _exercise(robots)
    checked, seen = set(), set()
    for name in MODULES:
        for attr, disp in vars(importlib.import_module(name)).items():
            if not isinstance(disp, Dispatcher) or id(disp) in seen:
                continue
            seen.add(id(disp))
            assert disp._cache is not None and type(disp._cache).__name__ == "FunctionCache", \
                f"{name}.{attr} is not compiled with cache=True"
            for sig, cres in disp.overloads.items():
                assert not cres.library.has_dynamic_globals, f"{name}.{attr}{sig}"
                assert disp._cache.load_overload(sig, disp.targetctx) is not None, \
                    f"{name}.{attr}{sig} is not in the on-disk cache"
                checked.add(attr)
    # the compiled entry points (their callees are linked into them and cached with them)
    # (the loops they call, e.g. sla_solve_dh, are linked into them; from a warm cache their own
    # dispatchers have no overloads in this process); simplex.linprog's entry is
    # simplex_solve_full (simplex_solve is called from compiled code only); every solve but the
    # decoupled one runs through track_entry (sla_entry_*, when a process compiled it, is
    # checked by the loop above like every other dispatcher)
    assert {"track_entry_dh", "track_entry_chain", "simplex_solve_full"} <= checked

"""Every built-in robot solves both reference tasks through the real config composition:
FK(q) matches every target to 1e-10 m, the limits hold, consecutive solutions are smooth (no
branch flips), and the rates integrate back to q."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from flexarm.pipeline.ik.tracking import track
from flexarm.pipeline.plan import make_plan
from flexarm.pipeline.rates.analysis import rate_analysis
from flexarm.pipeline.report import compose_config
from flexarm.pipeline.robot import kinematics as kin

from .conftest import BUILTIN_ROBOTS


@pytest.mark.parametrize("task", ["plate", "stepped_shaft"])
@pytest.mark.parametrize("robot", BUILTIN_ROBOTS)
def test_builtin_robot_solves_reference_task(robot, task):
    cfg = compose_config([f"robot={robot}", f"task={task}", "stages=[kinematics]"])
    plan = make_plan(cfg)
    r, s, opts = plan.robot, plan.samples, plan.tracking
    ik = track(r, plan.ik, s, seed=opts.seed, previous=opts.previous, multistart=opts.multistart)
    assert ik.success.all(), [m for m, ok in zip(ik.messages, ik.success) if not ok][:3]
    data = kin.make_data(r)
    err = [np.linalg.norm(kin.tool_pose(r, data, q)[:3, 3] - p) for q, p in zip(ik.q, s.position)]
    assert max(err) < 1e-10
    assert all(r.within_limits(q) for q in ik.q)
    # smooth, no branch flips: every step of q is the Hermite integral of the (unbounded) joint
    # rates and accelerations at its ends, J q̇ = Ẋ, J q̈ = Ẍ − J̇q̇ (a flip would leave a gap of
    # the order of a radian; the integration error of the fastest segments is ≤ 0.024 rad)
    free = dataclasses.replace(plan.rate_options, use_rate_limits=False, use_position_limits=False)
    rates = rate_analysis(r, plan.rates, s, ik.q, free)
    assert rates.success.all()
    dt = np.diff(s.t)[:, None]
    integral = dt / 2 * (rates.qd[1:] + rates.qd[:-1]) + dt**2 / 12 * (rates.qdd[:-1] - rates.qdd[1:])
    gap = np.abs(np.diff(ik.q, axis=0) - integral)
    assert gap.max() < 0.05, gap.max()

"""Constrained Newmark steps (docs/method.md §7) on the T3R3 transient: inactive constraints change
nothing, an active tip bound holds at every step, L1 (every LP method, against HiGHS) and
bounded least squares agree, and bad constraint sets are clear errors."""

from __future__ import annotations

import numpy as np
import pytest

from flexarm.pipeline.errors import ConfigError, SolverError
from flexarm.pipeline.fe.constrained import (build_constraints, constrained_step,
                                             constrained_transient)
from flexarm.pipeline.fe.reference_poses import t3r3_elbow_up
from flexarm.pipeline.fe.structure import structure_from_config

from .fe_support import SciPySolver, structure_config
from .test_fe_stages import _side_trajectory


@pytest.fixture(scope="module")
def case(robots):
    robot = robots["t3r3"]
    s = structure_from_config(structure_config("t3r3"), robot)
    return (robot, s, *_side_trajectory(t3r3_elbow_up([2.0, 0.125, 0.5])))


def _run(case, constraints, **kw):
    robot, s, t, q, qd, qdd = case
    return constrained_transient(robot, s, t, q, qd, qdd, SciPySolver(), constraints,
                                 update_matrices=False, **kw)


@pytest.mark.parametrize("initial", ["rest", "static"])
def test_inactive_constraints_reproduce_newmark(case, initial):
    far = [{"target": "tip", "axis": a, "lower": -1.0, "upper": 1.0} for a in "xyz"]
    far.append({"target": "row", "a": np.ones(66), "b": 10.0})
    r = _run(case, far, initial=initial)
    assert np.abs(r.free_tip_displacement).max() > 1e-4        # the arm really deflects
    np.testing.assert_allclose(r.tip_displacement, r.free_tip_displacement, rtol=0, atol=1e-10)
    assert not r.active.any() and set(r.status[1:]) == {"free"}


def _half_bound(case):
    free = _run(case, [{"target": "tip", "axis": "z", "lower": -1.0}]).free_tip_displacement
    return 0.5 * free[:, 2].min(), free


@pytest.mark.parametrize("method,lp_method", [("l1", "highs"), ("bounded_ls", "highs"),
                                              ("l1", "simplex"), ("l1", "karmarkar")])
def test_active_tip_bound_holds_and_methods_agree(case, method, lp_method):
    bound, free = _half_bound(case)
    assert free[:, 2].min() < bound < 0                  # the free response crosses the bound
    entry = [{"target": "tip", "axis": "z", "lower": bound}]
    ref = _run(case, entry, method="l1", lp_method="highs")
    r = ref if (method, lp_method) == ("l1", "highs") else _run(case, entry, method=method,
                                                               lp_method=lp_method)
    assert np.all(r.tip_displacement[:, 2] >= bound - 1e-12)     # the bound holds every step
    assert r.active.any() and "optimal" in r.status
    # the L1 vertex relaxes the tip equation only: the residual is the contact force there
    on = ref.active[:, 0]
    np.testing.assert_allclose(np.abs(ref.reaction_tip[on, 2]), ref.residual_norm[on],
                               rtol=1e-9)
    atol = 1e-7 if lp_method == "karmarkar" else 1e-12   # interior point: gap 1e-9 relative
    np.testing.assert_allclose(r.tip_displacement, ref.tip_displacement, rtol=0,
                               atol=atol * (1 + np.abs(ref.tip_displacement).max()))


def test_step_l1_and_bounded_ls_agree_on_random_spd():
    rng = np.random.default_rng(4)
    n = 8
    B = rng.normal(size=(n, n))
    A = B @ B.T + n * np.eye(n)
    b = rng.normal(size=n)
    u_free = np.linalg.solve(A, b)
    k = int(np.argmax(np.abs(u_free)))
    bound = 0.5 * u_free[k]
    cons = build_constraints([{"target": "dof", "index": k,
                               ("upper" if bound > 0 else "lower"): bound}], n, [-1, -1, -1])
    l1 = constrained_step(A, b, cons, "l1")
    ls = constrained_step(A, b, cons, "bounded_ls")
    assert l1.u[k] == pytest.approx(bound, abs=1e-12) and ls.u[k] == pytest.approx(bound, abs=1e-12)
    assert l1.active.all() and ls.active.all()
    # bounded LS in A's energy norm: the residual sits on the bounded DOF alone (a reaction)
    assert np.abs(np.delete(ls.residual, k)).max() < 1e-9 * np.abs(b).max()
    if np.argmax(np.abs(np.linalg.inv(A)[k])) == k:     # then L1 relaxes that row too
        np.testing.assert_allclose(l1.u, ls.u, atol=1e-10)


def test_bad_constraints_are_clear_errors(case):
    with pytest.raises(ConfigError, match="target"):
        build_constraints([{"target": "elbow", "lower": 0}], 66, [54, 55, 56])
    with pytest.raises(ConfigError, match="axis"):
        build_constraints([{"target": "tip", "axis": "w", "lower": 0}], 66, [54, 55, 56])
    with pytest.raises(ConfigError, match="index"):
        build_constraints([{"target": "dof", "index": 66, "upper": 0}], 66, [54, 55, 56])
    with pytest.raises(ConfigError, match="lower"):
        build_constraints([{"target": "tip", "axis": "z", "lower": 1, "upper": 0}], 66,
                          [54, 55, 56])
    with pytest.raises(ConfigError, match="66 numbers"):
        build_constraints([{"target": "row", "a": [1, 2], "b": 0}], 66, [54, 55, 56])
    with pytest.raises(ConfigError, match="general rows"):
        _run(case, [{"target": "row", "a": np.ones(66), "b": -1.0}], method="bounded_ls")
    with pytest.raises(ConfigError, match="method"):
        _run(case, [], method="l2")
    bound, _ = _half_bound(case)
    contradiction = [{"target": "tip", "axis": "z", "lower": bound},
                     {"target": "row", "a": np.eye(66)[56], "b": 2 * bound}]
    with pytest.raises(SolverError, match="infeasible"):
        _run(case, contradiction)

"""Constrained Newmark steps (pipeline/fe/constrained.py) on the T3R3 transient: inactive
constraints change nothing, an active tip bound is a contact that holds at every step without
adding energy, the three step methods agree (the study's L1 LP is the contact answer here),
every step is certified, an L1 answer that is not a contact is caught, and bad constraint sets
are clear errors."""

from __future__ import annotations

import numpy as np
import pytest

from flexarm.pipeline.errors import ConfigError, SolverError
from flexarm.pipeline.fe.constrained import (build_constraints, constrained_step,
                                             constrained_transient)
from flexarm.pipeline.fe.reference_poses import t3r3_elbow_up
from flexarm.pipeline.fe.build import structure_from_config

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
                                 update_matrices=kw.pop("update_matrices", False), **kw)


@pytest.mark.parametrize("initial,method", [("rest", "lcp"), ("static", "lcp"), ("rest", "l1")])
def test_inactive_constraints_reproduce_newmark(case, initial, method):
    far = [{"target": "tip", "axis": a, "lower": -1.0, "upper": 1.0} for a in "xyz"]
    far.append({"target": "row", "a": np.ones(66), "b": 10.0})
    r = _run(case, far, initial=initial, method=method)
    assert np.abs(r.free_tip_displacement).max() > 1e-4        # the arm really deflects
    np.testing.assert_array_equal(r.tip_displacement, r.free_tip_displacement)
    assert not r.active.any() and set(r.status[1:]) == {"free"}
    assert not r.reaction.any() and r.dual_residual.max() < 1e-7


@pytest.fixture(scope="module")
def half_bound(case):
    free = _run(case, [{"target": "tip", "axis": "z", "lower": -1.0}]).free_tip_displacement
    return 0.5 * free[:, 2].min(), free


@pytest.fixture(scope="module")
def lcp_run(case, half_bound):
    return _run(case, [{"target": "tip", "axis": "z", "lower": half_bound[0]}], method="lcp")


def test_active_tip_bound_is_a_contact(lcp_run, half_bound):
    bound, free = half_bound
    r = lcp_run
    assert free[:, 2].min() < bound < 0                  # the free response crosses the bound
    z = r.tip_displacement[:, 2]
    assert np.all(z >= bound * (1 + 1e-12)) and r.active.any()   # held on every step
    assert set(r.status[1:]) == {"free", "optimal"}
    # certified: bound, λ ≥ 0 with equilibrium A₁u − b = −Gᵀλ, complementarity
    assert r.primal_residual.max() <= 1e-12 and r.dual_residual.max() < 1e-8 and r.gap.max() < 1e-12
    pushed = r.multiplier[:, 0] > 0
    assert pushed.any() and np.all(r.active[pushed, 0]) and np.all(r.multiplier >= 0)
    # the reaction acts on the tip's z equation only, upward, and only while in contact
    assert np.all(r.reaction_tip[:, 2] >= 0) and not r.reaction_tip[:, :2].any()
    assert np.all(r.reaction_tip[~r.active[:, 0], 2] == 0)
    assert np.abs(r.tip_displacement).max() <= 2 * np.abs(free).max()


def test_contact_never_adds_energy(case, lcp_run):
    # fixed matrices, undamped: E + D − E0 − W is exactly the contacts' work (≤ 0, falling)
    free = _run(case, [{"target": "tip", "axis": "z", "lower": -1.0}])
    assert np.abs(free.energy_balance).max() < 1e-10 * free.transient.energy.max()
    balance = lcp_run.energy_balance
    scale = lcp_run.transient.energy.max()
    assert np.diff(balance).max() <= 1e-10 * scale
    assert balance[-1] < -1e-3 * scale                    # the impacts did dissipate


@pytest.mark.parametrize("method,lp_method", [("l1", "highs"), ("bounded_ls", "highs"),
                                              ("l1", "simplex"), ("l1", "karmarkar")])
def test_methods_agree_with_the_contact_answer(case, half_bound, lcp_run, method, lp_method):
    entry = [{"target": "tip", "axis": "z", "lower": half_bound[0]}]
    r = _run(case, entry, method=method, lp_method=lp_method)
    atol = 1e-12
    scale = 1 + np.abs(lcp_run.tip_displacement).max()
    np.testing.assert_allclose(r.tip_displacement, lcp_run.tip_displacement, rtol=0,
                               atol=atol * scale)
    # every step certified; a vertex answer as it is, an interior-point one (equilibrium
    # residual above the tolerance) only after the crossover to the contact answer next to it
    assert all(c.passed for c in r.certificates) and set(r.status[1:]) <= {"free", "optimal"}
    if lp_method != "karmarkar":                          # vertices need no crossover
        assert not r.polished.any()
    # the L1 answer relaxes the tip equation only: its residual is the contact multiplier
    on = r.active[:, 0]
    np.testing.assert_allclose(r.residual_norm[on], r.multiplier[on, 0], rtol=1e-6)


def test_moving_arm_contact_stays_bounded(case, half_bound):
    """Re-assembled M(q), K(q) (the stage's default): still bounded and certified."""
    bound, free = half_bound
    r = _run(case, [{"target": "tip", "axis": "z", "lower": bound}], method="lcp",
             update_matrices=True)
    assert np.all(r.tip_displacement[:, 2] >= bound * (1 + 1e-12)) and r.active.any()
    assert np.abs(r.tip_displacement).max() <= 2 * np.abs(r.free_tip_displacement).max()
    assert set(r.status[1:]) <= {"free", "optimal"}


def test_l1_answer_that_is_not_a_contact_is_uncertified():
    """A = [[10, 2], [2, 1]], b = (1, 0): u_free = (1/6, −1/3); bound u₀ ≤ 1/12. The contact
    pushes on DOF 0 (multiplier ½, u = (1/12, −1/6)); the L1 LP instead relaxes equation 1,
    the cheaper one (|A⁻¹₀₁| = 2/6 > A⁻¹₀₀ = 1/6): r = (0, ¼), u = (1/12, 1/12). That holds
    the bound but is no contact answer, and its certificate must say so."""
    A, b = np.array([[10.0, 2.0], [2.0, 1.0]]), np.array([1.0, 0.0])
    cons = build_constraints([{"target": "dof", "index": 0, "upper": 1 / 12}], 2, [-1, -1, -1])
    l1 = constrained_step(A, b, cons, "l1")
    np.testing.assert_allclose(l1.u, [1 / 12, 1 / 12], atol=1e-12)
    np.testing.assert_allclose(l1.residual, [0, 0.25], atol=1e-12)
    assert l1.status == "uncertified" and l1.certificate.dual_residual > 0.1
    assert not l1.polished                     # another point than the contact: no crossover
    for method in ("lcp", "bounded_ls"):
        c = constrained_step(A, b, cons, method)
        np.testing.assert_allclose(c.u, [1 / 12, -1 / 6], atol=1e-12)
        np.testing.assert_allclose(c.y, [0.5], atol=1e-12)
        assert c.status == "optimal" and c.certificate.passed and c.active.all()


def test_bad_constraints_are_clear_errors(case, half_bound):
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
    bound = half_bound[0]
    contradiction = [{"target": "tip", "axis": "z", "lower": bound},
                     {"target": "row", "a": np.eye(66)[56], "b": 2 * bound}]
    for method in ("l1", "lcp"):
        with pytest.raises(SolverError, match="infeasible"):
            _run(case, contradiction, method=method)


def test_two_active_bounds_lcp_and_bvls_agree(case, half_bound):
    """Tip z from below and tip y from above at once (two contacts that interact through
    A₁⁻¹): the dual active set and BVLS solve the same QP, and both are certified."""
    free = half_bound[1]
    entries = [{"target": "tip", "axis": "z", "lower": half_bound[0]},
               {"target": "tip", "axis": "y", "upper": 0.5 * free[:, 1].max()}]
    assert free[:, 1].max() > 0
    lcp = _run(case, entries, method="lcp")
    bvls = _run(case, entries, method="bounded_ls")
    assert lcp.active.all(axis=0).sum() < 2 and lcp.active.any(axis=0).all()   # both met
    assert (lcp.multiplier > 0).all(axis=1).any()                 # … at the same step
    np.testing.assert_allclose(lcp.tip_displacement, bvls.tip_displacement, rtol=0,
                               atol=1e-12 * (1 + np.abs(free).max()))
    for r in (lcp, bvls):
        assert set(r.status[1:]) <= {"free", "optimal"} and not r.polished.any()
        assert np.diff(r.energy_balance).max() <= 1e-10 * r.transient.energy.max()


def test_static_start_in_contact(case):
    """initial=static with a bound the static sag violates: u₀ is the static contact answer
    (bound held at t₀ with its static contact force), and the run goes on certified."""
    robot, s, t, q, qd, qdd = case
    from flexarm.pipeline.fe.stages import transient_stage

    sag = transient_stage(robot, s, t, q, qd, qdd, SciPySolver(), update_matrices=False,
                          initial="static").tip_displacement[0, 2]
    bound = 0.5 * sag                                          # the sag goes below it
    r = _run(case, [{"target": "tip", "axis": "z", "lower": bound}], method="lcp",
             initial="static")
    assert r.free_tip_displacement[0, 2] == sag
    assert r.tip_displacement[0, 2] == pytest.approx(bound, rel=1e-12)
    assert r.active[0, 0] and r.reaction[0, 0] > 0 and r.status[0] == "initial"
    assert np.all(r.tip_displacement[:, 2] >= bound * (1 + 1e-12))
    assert set(r.status[1:]) <= {"free", "optimal"}
    assert np.abs(r.tip_displacement).max() <= 2 * np.abs(r.free_tip_displacement).max()

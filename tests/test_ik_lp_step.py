"""The SLA full-step LP in closed form (square or one-redundant task Jacobian) against HiGHS, and
the fold escape direction against NumPy's SVD."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import linprog

from flexarm.pipeline.ik.sla_core import NOT_APPLICABLE, _lp_full_closed, fold_escape, sla_lp_step
from flexarm.pipeline.optim.simplex import INFEASIBLE, OPTIMAL


def _case(rng, k, box):
    m = 6
    J = rng.normal(size=(m, k))
    d_true = rng.uniform(-0.15, 0.15, size=k) * box
    F = -J @ d_true * rng.choice([1.0, 10.0])  # sometimes the Newton step leaves the box
    grad = rng.normal(size=k) * rng.choice([0.0, 1.0])
    dlo = -box * rng.uniform(0.2, 1.0, size=k)
    dhi = box * rng.uniform(0.2, 1.0, size=k)
    return grad, F, J, dlo, dhi


@pytest.mark.parametrize("k", [6, 7])
def test_closed_form_full_step_matches_highs(k):
    rng = np.random.default_rng(k)
    active = np.arange(k)
    seen = {OPTIMAL: 0, INFEASIBLE: 0}
    for _ in range(300):
        grad, F, J, dlo, dhi = _case(rng, k, 0.3)
        rho = np.max(np.abs(F))
        status, d = _lp_full_closed(grad, F, J, dlo, dhi, active, rho)
        ref = linprog(grad, A_eq=J, b_eq=-F, bounds=list(zip(dlo, dhi)), method="highs")
        assert status != NOT_APPLICABLE
        seen[status] += 1
        if ref.status == 2:
            assert status == INFEASIBLE
            continue
        assert ref.status == 0 and status == OPTIMAL
        np.testing.assert_allclose(J @ d, -F, rtol=0, atol=1e-8 * rho)  # bounds met to 1e-9·ρ
        assert np.all(d >= dlo) and np.all(d <= dhi)
        assert grad @ d <= ref.fun + 1e-9 * max(1.0, abs(ref.fun))
    assert seen[OPTIMAL] > 60 and seen[INFEASIBLE] > 60, seen  # both branches exercised


def test_closed_form_defers_to_simplex():
    rng = np.random.default_rng(3)
    J = rng.normal(size=(6, 8))  # two redundant joints: the simplex decides
    F = rng.normal(size=6) * 1e-3
    box = np.full(8, 0.3)
    grad = rng.normal(size=8)
    status, _ = _lp_full_closed(grad, F, J, -box, box, np.arange(8), 1e-3)
    assert status == NOT_APPLICABLE
    # zero movement gradient: every feasible step is optimal, the minimum-norm one is returned
    status, d = _lp_full_closed(np.zeros(8), F, J, -box, box, np.arange(8), 1e-3)
    assert status == OPTIMAL
    np.testing.assert_allclose(d, -np.linalg.pinv(J) @ F, rtol=0, atol=1e-14)
    ref = linprog(np.zeros(8), A_eq=J, b_eq=-F, bounds=list(zip(-box, box)), method="highs")
    assert ref.status == 0  # HiGHS agrees that the LP is feasible
    status, _ = _lp_full_closed(np.zeros(8), 1e3 * F, J, -box, box, np.arange(8), 1.0)
    assert status == NOT_APPLICABLE  # the minimum-norm step leaves the box: the simplex decides
    J6 = J[:, :6].copy()
    J6[:, 5] = J6[:, 4]  # rank deficient: the simplex factorises J itself
    status, _ = _lp_full_closed(np.zeros(6), F, J6, -box[:6], box[:6], np.arange(6), 1e-3)
    assert status == NOT_APPLICABLE
    # the public step still solves it (elastic LP: the best ℓ₁ decrease inside the box)
    status, d, frac = sla_lp_step(np.zeros(6), F, J6, np.zeros(0), np.zeros((0, 6)), np.zeros(0),
                                  -box[:6], box[:6], np.arange(6))
    assert status == OPTIMAL and 0.0 <= frac < 1.0
    assert np.abs(F + J6 @ d).sum() < np.abs(F).sum()


def test_fold_escape_moves_along_the_worst_conditioned_direction():
    rng = np.random.default_rng(5)
    U, _ = np.linalg.qr(rng.normal(size=(6, 6)))
    V, _ = np.linalg.qr(rng.normal(size=(7, 7)))
    sigma = np.array([3.0, 2.0, 1.5, 1.0, 0.5, 1e-6])  # one near-singular task direction
    J = U @ np.hstack([np.diag(sigma), np.zeros((6, 1))]) @ V.T
    q = rng.normal(size=7) * 0.1
    lim = np.full(7, 10.0)
    step = fold_escape(q, J, -lim, lim, np.arange(7), 0.05, 1) - q
    assert np.linalg.norm(step) == pytest.approx(0.05, rel=1e-12)
    assert abs(step @ V[:, 5]) == pytest.approx(0.05, rel=1e-9)  # ± the singular vector of 1e-6
    np.testing.assert_allclose(fold_escape(q, J, -lim, lim, np.arange(7), 0.05, 2) - q, -step,
                               atol=1e-15)
    clipped = fold_escape(q, J, q - 1e-3, q + 1e-3, np.arange(7), 0.05, 1)
    assert np.all(np.abs(clipped - q) <= 1e-3 + 1e-15)  # stays inside the limits

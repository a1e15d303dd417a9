"""The own QP on the Maros–Meszaros problems in tests/data/maros (2–100 unknowns): published
optima (benchmarks/_maros.py REFERENCE) and qpsolvers (DAQP, PIQP)."""

from __future__ import annotations

import numpy as np
import pytest
import qpsolvers

from benchmarks._maros import REFERENCE, load
from flexarm.pipeline.optim.qp import OPTIMAL, solve_qp


@pytest.mark.parametrize("name", sorted(REFERENCE))
def test_published_optimum(name):
    P, q, r, G, h, A, b, lb, ub = load(name)
    res = solve_qp(P, q, G, h, A, b, lb, ub)
    assert res.status == OPTIMAL
    obj = res.fun + r
    ref = REFERENCE[name]
    assert abs(obj - ref) <= 5e-8 * max(1.0, abs(ref)) + (1e-9 if name == "HS268" else 0.0)
    # feasibility of the returned point
    assert np.all(res.x >= lb - 1e-9) and np.all(res.x <= ub + 1e-9)
    if G.size:
        assert np.max(G @ res.x - h) <= 1e-8 * (1 + np.abs(h).max())
    if A.size:
        np.testing.assert_allclose(A @ res.x, b, atol=1e-8 * (1 + np.abs(b).max()))


@pytest.mark.parametrize("solver", ["daqp", "piqp"])
@pytest.mark.parametrize("name", ["HS21", "HS35", "HS76", "HS118", "ZECEVIC2", "LOTSCHD",
                                  "DUALC1", "DUALC2", "QAFIRO", "CVXQP1_S", "QADLITTL",
                                  "QSHARE2B", "DUAL1", "QPCBLEND"])
def test_same_objective_as_qpsolvers(name, solver):
    P, q, r, G, h, A, b, lb, ub = load(name)
    res = solve_qp(P, q, G, h, A, b, lb, ub)
    kw = {"eps_abs": 1e-10, "eps_rel": 0.0} if solver == "piqp" else {}
    n = q.shape[0]
    eye = np.eye(n)
    G = np.vstack([G.reshape(-1, n), eye[np.isfinite(ub)], -eye[np.isfinite(lb)]])
    h = np.concatenate([h, ub[np.isfinite(ub)], -lb[np.isfinite(lb)]])
    x = qpsolvers.solve_qp(P, q, G if G.size else None, h if G.size else None,
                           A if A.size else None, b if A.size else None, solver=solver, **kw)
    their = 0.5 * x @ P @ x + q @ x
    assert abs(res.fun - their) <= 1e-7 * max(1.0, abs(their))

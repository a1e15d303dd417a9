"""The own QP on small Maros–Meszaros problems: published optima and qpsolvers (DAQP, PIQP)."""

from __future__ import annotations

import numpy as np
import pytest
import qpsolvers

from benchmarks._maros import load
from flexarm.pipeline.optim.qp import OPTIMAL, solve_qp

# reference optima: Maros & Meszaros 00README.QP, 8 digits (see data/maros/README.txt; loader in benchmarks/_maros.py)
REFERENCE = {"HS21": -9.9960000e+01, "HS35": 1.1111111e-01, "HS35MOD": 2.5000000e-01,
             "HS51": 8.8817842e-16, "HS52": 5.3266476e+00, "HS53": 4.0930233e+00,
             "HS76": -4.6818182e+00, "HS118": 6.6482045e+02, "HS268": 0.0, "TAME": 0.0,
             "ZECEVIC2": -4.1250000e+00, "QPTEST": 4.3718750e+00, "GENHS28": 9.2717369e-01,
             "LOTSCHD": 2.3984159e+03, "DUALC1": 6.1552508e+03}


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
                                  "DUALC1"])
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

"""Conformance of every ``linprog`` method (own simplex, Karmarkar, HiGHS) through the certificate
checks: on an optimal NETLIB problem, a badly scaled one (the constrained stage's stiff L1 LP),
an infeasible and an unbounded LP, the status agrees with scipy's HiGHS (an oracle the methods do
not call), and the answer is certified again here on the problem as posed (the returned duals,
Farkas ray or primal ray, :mod:`pipeline.optim.certificate`) with HiGHS's optimum."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.optimize as so

from benchmarks._netlib import DATA, TARGET
from flexarm.pipeline.optim.certificate import certify_lp_status
from flexarm.pipeline.optim.lp import METHODS, linprog, read_lp
from flexarm.pipeline.optim.standard_form import lp_arrays

from .test_certificate import stiff_l1_lp

SCIPY_STATUS = {0: "optimal", 2: "infeasible", 3: "unbounded"}


def cases() -> dict[str, dict]:
    afiro, _ = read_lp(DATA / "afiro.mps")
    stiff = stiff_l1_lp()
    return {
        "afiro": afiro,
        "stiff L1": dict(c=stiff.c, A_ub=stiff.A_ub, b_ub=stiff.b_ub, A_eq=stiff.A_eq,
                         b_eq=stiff.b_eq, bounds=list(zip(stiff.lb, stiff.ub))),
        # x1 + x2 ≤ −1 with x ≥ 0, next to a row of size 1e6
        "infeasible": dict(c=np.ones(3), A_ub=np.array([[1.0, 1.0, 0.0], [0.0, 1e6, 1e6]]),
                           b_ub=np.array([-1.0, 5e6])),
        # min −x1 − x3, x1 − x2 ≤ 1, x3 ≤ 2: x1 = 1 + x2 grows without bound
        "unbounded": dict(c=np.array([-1.0, 0.0, -1.0]),
                          A_ub=np.array([[1.0, -1.0, 0.0], [0.0, 0.0, 1.0]]),
                          b_ub=np.array([1.0, 2.0])),
    }


CASES = cases()


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("case", list(CASES))
def test_status_agrees_with_highs_and_is_certified_again(method, case):
    kw = CASES[case]
    ref = so.linprog(**kw, method="highs")
    res = linprog(**kw, method=method)
    assert res.status_name == SCIPY_STATUS[ref.status], res.message
    lp = lp_arrays(**kw)
    again = certify_lp_status(res.status_name, lp, res.x, res.y_ub, res.y_eq, res.ray)
    assert again.passed, again.detail
    assert (again.primal_residual, again.dual_residual, again.gap) == pytest.approx(
        (res.primal_residual, res.dual_residual, res.gap), rel=1e-6, abs=1e-15, nan_ok=True)
    if res.status_name == "optimal":
        assert res.fun == pytest.approx(ref.fun, rel=1e-8, abs=1e-9)
        if case == "afiro":
            assert res.fun == pytest.approx(TARGET["afiro"], rel=1e-8)


@pytest.mark.parametrize("case", ["infeasible", "unbounded"])
def test_karmarkar_certifies_its_own_ray(case):
    """Karmarkar's phase-1 Farkas ray and its min cᵀd ray reach the LP's rows: no simplex
    crossover supplies the certificate."""
    res = linprog(**CASES[case], method="karmarkar")
    assert res.status_name == case and res.crossover == "", (res.message, res.crossover)

"""Karmarkar's method on the NETLIB LPs of tests/data/netlib through ``linprog``: the published
optimum and HiGHS on the same file. On the nine problems below it must converge to 1e-6 with
long steps in ≤ 60 iterations; on the others it must never claim a wrong optimum (it reports
``numerical_error`` on boeing2, where its last iterate is slightly infeasible and the bound
passes the objective)."""

from __future__ import annotations

import pytest

from flexarm.pipeline.optim import linprog, read_lp
from tests.test_simplex_netlib import DATA, PUBLISHED, highs_objective

REQUIRED = ["afiro", "adlittle", "blend", "sc50a", "sc50b", "sc105", "sc205", "kb2", "share2b"]


@pytest.mark.parametrize("name", REQUIRED)
def test_karmarkar_reaches_published_optimum(name):
    path = DATA / f"{name}.mps"
    kw, offset = read_lp(path)
    r = linprog(**kw, method="karmarkar")
    assert r.success, (r.message, r.stop_reason)
    fun = r.fun + offset
    assert fun == pytest.approx(PUBLISHED[name], rel=1e-6)
    assert fun == pytest.approx(highs_objective(path), rel=1e-6)
    assert r.iterations <= 60 and r.gap <= 1e-8


@pytest.mark.parametrize("name", sorted(set(PUBLISHED) - set(REQUIRED)))
def test_karmarkar_other_netlib_never_wrong(name):
    path = DATA / f"{name}.mps"
    kw, offset = read_lp(path)
    r = linprog(**kw, method="karmarkar")
    if r.success:
        assert r.fun + offset == pytest.approx(highs_objective(path), rel=1e-6)
    else:
        assert r.status_name == "numerical_error" and r.stop_reason

"""The simplex on NETLIB LPs (tests/data/netlib, copied from the shared data with its README):
the published optimum and HiGHS reading the same MPS file (an independent reader and solver)."""

from __future__ import annotations

import json
from pathlib import Path

import highspy
import numpy as np
import pytest

from benchmarks._netlib import DATA, PUBLISHED
from flexarm.pipeline.optim.mps import read_mps
from flexarm.pipeline.optim.simplex import OPTIMAL, linprog

REFERENCE = json.loads((DATA / "highs_verify.json").read_text())


def highs_objective(path: Path) -> float:
    h = highspy.Highs()
    h.setOptionValue("output_flag", False)
    h.readModel(str(path))
    h.run()
    assert h.getModelStatus() == highspy.HighsModelStatus.kOptimal
    return h.getInfo().objective_function_value


@pytest.mark.parametrize("name", sorted(PUBLISHED))
def test_netlib_optimum(name):
    path = DATA / f"{name}.mps"
    p = read_mps(path)
    r = linprog(p.c, p.A_ub if p.A_ub.shape[0] else None, p.b_ub if p.A_ub.shape[0] else None,
                p.A_eq if p.A_eq.shape[0] else None, p.b_eq if p.A_eq.shape[0] else None,
                p.lb, p.ub)
    assert r.status == OPTIMAL, r.status_name
    fun = r.fun + p.offset
    assert fun == pytest.approx(highs_objective(path), rel=1e-9)
    assert fun == pytest.approx(PUBLISHED[name], rel=1e-9)
    assert fun == pytest.approx(REFERENCE[name]["simplex"]["obj"], rel=1e-9)
    # primal feasibility of the returned point
    x = r.x
    assert np.all(x >= p.lb - 1e-9) and np.all(x <= p.ub + 1e-9)
    if p.A_ub.shape[0]:
        assert np.max(p.A_ub @ x - p.b_ub) <= 1e-7 * (1 + np.abs(p.b_ub).max())
    if p.A_eq.shape[0]:
        assert np.max(np.abs(p.A_eq @ x - p.b_eq)) <= 1e-7 * (1 + np.abs(p.b_eq).max())

"""The own simplex on the NETLIB LPs of tests/data/netlib (README.txt there: sources, published
optima): ``linprog(method="simplex")`` (presolve, simplex, certificate on the original rows) must
return a certified OPTIMAL at the target optimum (the published value, or HiGHS's where the
published one is off; :mod:`benchmarks._netlib`), on the problem as read and on its equivalent
forms (tests/_netlib_forms.py), and agree with HiGHS reading the same MPS file."""

from __future__ import annotations

import highspy
import numpy as np
import pytest

from benchmarks._netlib import DATA, ROWS, TARGET
from flexarm.pipeline.optim import linprog, read_lp
from flexarm.pipeline.optim.certificate import certify_lp_status
from flexarm.pipeline.optim.standard_form import lp_arrays
from tests._netlib_forms import FORMS, equivalent_form

#: problems of up to 500 rows, the size the dense simplex is tested and timed on
SMALL = sorted((n for n in ROWS if ROWS[n] <= 500), key=ROWS.get)
#: problems of 500 to 2 000 rows (slow: each solve takes seconds to minutes)
MEDIUM = sorted((n for n in ROWS if 500 < ROWS[n] <= 2000), key=ROWS.get)
#: problems on which the own simplex does not yet return a certified optimum (strict xfails)
KNOWN_WEAK: dict[str, str] = {}
#: problems whose single solve takes more than 20 s on the 2-core test machine
SLOW = {"d6cube"}


def highs_objective(name: str) -> float:
    h = highspy.Highs()
    h.setOptionValue("output_flag", False)
    h.readModel(str(DATA / f"{name}.mps"))
    h.run()
    assert h.getModelStatus() == highspy.HighsModelStatus.kOptimal
    return h.getInfo().objective_function_value


def _cases(names):
    def marks(n):
        m = [pytest.mark.slow] if n in SLOW else []
        if n in KNOWN_WEAK:
            m.append(pytest.mark.xfail(reason=KNOWN_WEAK[n], strict=True))
        return m

    return [pytest.param(n, marks=marks(n)) for n in names]


@pytest.mark.parametrize("name", _cases(SMALL))
def test_netlib_certified_optimum(name):
    _check_certified_optimum(name)


@pytest.mark.slow
@pytest.mark.parametrize("name", MEDIUM)
def test_netlib_medium_certified_optimum(name):
    _check_certified_optimum(name)


def _check_certified_optimum(name: str) -> None:
    kw, offset = read_lp(DATA / f"{name}.mps")
    r = linprog(**kw, method="simplex")
    assert r.status_name == "optimal", r.message
    fun = r.fun + offset
    assert fun == pytest.approx(TARGET[name], rel=1e-6)
    assert fun == pytest.approx(highs_objective(name), rel=1e-8)
    # the certificate, measured again here on the arrays as read (not the solver's rows)
    cert = certify_lp_status("optimal", lp_arrays(**kw), r.x, r.y_ub, r.y_eq)
    assert cert.passed, cert.detail
    assert r.primal_residual <= 1e-7 and r.dual_residual <= 1e-7 and r.gap <= 1e-7


FORM_PROBLEMS = [n for n in SMALL if ROWS[n] <= 250 and n not in set(KNOWN_WEAK) | SLOW]
#: forms on which the own simplex does not yet return a certified optimum
WEAK_FORMS: set[tuple[str, str]] = set()


@pytest.mark.parametrize("form", FORMS)
@pytest.mark.parametrize("name", FORM_PROBLEMS)
def test_netlib_equivalent_forms(name, form):
    if (name, form) in WEAK_FORMS:
        pytest.xfail("known weakness (false phase-1 infeasibility, caught by the certificate)")
    kw, offset = read_lp(DATA / f"{name}.mps")
    eq_kw, shift = equivalent_form(kw, form, seed=sum(map(ord, name)))
    r = linprog(**eq_kw, method="simplex")
    assert r.status_name == "optimal", (form, r.message)
    assert r.fun + shift + offset == pytest.approx(TARGET[name], rel=1e-6)


def test_brandy_dependent_rows():
    """brandy (220 rows, dependent equality rows) was called infeasible before presolve."""
    kw, offset = read_lp(DATA / "brandy.mps")
    r = linprog(**kw, method="simplex")
    assert r.success, r.message
    assert r.fun + offset == pytest.approx(1518.5098965, rel=1e-9)
    raw = linprog(**kw, method="simplex", presolve=False)
    # without presolve the simplex's claim is checked, never passed on unproven
    assert raw.status_name in ("optimal", "numerical_error")
    if raw.status_name == "numerical_error":
        assert "not certified" in raw.message
    assert np.isfinite(r.primal_residual)

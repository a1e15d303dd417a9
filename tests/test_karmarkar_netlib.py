"""Karmarkar's method (long steps) on every NETLIB LP of tests/data/netlib of up to 2 000 rows and
on equivalent forms of the first 16 (columns and rows permuted, rows scaled by 10⁻²…10², a
dependent row added, variables made free with an explicit sign row or boxed by a bound that does
not bind), through ``linprog(method="karmarkar")`` — presolve, standard form, the method,
postsolve — as an LP code runs it.

Oracles it did not produce: the target optimum (published, or HiGHS's where the published one
is off: benchmarks/_netlib.py), HiGHS reading the same MPS file, and the certificate module
checking x and the returned duals again here on the LP as posed."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.optimize as so
import scipy.sparse as sp

from benchmarks._netlib import DATA, PUBLISHED, ROWS, TARGET
from tests.test_simplex_netlib import highs_objective
from flexarm.pipeline.optim import linprog, read_lp
from flexarm.pipeline.optim.certificate import check_optimal
from flexarm.pipeline.optim.karmarkar import OPTIMAL, karmarkar
from flexarm.pipeline.optim.standard_form import LPArrays, lp_arrays, to_standard

MAX_ITERATIONS = 80          # issue 18: long steps, every problem and form
#: problems measured above MAX_ITERATIONS on some BLAS thread count, with their measured most
#: (none since the crossover at a relative gap of 1e-6: forplan took 74 long steps with
#: multithreaded OpenBLAS and 90 with one thread before, 69 now)
MORE_ITERATIONS: dict[str, int] = {}
FORMS = ["permuted", "scaled", "dependent", "free_boxed"]
#: every corpus problem of up to 2 000 rows, smallest first; all are slow (out of
#: ``make test-fast``: 140 CPU s for those up to 250 rows), and those above CORPUS_ROWS are
#: ``corpus`` (out of ``make test``: about 8 CPU min; ``make test-corpus`` / ``make test-all``)
CORPUS = sorted((n for n in ROWS if ROWS[n] <= 2000), key=ROWS.get)
CORPUS_ROWS = 356
#: corpus problems run to the end once with this version on the shared 2-core machine (issue 18;
#: those above stair by benchmarks/run_karmarkar_corpus.py, one BLAS thread, a 600 CPU-s guard
#: per problem, at fc2b29c): every corpus problem of up to 2 000 rows
MEASURED = set(CORPUS[:CORPUS.index("stair") + 1]) | {
    "standata", "standgub", "scorpion", "scsd8", "etamacro", "ship04l", "ship04s", "d6cube",
    "grow22", "degen2", "standmps", "scagr25", "agg", "scrs8", "finnis", "seba", "agg2", "agg3",
    "fffff800", "shell", "gfrd-pnc", "perold", "fit1p", "scfxm2", "modszk1", "ship08s",
    "maros", "bnl1", "pilotnov", "pilot4", "nesm", "ship08l", "25fv47", "czprob", "scfxm3",
    "truss", "sctap2", "woodw", "ship12l", "ship12s", "sierra", "ganges", "pilot", "sctap3",
    "degen3", "cycle"}
#: corpus problems Karmarkar does not certify yet, with the measured reason (strict xfail)
#: (standmps 82 → 76 since the crossover at a gap of 1e-4; perold 83 → 65 since a
#: restricted LP the simplex cannot settle grows; d6cube 124 → 61 with one BLAS thread since the
#: direction is projected again when Ã D p is visible — its step off Ã w = 0 had moved b by 61 %)
UNCERTIFIED: dict[str, str] = {
    "degen3": "certified (crossover, 2 simplex solves on all 2604 columns), but after 120 long "
              "steps (fc2b29c, one BLAS thread)",
}


def highs_solution(lp: LPArrays) -> tuple[float, np.ndarray]:
    """(objective, x) of HiGHS through SciPy on the same arrays (an independent solver)."""
    r = so.linprog(lp.c, A_ub=lp.A_ub if lp.A_ub.shape[0] else None,
                   b_ub=lp.b_ub if lp.A_ub.shape[0] else None,
                   A_eq=lp.A_eq if lp.A_eq.shape[0] else None,
                   b_eq=lp.b_eq if lp.A_eq.shape[0] else None,
                   bounds=np.column_stack([lp.lb, lp.ub]), method="highs")
    assert r.status == 0, r.message
    return r.fun, r.x


def netlib(name: str) -> tuple[LPArrays, float]:
    kw, offset = read_lp(DATA / f"{name}.mps")
    return lp_arrays(**kw), offset


def equivalent_form(lp: LPArrays, form: str, x_opt: np.ndarray, seed: int = 0) -> LPArrays:
    """An LP with the same optimal value as ``lp`` (x_opt (n,): one of its optima)."""
    rng = np.random.default_rng(seed)
    c, A_ub, b_ub, A_eq, b_eq = lp.c, lp.A_ub, lp.b_ub, lp.A_eq, lp.b_eq
    lb, ub = lp.lb.copy(), lp.ub.copy()
    n = c.size
    if form == "permuted":
        cols = rng.permutation(n)
        r_ub, r_eq = rng.permutation(b_ub.size), rng.permutation(b_eq.size)
        return LPArrays(c[cols], A_ub[r_ub][:, cols], b_ub[r_ub], A_eq[r_eq][:, cols], b_eq[r_eq],
                        lb[cols], ub[cols])
    if form == "scaled":
        s_ub = 10.0 ** rng.uniform(-2, 2, b_ub.size)
        s_eq = 10.0 ** rng.uniform(-2, 2, b_eq.size) * rng.choice([-1.0, 1.0], b_eq.size)
        return LPArrays(c, sp.diags(s_ub) @ A_ub, s_ub * b_ub, sp.diags(s_eq) @ A_eq, s_eq * b_eq,
                        lb, ub)
    if form == "dependent":       # the sum of two rows of the same kind is implied by them
        if b_eq.size >= 2:
            i, j = rng.choice(b_eq.size, 2, replace=False)
            A_eq = sp.vstack([A_eq, A_eq[i] + A_eq[j]]).tocsr()
            b_eq = np.append(b_eq, b_eq[i] + b_eq[j])
        else:
            i, j = rng.choice(b_ub.size, 2, replace=False)
            A_ub = sp.vstack([A_ub, A_ub[i] + A_ub[j]]).tocsr()
            b_ub = np.append(b_ub, b_ub[i] + b_ub[j])
        return LPArrays(c, A_ub, b_ub, A_eq, b_eq, lb, ub)
    if form == "free_boxed":
        plain = np.flatnonzero((lb == 0) & np.isinf(ub))
        free, boxed = plain[0::3], plain[1::3]
        lb[free] = -np.inf             # x_j ≥ 0 becomes the row −x_j ≤ 0
        sign_rows = sp.csr_matrix((-np.ones(free.size), (np.arange(free.size), free)),
                                  shape=(free.size, n))
        A_ub = sp.vstack([A_ub, sign_rows]).tocsr()
        b_ub = np.append(b_ub, np.zeros(free.size))
        ub[boxed] = x_opt[boxed] + 10.0 * (1.0 + np.abs(x_opt[boxed]))   # never binds
        return LPArrays(c, A_ub, b_ub, A_eq, b_eq, lb, ub)
    raise ValueError(form)


def solve_and_certify(lp: LPArrays, **options):
    """``linprog(method="karmarkar", **options)`` on ``lp`` (presolve, standard form,
    Karmarkar's method, postsolve); its x and duals checked again here on ``lp`` itself.
    Returns (result, x, certificate on lp)."""
    r = linprog(lp.c, lp.A_ub, lp.b_ub, lp.A_eq, lp.b_eq, np.column_stack([lp.lb, lp.ub]),
                method="karmarkar", **options)
    # the answer is Karmarkar's own (solved again without linprog's scaling at most)
    assert r.crossover == "" and r.polished in ("", "without_scaling")
    y_ub = np.zeros(lp.b_ub.size) if r.y_ub is None else r.y_ub
    y_eq = np.zeros(lp.b_eq.size) if r.y_eq is None else r.y_eq
    cert = check_optimal(lp.c, r.x, lp.A_ub, lp.b_ub, lp.A_eq, lp.b_eq, lp.lb, lp.ub, y_ub, y_eq,
                         float(lp.c @ r.x))
    return r, r.x, cert


def _corpus_case(name: str):
    long = ROWS[name] > CORPUS_ROWS
    marks = [pytest.mark.slow] + ([pytest.mark.corpus] if long else [])
    if name not in MEASURED:
        marks.append(pytest.mark.skip(reason="not run to the end yet (see MEASURED)"))
    elif name in UNCERTIFIED:
        marks.append(pytest.mark.xfail(strict=True, reason=UNCERTIFIED[name]))
    return pytest.param(name, marks=marks, id=name)


@pytest.mark.parametrize("name", [_corpus_case(n) for n in CORPUS])
def test_karmarkar_netlib_certified_optimum(name):
    lp, offset = netlib(name)
    r, x, cert = solve_and_certify(lp)
    assert r.status == OPTIMAL, (r.message, r.stop_reason)
    assert cert.passed, cert.detail          # the duals certify x on the LP as posed
    assert r.iterations <= MORE_ITERATIONS.get(name, MAX_ITERATIONS), r.iterations
    fun = float(lp.c @ x) + offset
    assert fun == pytest.approx(TARGET[name], rel=1e-6)
    assert fun == pytest.approx(highs_objective(name), rel=1e-6)


def test_karmarkar_itself_certified_without_presolve():
    """Karmarkar's method alone (no presolve) on a NETLIB LP with free-standing rows: its own
    certificate on the standard form and, mapped back, on the LP as posed."""
    lp, offset = netlib("sc105")
    sf = to_standard(lp)
    r = karmarkar(sf.c, sf.A, sf.b)
    assert r.status == OPTIMAL and r.certificate.passed, r.stop_reason
    x = sf.recover(r.x)
    y_ub, y_eq = sf.duals(r.y)
    cert = check_optimal(lp.c, x, lp.A_ub, lp.b_ub, lp.A_eq, lp.b_eq, lp.lb, lp.ub, y_ub, y_eq,
                         float(lp.c @ x))
    assert cert.passed, cert.detail
    assert float(lp.c @ x) + offset == pytest.approx(PUBLISHED["sc105"], rel=1e-6)


# forms Karmarkar does not certify yet: strict, so a fix shows as XPASS (lotfi and sc205
# free_boxed are certified since the polish also ranks columns by the basic indicator)
UNCERTIFIED_FORMS: dict[tuple[str, str], str] = {}


@pytest.mark.slow
@pytest.mark.parametrize("name,form", [
    pytest.param(name, form, marks=pytest.mark.xfail(
        strict=True, reason=UNCERTIFIED_FORMS[(name, form)]))
    if (name, form) in UNCERTIFIED_FORMS else (name, form)
    for name in sorted(PUBLISHED) for form in FORMS])
def test_karmarkar_netlib_equivalent_forms(name, form):
    lp, offset = netlib(name)
    ref, x_opt = highs_solution(lp)
    variant = equivalent_form(lp, form, x_opt, seed=sum(map(ord, name + form)))
    ref_variant, _ = highs_solution(variant)
    assert ref_variant == pytest.approx(ref, rel=1e-9)      # the form is equivalent indeed
    r, x, cert = solve_and_certify(variant)
    assert r.status == OPTIMAL and cert.passed, (r.stop_reason, cert.detail)
    assert r.iterations <= MAX_ITERATIONS, r.iterations
    assert float(variant.c @ x) + offset == pytest.approx(PUBLISHED[name], rel=1e-6)


#: NETLIB problems of 100–400 rows on which the normal-equations path (sparse Cholesky, QR for
#: the last iterates only) was measured certified
CHOLESKY_CASES = ["share1b", "bandm", "capri", "scfxm1", "stair", "scorpion", "ship04s"]


@pytest.mark.slow
@pytest.mark.parametrize("name", CHOLESKY_CASES)
def test_karmarkar_cholesky_certified_optimum(name):
    lp, offset = netlib(name)
    r, x, cert = solve_and_certify(lp, factorization="cholesky")
    assert r.status == OPTIMAL, (r.message, r.stop_reason)
    assert cert.passed, cert.detail
    assert r.iterations <= MAX_ITERATIONS, r.iterations
    assert float(lp.c @ x) + offset == pytest.approx(TARGET[name], rel=1e-6)

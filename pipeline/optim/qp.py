"""The project's own dense convex QP solver: a dual active-set method (Goldfarb–Idnani), compiled.

Problem::

    minimise  ½ xᵀ H x + fᵀ x
    s.t.      A_eq x = b_eq,   A_ub x ≤ b_ub,   lb ≤ x ≤ ub      (lb/ub may be ∓inf)

Method (dual active set, Goldfarb & Idnani 1983, written for tiny dense problems): start from the
unconstrained minimum −H⁻¹f, add the equality rows, then repeatedly add the most violated
inequality p. Each step solves the KKT system of the working set N (columns = active normals)
with the new normal n_p on the right-hand side: ``r = (NᵀH⁻¹N)⁻¹NᵀH⁻¹n_p``, ``z = H⁻¹(n_p − N r)``;
the primal point moves by −t z, the active multipliers by −t r, the new multiplier grows by t.
A full step (t = violation / zᵀn_p) makes p active; a shorter step (a multiplier of the working
set reaches zero first) drops that row and retries p. Dual feasibility holds throughout, so no
phase 1 is needed; the iterate is optimal as soon as no row is violated. For n ≤ 10 and a few
dozen rows every step is a few hundred flops (explicit H⁻¹, small Cholesky of NᵀH⁻¹N); two
rounds of iterative refinement of the final KKT system (residuals with H itself) remove the
round-off that the explicit inverse brings for ill-conditioned H.

For more unknowns the factored core keeps instead the factorization J = L⁻ᵀQ of Goldfarb &
Idnani (JᵀHJ = I, JᵀN = [R; 0]), updated by a Householder reflection when a row joins and
Givens rotations when one leaves — O(n²) per step — and reuses its working set between
proximal rounds; :func:`qp_solve` chooses the core by size. Both cores run the one add/drop
driver :func:`gi_solve`, compiled once per core. No kernel calls BLAS or LAPACK, so
the iterates do not depend on the BLAS thread count.

H must be positive definite for the core. :func:`solve_qp` also accepts positive
*semi*-definite H with proximal-point outer iterations (min f(x) + ρ/2‖x − x_k‖², x_k ← x), which
converge to a solution of the unregularised problem.

:func:`gi_solve` is the compiled core (callable from other ``@njit`` code, e.g. the rate kernels);
:func:`qp_solve_certified` adds the proximal rounds and decides the status by the KKT certificate
of the answer on the original problem (:mod:`.qp_certificate`); :func:`solve_qp` is the checked
Python entry point returning a :class:`QPResult`, every status confirmed by :mod:`.certificate`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit

from ..linalg.dense_cholesky import cholesky_inplace
from .common import SolverStatus
from .qp_certificate import confirm, kkt_residuals, passes

OPTIMAL, ITERATION_LIMIT, INFEASIBLE, NOT_CONVEX, UNBOUNDED, NUMERICAL = 0, 1, 2, 3, 4, 5
STATUS_NAMES = ("optimal", "iteration_limit", "infeasible", "not_convex", "unbounded",
                "numerical")

_TOL_DEP = 1e-12   # n_pᵀz below this fraction of n_pᵀH⁻¹n_p: n_p depends on the working set
_FACTORED_N = 10   # unknowns above which qp_solve uses the factored core (Givens updates)
_FACTORED_ROWS = 6  # … or, with proximal rounds, rows per unknown above which it does

# Compile time: integer starts and constant arguments are np.int64 values, not literals — a
# literal 0 or -1 (typed Literal[int], also while numba infers a loop) compiles a second copy of
# every callee it reaches (_kkt_point, refine_kkt, cholesky_leading, _drop_from_factor, …).


# --------------------------------------------------------------------------- small dense kernels
@njit(cache=True)
def cholesky_leading(A, k, no_tol):
    """Lower Cholesky factor of the leading k×k block of A, in place; False if not PD.

    ``no_tol`` (≥k,) holds zeros: the pivot test of the shared kernel is then plain s > 0.
    """
    return cholesky_inplace(A[:k, :k], no_tol, 0.0)[0] < 0


@njit(cache=True)
def cholesky_solve_inplace(L, k, y):
    """Solve (L Lᵀ) x = y for the leading k×k factor L; y (≥k,) is overwritten by x."""
    for i in range(k):
        s = y[i]
        for m in range(i):
            s -= L[i, m] * y[m]
        y[i] = s / L[i, i]
    for i in range(k - 1, -1, -1):
        s = y[i]
        for m in range(i + 1, k):
            s -= L[m, i] * y[m]
        y[i] = s / L[i, i]


@njit(cache=True)
def spd_inverse(H, Hinv):
    """Hinv ← H⁻¹ for a symmetric positive-definite H (n, n); False if H is not PD."""
    n = H.shape[0]
    L = H.copy()
    if not cholesky_leading(L, n, np.zeros(n)):
        return False
    e = np.empty(n)
    for j in range(n):
        e[:] = 0.0
        e[j] = 1.0
        cholesky_solve_inplace(L, n, e)
        Hinv[:, j] = e
    return True


# --------------------------------------------------------------------------- explicit core: H⁻¹
@njit(cache=True)
def _working_set_system(Hinv, C, active, k, HiN, S, no_tol):
    """HiN ← H⁻¹N and S ← chol(NᵀH⁻¹N) of the working set N = C[active[:k]]ᵀ.

    Returns False when NᵀH⁻¹N is not positive definite (linearly dependent working rows).
    """
    n = Hinv.shape[0]
    for a in range(k):
        row = active[a]
        for i in range(n):
            s = 0.0
            for j in range(n):
                s += Hinv[i, j] * C[row, j]
            HiN[i, a] = s
    for a in range(k):
        row = active[a]
        for b in range(k):
            s = 0.0
            for j in range(n):
                s += C[row, j] * HiN[j, b]
            S[a, b] = s
    return k == 0 or cholesky_leading(S, k, no_tol)


@njit(cache=True)
def _schur_step(C, active, k, HiN, S, v, r):
    """r ← S⁻¹(Nᵀv − r) and v ← v − HiN r, in place (S = chol(NᵀH⁻¹N) of the working set).

    With v = H⁻¹n_p, r = 0 this is the Goldfarb–Idnani step (r = multiplier change, v = the
    primal direction z); with v = H⁻¹r₁, r = r₂ it is the correction of :func:`refine_kkt`.
    """
    n = v.shape[0]
    for a in range(k):
        s = -r[a]
        for j in range(n):
            s += C[active[a], j] * v[j]
        r[a] = s
    if k > 0:
        cholesky_solve_inplace(S, k, r)
    for i in range(n):
        s = v[i]
        for a in range(k):
            s -= HiN[i, a] * r[a]
        v[i] = s


@njit(cache=True)
def refine_kkt(H, Hinv, f, C, d, active, k, x, u, HiN, S, no_tol, steps):
    """Iterative refinement of the KKT point of the working set: H x + f + N u = 0, Nᵀx = d_A.

    The residuals are formed with H itself, the corrections solved with H⁻¹ and the Schur
    complement (whose round-off grows with cond(H)); ``steps`` rounds remove that round-off.
    """
    n = H.shape[0]
    r1 = np.empty(n)
    r2 = np.empty(max(k, 1))
    dx = np.empty(n)
    _working_set_system(Hinv, C, active, k, HiN, S, no_tol)
    for _ in range(steps):
        for i in range(n):
            s = -f[i]
            for j in range(n):
                s -= H[i, j] * x[j]
            for a in range(k):
                s -= C[active[a], i] * u[a]
            r1[i] = s
        for a in range(k):
            s = d[active[a]]
            for j in range(n):
                s -= C[active[a], j] * x[j]
            r2[a] = s
        for i in range(n):
            s = 0.0
            for j in range(n):
                s += Hinv[i, j] * r1[j]
            dx[i] = s
        # du = S⁻¹ (NᵀH⁻¹r1 − r2); dx = H⁻¹r1 − HiN du
        _schur_step(C, active, k, HiN, S, dx, r2)
        for i in range(n):
            x[i] += dx[i]
        for a in range(k):
            u[a] += r2[a]


@njit(cache=True, inline="always")
def _dual_step_limit(active, k, n_eq, r, u, sign):
    """(t₁, position): the longest dual step ``sign``·t along −r before a working inequality's
    multiplier u (k,) reaches zero, and that row's working-set position (−1: none blocks)."""
    t1 = np.inf
    drop = np.int64(-1)
    for a in range(k):
        if active[a] < n_eq:
            continue
        ra = sign * r[a]
        if ra > 1e-14 * (1.0 + abs(u[a])) and u[a] / ra < t1:
            t1 = u[a] / ra
            drop = a
    return t1, drop


@njit(cache=True, inline="always")
def _consistent_dependent(active, k, d, r, viol, scale_p, tol):
    """True when a candidate row that depends on the working set (n_p = N r) is violated by no
    more than round-off: its violation is then Σ r_a d_a − d_p, and r's round-off (relative to
    max|r_a|, of order ``tol``) on working rows with large |d_a| fakes violations of
    ~tol·max|r_a|·max|d_a| (QFORPLAN: x ≥ 0 "violated" by 3e-9 through equalities of
    rhs 7e6, which made the core drop and re-add the same rows forever)."""
    rmax = 0.0
    dmax = 0.0
    for a in range(k):
        rmax = max(rmax, abs(r[a]))
        dmax = max(dmax, abs(d[active[a]]))
    return abs(viol) <= scale_p + tol * rmax * dmax


@njit(cache=True, inline="always")
def _take_step(x, z, u, r, k, step):
    """The primal–dual step of the core: x −= step·z, u[:k] −= step·r[:k]."""
    for i in range(x.shape[0]):
        x[i] -= step * z[i]
    for a in range(k):
        u[a] -= step * r[a]


@njit(cache=True, inline="always")
def _drop_working_row(active, u, is_active, drop, k):
    """Remove working-set position ``drop`` (row and multiplier); returns the new size."""
    is_active[active[drop]] = False
    for a in range(drop, k - 1):
        active[a] = active[a + 1]
        u[a] = u[a + 1]
    return k - 1


@njit(cache=True, inline="always")
def _write_ray(lam, active, k, r, cand, sign):
    """lam (mc,) ← the Farkas ray of a violated row ``cand`` that the working set cannot take.

    With z = 0 the normal is n_p = N r and no working inequality blocks (sign·r_a ≤ 0), so
    λ_p = sign, λ_a = −sign·r_a (≥ 0 on inequalities) gives Cᵀλ = 0 and dᵀλ = −|violation| < 0:
    no x satisfies the rows (checked by :func:`certificate.check_infeasible`)."""
    lam[:] = 0.0
    lam[cand] = sign
    for a in range(k):
        lam[active[a]] = -sign * r[a]


# --------------------------------------------------------------------------- medium size: J = L⁻ᵀQ
@njit(cache=True)
def compressed_rows(C):
    """Compressed rows of a dense (mc, n) matrix: (start (mc+1,), col (nnz,), value (nnz,))."""
    mc, n = C.shape
    nnz = 0
    for i in range(mc):
        for j in range(n):
            if C[i, j] != 0.0:
                nnz += 1
    start = np.zeros(mc + 1, dtype=np.int64)
    col = np.empty(nnz, dtype=np.int64)
    val = np.empty(nnz)
    k = np.int64(0)
    for i in range(mc):
        for j in range(n):
            if C[i, j] != 0.0:
                col[k] = j
                val[k] = C[i, j]
                k += 1
        start[i + 1] = k
    return start, col, val


@njit(cache=True)
def profile_cholesky(L):
    """Lower Cholesky factor of the symmetric (n, n) L in place, skipping its envelope of zeros.

    Row i of the factor is zero left of row i's first nonzero (the profile), so the sums run over
    the overlap of two rows' profiles only: O(n²) for diagonal or banded H, n³/6 for dense.
    The strict upper triangle is zeroed. Returns False if a pivot is ≤ 0 (not PD) or not finite.
    """
    n = L.shape[0]
    first = np.empty(n, dtype=np.int64)
    for i in range(n):
        first[i] = i
        for j in range(i):
            if L[i, j] != 0.0:
                first[i] = j
                break
        for j in range(i + 1, n):
            L[i, j] = 0.0
    for j in range(n):
        s = L[j, j]
        for m in range(first[j], j):
            s -= L[j, m] * L[j, m]
        if not (np.isfinite(s) and s > 0.0):
            return False
        ljj = np.sqrt(s)
        L[j, j] = ljj
        for i in range(j + 1, n):
            if first[i] > j:
                continue
            t = L[i, j]
            for m in range(max(first[i], first[j]), j):
                t -= L[i, m] * L[j, m]
            L[i, j] = t / ljj
    return True


@njit(cache=True)
def inverse_factor(H, JT):
    """JT ← L⁻¹ with H = L Lᵀ (so that J = L⁻ᵀ and J Jᵀ = H⁻¹); False if H is not PD."""
    n = H.shape[0]
    L = H.copy()
    if not profile_cholesky(L):
        return False
    first = np.empty(n, dtype=np.int64)   # first nonzero of each row of L
    for i in range(n):
        first[i] = i
        for j in range(i):
            if L[i, j] != 0.0:
                first[i] = j
                break
    JT[:, :] = 0.0
    for j in range(n):   # column j of L⁻¹ by forward substitution (zeros of L skipped)
        JT[j, j] = 1.0 / L[j, j]
        for i in range(j + 1, n):
            s = 0.0
            for m in range(max(j, first[i]), i):
                s -= L[i, m] * JT[m, j]
            JT[i, j] = s / L[i, i]
    return True


@njit(cache=True)
def _jt_times_row(JT, start, col, val, p, dv):
    """dv ← Jᵀ c_p for the sparse constraint row p (J = JTᵀ)."""
    n = JT.shape[0]
    for i in range(n):
        s = 0.0
        for q in range(start[p], start[p + 1]):
            s += JT[i, col[q]] * val[q]
        dv[i] = s


@njit(cache=True)
def _givens(a, b):
    """(c, s, h) with [c s; −s c]·(a, b) = (h, 0)."""
    if b == 0.0:
        return 1.0, 0.0, a
    h = np.hypot(a, b)
    return a / h, b / h, h


@njit(cache=True)
def _rotate_rows(M, i, c, s, first):
    """Rows i, i+1 of M ← [c s; −s c]·(rows i, i+1), from column ``first`` on."""
    for t in range(first, M.shape[1]):
        a = M[i, t]
        b = M[i + 1, t]
        M[i, t] = c * a + s * b
        M[i + 1, t] = -s * a + c * b


@njit(cache=True)
def _add_to_factor(JT, R, k, dv, z):
    """Append the row whose Jᵀn_p is ``dv`` to the working set of size k.

    A Householder reflection of J[:, k:] maps dv[k:] to (α, 0, …, 0); only the rows of Jᵀ where
    the reflector v = dv[k:] − α·e₁ is nonzero change (a bound row touches few). ``z`` (n,) is
    J[:, k:]·dv[k:] (the step direction, already computed), so vᵀJ[:, k:]ᵀ = z − α·J[:, k] costs
    O(n) and the update O(n·nnz(v)).
    """
    n = JT.shape[0]
    norm2 = 0.0
    for i in range(k, n):
        norm2 += dv[i] * dv[i]
    tail = norm2 - dv[k] * dv[k]
    if tail > 0.0:
        norm = np.sqrt(norm2)
        alpha = -norm if dv[k] >= 0.0 else norm
        v0 = dv[k] - alpha
        vtv = tail + v0 * v0
        beta = 2.0 / vtv
        dv[k] = v0   # the reflector v in dv[k:]
        w = np.empty(n)
        for t in range(n):
            w[t] = z[t] - alpha * JT[k, t]
        for i in range(k, n):
            vi = dv[i]
            if vi != 0.0:
                c = beta * vi
                for t in range(n):
                    JT[i, t] -= c * w[t]
        dv[k] = alpha
    for i in range(k):
        R[i, k] = dv[i]
    R[k, k] = dv[k]


@njit(cache=True)
def _drop_from_factor(JT, R, k, l):
    """Remove position l of the working set of size k: shift R's columns, restore the triangle."""
    for c in range(l, k - 1):
        for i in range(c + 2):
            R[i, c] = R[i, c + 1]
    for i in range(l, k - 1):
        c, s, h = _givens(R[i, i], R[i + 1, i])
        if s != 0.0:
            R[i, i] = h
            R[i + 1, i] = 0.0
            for t in range(i + 1, k - 1):
                a = R[i, t]
                b = R[i + 1, t]
                R[i, t] = c * a + s * b
                R[i + 1, t] = -s * a + c * b
            _rotate_rows(JT, i, c, s, 0)


@njit(cache=True)
def _solve_upper(R, k, y):
    """y[:k] ← R⁻¹ y[:k] (R upper triangular)."""
    for i in range(k - 1, -1, -1):
        s = y[i]
        for j in range(i + 1, k):
            s -= R[i, j] * y[j]
        y[i] = s / R[i, i]


@njit(cache=True)
def _solve_upper_transposed(R, k, y):
    """y[:k] ← R⁻ᵀ y[:k]."""
    for i in range(k):
        s = y[i]
        for j in range(i):
            s -= R[j, i] * y[j]
        y[i] = s / R[i, i]


@njit(cache=True)
def _kkt_solve(JT, R, k, g1, g2, dx, du):
    """Solve H dx + N du = g1, Nᵀdx = g2 (g2 (≥k,)) with J Jᵀ = H⁻¹, JᵀN = [R; 0].

    With dx = J w: w[:k] = R⁻ᵀg2, w[k:] = (Jᵀg1)[k:], du = R⁻¹((Jᵀg1)[:k] − w[:k]).
    """
    n = JT.shape[0]
    w = np.empty(n)
    for i in range(n):
        s = 0.0
        for j in range(n):
            s += JT[i, j] * g1[j]
        w[i] = s
    for a in range(k):
        du[a] = w[a]
        w[a] = g2[a]
    _solve_upper_transposed(R, k, w)
    for a in range(k):
        du[a] -= w[a]
    _solve_upper(R, k, du)
    dx[:] = 0.0
    for i in range(n):
        wi = w[i]
        if wi != 0.0:
            for j in range(n):
                dx[j] += wi * JT[i, j]


@njit(cache=True)
def _kkt_point(H, JT, R, f, C, d, active, k, x, u, steps):
    """(x, u) ← the KKT point of the working set (H x + f + N u = 0, Nᵀx = d_A), refined.

    ``steps`` < 0: start from the current (x, u) (refinement only); else solve from scratch.
    Every refinement round forms the residuals with H itself.
    """
    n = H.shape[0]
    g1 = np.empty(n)
    g2 = np.empty(max(k, 1))
    dx = np.empty(n)
    du = np.empty(max(k, 1))
    rounds = steps
    if steps >= 0:
        for i in range(n):
            g1[i] = -f[i]
        for a in range(k):
            g2[a] = d[active[a]]
        _kkt_solve(JT, R, k, g1, g2, x, u)
    else:
        rounds = -steps
    for _ in range(rounds):
        for i in range(n):
            s = -f[i]
            for j in range(n):
                s -= H[i, j] * x[j]
            g1[i] = s
        for a in range(k):
            row = active[a]
            s = d[row]
            for j in range(n):
                s -= C[row, j] * x[j]
                g1[j] -= C[row, j] * u[a]
            g2[a] = s
        _kkt_solve(JT, R, k, g1, g2, dx, du)
        for i in range(n):
            x[i] += dx[i]
        for a in range(k):
            u[a] += du[a]


@njit(cache=True)
def _restart_working_set(H, JT, R, f, C, d, n_eq, active, k, x, u, is_active):
    """(x, u) ← the KKT point of the working set, dropping rows whose multipliers are negative.

    Any working set with multipliers ≥ 0 is a valid dual-feasible start of the method. Returns
    (new size, rows dropped); JT/R/active/is_active are updated in place.
    """
    drops = 0
    while True:
        _kkt_point(H, JT, R, f, C, d, active, k, x, u, np.int64(0))
        drop = np.int64(-1)
        for a in range(k):
            if active[a] >= n_eq and u[a] < 0.0 and (drop < 0 or u[a] < u[drop]):
                drop = a
        if drop < 0:
            return k, drops
        drops += 1
        _drop_from_factor(JT, R, k, drop)
        is_active[active[drop]] = False
        for a in range(drop, k - 1):
            active[a] = active[a + 1]
        k -= 1


# --------------------------------------------------------------------------- the add/drop driver
@njit(cache=True)
def make_workspace(n, mc):
    """State of :func:`gi_solve` for n unknowns and mc rows (allocate once; keep it between calls
    on the same H and rows to warm-start the factored core): (scale (mc,) the rows' feasibility
    tolerances, active (n,) working rows, u (n + 1,) their multipliers, is_active (mc,),
    skipped (mc,) rows set aside as dependent, z (n,) and r (n,) the step, T (n, n) chol(NᵀH⁻¹N)
    or the triangle R of JᵀN = [R; 0], HiN (n, n) H⁻¹N, no_tol (n,) zeros, size (1,) the
    working-set size)."""
    return (np.empty(mc), np.empty(n, dtype=np.int64), np.zeros(n + 1),
            np.zeros(mc, dtype=np.bool_), np.zeros(mc, dtype=np.bool_), np.empty(n),
            np.empty(n), np.zeros((n, n)), np.empty((n, n)), np.zeros(n),
            np.zeros(1, dtype=np.int64))


@njit(cache=True, inline="always")
def _step_explicit(Hinv, C, d, active, k, cand, x, z, r, HiN, S, no_tol):
    """Explicit core: z ← H⁻¹n_p − H⁻¹N r, r[:k] ← S⁻¹NᵀH⁻¹n_p with H⁻¹N and S = chol(NᵀH⁻¹N)
    rebuilt; returns (n_pᵀH⁻¹n_p, zᵀn_p, c_pᵀx − d_p)."""
    n = Hinv.shape[0]
    npHnp = 0.0
    for i in range(n):
        s = 0.0
        for j in range(n):
            s += Hinv[i, j] * C[cand, j]
        z[i] = s
        npHnp += s * C[cand, i]
    _working_set_system(Hinv, C, active, k, HiN, S, no_tol)
    r[:k] = 0.0
    _schur_step(C, active, k, HiN, S, z, r)
    zn = 0.0
    viol = -d[cand]
    for j in range(n):
        zn += z[j] * C[cand, j]
        viol += C[cand, j] * x[j]
    return npHnp, zn, viol


@njit(cache=True, inline="always")
def _step_factored(JT, R, start, col, val, d, k, cand, x, z, r, dv):
    """Factored core: dv ← Jᵀn_p, r[:k] ← R⁻¹dv[:k], z ← J[:, k:]dv[k:] (rows by their
    nonzeros); returns (n_pᵀH⁻¹n_p, zᵀn_p, c_pᵀx − d_p)."""
    n = JT.shape[0]
    _jt_times_row(JT, start, col, val, cand, dv)
    npHnp = 0.0
    zn = 0.0
    for i in range(n):
        npHnp += dv[i] * dv[i]
        r[i] = dv[i]
        if i >= k:
            zn += dv[i] * dv[i]
    z[:] = 0.0
    for i in range(k, n):
        di = dv[i]
        if di != 0.0:
            for j in range(n):
                z[j] += di * JT[i, j]
    _solve_upper(R, k, r)
    viol = -d[cand]
    for q in range(start[cand], start[cand + 1]):
        viol += val[q] * x[col[q]]
    return npHnp, zn, viol


@njit(cache=True)
def gi_solve(H, F, f, C, d, n_eq, x, lam, max_iter, tol, work, rows, warm):
    """Goldfarb–Idnani dual active-set core, written once for two ways to solve the working
    set's KKT systems; ``rows`` chooses the way, and numba compiles one specialisation per
    choice (``rows is None`` branches are pruned at compile time), so neither pays for the other:

    - ``rows`` None (robot-sized QPs): F = H⁻¹ explicit; every step rebuilds H⁻¹N and
      chol(NᵀH⁻¹N) (a few hundred flops for n ≤ 10); every call starts from −H⁻¹f.
    - ``rows`` = :func:`compressed_rows` (C) (medium sizes): F = Jᵀ with J = L⁻ᵀQ (JᵀHJ = I,
      JᵀN = [R; 0], from :func:`inverse_factor`), updated by a Householder reflection when a row
      joins and Givens rotations when one leaves (O(n²) per step); rows used through their
      nonzeros; with ``warm`` the call starts from the previous call's working set in ``work``
      (same H, C, d; only f changed) after dropping rows whose multipliers turn negative, and a
      dependent row that seems inconsistent first restarts from the working set's exact KKT
      point (round-off in x can fake a violation).

    A candidate that depends on the working set and is violated by no more than round-off
    (:func:`_consistent_dependent`) is skipped until a row leaves.

    Args:
        H: (n, n) the positive-definite Hessian (for the final refinement).
        F: (n, n) H⁻¹ or Jᵀ (see above).
        f: (n,) linear term.
        C: (mc, n) constraint rows; rows 0…n_eq−1 are equalities ``C x = d``, the rest ``C x ≤ d``.
        d: (mc,) right-hand sides.
        n_eq: number of leading equality rows.
        x: (n,) output: the solution (the last iterate if not optimal).
        lam: (mc,) output: multipliers (≥ 0 for inequalities; 0 for inactive rows); on
            INFEASIBLE the Farkas ray of :func:`_write_ray` instead.
        max_iter: limit on added/dropped rows (≤ 0: automatic, 10·(mc + n) + 50).
        tol: feasibility tolerance, relative to 1 + |d_i| and the row norm.
        work: from :func:`make_workspace` (n, mc).
        rows: None or :func:`compressed_rows` (C).
        warm: reuse the working set in ``work`` (factored core only).

    Returns:
        (status, iterations): status OPTIMAL, ITERATION_LIMIT or INFEASIBLE.
    """
    n = H.shape[0]
    mc = C.shape[0]
    if max_iter <= 0:
        max_iter = 10 * (mc + n) + 50
    scale, active, u, is_active, skipped, z, r, T, HiN, no_tol, size = work
    if rows is not None:
        start, col, val = rows
        dv = np.empty(n)
    it = 0
    if rows is not None and warm:
        k, drops = _restart_working_set(H, F, T, f, C, d, n_eq, active, size[0], x, u,
                                        is_active)
        it += drops
        p = n_eq
    else:
        if rows is None:   # x = −H⁻¹f
            for i in range(n):
                s = 0.0
                for j in range(n):
                    s -= F[i, j] * f[j]
                x[i] = s
        else:              # x = −J Jᵀf
            for i in range(n):
                s = 0.0
                for j in range(n):
                    s += F[i, j] * f[j]
                dv[i] = s
            x[:] = 0.0
            for i in range(n):
                for j in range(n):
                    x[j] -= dv[i] * F[i, j]
        is_active[:] = False
        for i in range(mc):
            nrm = 0.0
            for j in range(n):
                nrm = max(nrm, abs(C[i, j]))
            scale[i] = tol * max(1.0, abs(d[i])) * max(1.0, nrm)
        k = np.int64(0)
        p = 0
    lam[:] = 0.0
    skipped[:] = False
    n_skipped = 0
    status = OPTIMAL
    restarted = False
    while True:
        # ---- choose the row to add: equalities first (in order), then the most violated
        if p < n_eq:   # (with k == n the row is dependent: skipped if consistent, else a ray)
            cand = p
            p += 1
        else:
            cand = np.int64(-1)
            worst = 0.0
            for i in range(n_eq, mc):
                if is_active[i] or skipped[i]:
                    continue
                if rows is None:
                    s = 0.0
                    for j in range(n):
                        s += C[i, j] * x[j]
                    s -= d[i]
                else:
                    s = -d[i]
                    for q in range(start[i], start[i + 1]):
                        s += val[q] * x[col[q]]
                v = s / (scale[i] / tol)
                if s > scale[i] and v > worst:
                    worst = v
                    cand = i
            if cand < 0:
                break
        is_eq = cand < n_eq
        u_p = 0.0
        # ---- add cand, dropping working rows until it becomes active
        while True:
            it += 1
            if it > max_iter:
                status = ITERATION_LIMIT
                break
            if rows is None:
                npHnp, zn, viol = _step_explicit(F, C, d, active, k, cand, x, z, r, HiN, T,
                                                 no_tol)
            else:
                npHnp, zn, viol = _step_factored(F, T, start, col, val, d, k, cand, x, z, r, dv)
            sign = 1.0
            if is_eq and viol < 0.0:
                sign = -1.0   # an equality may need the opposite direction
            t1, drop = _dual_step_limit(active, k, n_eq, r, u, sign)
            dependent = k == n or zn <= _TOL_DEP * npHnp
            t2 = np.inf
            if dependent:
                if _consistent_dependent(active, k, d, r, viol, scale[cand], tol):
                    if not is_eq:   # not a candidate again until a row leaves
                        skipped[cand] = True
                        n_skipped += 1
                    break   # a redundant row: skip it
                if drop < 0 and rows is not None and not restarted:
                    k, drops = _restart_working_set(H, F, T, f, C, d, n_eq, active, k, x, u,
                                                    is_active)
                    it += drops
                    restarted = True
                    skipped[:] = False
                    n_skipped = 0
                    if is_eq:
                        p -= 1
                    break
                if drop < 0:
                    status = INFEASIBLE
                    _write_ray(lam, active, k, r, cand, sign)
                    break
                t = t1
            else:
                t2 = abs(viol) / zn
                t = min(t1, t2)
            _take_step(x, z, u, r, k, sign * t)
            u_p += sign * t
            if not dependent and t2 <= t1:
                if rows is not None:
                    _add_to_factor(F, T, k, dv, z)
                active[k] = cand
                u[k] = u_p
                is_active[cand] = True
                k += 1
                restarted = False
                break
            # partial step: drop the blocking row and retry cand (rows skipped as dependent
            # may be independent of the smaller working set)
            if n_skipped > 0:
                skipped[:] = False
                n_skipped = 0
            if rows is not None:
                _drop_from_factor(F, T, k, drop)
            k = _drop_working_row(active, u, is_active, drop, k)
        if status != OPTIMAL:
            break
    size[0] = k
    if status == OPTIMAL:
        if rows is None:
            refine_kkt(H, F, f, C, d, active, k, x, u, HiN, T, no_tol, np.int64(2))
        else:
            _kkt_point(H, F, T, f, C, d, active, k, x, u, np.int64(-2))
    if status != INFEASIBLE:
        for a in range(k):
            lam[active[a]] = u[a]
    return status, it


@njit(cache=True)
def box_rows(lb, ub, A_ub, b_ub, A_eq, b_eq):
    """Stack equalities, finite bounds and general rows into (C, d, n_eq) for :func:`gi_solve`."""
    n = lb.shape[0]
    n_eq = A_eq.shape[0]
    nb = 0
    for i in range(n):
        if ub[i] < np.inf:
            nb += 1
        if lb[i] > -np.inf:
            nb += 1
    mc = n_eq + nb + A_ub.shape[0]
    C = np.zeros((mc, n))
    d = np.empty(mc)
    for i in range(n_eq):
        C[i] = A_eq[i]
        d[i] = b_eq[i]
    row = n_eq
    for i in range(n):
        if ub[i] < np.inf:
            C[row, i] = 1.0
            d[row] = ub[i]
            row += 1
        if lb[i] > -np.inf:
            C[row, i] = -1.0
            d[row] = -lb[i]
            row += 1
    for i in range(A_ub.shape[0]):
        C[row] = A_ub[i]
        d[row] = b_ub[i]
        row += 1
    return C, d, n_eq


@njit(cache=True)
def qp_solve(H, f, A_ub, b_ub, A_eq, b_eq, lb, ub, prox, max_outer, max_iter, tol, x0):
    """:func:`qp_solve_certified` without the measured residuals: (status, x (n,),
    multipliers (mc,), iterations)."""
    status, x, lam, total, _, _, _, _ = qp_solve_certified(H, f, A_ub, b_ub, A_eq, b_eq, lb, ub,
                                                           prox, max_outer, max_iter, tol, x0)
    return status, x, lam, total


@njit(cache=True)
def qp_solve_certified(H, f, A_ub, b_ub, A_eq, b_eq, lb, ub, prox, max_outer, max_iter, tol,
                       x0):
    """Compiled entry: min ½xᵀHx + fᵀx under equalities, inequalities and bounds, certified.

    ``prox`` > 0 adds proximal outer iterations (H + prox·I, f − prox·x_k, x_0 = ``x0`` (n,),
    x_k ← solution) for PSD H, at most ``max_outer``, until the step (or the error predicted
    from the observed contraction) is below ~1e-14·max(1, |x|);
    ``prox`` = 0 requires H positive definite (one solve, ``x0`` unused).
    Robot-sized problems use :func:`gi_solve`'s explicit core (H⁻¹); more than ``_FACTORED_N``
    unknowns, or proximal rounds over more than ``_FACTORED_ROWS``·n rows, its factored core,
    whose later rounds start from the previous working set.

    Status: OPTIMAL only when the KKT certificate of x on (H, f) and the original rows passes
    (:func:`.qp_certificate.kkt_residuals`, tolerances :data:`.certificate.TOL`); a converged
    answer that fails it is polished once (:func:`polish_active_set`, positive-definite H only)
    and is NUMERICAL if that does not make it pass; rounds that run out on an uncertified
    answer give ITERATION_LIMIT. INFEASIBLE comes with the core's Farkas ray in the multipliers
    (checked by :func:`solve_qp`); NOT_CONVEX when H + prox·I is not positive definite.

    Returns (status, x (n,), multipliers (mc,) in :func:`box_rows` order, iterations,
    primal_residual, dual_residual, gap, polished) — the residuals of the returned x (NaN dual
    residual and gap when there is no optimality claim to measure: INFEASIBLE, NOT_CONVEX).
    """
    n = H.shape[0]
    C, d, n_eq = box_rows(lb, ub, A_ub, b_ub, A_eq, b_eq)
    lam = np.zeros(C.shape[0])
    x = np.zeros(n)
    row = n_eq
    for i in range(n):
        if lb[i] > ub[i]:   # crossed bounds: the ray of its two rows (ub row, then lb row)
            lam[row] = 1.0
            lam[row + 1] = 1.0
            return INFEASIBLE, x, lam, 0, np.inf, np.nan, np.nan, False
        row += (ub[i] < np.inf) + (lb[i] > -np.inf)
    Hr = H.copy()
    for i in range(n):
        Hr[i, i] += prox
    # Givens-updated factorization for medium n, and for proximal rounds over many rows (its
    # working set carries over between rounds); the explicit inverse for robot-sized QPs
    factored = n > _FACTORED_N or (prox > 0.0 and C.shape[0] > _FACTORED_ROWS * n)
    rounds = max(1, max_outer) if prox > 0.0 else 1
    if factored:   # (two calls: each compiles its own core, see gi_solve)
        status, total, converged = _proximal_rounds(Hr, f, C, d, n_eq, prox, rounds, max_iter,
                                                    tol, x0, x, lam, compressed_rows(C))
    else:
        status, total, converged = _proximal_rounds(Hr, f, C, d, n_eq, prox, rounds, max_iter,
                                                    tol, x0, x, lam, None)
    primal, dual, gap = kkt_residuals(H, f, A_ub, b_ub, A_eq, b_eq, lb, ub, x, lam)
    if status == INFEASIBLE or status == NOT_CONVEX:
        return status, x, lam, total, primal, np.nan, np.nan, False
    polished = False
    if status == OPTIMAL and not passes(primal, dual, gap):
        status = ITERATION_LIMIT if not converged else NUMERICAL
        if converged:
            ok, xp, lp = polish_active_set(H, f, C, d, n_eq, x, lam, tol)
            if ok:
                p2, d2, g2 = kkt_residuals(H, f, A_ub, b_ub, A_eq, b_eq, lb, ub, xp, lp)
                if passes(p2, d2, g2):
                    x[:] = xp
                    lam[:] = lp
                    primal, dual, gap = p2, d2, g2
                    status = OPTIMAL
                    polished = True
    return status, x, lam, total, primal, dual, gap, polished


@njit(cache=True)
def _proximal_rounds(Hr, f, C, d, n_eq, prox, rounds, max_iter, tol, x0, x, lam, rows):
    """Proximal rounds of :func:`qp_solve_certified` with :func:`gi_solve` (``rows``: its core;
    the factored core starts every round after the first from the previous working set).

    Returns (status of the last round, iterations, converged): converged is False when the
    rounds ran out before :func:`proximal_converged` (always True without rounds, prox = 0).
    """
    n = Hr.shape[0]
    F = np.empty((n, n))
    if rows is None:
        ok = spd_inverse(Hr, F)
    else:
        ok = inverse_factor(Hr, F)
    if not ok:
        return NOT_CONVEX, 0, False
    work = make_workspace(n, C.shape[0])
    fk = f.copy()
    xk = x0.copy()
    total = 0
    last_step = np.inf
    for outer in range(rounds):
        for i in range(n):
            fk[i] = f[i] - prox * xk[i]
        status, it = gi_solve(Hr, F, fk, C, d, n_eq, x, lam, max_iter, tol, work, rows,
                              outer > 0)
        total += it
        if status != OPTIMAL:
            return status, total, False
        done, last_step = proximal_converged(x, xk, last_step)
        if done:
            return OPTIMAL, total, True
    return OPTIMAL, total, prox == 0.0


@njit(cache=True)
def proximal_converged(x, xk, last_step):
    """Stopping rule of the proximal outer rounds, shared by every QP backend.

    Compares the new solution x (n,) with the previous centre xk (n,), then sets xk ← x.
    The rounds contract linearly: the remaining error is about step·ρ/(1 − ρ) with the observed
    rate ρ = step / last_step (``last_step`` = inf before the second round); steps below
    1e-11·max(1, |x|) that no longer shrink (ρ > 0.8) are the round-off floor. Returns
    (converged, step) — pass ``step`` back as ``last_step`` of the next round.
    """
    step = 0.0
    size = 1.0
    for i in range(x.shape[0]):
        step = max(step, abs(x[i] - xk[i]))
        size = max(size, abs(x[i]))
        xk[i] = x[i]
    rate = step / last_step if last_step < np.inf else 1.0
    done = step <= 1e-14 * size or (rate < 0.5 and step * rate / (1.0 - rate) <= 1e-15 * size)
    # round-off floor: steps of ~1e-12 that no longer shrink are drift along a direction in which
    # the objective is flat to round-off (PSD H), not progress
    done = done or (step <= 1e-11 * size and rate > 0.8)
    return done, step


@njit(cache=True)
def polish_active_set(H, f, C, d, n_eq, x, z, tol):
    """Exact KKT point of the active set that an approximate solution (x, z) identifies.

    Other QP solvers (interior-point, ADMM, proximal) stop at a KKT residual ~1e-10, which a
    nearly singular H (regularised redundant J) turns into x errors ~1e-4. This step takes their
    active set — row i is active if its multiplier outweighs its slack, z_i > h·(d_i − C_i x),
    with h = 1/‖H⁻¹‖_∞ ≤ λ_min(H) since slack errors reach 1/λ_min times multiplier errors — and
    solves the equality-constrained KKT system of those rows exactly (rounds of
    :func:`refine_kkt` from (x, z)), as OSQP's polishing does. Weakly active rows (z ≈ 0 and
    slack ≈ 0, which no threshold classifies reliably) are then corrected one at a time: a
    negative multiplier drops its row, else the most violated row joins; at most mc + n
    corrections.

    Args:
        H (n, n) positive definite, f (n,), C (mc, n), d (mc,), n_eq: as for :func:`gi_solve`.
        x (n,), z (mc,): the approximate solution and its multipliers (z ≥ 0 for inequalities).
        tol: relative feasibility tolerance (as in :func:`gi_solve`) of the polished point; its
            multipliers must be ≥ −tol·max(1, max|u|).

    Returns:
        (accepted, x_polished (n,), multipliers (mc,)); (False, x, z) unchanged when the rows
        become dependent or the corrections do not settle. When (x, z) flags more than n rows,
        the n with the largest multiplier-to-slack ratio start the working set.
    """
    n = H.shape[0]
    mc = C.shape[0]
    Hinv = np.empty((n, n))
    if not spd_inverse(H, Hinv):
        return False, x, z
    scale, active, u, is_active, _, _, _, S, HiN, no_tol, _ = make_workspace(n, mc)
    h = 0.0
    for i in range(n):
        s = 0.0
        for j in range(n):
            s += abs(Hinv[i, j])
        h = max(h, s)
    h = 1.0 / h
    # confidence of each row being active: multiplier over (scaled) slack; equalities first
    confidence = np.full(mc, -np.inf)
    for i in range(mc):
        nrm = 0.0
        slack = d[i]
        for j in range(n):
            nrm = max(nrm, abs(C[i, j]))
            slack -= C[i, j] * x[j]
        scale[i] = tol * max(1.0, abs(d[i])) * max(1.0, nrm)
        if i < n_eq:
            confidence[i] = np.inf
        elif z[i] > h * slack:
            confidence[i] = z[i] / max(h * slack, 1e-300)
    # at most n rows start active (a vertex); when the approximate solution flags more, the
    # least confident ones are left to the corrections below (they join again if violated)
    k = np.int64(0)
    for i in np.argsort(-confidence, kind="mergesort"):  # stable: ties keep row order
        if k == n or confidence[i] == -np.inf:
            break
        active[k] = i
        u[k] = z[i]
        is_active[i] = True
        k += 1
    xp = x.copy()
    for _ in range(mc + n + 1):
        if not _working_set_system(Hinv, C, active, k, HiN, S, no_tol):
            return False, x, z
        for a in range(k):   # squared pivot vs the row's own n_aᵀH⁻¹n_a: (nearly) dependent?
            own = 0.0
            for j in range(n):
                own += C[active[a], j] * HiN[j, a]
            if S[a, a] * S[a, a] <= _TOL_DEP * own:
                return False, x, z
        refine_kkt(H, Hinv, f, C, d, active, k, xp, u, HiN, S, no_tol, np.int64(3))
        umax = 1.0
        for a in range(k):
            umax = max(umax, abs(u[a]))
        drop = np.int64(-1)
        for a in range(k):
            if active[a] >= n_eq and u[a] < -tol * umax and (drop < 0 or u[a] < u[drop]):
                drop = a
        if drop >= 0:
            is_active[active[drop]] = False
            for a in range(drop, k - 1):
                active[a] = active[a + 1]
                u[a] = u[a + 1]
            k -= 1
            continue
        add = np.int64(-1)
        worst = 0.0
        for i in range(mc):
            if is_active[i]:
                continue
            s = -d[i]
            for j in range(n):
                s += C[i, j] * xp[j]
            if i < n_eq:
                s = abs(s)
            if s > scale[i] and s / scale[i] > worst:
                worst = s / scale[i]
                add = i
        if add < 0:
            lam = np.zeros(mc)
            for a in range(k):
                lam[active[a]] = u[a]
            return True, xp, lam
        if k == n:
            return False, x, z
        active[k] = add
        u[k] = 0.0
        is_active[add] = True
        k += 1
    return False, x, z


@njit(cache=True)
def auto_prox(H):
    """The proximal weight :func:`solve_qp` picks for H (n, n): 0 if H is well positive
    definite (λ_min > 1e-9·λ_max), else 1e-6·max(1, λ_max). Loops only (no BLAS/LAPACK), so the
    choice does not depend on the thread count: λ_max from power iterations, λ_min from inverse
    iterations on the Cholesky factor (a failed factorization means not positive definite).
    """
    n = H.shape[0]
    if n == 0:
        return 0.0
    v = np.empty(n)
    w = np.empty(n)
    for i in range(n):
        v[i] = 1.0 + i / n
    lam_max = 0.0
    for _ in range(8):
        nv = 0.0
        for i in range(n):
            nv += v[i] * v[i]
        nv = np.sqrt(nv)
        if nv == 0.0:
            break
        for i in range(n):
            v[i] /= nv
        rq = 0.0
        for i in range(n):
            s = 0.0
            for j in range(n):
                s += H[i, j] * v[j]
            w[i] = s
            rq += v[i] * s
        lam_max = max(lam_max, rq)
        v[:] = w
    for i in range(n):
        lam_max = max(lam_max, H[i, i])
    psd = 1e-6 * max(1.0, lam_max)
    L = H.copy()
    if not profile_cholesky(L):
        return psd
    for i in range(n):
        v[i] = 1.0 + i / n
    for _ in range(4):
        nv = 0.0
        for i in range(n):
            nv += v[i] * v[i]
        nv = np.sqrt(nv)
        for i in range(n):
            v[i] /= nv
        w[:] = v
        cholesky_solve_inplace(L, n, w)   # w = H⁻¹v; vᵀw ≥ 1/λ_min-ish from above
        rq = 0.0
        for i in range(n):
            rq += v[i] * w[i]
        if not rq > 0.0 or 1.0 / rq <= 1e-9 * lam_max:
            return psd
        v[:] = w
    return 0.0


@njit(cache=True)
def objective(H, f, x):
    """½xᵀHx + fᵀx in a fixed summation order (no BLAS)."""
    n = x.shape[0]
    s = 0.0
    for i in range(n):
        t = 0.0
        for j in range(n):
            t += H[i, j] * x[j]
        s += x[i] * (0.5 * t + f[i])
    return s


# --------------------------------------------------------------------------- Python entry point
@dataclass
class QPResult(SolverStatus, names=STATUS_NAMES):
    """Outcome of :func:`solve_qp`.

    Attributes:
        x: (n,) the solution (the last iterate when not optimal).
        fun: ½xᵀHx + fᵀx.
        status: OPTIMAL, ITERATION_LIMIT, INFEASIBLE, NOT_CONVEX, UNBOUNDED or NUMERICAL; each of
            OPTIMAL, INFEASIBLE, UNBOUNDED backed by the passing check of :mod:`.certificate`.
        iterations: rows added or dropped, summed over the proximal outer iterations.
        multipliers: (mc,) multipliers of the stacked rows [equalities; finite bounds (ub then lb
            per variable); A_ub rows] (H x + f + Cᵀλ = 0, λ ≥ 0 on inequalities); for
            INFEASIBLE the Farkas ray in the same order.
        primal_residual, dual_residual, gap: the measures of :mod:`.certificate` of the check
            that decided the status (relative; NaN where it does not use them).
        polished: True when :func:`polish_active_set` turned an uncertified answer into OPTIMAL.
        detail: why the check failed ("" when it passed).
    """

    x: np.ndarray
    fun: float
    status: int
    iterations: int
    multipliers: np.ndarray
    primal_residual: float = float("nan")
    dual_residual: float = float("nan")
    gap: float = float("nan")
    polished: bool = False
    detail: str = ""


def _rows(A, b, n: int, name: str) -> tuple[np.ndarray, np.ndarray]:
    if A is None or np.size(A) == 0:
        return np.zeros((0, n)), np.zeros(0)
    A = np.ascontiguousarray(np.atleast_2d(np.asarray(A, dtype=float)))
    b = np.ascontiguousarray(np.atleast_1d(np.asarray(b, dtype=float)))
    if A.shape[1] != n or b.shape != (A.shape[0],):
        raise ValueError(f"{name}: A must be (k, {n}) and b (k,), got {A.shape} and {b.shape}")
    return A, b


def solve_qp(H, f, A_ub=None, b_ub=None, A_eq=None, b_eq=None, lb=None, ub=None,
             prox: float | None = None, max_outer: int = 500, max_iter: int = 0,
             tol: float = 1e-10) -> QPResult:
    """Solve min ½xᵀHx + fᵀx s.t. A_ub x ≤ b_ub, A_eq x = b_eq, lb ≤ x ≤ ub with :func:`gi_solve`.

    The status is :func:`qp_solve_certified`'s, confirmed by :mod:`.certificate` on the rows as
    given (:func:`.qp_certificate.confirm`): OPTIMAL by the KKT check, INFEASIBLE by the core's
    Farkas ray, UNBOUNDED by a checked ray (an unbounded PSD problem never converges in the
    proximal rounds; the step of one more round is the ray).

    Args:
        H: (n, n) symmetric positive (semi-)definite. f: (n,).
        A_ub (p, n), b_ub (p,); A_eq (q, n), b_eq (q,): may be None.
        lb, ub: (n,) bounds (default −inf / +inf).
        prox: proximal weight for PSD H; None: :func:`auto_prox` — 0 if H is well positive
            definite (λ_min > 1e-9·λ_max), else 1e-6·max(1, λ_max); an automatic weight whose
            answer is not certified (and not a certified ray) is retried with 10⁻² and 10²
            times the weight, then with 10× ``max_outer`` rounds; the first certified answer
            counts.
        max_outer: proximal outer iterations (only with prox > 0).
        max_iter: active-set changes per outer iteration (0: automatic).
        tol: relative feasibility tolerance.
    """
    H = np.ascontiguousarray(np.atleast_2d(np.asarray(H, dtype=float)))
    f = np.ascontiguousarray(np.atleast_1d(np.asarray(f, dtype=float)))
    n = f.shape[0]
    if H.shape != (n, n):
        raise ValueError(f"H must be ({n}, {n}), got {H.shape}")
    H = 0.5 * (H + H.T)
    Aub, bub = _rows(A_ub, b_ub, n, "A_ub/b_ub")
    Aeq, beq = _rows(A_eq, b_eq, n, "A_eq/b_eq")
    lo = _bounds(lb, n, -np.inf)
    hi = _bounds(ub, n, np.inf)
    auto = prox is None
    if auto:
        prox = auto_prox(H)
    rows = (Aub, bub, Aeq, beq, lo, hi)
    status, x, lam, it, _, _, _, polished = qp_solve_certified(
        H, f, *rows, float(prox), int(max_outer), int(max_iter), float(tol), np.zeros(n))
    ray = None
    if status in (ITERATION_LIMIT, NUMERICAL) and prox > 0.0:
        # a proximal round moves an unbounded problem by a constant step: that step is the ray
        x_next = qp_solve_certified(H, f, *rows, float(prox), 1, int(max_iter), float(tol), x)[1]
        ray = x_next - x
    status, cert = confirm(int(status), H, f, *rows, x, lam, ray)
    if auto and status in (ITERATION_LIMIT, NUMERICAL):
        # the automatic weight is a guess: a smaller one converges in fewer rounds, a larger one
        # conditions the rounds better (a false infeasibility), more rounds finish slow ones
        for weight, outer in ((1e-2 * prox, max_outer), (1e2 * prox, max_outer),
                              (prox, 10 * max_outer)):
            again = qp_solve_certified(H, f, *rows, float(weight), int(outer), int(max_iter),
                                       float(tol), np.zeros(n))
            it += int(again[3])
            if again[0] == OPTIMAL:
                st, c = confirm(OPTIMAL, H, f, *rows, again[1], again[2])
                if st == OPTIMAL:
                    status, cert, x, lam, polished = st, c, again[1], again[2], again[7]
                    break
    return QPResult(x=x, fun=float(objective(H, f, x)), status=int(status), iterations=int(it),
                    multipliers=lam, primal_residual=cert.primal_residual,
                    dual_residual=cert.dual_residual, gap=cert.gap,
                    polished=bool(polished) and status == OPTIMAL, detail=cert.detail)


def _bounds(v, n: int, default: float) -> np.ndarray:
    """(n,) float bounds from None (``default``), a scalar or an (n,) sequence."""
    if v is None:
        return np.full(n, default)
    a = np.asarray(v, dtype=float)
    return a.copy() if a.shape == (n,) else np.broadcast_to(a, (n,)).copy()

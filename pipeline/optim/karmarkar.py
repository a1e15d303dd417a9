"""Karmarkar's projective algorithm for min cᵀx, A x = b, x ≥ 0 (docs/method.md §7, reference §3.2.5).

Standard form → Karmarkar's canonical form (reference Eqs. 3.46–3.58). With ξ = x·n/σ (σ a
plausible bound on Σx, so the start x = σ/n·e) the bound Σξ ≤ n gets a slack, a homogenising
variable y_d and an artificial column make the centre e/N (N = n + 3) feasible::

    A y − β y_d − (A e − β) y_a = 0          β = b·n/σ
    eᵀy + y_s − n y_d − y_a = 0              (the σ row)
    eᵀy + y_s + y_d + y_a = 1,  w = (y, y_s, y_d, y_a) ≥ 0

with costs c̃ = (c, 0, 0, M) (M a big-M weight on the artificial). When y_a = 0, y_d = 1/(n + 1)
and x = σ/n · y/y_d. Rows and columns of A are equilibrated first (powers of 2), c is divided
by max|c|.

Each iteration (D = diag(w), centre e/N after the projective transformation y ↦ D⁻¹y/eᵀD⁻¹y):
the projection of D(c̃ − z e) onto the null space of [ÃD; eᵀ] is the residual of the least-
squares problem min ‖DÃᵀu − D(c̃ − z e)‖ (Eqs. 3.60–3.63), minus its mean. It is solved by
Householder QR block by block (:mod:`.bordered_ls`, ``factorization="qr"``), or by a Cholesky
factorisation of the normal equations
Ã D² Ãᵀ u = Ã D² (c̃ − z e) (``"cholesky"``, :mod:`.normal_equations`: box rows eliminated,
dense columns by Woodbury, regularised pivots, iterative refinement), with QR for an iterate
where the refined projection misses the null space by more than ``_ACCURACY`` (relative), for
the last iterates (gap below ``_QR_GAP``) and for the multipliers the certificate is tried with:
the normal equations determine u only up to the condition of Ã D² Ãᵀ, which the dual
certificate sees. (Measured on NETLIB: the Cholesky path is faster on problems with many
bounds, but certifies fewer of them; see benchmarks/bench_karmarkar.py.) The step goes from the
centre along the negative projection p:

- ``step="classical"``: α·r·p/‖p‖ with r = 1/√(N(N−1)) (α = ¼ Karmarkar's, 0.15 the study's
  example) — the study's method, unchanged;
- ``step="long"``: a fraction α (≤ 0.99) of the distance to the boundary of the simplex.
  (Halving it while Karmarkar's potential N·log(c̃ᵀw − z) − Σ log w_j rises was tried and
  measured: 2–6× more iterations on NETLIB — the potential's rises come late, when c̃ᵀw − z is
  round-off — so the safeguards are the ones below and the certificate-gated stop.)

Either way the new point stays strictly positive (a step that would leave the orthant is
refused) and is mapped back by w ← D y'/eᵀD y'. Round-off: the projection is accurate relative
to ‖D(c̃ − z e)‖, but near the optimum p is far shorter, so what it leaves of ÃDp can be a large
part of p (d6cube, one BLAS thread: a step off Ãw = 0 by 1.6 moved b by 61 % and cost 50
steps); p is projected again (same factorisation) when ÃDp is above ``_DIRECTION`` of its
scale. The new point is projected once more too, and what is left of Ãw is taken up by the
artificial column (:meth:`_Canonical.absorb_drift`) — so it shows in the primal residual of x,
not in the method.

The optimal value need not be known: z is Todd and Burrell's lower bound (1986). The least-
squares multipliers u(z) are dual estimates; z ← min_j (c̃ − Ãᵀu(z))_j whenever that is larger
(weak duality of the canonical form). Their block part, unscaled, is the standard form's row
dual y (c − Aᵀy ≥ 0 at the optimum; the σ row's multiplier is −z when the bound Σx ≤ σ does not
bind).

Stopping rule: when the relative gap c̃ᵀw − z is below ``tol`` (long steps: or the objective
no longer moves by ``tol``, e.g. when the bound z lags) and the artificial has vanished, x and y
are mapped back and checked by ``certify`` (default: :func:`.certificate.check_optimal` on the
standard form; a caller may pass the check on its own, original problem). When the iterate
itself fails, purified candidates are checked (:mod:`.purify`: x projected back onto A x = b on
the guessed optimal face, the least-squares or the complementary duals). Only a passing
certificate ends the iteration as optimal; otherwise it goes on (at most ``_STALL`` further
steps). ``polish`` then picks a basis from the largest components (a pivoted
QR), or — a degenerate vertex needs columns at zero — from the largest values of the basic
indicator x_j/(x_j + d_j), completed to full rank by the columns next in that order, and keeps
its vertex when the same check passes on it and it is no worse (an exact answer
instead of an interior point; ``polished`` says so).

Crossover (:mod:`.crossover`, with ``polish``): each time the relative gap falls below the next
of ``_CROSS_GAPS`` (1e-4, 1e-6, 1e-8) with the artificial gone, or stops falling (below 1e-4 and
not halved in 5 steps: the projection's round-off, not the method, then decides the steps), at
most ``_CROSSINGS`` times, and once more after the iteration when nothing certified, the columns
with a large basic indicator form a restricted LP that the own simplex solves; columns that
price out against its duals join it, and its vertex, checked by the same ``certify``, ends the
method (``polished``; the stop reason says "crossed over" with the simplex solves and pivots).
At a gap of 1e-4 the indicator already separates most columns (standmps: certified 6 steps
earlier, in 76); where it does not, the column generation grows the restricted LP, and a
crossover that fails costs a simplex solve, not a wrong answer. This is the scalable end game:
the dual recovery of the purification is dense (BVLS up to m·n = ``_BVLS_SIZE``), the
restricted LP's duals are exact B⁻ᵀc_B of a sparse basis factorisation. A point whose
certificate fails on all of these is returned as ``numerical_error`` with its measured
residuals (``certificate``).

Infeasible: the bound rises above every point without the artificial, also after σ and M grow
×100 (``restarts``); unbounded: the σ row keeps binding while the objective keeps falling as σ
grows. Either claim is returned only with a ray that passes its check
(:mod:`.karmarkar_rays`: the certified duals of a phase-1 LP give the Farkas ray, the certified
optimum of min cᵀd over A d = 0, Σd ≤ 1, d ≥ 0 the primal ray); without one the status is
NUMERICAL.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
from scipy.sparse.linalg import lsqr

from ..errors import ConfigError
from .bordered_ls import BorderedLS, block_groups
from .normal_equations import NormalProjector, NormalStructure, choose_factorization
from .certificate import TOL, Certificate, check_optimal
from .purify import (complementary_duals, nearest_support_duals, project_primal, support_duals,
                     zero_set)

OPTIMAL, ITERATION_LIMIT, INFEASIBLE, UNBOUNDED, NUMERICAL = 0, 1, 2, 3, 4
STATUS_NAMES = ("optimal", "iteration_limit", "infeasible", "unbounded", "numerical_error")
STEPS = ("long", "classical")
FACTORIZATIONS = ("cholesky", "qr")
_ACCURACY = 1e-10   # relative accuracy of a normal-equations projection before QR takes over
_BVLS_SIZE = 250_000  # m·n up to which purification tries the complementary (BVLS) duals
_QR_GAP = 1e-6      # normal equations: the last iterations (relative gap below this) by QR
_STALL = 3          # steps after the gap test passed while the certificate still fails
_CROSS_GAPS = (1e-4, 1e-6, 1e-8)   # relative gaps at which a crossover is tried
_STAGNANT = (5, 0.5, 1e-4)   # a crossover also when the gap (≤ 1e-4) has not halved in 5 steps
_CROSSINGS = 4               # crossovers tried during one run of the iteration at most
_DIRECTION = 1e-13           # |Ã D p| relative to max|Ã|·max|D p| above which p is projected again

#: certify(x (n,), y (m,)) → Certificate of a standard-form point and its row duals
Certify = Callable[[np.ndarray, np.ndarray], Certificate]
#: cross(w (N,), u (m,), u_alt (m,)) → (the certified vertex of a crossover from the iterate w
#: with the multipliers u or u_alt, or None; what was done, in words)
Cross = Callable[[np.ndarray, np.ndarray, np.ndarray], "tuple[_Checked | None, str]"]


@dataclass
class KarmarkarResult:
    """Outcome of :func:`karmarkar` on a standard-form LP (m rows, n columns).

    Attributes:
        x: (n,) solution (last iterate when not optimal); fun: cᵀx.
        y: (m,) row duals of the standard form (scipy's ``eqlin.marginals`` convention: the
            reduced costs c − Aᵀy are ≥ 0 at an optimum, x_j (c − Aᵀy)_j → 0): the unscaled
            least-squares multipliers of the last iterate, or B⁻ᵀc_B of the polished vertex.
            To carry them to an LP with ≤ rows and bounds use
            :meth:`.standard_form.StandardForm.duals`.
        status: OPTIMAL … NUMERICAL (OPTIMAL only with ``certificate.passed``);
            iterations: projective steps (all restarts).
        gap: last relative gap (c̃ᵀw − z)/(1 + |c̃ᵀw|) in objective units.
        certificate: the check of (x, y) by ``certify`` — measured ``primal_residual``,
            ``dual_residual`` and ``gap`` (``None`` when no point was checked, e.g. infeasible).
        stop_reason: why it stopped, in words; polished: x is a certified vertex of the polish
            or of the crossover (the stop reason says which: "polished", "crossed over").
        restarts: how often σ or M were enlarged; sigma: the last σ.
        ray: (n,) the checked primal ray when UNBOUNDED (else None); when INFEASIBLE, y is the
            checked Farkas ray (Aᵀy ≤ 0, bᵀy > 0) and ``certificate`` its check.
    """

    x: np.ndarray
    y: np.ndarray
    fun: float
    status: int
    iterations: int
    gap: float
    certificate: Certificate | None
    stop_reason: str
    polished: bool
    restarts: int
    sigma: float
    ray: np.ndarray | None = None

    @property
    def primal_residual(self) -> float:
        return self.certificate.primal_residual if self.certificate else float("nan")

    @property
    def dual_residual(self) -> float:
        return self.certificate.dual_residual if self.certificate else float("nan")


def _geometric_scale(M, values: np.ndarray) -> np.ndarray:
    """√(largest · smallest) of each compressed row (CSR) or column (CSC) of ``values``, the
    smallest taken as at least 1e-3 of the largest; 1 for empty ones."""
    counts = np.diff(M.indptr)
    out = np.ones(counts.size)
    full = counts > 0
    if values.size:
        starts = M.indptr[:-1][full]
        big = np.maximum.reduceat(values, starts)
        small = np.minimum.reduceat(values, starts)
        out[full] = np.sqrt(big * np.maximum(small, 1e-3 * big))
    return out


def equilibrate(A: sp.csr_matrix, passes: int = 4) -> tuple[np.ndarray, np.ndarray]:
    """Row and column scale factors (r (m,), s (n,)) making diag(r)·A·diag(s) entries near 1
    (geometric-mean passes, powers of 2 so that scaling adds no round-off). Entries below
    1e-3 of their row's or column's largest count as that (round-off such as cos(π/2) must not
    decide the scale)."""
    m, n = A.shape
    r, s = np.ones(m), np.ones(n)
    B = abs(A).tocsr()
    B.eliminate_zeros()
    Bc = B.tocsc()
    for _ in range(passes):
        r /= _geometric_scale(B, B.data * r[np.repeat(np.arange(m), np.diff(B.indptr))]
                              * s[B.indices])
        s /= _geometric_scale(Bc, Bc.data * s[np.repeat(np.arange(n), np.diff(Bc.indptr))]
                              * r[Bc.indices])
    return 2.0 ** np.round(np.log2(r)), 2.0 ** np.round(np.log2(s))


class _Canonical:
    """Karmarkar's canonical form of a scaled standard-form LP for one σ and M."""

    def __init__(self, A: sp.csr_matrix, b: np.ndarray, c: np.ndarray, sigma: float,
                 big_m: float, structure: NormalStructure | list) -> None:
        m, n = A.shape
        self.A, self.n, self.m, self.sigma, self.structure = A, n, m, sigma, structure
        self.groups: list | None = None
        self.AT = A.T.tocsr()
        self.scale = max(1.0, float(abs(A).max()) if A.nnz else 1.0, float(np.abs(b).max(initial=0)))
        self.beta = b * n / sigma
        self.rho = np.asarray(A.sum(axis=1)).ravel() - self.beta
        self.rho_sigma = 1.0            # the artificial's coefficient in the σ row (negated)
        self.eta = float(n)             # y_d's coefficient in the σ row (negated)
        self.cost = np.concatenate([c, [0.0, 0.0, big_m]])
        self.N = n + 3

    def times_transpose(self, u: np.ndarray) -> np.ndarray:
        """Ãᵀu for u = (block multipliers (m,), σ-row multiplier)."""
        ub, us = u[:self.m], u[self.m]
        return np.concatenate([self.AT @ ub + us, [us, -self.beta @ ub - self.eta * us,
                                                    -self.rho @ ub - self.rho_sigma * us]])

    def residual(self, w: np.ndarray) -> tuple[np.ndarray, float]:
        """Ã w: (block rows (m,), σ row) — zero up to round-off on the iterates."""
        n = self.n
        y, ys, yd, ya = w[:n], w[n], w[n + 1], w[n + 2]
        return (self.A @ y - self.beta * yd - self.rho * ya,
                float(y.sum() + ys - self.eta * yd - self.rho_sigma * ya))

    def absorb_drift(self, w: np.ndarray) -> None:
        """Re-fit the artificial column so that Ã w = 0 exactly at the iterate w.

        The least-squares projection is exact only to round-off times the condition of DÃᵀ,
        which grows as components of w go to zero; the residual Ã w it leaves would accumulate.
        The artificial column serves only to make the start feasible, so it takes up that
        residual instead: the problem on y_a = 0 (the LP itself) does not change, and every
        Todd–Burrell bound stays a lower bound on it. Once y_a is so small that the re-fit
        would change that column by more than a thousandth (r/y_a: it would blow up), the
        homogenising column takes it instead (y_d ≈ 1/(n + 1) never vanishes): β, i.e. b, moves
        by round-off — that shows, honestly, in the primal residual of x, and
        :func:`.purify.project_primal` removes it at the end.
        """
        r1, r2 = self.residual(w)
        ya, yd = w[self.n + 2], w[self.n + 1]
        drift = max(float(np.abs(r1).max(initial=0.0)), abs(r2))
        if drift <= 1e-3 * ya * (1.0 + max(float(np.abs(self.rho).max(initial=0.0)),
                                           abs(self.rho_sigma))):
            self.rho = self.rho + r1 / ya
            self.rho_sigma += r2 / ya
        else:
            self.beta = self.beta + r1 / yd
            self.eta += r2 / yd

    def projector(self, w: np.ndarray) -> NormalProjector | BorderedLS:
        """The least-squares factorisation of DÃᵀ at w (normal equations, or the block QR when
        the structure is :func:`.bordered_ls.block_groups`' list)."""
        if isinstance(self.structure, NormalStructure):
            return NormalProjector(self.structure, self.beta, self.rho, self.eta,
                                   self.rho_sigma, w)
        return self.qr_projector(w)

    def qr_projector(self, w: np.ndarray) -> BorderedLS:
        """The block Householder QR of DÃᵀ at w (:mod:`.bordered_ls`): the fallback when the
        normal equations lose accuracy (its blocks computed on first use)."""
        if self.groups is None:
            self.groups = (self.structure if isinstance(self.structure, list)
                           else block_groups(self.A))
        n = self.n
        M_db = np.vstack([np.zeros(self.m), -w[n + 1] * self.beta, -w[n + 2] * self.rho])
        m_dc = np.array([w[n], -self.eta * w[n + 1], -self.rho_sigma * w[n + 2]])
        return BorderedLS(self.groups, self.m, w[:n], M_db, w[:n], m_dc)

    def x_of(self, w: np.ndarray) -> np.ndarray:
        n = self.n
        return self.sigma / n * w[:n] / max(w[n + 1], 1e-300)


@dataclass
class _Scaling:
    """x = cs·x_s, y = cmax·rs·u of the equilibrated problem (rs (m,), cs (n,), cmax > 0)."""

    rs: np.ndarray
    cs: np.ndarray
    cmax: float

    def x(self, xs: np.ndarray) -> np.ndarray:
        return self.cs * xs

    def y(self, u_rows: np.ndarray) -> np.ndarray:
        return self.cmax * self.rs * u_rows


def _check(alpha: float, step: str) -> None:
    if step not in STEPS:
        raise ConfigError(f"karmarkar step must be one of {list(STEPS)}, got {step!r}.")
    if not 0.0 < alpha < 1.0:
        raise ConfigError(f"karmarkar alpha must be in (0, 1) (¼ classical, ≤ 0.99 long "
                          f"steps), got {alpha}.")


def _todd_burrell(rc: np.ndarray, re: np.ndarray) -> float:
    """The largest z with min_j (c̃ − Ãᵀu(z))_j ≥ z, u(z) = u_c − z u_e the least-squares
    multipliers (−inf if none): with rc = c̃ − Ãᵀu_c and re = e − Ãᵀu_e it is the largest z
    with rc − z re ≥ 0 componentwise."""
    pos, neg = re > 0, re < 0
    if np.any((re == 0) & (rc < 0)):
        return -np.inf
    hi = np.min(rc[pos] / re[pos]) if pos.any() else np.inf
    lo = np.max(rc[neg] / re[neg]) if neg.any() else -np.inf
    return float(hi) if hi >= lo and np.isfinite(hi) else -np.inf


@dataclass
class _Checked:
    """A checked candidate: the standard-form point x (n,), its duals y (m,), the certificate."""

    x: np.ndarray
    y: np.ndarray
    certificate: Certificate

    @property
    def badness(self) -> float:
        return badness(self.certificate)


def badness(c: Certificate) -> float:
    """The largest measure of a certificate relative to its tolerance (≤ 1 when passed)."""
    worst = max(c.primal_residual / TOL["primal"], c.dual_residual / TOL["dual"],
                c.gap / TOL["gap"])
    return worst if np.isfinite(worst) else np.inf


def negated_pairs(A: sp.csr_matrix, c: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Index pairs (j (k,), l (k,)) of columns with A[:, l] = −A[:, j] and c_l = −c_j: the two
    non-negative parts of a free variable, x = x_j − x_l (both may grow together inside the
    method; only their difference matters)."""
    Ac = sp.csc_matrix(A)
    Ac.sort_indices()
    keys: dict[tuple, int] = {}
    pj, pl = [], []
    for j in range(Ac.shape[1]):
        lo, hi = Ac.indptr[j], Ac.indptr[j + 1]
        rows, vals = Ac.indices[lo:hi].tobytes(), Ac.data[lo:hi]
        mate = keys.pop((rows, (-vals).tobytes(), -c[j]), None)
        if mate is not None:
            pj.append(mate)
            pl.append(j)
        else:
            keys[(rows, vals.tobytes(), c[j])] = j
    return np.array(pj, dtype=int), np.array(pl, dtype=int)


def _cancel_pairs(xs: np.ndarray, pairs: tuple[np.ndarray, np.ndarray]) -> np.ndarray:
    """xs with min(x_j, x_l) taken off both parts of every free variable (the same x, A x and
    cᵀx in exact arithmetic, without the cancellation of two large parts in floating point)."""
    j, l = pairs
    if not j.size:
        return xs
    out = xs.copy()
    common = np.minimum(out[j], out[l])
    out[j] -= common
    out[l] -= common
    return out


def _check_point(certify: Certify, scaling: _Scaling, As: sp.csr_matrix, bs: np.ndarray,
                 cn: np.ndarray, xs: np.ndarray, u: np.ndarray,
                 pairs: tuple[np.ndarray, np.ndarray], u_alt: np.ndarray | None = None
                 ) -> _Checked:
    """Certify the iterate (scaled xs (n,), multipliers u (m,) or the alternative u_alt; the
    free variables' two parts ``pairs`` reduced to their difference) as it is and, when that
    fails, purified (:mod:`.purify`): x projected back onto A x = b on the guessed optimal face
    (or as it is), with the better multipliers, the support's duals nearest them, the support's
    least-squares duals or those of the complementary active set; the first candidate that
    passes, else the least bad."""
    def checked(x: np.ndarray, v: np.ndarray) -> _Checked:
        return _Checked(scaling.x(x), scaling.y(v), certify(scaling.x(x), scaling.y(v)))

    xs = _cancel_pairs(xs, pairs)
    best = checked(xs, u)
    if best.certificate.passed:
        return best
    if u_alt is not None:
        alt = checked(xs, u_alt)
        if alt.badness < best.badness:
            best, u = alt, u_alt
    if best.certificate.passed:
        return best
    zero = zero_set(xs, cn - As.T @ u)
    face = np.where(zero, 0.0, xs)
    # cheapest first; None: computed when first needed (the bounded least squares of the
    # complementary duals is a dense BVLS: only on problems up to _BVLS_SIZE = m·n)
    duals: list = [u, None, None]
    makers: list = [None, lambda: nearest_support_duals(As, cn, face, u),
                    lambda: support_duals(As, cn, face)]
    if As.shape[0] * As.shape[1] <= _BVLS_SIZE:
        duals.append(None)
        makers.append(lambda: complementary_duals(As, bs, cn, face))
    for start in (face, xs):      # on the guessed optimal face, or as is
        xp = project_primal(As, bs, start)
        for k in range(len(duals)):
            if duals[k] is None:
                duals[k] = makers[k]()
            cand = checked(xp, duals[k])
            if cand.badness < best.badness:
                best = cand
            if best.certificate.passed:
                return best
    return best


@dataclass
class _Outcome:
    """What one run of :func:`_iterate` ends with."""

    w: np.ndarray
    u: np.ndarray           # the block rows' multipliers u(z) of the last iterate (m,)
    iterations: int
    gap: float
    reason: str
    converged: bool         # the gap test passed (or the bound proved infeasibility)
    checked: _Checked | None   # the best checked candidate
    crossed: bool = False   # checked is the certified vertex of a crossover


def _iterate(can: _Canonical, alpha: float, step: str, tol: float, max_iter: int,
             fscale: float, check: Callable[[np.ndarray, np.ndarray], _Checked],
             cross: Cross | None = None) -> _Outcome:
    """Projective iterations from the centre until a certified point (see the module
    docstring); ``check(w, u)`` certifies the iterate w with multipliers u; ``cross(w, u,
    u_alt)`` (None: no crossover) tries a crossover from it, each time the relative gap falls
    below the next of _CROSS_GAPS or stagnates (_STAGNANT), at most _CROSSINGS times."""
    N, m = can.N, can.m
    w = np.full(N, 1.0 / N)
    z = float(can.cost.min())           # Todd–Burrell: any u gives min_j(c̃ − Ãᵀu)_j ≤ optimum
    radius = 1.0 / np.sqrt(N * (N - 1.0))
    # with y_a = 0, c̃ᵀw = cᵀy ≤ max(0, max c) on the simplex: a larger bound proves infeasibility
    z_feasible = max(0.0, float(can.cost[:-1].max()))
    z_feasible += 1e-9 * (1.0 + abs(z_feasible))
    gap, best, stalls, u_z, obj_prev = np.inf, None, 0, np.zeros(m), np.inf
    cross_levels = list(_CROSS_GAPS)
    gaps: list[float] = []              # the relative gap of every iterate
    crossings, crossed_at = (0 if cross is not None else _CROSSINGS), -_STAGNANT[0]

    def out(it: int, reason: str, converged: bool) -> _Outcome:
        return _Outcome(w, u_z, it, gap, reason, converged, best)

    for it in range(1, max_iter + 1):
        ls = can.qr_projector(w) if gap <= _QR_GAP else can.projector(w)
        u, r = ls.solve(np.column_stack([w * can.cost, w]))
        if getattr(ls, "accuracy", 0.0) > _ACCURACY:     # normal equations not accurate here
            ls = can.qr_projector(w)
            u, r = ls.solve(np.column_stack([w * can.cost, w]))
        rc, re = r[:, 0], r[:, 1]
        # dual slacks computed from the multipliers themselves (any u gives a valid bound)
        a = can.cost - can.times_transpose(u[:, 0])
        g = 1.0 - can.times_transpose(u[:, 1])
        z = max(z, _todd_burrell(a, g))
        u_z = u[:m, 0] - z * u[:m, 1] if np.isfinite(z) else u[:m, 0]
        if z > z_feasible:
            return out(it - 1, "lower bound above every point without the artificial", True)
        obj = float(can.cost @ w)
        gap = (obj - z) * (can.n + 1) * fscale / (1.0 + abs(obj) * (can.n + 1) * fscale)
        # long steps only (short ones move little by design): no progress, e.g. a poor bound z
        stalled = step == "long" and abs(obj - obj_prev) <= tol * abs(obj)
        obj_prev = obj
        artificial_gone = w[-1] <= tol * 1e-2 / (can.n + 1)
        gaps.append(gap)
        window, factor, below = _STAGNANT
        level = bool(cross_levels) and gap <= cross_levels[0]
        stagnant = (gap <= below and it - crossed_at >= window and len(gaps) > window
                    and gap > factor * gaps[-1 - window])
        if crossings < _CROSSINGS and artificial_gone and (level or stagnant):
            while cross_levels and gap <= cross_levels[0]:
                cross_levels.pop(0)
            crossings, crossed_at = crossings + 1, it
            crossed, note = cross(w, u_z, u[:m, 0] - obj * u[:m, 1])
            if crossed is not None:
                best = crossed
                return _Outcome(w, u_z, it - 1, gap, note, True, best, crossed=True)
        if (gap <= tol or stalled) and artificial_gone:
            # the multipliers again by QR (the normal equations' u is exact only up to the
            # condition of Ã D² Ãᵀ in the directions the projection does not see), at the bound
            # z and at the objective (when z lags, those at the objective are nearer the duals)
            uq = can.qr_projector(w).solve(np.column_stack([w * can.cost, w]))[0] \
                if isinstance(ls, NormalProjector) else u
            u_z = uq[:m, 0] - z * uq[:m, 1] if np.isfinite(z) else uq[:m, 0]
            cand = check(w, u_z, uq[:m, 0] - obj * uq[:m, 1])
            if best is None or cand.badness < best.badness:
                best = cand
            if cand.certificate.passed:
                return out(it - 1, "certificate passed", True)
            stalls += 1
            if stalls > _STALL:
                return out(it - 1, f"certificate fails ({best.certificate.detail})", True)
        p = rc - z * re
        p -= p.mean()
        # the projection is accurate to round-off relative to D(c̃ − z e), but p is much shorter
        # near the optimum: what is left of Ã D p would move the step off Ã w = 0 (d6cube: β
        # moved by 61 % in one step) — project p once more when that is visible
        r1, r2 = can.residual(w * p)
        if max(np.abs(r1).max(initial=0.0), abs(r2)) \
                > _DIRECTION * can.scale * np.abs(w * p).max():
            p = ls.solve(p[:, None])[1][:, 0]
            p -= p.mean()
        pmax = p.max()
        if not np.isfinite(pmax) or pmax <= 0.0:
            return out(it - 1, "projected direction vanished", gap <= tol)
        if step == "classical":
            theta = alpha * radius / np.linalg.norm(p)
        else:
            theta = alpha / (N * pmax)
        y = 1.0 / N - theta * p
        # one more projection removes the round-off that would move the iterate off Ãw = 0
        # (long steps: only once it is visible, |Ã D y| above 1e-13 of |D y|·max|Ã|; the
        # hundreds of short classical steps would pile up what stays below that)
        r1, r2 = can.residual(w * y)
        if step == "classical" or max(np.abs(r1).max(initial=0.0), abs(r2)) \
                > 1e-13 * can.scale * (w * y).max():
            y_proj = ls.solve(y[:, None])[1][:, 0]
            if np.all(y_proj > 0.0):
                y = y_proj
        w_new = w * y
        w_new /= w_new.sum()
        if not np.all(np.isfinite(w_new)) or np.any(w_new <= 0.0):
            return out(it - 1, "step left the simplex (round-off)", gap <= tol)
        w = w_new
        can.absorb_drift(w)
    return out(max_iter, "iteration limit", False)


def _polish(As: sp.csr_matrix, A: sp.csr_matrix, b: np.ndarray, c: np.ndarray,
            weight: np.ndarray) -> tuple[np.ndarray, np.ndarray] | None:
    """(vertex x (n,), its row duals y = B⁻ᵀc_B (m,)) near the interior point, or ``None``.

    The basis: the columns of the equilibrated As weighted by ``weight`` (n,) ≥ 0 (the scaled
    point, or an indicator of the basic columns), picked by a pivoted Householder QR among the
    2m + 1 largest (linearly independent, largest first); the vertex solves B x = b by a sparse
    LU of the unscaled A. ``None`` when no such basis exists or its vertex is not feasible to
    round-off (the caller certifies the rest).
    """
    import scipy.linalg as sla
    from scipy.sparse.linalg import splu

    m, n = A.shape
    if m == 0 or n < m:
        return None
    order = np.argsort(-weight)
    cand = order[:min(n, 2 * m + 1)]
    W = As[:, cand].toarray() * weight[cand]
    R, piv = sla.qr(W, mode="r", pivoting=True)
    d = np.abs(np.diag(R))
    rank = min(m, int(np.sum(d > 1e-11 * max(d[0] if d.size else 0.0, 1e-300))))
    basis = cand[piv[:rank]]
    if rank < m:
        basis = _complete_basis(As, basis, order)
        if basis is None:
            return None
    basis = np.sort(basis)
    try:
        lu = splu(A[:, basis].tocsc())
    except RuntimeError:            # exactly singular
        return None
    x = np.zeros(n)
    x[basis] = lu.solve(b)
    if not np.all(np.isfinite(x)) or x.min() < -1e-9 * (1.0 + np.abs(x).max()):
        return None
    x = np.maximum(x, 0.0)
    y = lu.solve(c[basis], trans="T")
    return (x, y) if np.all(np.isfinite(y)) else None


def _cross_over(c: np.ndarray, A: sp.csr_matrix, b: np.ndarray, indicator: np.ndarray,
                certify: Certify) -> tuple[_Checked | None, str]:
    """(the vertex :func:`.crossover.crossover` reaches from the basic indicator (n,) when
    ``certify`` passes it, else ``None``; what was done, in words)."""
    from .crossover import crossover

    certs: list[Certificate] = []

    def accept(x: np.ndarray, y: np.ndarray) -> bool:
        certs.append(certify(x, y))
        return certs[-1].passed

    crossed = crossover(c, A, b, indicator, accept)
    if crossed is None:
        why = f"last vertex: {certs[-1].detail}" if certs else "no restricted LP solved"
        return None, f"no certified crossover ({why})"
    return _Checked(crossed.x, crossed.y, certs[-1]), (
        f"crossed over to a certified vertex ({crossed.solves} simplex solves, "
        f"{crossed.pivots} pivots, {crossed.columns.size} of {c.size} columns)")


def _complete_basis(As: sp.csr_matrix, basis: np.ndarray, order: np.ndarray
                    ) -> np.ndarray | None:
    """``basis`` (r < m column indices of As (m, n)) completed to m independent columns, taken
    from ``order`` (preference, best first; the 4m first that are not in it) by a
    pivoted QR of their parts orthogonal to the basis (unit columns, weighted by preference
    down to 1e-3); ``None`` when they do not span the rest."""
    import scipy.linalg as sla

    m = As.shape[0]
    rest = order[~np.isin(order, basis)][:4 * m]
    P = As[:, rest].toarray()
    if basis.size:
        Q = np.linalg.qr(As[:, basis].toarray())[0]
        P -= Q @ (Q.T @ P)
        P -= Q @ (Q.T @ P)                  # twice is enough (Kahan–Parlett)
    norms = np.linalg.norm(P, axis=0)
    keep = norms > 1e-9 * max(1.0, float(norms.max(initial=0.0)))
    P, rest = P[:, keep] / norms[keep], rest[keep]
    P *= np.maximum(np.linspace(1.0, 0.0, rest.size), 1e-3)
    if rest.size < m - basis.size:
        return None
    R, piv = sla.qr(P, mode="r", pivoting=True)
    d = np.abs(np.diag(R))
    need = m - basis.size
    if d.size < need or not d[need - 1] > 1e-9 * 1e-3:
        return None
    return np.concatenate([basis, rest[piv[:need]]])


def basic_indicator(xs: np.ndarray, ds: np.ndarray) -> np.ndarray:
    """(n,) x_j / (x_j + d_j⁺) of a near-optimal point xs and its reduced costs ds (both of the
    equilibrated problem): near 1 for the columns of an optimal basis, also for those at zero
    with a zero reduced cost that a degenerate vertex needs (where ranking by x alone picks a
    basis that is not dual feasible), near 0 for the nonbasic ones (El-Bakry, Tapia, Zhang
    1994)."""
    ds = np.maximum(ds, 0.0)
    den = xs + ds
    return np.where(den > 0, xs / np.where(den > 0, den, 1.0), 0.0)


def _empty_row_infeasible(A: sp.csr_matrix, b: np.ndarray) -> np.ndarray | None:
    """A Farkas ray y = sign(b_i)·e_i (m,) for a row without entries and b_i ≠ 0, else None."""
    empty = np.flatnonzero((np.diff(A.indptr) == 0) & (b != 0))
    if not empty.size:
        return None
    y = np.zeros(A.shape[0])
    y[empty[0]] = np.sign(b[empty[0]])
    return y


def _default_sigma(As: sp.csr_matrix, bs: np.ndarray) -> float:
    """1000·(1 + ‖A⁺b‖₁) of the scaled problem, at least n: a plausible bound on Σx."""
    m, n = As.shape
    if not m:
        x_ls = np.zeros(n)
    elif m * n <= 200_000:
        x_ls = np.linalg.lstsq(As.toarray(), bs, rcond=None)[0]
    else:
        x_ls = lsqr(As, bs, atol=1e-8, btol=1e-8, iter_lim=10 * (m + 10))[0]
    return max(1e3 * (1.0 + np.abs(x_ls).sum()), float(n))


def standard_certify(c: np.ndarray, A, b: np.ndarray) -> Certify:
    """The default ``certify`` of :func:`karmarkar`: :func:`.certificate.check_optimal` of
    (x, y) on min cᵀx, A x = b, x ≥ 0 itself."""
    n = c.size
    lb, ub = np.zeros(n), np.full(n, np.inf)
    return lambda x, y: check_optimal(c, x, None, None, A, b, lb, ub, None, y, float(c @ x))


def karmarkar(c, A, b, alpha: float = 0.99, step: str = "long", sigma: float | None = None,
              big_m: float | None = None, tol: float = 1e-9, max_iter: int = 500,
              scale: bool = True, polish: bool = True, restarts: int = 4,
              certify: Certify | None = None,
              factorization: str = "auto", rays: bool = True) -> KarmarkarResult:
    """Solve min cᵀx s.t. A x = b, x ≥ 0 by Karmarkar's projective method.

    Args:
        c: (n,) costs; A: (m, n) dense or sparse; b: (m,).
        alpha: step length (fraction of the distance to the boundary for ``step="long"``, of
            the inscribed radius for ``"classical"``; Karmarkar's ¼).
        sigma: plausible bound on Σx (default: 1000·(1 + ‖A⁺b‖₁) after scaling, at least n).
        big_m: weight of the artificial column relative to max|c| (default 1e4·n).
        tol: relative gap at which the certificate is tried; max_iter: projective steps per
            attempt.
        scale: equilibrate rows and columns first; polish: finish on a vertex when possible.
        restarts: attempts with σ and M enlarged ×100 when the σ row binds or the artificial
            stays.
        certify: ``certify(x (n,), y (m,)) → Certificate`` deciding OPTIMAL (default
            :func:`standard_certify`; :func:`.lp.linprog` passes the check on the user's
            problem).
        factorization: ``"auto"`` (the default: chosen by size,
            :func:`.normal_equations.choose_factorization`), ``"qr"`` (block Householder QR,
            :mod:`.bordered_ls`) or ``"cholesky"`` (normal equations, :mod:`.normal_equations`,
            faster on large problems, with QR for the iterates where it loses accuracy and for
            the last ones, relative gap below ``_QR_GAP``).
        rays: prove INFEASIBLE / UNBOUNDED by a checked ray from an auxiliary LP
            (:mod:`.karmarkar_rays`); without one (or with ``rays=False``) the status is
            NUMERICAL.
    """
    _check(alpha, step)
    A = sp.csr_matrix(A, dtype=float)
    b = np.asarray(b, float).ravel()
    c = np.asarray(c, float).ravel()
    m, n = A.shape
    if b.shape != (m,) or c.shape != (n,):
        raise ConfigError(f"karmarkar: A is {A.shape}, so b must be ({m},) and c ({n},); got "
                          f"{b.shape} and {c.shape}.")
    certify = standard_certify(c, A, b) if certify is None else certify
    ray = _empty_row_infeasible(A, b)
    if n == 0 or ray is not None:
        infeasible = ray is not None or bool(np.any(b))
        return KarmarkarResult(np.zeros(n), np.zeros(m) if ray is None else ray, 0.0,
                               INFEASIBLE if infeasible else OPTIMAL, 0, 0.0,
                               None if infeasible else certify(np.zeros(n), np.zeros(m)),
                               "a row without entries and b ≠ 0" if ray is not None else
                               "no variables", False, 0, 0.0)
    rs, cs = equilibrate(A) if scale and A.nnz else (np.ones(m), np.ones(n))
    As = (sp.diags(rs) @ A @ sp.diags(cs)).tocsr()
    bs, c_s = rs * b, cs * c
    cmax = float(np.abs(c_s).max(initial=0.0))
    cmax = cmax if cmax > 1e-300 else 1.0
    scaling = _Scaling(rs, cs, cmax)
    cn = c_s / cmax
    if sigma is None:
        sigma = _default_sigma(As, bs)
    else:
        sigma = float(sigma)
        if not sigma > 0:
            raise ConfigError(f"karmarkar sigma must be > 0 (a plausible bound on Σx), got "
                              f"{sigma}.")
    weight = 1e4 * n if big_m is None else float(big_m)
    factorization = choose_factorization(As, factorization)   # "auto": by size
    if factorization not in FACTORIZATIONS:
        raise ConfigError(f"karmarkar factorization must be one of {list(FACTORIZATIONS)}, got "
                          f"{factorization!r}.")
    structure = NormalStructure(As) if factorization == "cholesky" else block_groups(As)
    pairs = negated_pairs(As, cn)       # equal scales: |entries| of both columns agree
    total_it, attempt, prev_fun = 0, 0, None
    while True:
        can = _Canonical(As, bs, cn, sigma, weight, structure)

        def check(w: np.ndarray, u: np.ndarray, u_alt: np.ndarray, can=can) -> _Checked:
            return _check_point(certify, scaling, As, bs, cn, can.x_of(w), u, pairs, u_alt)

        def cross(w: np.ndarray, u: np.ndarray, u_alt: np.ndarray, can=can
                  ) -> tuple[_Checked | None, str]:
            # the reduced costs of the less dual-infeasible multipliers (at the bound z or at
            # the objective: when z lags, those at the objective are nearer the duals)
            d = min((cn - As.T @ v for v in (u, u_alt)),
                    key=lambda d: float(np.maximum(-d, 0.0).sum()))
            return _cross_over(c, A, b, basic_indicator(can.x_of(w), d), certify)

        res = _iterate(can, alpha, step, tol, max_iter, sigma / n, check,
                       cross if polish else None)
        total_it += res.iterations
        reason, w = res.reason, res.w
        xs = can.x_of(w)
        art = 1.0 if reason.startswith("lower bound") else w[-1] * (n + 1)
        bound_binds = w[n] * (n + 1) < 1e-6
        fun_s = float(cn @ xs)
        certified = res.checked is not None and res.checked.certificate.passed
        if not res.converged:
            status = ITERATION_LIMIT if reason == "iteration limit" else NUMERICAL
            break
        if certified:
            status = OPTIMAL
            break
        if art > 1e-7:
            if attempt >= restarts:
                status, reason = INFEASIBLE, "the artificial variable does not vanish"
                break
        elif bound_binds:
            if prev_fun is not None and fun_s >= prev_fun - tol * (1.0 + abs(prev_fun)):
                status = NUMERICAL
                break
            if attempt >= restarts:
                status, reason = UNBOUNDED, "objective keeps falling as the bound σ grows"
                break
            prev_fun = fun_s
        else:
            status = NUMERICAL
            break
        attempt += 1
        sigma *= 100.0
        weight *= 100.0
    if res.checked is not None:
        x, y, cert = res.checked.x, res.checked.y, res.checked.certificate
    else:
        x, y, cert = scaling.x(xs), scaling.y(res.u), None
    polished = res.crossed
    if polish and not polished and status in (OPTIMAL, NUMERICAL, ITERATION_LIMIT):
        # the basis by the size of x, else (degenerate vertices) by the basic indicator of
        # x and the reduced costs of the best duals seen
        u_s = res.u if res.checked is None else res.checked.y / (cmax * rs)
        indicator = lambda: basic_indicator(xs, cn - As.T @ u_s)  # noqa: E731
        for weight in (lambda: xs, indicator):
            vertex = _polish(As, A, b, c, weight())
            if vertex is None:
                continue
            v_cert = certify(*vertex)
            # a vertex is kept when no worse in cost or more accurate (the interior point may be
            # below the optimum by its infeasibility)
            no_worse = c @ vertex[0] <= c @ x + max(tol, 1e-9) * (1.0 + abs(c @ x)) \
                or cert is None or badness(v_cert) < badness(cert)
            if v_cert.passed and (no_worse or status != OPTIMAL):
                (x, y), cert, polished, status = vertex, v_cert, True, OPTIMAL
                reason += ", polished to a certified vertex"
            if v_cert.passed:
                break
        if status != OPTIMAL and art <= 1e-7:
            crossed, done = _cross_over(c, A, b, indicator(), certify)
            if crossed is not None:
                x, y, cert = crossed.x, crossed.y, crossed.certificate
                polished, status = True, OPTIMAL
            reason += f", {done}"
    ray = None
    options = dict(alpha=alpha, step=step, tol=tol, max_iter=max_iter, scale=scale,
                   factorization=factorization)
    if status in (INFEASIBLE, UNBOUNDED):
        status, reason, x, y, cert, ray = _prove(status, reason, c, A, b, x, y, cert, rays,
                                                 options)
    elif status != OPTIMAL and rays:
        # stopped without a certified point: infeasible if phase 1 proves it
        proved = _prove(INFEASIBLE, reason, c, A, b, x, y, cert, rays, options)
        if proved[0] == INFEASIBLE:
            status, reason, x, y, cert, ray = proved
    if status == NUMERICAL and cert is not None and not cert.passed \
            and "certificate fails" not in reason:
        reason += f" (not certified: {cert.detail})"
    return KarmarkarResult(x=x, y=y, fun=float(c @ x), status=status, iterations=total_it,
                           gap=float(res.gap), certificate=cert, stop_reason=reason,
                           polished=polished, restarts=attempt, sigma=sigma, ray=ray)


def _prove(status: int, reason: str, c: np.ndarray, A: sp.csr_matrix, b: np.ndarray,
           x: np.ndarray, y: np.ndarray, cert: Certificate | None, rays: bool, options: dict):
    """(status, reason, x, y, certificate, primal ray) of an INFEASIBLE or UNBOUNDED claim:
    kept only with a ray that passes its check (:mod:`.karmarkar_rays`), else NUMERICAL."""
    from .karmarkar_rays import farkas_ray, primal_ray
    from .purify import project_primal

    if not rays:
        return NUMERICAL, reason + " (no ray sought)", x, y, cert, None

    def solve(c1, A1, b1):
        return karmarkar(c1, A1, b1, rays=False, **options)

    if status == INFEASIBLE:
        ray_y, check = farkas_ray(A, b, solve)
        if check is not None and check.passed:
            return INFEASIBLE, reason + ", Farkas ray checked", x, ray_y, check, None
    else:
        x_feas = project_primal(A, b, np.maximum(x, 0.0))
        d, check = primal_ray(c, A, b, x_feas, solve)
        if check is not None and check.passed:
            return UNBOUNDED, reason + ", ray checked", x_feas, y, check, d
    why = "no certified ray" if check is None else f"ray fails ({check.detail})"
    return NUMERICAL, f"{reason}, but {why}", x, y, cert, None

"""Static condensation and master-DOF ranking shared by the Guyan and Craig–Bampton reductions.

For a split of the DOF into kept ("masters", "interface") and condensed ("slaves", "free")
sets, the static (constraint) modes are the columns of T = [I; −K_ss⁻¹K_sm] written back in the
original DOF order: unit displacement at one kept DOF, zero at the other kept DOF, and the
condensed DOF in static equilibrium. K and M may be dense ndarrays or scipy.sparse matrices.
"""

from __future__ import annotations

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from ..errors import ConfigError, ModelError, SolverError

#: below this many DOF a sparse K is condensed densely (LAPACK Cholesky beats SuperLU there)
SPARSE_MIN_DOFS = 300


def check_pair(K, M, who: str) -> int:
    """Check that K and M are square, of the same size and finite; returns N."""
    for name, A in (("K", K), ("M", M)):
        shape = A.shape
        if len(shape) != 2 or shape[0] != shape[1]:
            raise ModelError(f"{who}: {name} must be a square matrix, got shape {shape}.")
        data = A.data if sp.issparse(A) else np.asarray(A)
        if not np.all(np.isfinite(data)):
            raise ModelError(f"{who}: {name} contains NaN or inf entries; check the FE model.")
    if K.shape != M.shape:
        raise ModelError(f"{who}: K {K.shape} and M {M.shape} differ in size; pass the stiffness "
                         "and mass matrices of the same free DOF.")
    return int(K.shape[0])


def check_count(value, name: str, low: int, high: int) -> int:
    """A config integer in [low, high], else ConfigError."""
    integer = isinstance(value, (int, np.integer)) and not isinstance(value, bool)
    if not integer or not low <= value <= high:
        raise ConfigError(f"reduction.{name}={value!r}: expected an integer between {low} and "
                          f"{high} for this model.")
    return int(value)


def check_indices(idx, N: int, who: str) -> np.ndarray:
    """Sorted unique DOF indices in [0, N), else ConfigError."""
    arr = np.asarray(idx)
    if arr.ndim != 1 or (arr.size and not np.issubdtype(arr.dtype, np.integer)):
        raise ConfigError(f"{who}: interface must be a list of integer DOF indices, got {idx!r}.")
    out = np.unique(arr.astype(np.int64))
    if out.size != arr.size or (out.size and (out[0] < 0 or out[-1] >= N)):
        raise ConfigError(f"{who}: interface DOF {arr.tolist()} must be distinct indices in "
                          f"[0, {N - 1}].")
    return out


def dense_if_small(A):
    """``A`` as a dense ndarray when it is sparse with at most SPARSE_MIN_DOFS rows (LAPACK on
    small dense blocks beats sparse indexing and SuperLU), else unchanged."""
    if sp.issparse(A) and A.shape[0] <= SPARSE_MIN_DOFS:
        return A.toarray()
    return A


def diagonal(A) -> np.ndarray:
    """(N,) diagonal of a dense or sparse matrix."""
    return np.asarray(A.diagonal(), dtype=float).copy()


#: K_ii/M_ii within this relative distance of each other are a tie: the DOF of a symmetric
#: structure have equal ratios up to round-off, which must not decide the masters
TIE_RTOL = 1e-9


def _ratios(K, M) -> np.ndarray:
    """(N,) K_ii/M_ii (inf for a massless DOF)."""
    k, m = diagonal(K), diagonal(M)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(m > 0, k / m, np.inf)


def ratio_ranking(K, M) -> np.ndarray:
    """DOF indices sorted by K_ii/M_ii ascending (massless DOF last); ratios within ``TIE_RTOL``
    of the first of their run are tied and keep index order."""
    ratio = _ratios(K, M)
    order = np.argsort(ratio, kind="stable")
    r = ratio[order]
    group = np.zeros(r.size, dtype=np.int64)
    lead = 0
    for i in range(1, r.size):
        if not r[i] <= r[lead] + TIE_RTOL * abs(r[lead]):   # inf after finite: a new group
            lead = i
        group[i] = lead
    return order[np.lexsort((order, group))]


def iterative_masters(K, M, n_keep: int, who: str, max_dofs: int = 3000) -> np.ndarray:
    """Masters chosen one at a time: condense the DOF with the largest K_ii/M_ii (ties within
    ``TIE_RTOL``: the highest DOF index, as in the single ranking), update the condensed K and M in place
    (rank-one Schur updates of the leading block after swapping that DOF last), re-rank,
    repeat until ``n_keep`` remain. Returns the kept DOF (unsorted).

    Dense O(N³); refused above ``max_dofs`` (use the single ranking there).
    """
    N = K.shape[0]
    if N > max_dofs:
        raise ConfigError(f"{who}: selection=iterative is dense O(N³) and limited to {max_dofs} "
                          f"DOF (this model has {N}); use selection=ratio.")
    Kc = K.toarray() if sp.issparse(K) else np.array(K, dtype=float)
    Mc = M.toarray() if sp.issparse(M) else np.array(M, dtype=float)
    keep = np.arange(N)
    for last in range(N - 1, n_keep - 1, -1):
        ratio = _ratios(Kc[:last + 1, :last + 1], Mc[:last + 1, :last + 1])
        top = ratio.max()
        ties = np.flatnonzero(ratio >= top - TIE_RTOL * abs(top)) if np.isfinite(top) \
            else np.flatnonzero(ratio == top)
        s = int(ties[np.argmax(keep[ties])])
        if s != last:                                   # move DOF s to position `last`
            for A in (Kc, Mc):
                A[[s, last], :] = A[[last, s], :]
                A[:, [s, last]] = A[:, [last, s]]
            keep[[s, last]] = keep[[last, s]]
        kss = Kc[last, last]
        if not kss > 0.0:
            raise SolverError(f"{who}: condensing DOF {keep[last]} needs K_ss > 0, got "
                              f"{kss:.3g}: the structure is unsupported or the DOF has no "
                              "stiffness. Add supports, or keep that DOF as a master.")
        t = -Kc[last, :last] / kss
        ks, ms = Kc[:last, last].copy(), Mc[:last, last].copy()
        Kc[:last, :last] += np.outer(ks, t)
        Mc[:last, :last] += np.outer(ms, t) + np.outer(t, ms + Mc[last, last] * t)
    return keep[:n_keep]


def static_modes(K, kept: np.ndarray, who: str) -> np.ndarray:
    """(N, n_kept) static modes T with T[kept] = I and T[rest] = −K_rr⁻¹ K_r,kept."""
    N = K.shape[0]
    rest = np.setdiff1d(np.arange(N), kept)
    T = np.zeros((N, kept.size))
    T[kept, np.arange(kept.size)] = 1.0
    if rest.size == 0 or kept.size == 0:
        return T
    if sp.issparse(K):
        Kc = sp.csc_matrix(K)
        Krr, Krk = Kc[rest][:, rest], Kc[rest][:, kept].toarray()
        try:
            lu = spla.splu(sp.csc_matrix(Krr))
        except RuntimeError:
            lu = None
        if lu is None or np.min(np.abs(lu.U.diagonal())) <= 1e-12 * abs(Krr).max():
            raise _singular_rest(who)
        T[rest] = -lu.solve(Krk)
    else:
        Kd = np.asarray(K, dtype=float)
        Krr, Krk = Kd[np.ix_(rest, rest)], Kd[np.ix_(rest, kept)]
        try:
            c = sla.cho_factor(Krr, check_finite=False)
        except sla.LinAlgError:
            raise _singular_rest(who) from None
        if np.min(np.diag(c[0])) ** 2 <= 1e-12 * np.abs(np.diag(Krr)).max():
            raise _singular_rest(who)
        T[rest] = -sla.cho_solve(c, Krk, check_finite=False)
    return T


def _singular_rest(who: str) -> SolverError:
    return SolverError(f"{who}: the stiffness of the condensed DOF (K_ss) is singular or not "
                       "positive definite: with the kept DOF held, the rest can still move "
                       "without strain (the structure lacks supports). Add supports, or keep "
                       "more DOF (raise n_retained / give an interface).")


def project(A, T: np.ndarray) -> np.ndarray:
    """Reduced (k, k) matrix TᵀAT (symmetrised), for dense or sparse A (used for M)."""
    Ar = T.T @ np.asarray(A @ T)
    return 0.5 * (Ar + Ar.T)


def condensed_stiffness(K, T: np.ndarray, kept: np.ndarray) -> np.ndarray:
    """TᵀKT of the static modes T of :func:`static_modes`, evaluated as
    (K T)[kept] = K_kk − K_kr K_rr⁻¹ K_rk (symmetrised).

    Equal to TᵀKT in exact arithmetic (K T vanishes on the condensed rows), but TᵀKT sums N
    near-cancelling products whose round-off (~ N·eps·‖K‖·‖T‖²) swamps the lowest frequencies
    of fine meshes; this form touches only the kept rows.
    """
    Kr = np.asarray(K @ T)[kept]
    return 0.5 * (Kr + Kr.T)

"""Sparse Cholesky factorisation of K = A diag(d) Aᵀ for a fixed pattern of A, refactored per d.

An interior method factorises the normal matrix of the same A (m, n) at every iterate with new
weights d (n,) ≥ 0. :class:`NormalCholesky` does the symbolic work once:

- a fill-reducing symmetric ordering P (SuperLU's minimum degree on the pattern of A Aᵀ + I,
  ``permc_spec="MMD_AT_PLUS_A"``);
- the upper triangle of C = P K Pᵀ as a fixed CSC pattern with, for every pair of rows (a, b)
  sharing a column j of A, the position its product a_aj a_bj d_j adds to (so a refactorisation
  forms C by one weighted ``bincount``);
- the elimination tree of C and the column counts of its factor L (CSparse's up-looking
  symbolic analysis, Davis 2006 §4).

The numeric factorisation (compiled, up-looking: row k of L from a triangular solve on the
subtree of row k) scales C to unit diagonal first (Jacobi) and treats a pivot below ``tiny``
(relative to its unit diagonal) as belonging to a dependent row: it is replaced by a huge value,
so that the row's component of the solution becomes 0 (Wright's modification for rank-deficient
normal matrices in interior methods) — the caller's iterative refinement on the exact operator
measures what the factor achieved.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp
from numba import njit
from scipy.sparse.linalg import splu

_HUGE = 1e128       # the pivot that stands in for a dependent row's


@njit(cache=True)
def _pairs(indptr, indices, data, inv):
    """(a, b, j, a_aj·a_bj) for every pair of entries a ≤ b (rows renumbered by ``inv``) of each
    column j of the CSC matrix (indptr, indices, data)."""
    counts = np.diff(indptr)
    total = int(np.sum(counts * (counts + 1) // 2))
    pa = np.empty(total, np.int64)
    pb = np.empty(total, np.int64)
    col = np.empty(total, np.int64)
    val = np.empty(total)
    t = 0
    for j in range(indptr.size - 1):
        for p in range(indptr[j], indptr[j + 1]):
            for q in range(p, indptr[j + 1]):
                a, b = inv[indices[p]], inv[indices[q]]
                pa[t], pb[t] = min(a, b), max(a, b)
                col[t] = j
                val[t] = data[p] * data[q]
                t += 1
    return pa, pb, col, val


@njit(cache=True)
def _form(pos, val, col, d, Cp, Ci):
    """(C scaled to unit diagonal, s) for C = P A diag(d) Aᵀ Pᵀ: every pair product
    val[t]·d[col[t]] added into its slot pos[t] of C's fixed pattern (Cp, Ci; the diagonal last
    in each column), then C_ab·s_a·s_b with s = diag(C)^-½ (a zero diagonal taken as 1e-300 of
    the largest)."""
    m = Cp.size - 1
    Cx = np.zeros(Ci.size)
    for t in range(pos.size):
        Cx[pos[t]] += val[t] * d[col[t]]
    big = 1e-300
    for j in range(m):
        big = max(big, Cx[Cp[j + 1] - 1])
    s = np.empty(m)
    for j in range(m):
        s[j] = 1.0 / np.sqrt(max(Cx[Cp[j + 1] - 1], 1e-300 * big))
    for j in range(m):
        for p in range(Cp[j], Cp[j + 1]):
            Cx[p] = Cx[p] * s[Ci[p]] * s[j]
    return Cx, s


@njit(cache=True)
def _etree(Cp: np.ndarray, Ci: np.ndarray, m: int) -> np.ndarray:
    """Elimination tree of the symmetric matrix whose upper triangle is the CSC (Cp, Ci)."""
    parent = np.full(m, -1, np.int64)
    ancestor = np.full(m, -1, np.int64)
    for k in range(m):
        for p in range(Cp[k], Cp[k + 1]):
            i = Ci[p]
            while i != -1 and i < k:
                nxt = ancestor[i]
                ancestor[i] = k
                if nxt == -1:
                    parent[i] = k
                i = nxt
    return parent


@njit(cache=True)
def _ereach(Cp, Ci, k, parent, stack, flag):
    """The pattern of row k of L (columns < k) in topological order: stack[top:m]."""
    m = parent.size
    top = m
    flag[k] = k
    for p in range(Cp[k], Cp[k + 1]):
        i = Ci[p]
        if i > k:
            continue
        length = 0
        while flag[i] != k:
            stack[length] = i      # path from i up to an already marked node
            length += 1
            flag[i] = k
            i = parent[i]
        while length > 0:
            length -= 1
            top -= 1
            stack[top] = stack[length]
    return top


@njit(cache=True)
def _column_counts(Cp, Ci, parent):
    """Entries per column of L (diagonal included)."""
    m = parent.size
    counts = np.ones(m, np.int64)
    stack = np.empty(m, np.int64)
    flag = np.full(m, -1, np.int64)
    for k in range(m):
        top = _ereach(Cp, Ci, k, parent, stack, flag)
        for t in range(top, m):
            counts[stack[t]] += 1
    return counts


@njit(cache=True)
def _factor(Cp, Ci, Cx, parent, Lp, Li, Lx, tiny):
    """Up-looking Cholesky of the unit-diagonal C into (Lp, Li, Lx) (CSC, diagonal first in
    each column); pivots below ``tiny`` become _HUGE. Returns how many did."""
    m = parent.size
    x = np.zeros(m)
    stack = np.empty(m, np.int64)
    flag = np.full(m, -1, np.int64)
    nxt = Lp[:-1].copy()
    dropped = 0
    for k in range(m):
        top = _ereach(Cp, Ci, k, parent, stack, flag)
        x[k] = 0.0
        for p in range(Cp[k], Cp[k + 1]):
            if Ci[p] <= k:
                x[Ci[p]] += Cx[p]
        d = x[k]
        x[k] = 0.0
        for t in range(top, m):
            i = stack[t]
            lki = x[i] / Lx[Lp[i]]
            x[i] = 0.0
            for p in range(Lp[i] + 1, nxt[i]):
                x[Li[p]] -= Lx[p] * lki
            d -= lki * lki
            p = nxt[i]
            nxt[i] += 1
            Li[p] = k
            Lx[p] = lki
        if not d > tiny:
            d = _HUGE
            dropped += 1
        p = nxt[k]
        nxt[k] += 1
        Li[p] = k
        Lx[p] = np.sqrt(d)
    return dropped


@njit(cache=True)
def _forward(Lp, Li, Lx, B):
    """L Y = B in place for B (m, p) (L by columns, diagonal first)."""
    m, q = B.shape
    for j in range(m):
        piv = Lx[Lp[j]]
        for c in range(q):
            B[j, c] /= piv
        for p in range(Lp[j] + 1, Lp[j + 1]):
            i = Li[p]
            for c in range(q):
                B[i, c] -= Lx[p] * B[j, c]


@njit(cache=True)
def _backward(Lp, Li, Lx, B):
    """Lᵀ X = B in place for B (m, p)."""
    m, q = B.shape
    for j in range(m - 1, -1, -1):
        for p in range(Lp[j] + 1, Lp[j + 1]):
            i = Li[p]
            for c in range(q):
                B[j, c] -= Lx[p] * B[i, c]
        piv = Lx[Lp[j]]
        for c in range(q):
            B[j, c] /= piv


@njit(cache=True)
def _solve(Lp, Li, Lx, B):
    """L Lᵀ X = B in place for B (m, p)."""
    _forward(Lp, Li, Lx, B)
    _backward(Lp, Li, Lx, B)


class NormalCholesky:
    """Symbolic analysis of K = A diag(d) Aᵀ for A (m, n) sparse (see the module docstring);
    :meth:`factor` per d gives a :class:`CholeskyFactor` to solve with.

    Args:
        A: (m, n) sparse matrix (its pattern; values are used as given).
        tiny: pivots below this (C scaled to unit diagonal) count as dependent rows.
    """

    def __init__(self, A, tiny: float = 1e-14) -> None:
        A = sp.csc_matrix(A, dtype=float)
        A.sum_duplicates()
        self.m, self.n = A.shape
        self.tiny = tiny
        m = self.m
        pattern = (abs(A) @ abs(A).T + sp.identity(m)).tocsc()
        if m > 1:
            # SuperLU's perm_c maps a row to its position: the order is its inverse
            self.perm = np.argsort(splu(pattern, permc_spec="MMD_AT_PLUS_A",
                                        diag_pivot_thresh=0.0,
                                        options={"SymmetricMode": True}).perm_c).astype(np.int64)
        else:
            self.perm = np.arange(m, dtype=np.int64)
        inv = np.empty(m, np.int64)
        inv[self.perm] = np.arange(m)
        # every pair (a ≤ b in the permuted order) of rows sharing a column: its entry of C
        pa, pb, col, val = _pairs(A.indptr.astype(np.int64), A.indices.astype(np.int64),
                                  A.data, inv)
        diag = np.arange(m)          # the diagonal always in the pattern
        pa = np.concatenate([pa, diag])
        pb = np.concatenate([pb, diag])
        key = pb.astype(np.int64) * m + pa                      # column-major (column pb)
        uniq, self._pos = np.unique(key, return_inverse=True)
        n_pairs = self._pos.size - m
        self._pos = self._pos[:n_pairs]
        self._col, self._val = col, val
        self.Ci = (uniq % m).astype(np.int64)
        self.Cp = np.searchsorted(uniq // m, np.arange(m + 1)).astype(np.int64)
        self.parent = _etree(self.Cp, self.Ci, m)
        counts = _column_counts(self.Cp, self.Ci, self.parent)
        self.Lp = np.concatenate([[0], np.cumsum(counts)]).astype(np.int64)
        self.Li = np.empty(self.Lp[-1], np.int64)

    @property
    def fill(self) -> int:
        """Entries of L."""
        return int(self.Lp[-1])

    def factor(self, d: np.ndarray) -> "CholeskyFactor":
        """The factor P (S K S) Pᵀ = L Lᵀ for the weights d (n,) ≥ 0, S = diag(K)^-½
        (Jacobi)."""
        Cx, s = _form(self._pos, self._val, self._col, np.asarray(d, float), self.Cp, self.Ci)
        Lx = np.empty(self.Lp[-1])
        dropped = _factor(self.Cp, self.Ci, Cx, self.parent, self.Lp, self.Li, Lx, self.tiny)
        scale = np.empty(self.m)
        scale[self.perm] = s
        return CholeskyFactor(self, Lx, scale, int(dropped))


class CholeskyFactor:
    """One numeric factor of :class:`NormalCholesky` (``dropped``: pivots taken as dependent
    rows)."""

    def __init__(self, sym: NormalCholesky, Lx: np.ndarray, scale: np.ndarray,
                 dropped: int) -> None:
        self.sym, self.Lx, self.scale, self.dropped = sym, Lx, scale, dropped

    def solve(self, B: np.ndarray) -> np.ndarray:
        """K⁻¹ B for B (m,) or (m, p) (dependent rows' components 0)."""
        sym = self.sym
        B = np.asarray(B, float)
        vec = B.ndim == 1
        X = np.ascontiguousarray((B.reshape(sym.m, -1) * self.scale[:, None])[sym.perm])
        _solve(sym.Lp, sym.Li, self.Lx, X)
        out = np.empty_like(X)
        out[sym.perm] = X
        out *= self.scale[:, None]
        return out[:, 0] if vec else out

    def solve_rt(self, B: np.ndarray) -> np.ndarray:
        """R⁻ᵀ B for B (m, p), K = RᵀR with R = Lᵀ P S⁻¹ (half of :meth:`solve`: a
        preconditioner's transpose)."""
        sym = self.sym
        X = np.ascontiguousarray((B * self.scale[:, None])[sym.perm])
        _forward(sym.Lp, sym.Li, self.Lx, X)
        return X

    def solve_r(self, B: np.ndarray) -> np.ndarray:
        """R⁻¹ B for B (m, p) (the other half: ``solve(B) = solve_r(solve_rt(B))``)."""
        sym = self.sym
        X = np.array(B, dtype=float, order="C")
        _backward(sym.Lp, sym.Li, self.Lx, X)
        out = np.empty_like(X)
        out[sym.perm] = X
        out *= self.scale[:, None]
        return out

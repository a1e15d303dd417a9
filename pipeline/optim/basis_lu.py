"""Basis factorization of the revised simplex: B = B₀ E₁ ⋯ E_k, B₀ = P·(unit part, dense LU kernel).

The basis B (m, m) has columns taken from compressed columns (start, row, val) of [A | I | ±I]
by ``basis`` (position → column). Unit columns (slacks, artificials: one nonzero) cover their
rows directly; the remaining "kernel" columns restricted to the uncovered rows form a square
matrix K (nk, nk) that is factored densely with partial pivoting, P K = L U. A pivot of the
simplex appends a product-form eta E (the entering column's B⁻¹a and its position) instead of
changing the factors; the caller refactors after ``max_eta`` updates or when its accuracy
checks fail. Columns of K without an acceptable pivot (|pivot| ≤ ``tol``·max|column|; B is
numerically singular) are reported with the uncovered rows they leave, so the caller can put
unit columns there and refactor (rank-safe).

The state is one tuple ``fac`` made by :func:`new_factor`; every kernel is ``@njit`` and calls no
BLAS, so results do not depend on the BLAS thread count. Cost: factor O(nk·nnz) with
sparse updates, :func:`ftran` O(nk·nnz(x) + nnz(B) + etas), :func:`btran` O(nk² + etas).
"""

from __future__ import annotations

import numpy as np
from numba import njit

# indices into fac
_LUT, _KROW, _KPOS, _POSK, _ROWK, _UROW, _UVAL, _META, _EPOS, _ESTART, _EIDX, _EVAL, _W1, _W2, _B0 = \
    range(15)


@njit(cache=True)
def new_factor(m, max_eta):
    """Empty factor state for m rows and up to ``max_eta`` eta updates between refactorizations.

    Tuple (LUt (m, m) kernel factors stored by column (LUt[j, i] = (L\\U)[i, j]),
    krow (m,) original row of kernel row t in pivot order, kpos (m,) basis position of kernel
    column t, pos_k (m,) position → kernel column or −1, row_k (m,) row → kernel row or −1,
    unit_row (m,) position → its row or −1, unit_val (m,), meta (3,) [nk, n_eta, eta nnz],
    eta_pos (max_eta,), eta_start (max_eta + 1,), eta_idx, eta_val (max_eta·(m+1),), two (m,)
    scratch vectors, b0 (m,) the columns of B₀ by position).
    """
    cap = max_eta * (m + 1)
    return (np.zeros((m, m)), np.zeros(m, dtype=np.int64), np.zeros(m, dtype=np.int64),
            np.zeros(m, dtype=np.int64), np.zeros(m, dtype=np.int64),
            np.zeros(m, dtype=np.int64), np.ones(m), np.zeros(3, dtype=np.int64),
            np.zeros(max_eta, dtype=np.int64), np.zeros(max_eta + 1, dtype=np.int64),
            np.zeros(cap, dtype=np.int64), np.zeros(cap), np.zeros(m), np.zeros(m),
            np.zeros(m, dtype=np.int64))


@njit(cache=True)
def eta_room(fac):
    """True while another eta update fits (else the caller must refactor)."""
    return fac[_META][1] < fac[_EPOS].shape[0]


@njit(cache=True)
def n_updates(fac):
    """Eta updates since the last factorization."""
    return fac[_META][1]


@njit(cache=True)
def factor(fac, start, row, val, basis, tol, drop_pos, drop_row):
    """Factor B₀ = the columns ``basis`` (m,) afresh (the eta file is emptied).

    Returns the number d of dependent kernel columns: their positions in drop_pos[:d] and d
    rows no column covers in drop_row[:d]; B is singular when d > 0 and the factors then
    describe only the independent part (the caller replaces those positions and refactors).
    """
    LUt, krow, kpos, pos_k, row_k, unit_row, unit_val, meta = fac[:8]
    cmax = fac[_W1]
    m = basis.shape[0]
    fac[_B0][:] = basis
    row_k[:] = -1
    nk = 0
    for p in range(m):
        j = basis[p]
        s0 = start[j]
        if start[j + 1] - s0 == 1 and row_k[row[s0]] != -2:
            row_k[row[s0]] = -2
            unit_row[p] = row[s0]
            unit_val[p] = val[s0]
            pos_k[p] = -1
        else:
            unit_row[p] = -1
            kpos[nk] = p
            pos_k[p] = nk
            nk += 1
    t = 0
    for i in range(m):
        if row_k[i] == -2:
            row_k[i] = -1
        else:
            krow[t] = i
            row_k[i] = t
            t += 1
    for j in range(nk):
        col = LUt[j]
        col[:nk] = 0.0
        big = 0.0
        jj = basis[kpos[j]]
        for q in range(start[jj], start[jj + 1]):
            big = max(big, abs(val[q]))
            i = row_k[row[q]]
            if i >= 0:
                col[i] = val[q]
        cmax[j] = big
    nz = np.empty(nk, dtype=np.int64)
    last = nk
    t = 0
    while t < last:
        col = LUt[t]
        best = 0.0
        piv_row = -1
        for i in range(t, nk):
            if abs(col[i]) > best:
                best = abs(col[i])
                piv_row = i
        if best <= tol * max(cmax[t], 1.0):
            last -= 1   # dependent on the columns factored so far: move it behind the rest
            for i in range(nk):
                col[i], LUt[last, i] = LUt[last, i], col[i]
            kpos[t], kpos[last] = kpos[last], kpos[t]
            cmax[t], cmax[last] = cmax[last], cmax[t]
            continue
        if piv_row != t:
            for j in range(nk):
                LUt[j, t], LUt[j, piv_row] = LUt[j, piv_row], LUt[j, t]
            krow[t], krow[piv_row] = krow[piv_row], krow[t]
        piv = col[t]
        nnz = 0
        for i in range(t + 1, nk):
            if col[i] != 0.0:
                col[i] /= piv
                nz[nnz] = i
                nnz += 1
        if nnz > 0:
            for j in range(t + 1, last):
                other = LUt[j]
                f = other[t]
                if f != 0.0:
                    for s in range(nnz):
                        i = nz[s]
                        other[i] -= f * col[i]
        t += 1
    for t in range(nk):
        pos_k[kpos[t]] = t
        row_k[krow[t]] = t
    d = nk - last
    for s in range(d):
        drop_pos[s] = kpos[last + s]
        drop_row[s] = krow[last + s]
    meta[0] = nk
    meta[1] = 0
    meta[2] = 0
    return d


@njit(cache=True)
def ftran(fac, start, row, val, rhs, x):
    """x ← B⁻¹ rhs: rhs (m,) indexed by row, x (m,) by basis position (rhs is kept)."""
    LUt, krow, kpos, pos_k, row_k, unit_row, unit_val, meta, eta_pos, eta_start, eta_idx, \
        eta_val, v, r2, basis = fac
    m = basis.shape[0]
    nk = meta[0]
    for t in range(nk):
        v[t] = rhs[krow[t]]
    for t in range(nk):
        vt = v[t]
        if vt != 0.0:
            col = LUt[t]
            for i in range(t + 1, nk):
                v[i] -= vt * col[i]
    for t in range(nk - 1, -1, -1):
        vt = v[t]
        if vt != 0.0:
            col = LUt[t]
            vt /= col[t]
            v[t] = vt
            for i in range(t):
                v[i] -= vt * col[i]
    r2[:] = rhs
    for t in range(nk):
        vt = v[t]
        x[kpos[t]] = vt
        if vt != 0.0:
            j = basis[kpos[t]]
            for q in range(start[j], start[j + 1]):
                if row_k[row[q]] < 0:
                    r2[row[q]] -= val[q] * vt
    for p in range(m):
        if unit_row[p] >= 0:
            x[p] = r2[unit_row[p]] / unit_val[p]
    for e in range(meta[1]):
        r = eta_pos[e]
        xr = x[r]
        if xr != 0.0:
            s0 = eta_start[e]
            x[r] = eta_val[s0] * xr
            for q in range(s0 + 1, eta_start[e + 1]):
                x[eta_idx[q]] += eta_val[q] * xr


@njit(cache=True)
def btran(fac, start, row, val, rhs, y):
    """y ← B⁻ᵀ rhs: rhs (m,) indexed by basis position (overwritten), y (m,) by row."""
    LUt, krow, kpos, pos_k, row_k, unit_row, unit_val, meta, eta_pos, eta_start, eta_idx, \
        eta_val, z, _, basis = fac
    m = basis.shape[0]
    nk = meta[0]
    for e in range(meta[1] - 1, -1, -1):
        s0 = eta_start[e]
        r = eta_pos[e]
        s = eta_val[s0] * rhs[r]
        for q in range(s0 + 1, eta_start[e + 1]):
            s += eta_val[q] * rhs[eta_idx[q]]
        rhs[r] = s
    y[:] = 0.0
    for p in range(m):
        if unit_row[p] >= 0:
            y[unit_row[p]] = rhs[p] / unit_val[p]
    for t in range(nk):
        j = basis[kpos[t]]
        s = rhs[kpos[t]]
        for q in range(start[j], start[j + 1]):
            if row_k[row[q]] < 0:
                s -= val[q] * y[row[q]]
        z[t] = s
    for t in range(nk):          # Uᵀ z = w
        col = LUt[t]
        s = z[t]
        for i in range(t):
            s -= col[i] * z[i]
        z[t] = s / col[t]
    for t in range(nk - 2, -1, -1):   # Lᵀ z = z
        col = LUt[t]
        s = z[t]
        for i in range(t + 1, nk):
            s -= col[i] * z[i]
        z[t] = s
    for t in range(nk):
        y[krow[t]] = z[t]


@njit(cache=True)
def update(fac, alpha, r):
    """Record the basis change at position r by the column with B⁻¹a = alpha (m,) (an eta)."""
    meta, eta_pos, eta_start, eta_idx, eta_val = fac[_META], fac[_EPOS], fac[_ESTART], \
        fac[_EIDX], fac[_EVAL]
    e = meta[1]
    q = meta[2]
    piv = alpha[r]
    eta_pos[e] = r
    eta_start[e] = q
    eta_idx[q] = r
    eta_val[q] = 1.0 / piv
    q += 1
    for i in range(alpha.shape[0]):
        if i != r and alpha[i] != 0.0:
            eta_idx[q] = i
            eta_val[q] = -alpha[i] / piv
            q += 1
    eta_start[e + 1] = q
    meta[1] = e + 1
    meta[2] = q

"""Basis factorization of the revised simplex: B = B₀ E₁ ⋯ E_k, B₀ = P·(unit part, dense LU kernel).

The basis B (m, m) has columns taken from compressed columns (start, row, val) of [A | I | ±I]
by ``basis`` (position → column). Unit columns (slacks, artificials: one nonzero) cover their
rows directly; the remaining "kernel" columns restricted to the uncovered rows form a square
matrix K (nk, nk) that is factored densely with partial pivoting, P K = L U. Columns of K
without an acceptable pivot (|pivot| ≤ ``tol``·max|column|; B is numerically singular) are
reported with the uncovered rows they leave, so the caller can put unit columns there and
refactor (rank-safe).

Two update forms, chosen by :func:`new_factor`: a pivot of the simplex appends a product-form
eta E (the entering column's B⁻¹a and its position) to the LU (large bases), or — for small
bases, where the fixed cost of the LU and eta passes dominates — the same product-form step is
applied to an explicit B⁻¹ formed from the LU at each factorization (cost m·nnz(B⁻¹a)). The
caller refactors after ``max_eta`` updates or when its accuracy checks fail. A basis of unit
columns, one per row, gets its explicit inverse without the LU (:func:`unit_inverse`).

The state ``fac`` made by :func:`new_factor` is four arrays (a call passes each array's
descriptor, so fewer arrays make every call cheaper — it matters for the 6-row LPs the IK
solves thousands of times): ``(LUt (m, m), inv (m, m) or (0, 0), fw, iw)``, the float and
integer vectors holding the named parts listed in :func:`_parts`. Every kernel is ``@njit``
and calls no BLAS, so results do not depend on the BLAS thread count. Cost: factor
O(nk·nnz) with sparse updates (plus O(m·nk²) forming B⁻¹), :func:`ftran` O(nk·nnz(x) + nnz(B)
+ etas) or O(m·nnz(rhs)), :func:`btran` O(nk² + etas) or O(m·nnz(rhs)).
"""

from __future__ import annotations

import numpy as np
from numba import njit

_N_META = 4   # meta = [nk, updates since the factorization, eta nnz, max_eta]


@njit(cache=True)
def new_factor(m, max_eta, dense_inverse):
    """Empty factor state for m rows and up to ``max_eta`` updates between refactorizations;
    ``dense_inverse`` (bool) keeps an explicit B⁻¹ updated in product form instead of etas."""
    cap = 0 if dense_inverse else max_eta * (m + 1)
    n_eta = 0 if dense_inverse else max_eta
    fw = np.zeros(3 * m + cap)
    fw[:m] = 1.0
    iw = np.zeros(6 * m + _N_META + 2 * n_eta + 1 + cap, dtype=np.int64)
    iw[6 * m] = -1   # not factored yet
    iw[6 * m + 3] = max_eta
    k = m if dense_inverse else 0
    return np.zeros((m, m)), np.zeros((k, k)), fw, iw


@njit(cache=True, inline='always')
def _parts(fac):
    """Views of the named parts of ``fac`` (kernels index 2-D arrays as A[i, j]: a row view
    taken in a loop costs reference counting per pass).

    (LUt (m, m) kernel factors stored by column (LUt[j, i] = (L\\U)[i, j]), invT (m, m):
    (B⁻¹)ᵀ — invT[i, k] = B⁻¹[k, i] — or (0, 0), krow (m,) original row of kernel row t in
    pivot order, kpos (m,) basis position of kernel column t, pos_k (m,) position → kernel
    column or −1, row_k (m,) row → kernel row or −1, unit_row (m,) position → its row or −1,
    unit_val (m,), meta (4,), eta_pos (max_eta,), eta_start (max_eta + 1,), eta_idx, eta_val
    (max_eta·(m+1),), w1, w2 (m,) scratch vectors, b0 (m,) the columns of B₀ by position).
    """
    LUt, invT, fw, iw = fac
    m = LUt.shape[0]
    meta = iw[6 * m:6 * m + _N_META]
    e0 = 6 * m + _N_META
    ne = meta[3] if invT.shape[0] == 0 else 0
    eta_pos = iw[e0:e0 + ne]
    eta_start = iw[e0 + ne:e0 + 2 * ne + 1]
    eta_idx = iw[e0 + 2 * ne + 1:]
    return (LUt, invT, iw[:m], iw[m:2 * m], iw[2 * m:3 * m], iw[3 * m:4 * m], iw[4 * m:5 * m],
            fw[:m], meta, eta_pos, eta_start, eta_idx, fw[3 * m:], fw[m:2 * m], fw[2 * m:3 * m],
            iw[5 * m:6 * m])


@njit(cache=True, inline='always')
def unit_inverse(fac, start, val, basis):
    """Factor a basis of unit columns, position i covering row i (the slack/artificial start
    basis of the simplex) without the LU: invT = diag(1/a_i). ``fac`` must keep an explicit
    B⁻¹ (:func:`new_factor` with ``dense_inverse``); the result equals :func:`factor`'s."""
    invT, iw = fac[1], fac[3]
    m = invT.shape[0]
    for i in range(m):
        invT[i, i] = 1.0 / val[start[basis[i]]]
    iw[6 * m] = 0   # factored, no kernel columns
    iw[6 * m + 1] = 0


@njit(cache=True, inline='always')
def kept_inverse(fac):
    """True when ``fac`` holds an explicit B⁻¹ of a factored basis (a caller may keep it across
    phases instead of refactoring; with etas, a fresh LU is cheap against the solves)."""
    return fac[1].shape[0] > 0 and fac[3][6 * fac[0].shape[0]] >= 0


@njit(cache=True, inline='always')
def n_updates(fac):
    """Updates since the last factorization."""
    return fac[3][6 * fac[0].shape[0] + 1]


@njit(cache=True, inline='always')
def set_updates(fac, k):
    """Record that the explicit B⁻¹ of ``fac`` had k updates since its factorization (a caller
    that applies :func:`inverse_update` to ``fac[1]`` itself, without :func:`update`'s call)."""
    fac[3][6 * fac[0].shape[0] + 1] = k


@njit(cache=True)
def factor(fac, start, row, val, basis, tol, drop_pos, drop_row):
    """Factor B₀ = the columns ``basis`` (m,) afresh (the eta file is emptied).

    Returns the number d of dependent kernel columns: their positions in drop_pos[:d] and d
    rows no column covers in drop_row[:d]; B is singular when d > 0 and the factors then
    describe only the independent part (the caller replaces those positions and refactors).
    ``drop_pos`` is also the pivot-search scratch.
    """
    LUt, invT, krow, kpos, pos_k, row_k, unit_row, unit_val, meta, _, _, _, _, cmax, _, _ = \
        _parts(fac)
    m = basis.shape[0]
    fac[3][5 * m:6 * m] = basis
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
        for i in range(nk):
            LUt[j, i] = 0.0
        big = 0.0
        jj = basis[kpos[j]]
        for q in range(start[jj], start[jj + 1]):
            big = max(big, abs(val[q]))
            i = row_k[row[q]]
            if i >= 0:
                LUt[j, i] = val[q]
        cmax[j] = big
    nz = drop_row   # nonzero rows of the pivot column (scratch until the end)
    last = nk
    t = 0
    while t < last:
        best = 0.0
        piv_row = -1
        for i in range(t, nk):
            if abs(LUt[t, i]) > best:
                best = abs(LUt[t, i])
                piv_row = i
        if best <= tol * max(cmax[t], 1.0):
            last -= 1   # dependent on the columns factored so far: move it behind the rest
            for i in range(nk):
                LUt[t, i], LUt[last, i] = LUt[last, i], LUt[t, i]
            kpos[t], kpos[last] = kpos[last], kpos[t]
            cmax[t], cmax[last] = cmax[last], cmax[t]
            continue
        if piv_row != t:
            for j in range(nk):
                LUt[j, t], LUt[j, piv_row] = LUt[j, piv_row], LUt[j, t]
            krow[t], krow[piv_row] = krow[piv_row], krow[t]
        piv = LUt[t, t]
        nnz = 0
        for i in range(t + 1, nk):
            if LUt[t, i] != 0.0:
                LUt[t, i] /= piv
                nz[nnz] = i
                nnz += 1
        if nnz > 0:
            for j in range(t + 1, last):
                f = LUt[j, t]
                if f != 0.0:
                    for s in range(nnz):
                        i = nz[s]
                        LUt[j, i] -= f * LUt[t, i]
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
    if invT.shape[0] > 0 and d == 0:
        _form_inverse(fac, start, row, val)
    return d


@njit(cache=True)
def _form_inverse(fac, start, row, val):
    """invT ← (B₀⁻¹)ᵀ from the LU: row i of invT is B₀⁻¹e_i (m solves of O(nk² + nnz(B)));
    a basis of unit columns only directly."""
    invT, iw = fac[1], fac[3]
    m = invT.shape[0]
    if iw[6 * m] > 0:
        _lu_solve(fac, start, row, val, np.eye(m), invT)
        return
    for i in range(m):
        for k in range(m):
            invT[i, k] = 0.0
    for p in range(m):   # unit column p covers row unit_row[p] = iw[4m + p]
        invT[iw[4 * m + p], p] = 1.0 / fac[2][p]


@njit(cache=True)
def _lu_solve(fac, start, row, val, rhs, x):
    """x[s] ← B₀⁻¹ rhs[s] for each row s of rhs (k, m) (by row) into x (k, m) (by position),
    with the LU of the last factorization (no updates)."""
    LUt, _, krow, kpos, _, row_k, unit_row, unit_val, meta, _, _, _, _, v, r2, basis = _parts(fac)
    m = basis.shape[0]
    nk = meta[0]
    for s in range(rhs.shape[0]):
        for t in range(nk):
            v[t] = rhs[s, krow[t]]
        for t in range(nk):
            vt = v[t]
            if vt != 0.0:
                for i in range(t + 1, nk):
                    v[i] -= vt * LUt[t, i]
        for t in range(nk - 1, -1, -1):
            vt = v[t]
            if vt != 0.0:
                vt /= LUt[t, t]
                v[t] = vt
                for i in range(t):
                    v[i] -= vt * LUt[t, i]
        for i in range(m):
            r2[i] = rhs[s, i]
        for t in range(nk):
            vt = v[t]
            x[s, kpos[t]] = vt
            if vt != 0.0:
                j = basis[kpos[t]]
                for q in range(start[j], start[j + 1]):
                    if row_k[row[q]] < 0:
                        r2[row[q]] -= val[q] * vt
        for p in range(m):
            if unit_row[p] >= 0:
                x[s, p] = r2[unit_row[p]] / unit_val[p]


@njit(cache=True, inline='always')
def ftran(fac, start, row, val, rhs, x):
    """x ← B⁻¹ rhs: rhs (m,) indexed by row, x (m,) by basis position (rhs is kept)."""
    if fac[1].shape[0] > 0:
        _inverse_apply(fac[1], rhs, x, False)
    else:
        _eta_ftran(fac, start, row, val, rhs, x)


@njit(cache=True)
def ftran_column(fac, start, row, val, j, dense, x):
    """x ← B⁻¹a_j for the compressed column j (``dense`` (m,) zero scratch, left zero)."""
    if fac[1].shape[0] > 0:
        inverse_column(fac[1], start, row, val, j, x)
        return
    for q in range(start[j], start[j + 1]):
        dense[row[q]] = val[q]
    _eta_ftran(fac, start, row, val, dense, x)
    for q in range(start[j], start[j + 1]):
        dense[row[q]] = 0.0


@njit(cache=True, inline='always')   # inlined: the simplex calls it once per pivot
def inverse_column(invT, start, row, val, j, x):
    """x ← B⁻¹a_j (m,) for the compressed column j from the explicit inverse invT = (B⁻¹)ᵀ."""
    m = x.shape[0]
    for k in range(m):
        x[k] = 0.0
    for q in range(start[j], start[j + 1]):
        i = row[q]
        a = val[q]
        for k in range(m):
            x[k] += invT[i, k] * a


@njit(cache=True, inline='always')
def _inverse_apply(invT, rhs, out, transpose):
    """out ← B⁻¹ rhs (rhs by row, out by position) or with ``transpose`` B⁻ᵀ rhs (rhs by
    position, out by row), from the explicit inverse; zero entries of rhs are skipped (a pivot
    row's e_r costs m)."""
    m = out.shape[0]
    for t in range(m):
        out[t] = 0.0
    for s in range(m):
        rs = rhs[s]
        if rs != 0.0:
            if transpose:
                for t in range(m):
                    out[t] += invT[t, s] * rs
            else:
                for t in range(m):
                    out[t] += invT[s, t] * rs


@njit(cache=True)
def _eta_ftran(fac, start, row, val, rhs, x):
    """x ← B⁻¹ rhs with the LU and the eta file."""
    m = x.shape[0]
    _lu_solve(fac, start, row, val, rhs.reshape((1, m)), x.reshape((1, m)))
    meta, eta_pos, eta_start, eta_idx, eta_val = _parts(fac)[8:13]
    for e in range(meta[1]):
        r = eta_pos[e]
        xr = x[r]
        if xr != 0.0:
            s0 = eta_start[e]
            x[r] = eta_val[s0] * xr
            for q in range(s0 + 1, eta_start[e + 1]):
                x[eta_idx[q]] += eta_val[q] * xr


@njit(cache=True, inline='always')
def btran(fac, start, row, val, rhs, y):
    """y ← B⁻ᵀ rhs: rhs (m,) indexed by basis position (overwritten), y (m,) by row."""
    if fac[1].shape[0] > 0:
        _inverse_apply(fac[1], rhs, y, True)
    else:
        _eta_btran(fac, start, row, val, rhs, y)


@njit(cache=True)
def _eta_btran(fac, start, row, val, rhs, y):
    """y ← B⁻ᵀ rhs with the eta file and the LU (rhs overwritten)."""
    LUt, _, krow, kpos, _, row_k, unit_row, unit_val, meta, eta_pos, eta_start, eta_idx, \
        eta_val, z, _, basis = _parts(fac)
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
        s = z[t]
        for i in range(t):
            s -= LUt[t, i] * z[i]
        z[t] = s / LUt[t, t]
    for t in range(nk - 2, -1, -1):   # Lᵀ z = z
        s = z[t]
        for i in range(t + 1, nk):
            s -= LUt[t, i] * z[i]
        z[t] = s
    for t in range(nk):
        y[krow[t]] = z[t]


@njit(cache=True)
def update(fac, alpha, r):
    """Record the basis change at position r by the column with B⁻¹a = alpha (m,): an eta, or
    the product-form step on the explicit B⁻¹."""
    if fac[1].shape[0] > 0:
        inverse_update(fac[1], alpha, r)
        fac[3][6 * alpha.shape[0] + 1] += 1
    else:
        _eta_update(fac, alpha, r)


@njit(cache=True, inline='always')
def inverse_update(invT, alpha, r):
    """B⁻¹ ← E B⁻¹: row r divided by α_r, α_k × (new row r) taken from the rows k with α_k ≠ 0."""
    m = alpha.shape[0]
    piv = alpha[r]
    for i in range(m):
        br = invT[i, r] / piv
        if br != 0.0:
            for k in range(m):
                invT[i, k] -= alpha[k] * br
        invT[i, r] = br


@njit(cache=True)
def _eta_update(fac, alpha, r):
    """Append the eta of the basis change at position r (α = B⁻¹a of the entering column)."""
    meta, eta_pos, eta_start, eta_idx, eta_val = _parts(fac)[8:13]
    m = alpha.shape[0]
    piv = alpha[r]
    e = meta[1]
    q = meta[2]
    eta_pos[e] = r
    eta_start[e] = q
    eta_idx[q] = r
    eta_val[q] = 1.0 / piv
    q += 1
    for i in range(m):
        if i != r and alpha[i] != 0.0:
            eta_idx[q] = i
            eta_val[q] = -alpha[i] / piv
            q += 1
    eta_start[e + 1] = q
    meta[1] = e + 1
    meta[2] = q

"""The simplex's basis factorization (pipeline/optim/basis_lu.py) against dense NumPy solves:
B x = a and Bᵀy = c after a factorization and after updates (eta file or explicit inverse), and
the dependent columns of a singular basis."""

from __future__ import annotations

import numpy as np
import pytest

from flexarm.pipeline.optim.basis_lu import (btran, factor, ftran, kept_inverse, n_updates,
                                             new_factor, unit_inverse, update)
from flexarm.pipeline.optim.simplex import _csc


def _columns(m: int, seed: int) -> np.ndarray:
    """[A | I | −I] with a sparse random A (m, m)."""
    rng = np.random.default_rng(seed)
    A = rng.normal(size=(m, m)) * (rng.random((m, m)) < 0.3)
    A[np.arange(m), np.arange(m)] += 3.0   # nonsingular structural block
    return np.hstack([A, np.eye(m), -np.eye(m)])


def _check_solves(fac, start, row, val, B, rng):
    m = B.shape[0]
    a = rng.normal(size=m)
    x = np.empty(m)
    ftran(fac, start, row, val, a, x)
    assert np.abs(B @ x - a).max() <= 1e-10 * (1 + np.abs(a).max())
    c = rng.normal(size=m)
    y = np.empty(m)
    btran(fac, start, row, val, c.copy(), y)
    assert np.abs(B.T @ y - c).max() <= 1e-10 * (1 + np.abs(c).max())


@pytest.mark.parametrize("dense_inverse", [False, True])
@pytest.mark.parametrize("seed", range(4))
def test_solves_after_factor_and_updates(seed, dense_inverse):
    m = 15
    full = _columns(m, seed)
    start, row, val = _csc(full)
    rng = np.random.default_rng(100 + seed)
    # a mixed basis: some structurals, slacks and negative artificials
    basis = np.array([j if j % 3 else m + j if j % 2 else 2 * m + j for j in range(m)],
                     dtype=np.int64)
    fac = new_factor(m, 20, dense_inverse)
    drop_pos, drop_row = np.empty(m, np.int64), np.empty(m, np.int64)
    assert factor(fac, start, row, val, basis, 1e-10, drop_pos, drop_row) == 0
    _check_solves(fac, start, row, val, full[:, basis], rng)
    for k in range(10):   # basis changes: column j enters at its largest |B⁻¹a_j|
        j = int(rng.integers(3 * m))
        if j in basis:
            continue
        alpha = np.empty(m)
        ftran(fac, start, row, val, full[:, j].copy(), alpha)
        r = int(np.argmax(np.abs(alpha)))
        update(fac, alpha, r)
        basis[r] = j
        _check_solves(fac, start, row, val, full[:, basis], rng)
    assert n_updates(fac) > 0


@pytest.mark.parametrize("dense_inverse", [False, True])
def test_singular_basis_reports_dependent_columns(dense_inverse):
    m = 6
    full = _columns(m, 7)
    full[:, 2] = full[:, 0] + 2.0 * full[:, 1]   # column 2 depends on columns 0 and 1
    start, row, val = _csc(full)
    basis = np.array([0, 1, 2, m + 3, m + 4, m + 5], dtype=np.int64)
    fac = new_factor(m, 5, dense_inverse)
    drop_pos, drop_row = np.empty(m, np.int64), np.empty(m, np.int64)
    d = factor(fac, start, row, val, basis, 1e-10, drop_pos, drop_row)
    assert d == 1
    # the dropped position is one of the three dependent columns; the free row is one they span
    assert basis[drop_pos[0]] in (0, 1, 2)
    assert drop_row[0] in (0, 1, 2)
    # replacing it by the unit column of that row gives a nonsingular basis
    basis[drop_pos[0]] = m + drop_row[0]
    assert factor(fac, start, row, val, basis, 1e-10, drop_pos, drop_row) == 0
    _check_solves(fac, start, row, val, full[:, basis], np.random.default_rng(0))


def test_unit_inverse_is_the_factor_of_a_unit_basis():
    """The simplex's start basis (slacks +e_i, artificials −e_i, position i on row i) set up
    without the LU: the same explicit inverse as factor's, solves as NumPy's, updates on top."""
    m = 7
    full = _columns(m, 3)
    start, row, val = _csc(full)
    basis = np.array([m + i if i % 3 else 2 * m + i for i in range(m)], dtype=np.int64)
    fac = new_factor(m, 20, True)
    assert not kept_inverse(fac)
    unit_inverse(fac, start, val, basis)
    assert kept_inverse(fac) and n_updates(fac) == 0
    ref = new_factor(m, 20, True)
    drop_pos, drop_row = np.empty(m, np.int64), np.empty(m, np.int64)
    assert factor(ref, start, row, val, basis, 1e-10, drop_pos, drop_row) == 0
    assert np.array_equal(fac[1], ref[1])
    rng = np.random.default_rng(1)
    _check_solves(fac, start, row, val, full[:, basis], rng)
    alpha = np.empty(m)
    ftran(fac, start, row, val, full[:, 0].copy(), alpha)   # a structural enters
    r = int(np.argmax(np.abs(alpha)))
    update(fac, alpha, r)
    basis[r] = 0
    _check_solves(fac, start, row, val, full[:, basis], rng)

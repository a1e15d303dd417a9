"""Test matrices for the linear-solver and reduction tests (built here, independent of the code
under test): random SPD, 1-D/2-D Laplacians, a spring–mass chain; the 1-D Euler–Bernoulli beam
comes from :mod:`benchmarks._beam` (shared with the reduction benchmark)."""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from benchmarks._beam import beam_1d  # noqa: F401  (re-exported for the tests)

SPEC_A = np.array([[5, -4, 1, 0], [-4, 6, -4, 1], [1, -4, 6, -4], [0, 1, -4, 5]], dtype=float)
SPEC_B = np.array([0.0, 1.0, 0.0, 0.0])
SPEC_Q = np.array([1.6, 2.6, 2.4, 1.4])   # docs/method.md §6.8, Eq. 3.20 (exact)


def random_spd(n: int, rng: np.random.Generator, cond: float = 1e3) -> np.ndarray:
    """Dense SPD (n, n) with eigenvalues log-spaced in [1, cond]."""
    Q, _ = np.linalg.qr(rng.standard_normal((n, n)))
    A = (Q * np.logspace(0, np.log10(cond), n)) @ Q.T
    return 0.5 * (A + A.T)


def laplacian_1d(n: int) -> sp.csr_array:
    """Dirichlet 1-D Laplacian tridiag(−1, 2, −1), SPD."""
    return sp.csr_array(sp.diags([-np.ones(n - 1), 2 * np.ones(n), -np.ones(n - 1)], [-1, 0, 1]))


def laplacian_2d(nx: int, ny: int) -> sp.csr_array:
    """Dirichlet 5-point 2-D Laplacian on an nx × ny grid, SPD, bandwidth nx."""
    I_x, I_y = sp.identity(nx), sp.identity(ny)
    return sp.csr_array(sp.kron(I_y, laplacian_1d(nx)) + sp.kron(laplacian_1d(ny), I_x))


def spring_mass_chain(n: int, k: float = 1000.0, m: float = 2.0,
                      rng: np.random.Generator | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Fixed–free chain of n masses and springs (random values in [0.5, 1.5]·k, ·m if rng)."""
    ks = k * (rng.uniform(0.5, 1.5, n) if rng is not None else np.ones(n))
    ms = m * (rng.uniform(0.5, 1.5, n) if rng is not None else np.ones(n))
    K = np.zeros((n, n))
    for e in range(n):          # spring e joins mass e−1 (or the wall) to mass e
        K[e, e] += ks[e]
        if e > 0:
            K[e - 1, e - 1] += ks[e]
            K[e - 1, e] -= ks[e]
            K[e, e - 1] -= ks[e]
    return K, np.diag(ms)


def banded_spd(n: int, half_band: int, rng: np.random.Generator) -> sp.csr_array:
    """Random sparse SPD matrix with the given half bandwidth (diagonally dominant)."""
    offs = range(1, half_band + 1)
    diags = [rng.uniform(-1, 1, n - o) for o in offs]
    L = sp.diags(diags, [-o for o in offs], shape=(n, n))
    A = L + L.T
    d = np.asarray(abs(A).sum(axis=1)).ravel() + 1.0
    return sp.csr_array(A + sp.diags(d))

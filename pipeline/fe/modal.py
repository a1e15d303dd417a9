"""Natural frequencies of K φ = ω² M φ (docs/method.md §6.6).

Small models use the dense LAPACK generalised symmetric solver (``scipy.linalg.eigh`` with a
subset of eigenvalues); large ones the sparse ARPACK Lanczos in shift-invert mode
(``scipy.sparse.linalg.eigsh``) around a shift σ ≤ 0, so no dense matrix is ever formed.
Shapes are mass-normalised (φᵀ M φ = 1); frequencies f = ω/2π in Hz, sorted ascending; the
tiny negative eigenvalues of rigid-body modes are reported as 0 Hz.

Precision limit: the lowest eigenvalues are only as good as ε·λ_max/λ₁ allows, and λ_max/λ₁
grows like (elements per beam chain)⁴ — already in the assembled K, whatever the solver. Up to
~2,000 elements along one chain (the 13,200-DOF ``t3r3_fine``) f₁ agrees with the coarse model
to 10⁻⁴; at ~10,000 elements (105,600 DOF, 0.16 mm elements on a 152 mm section) it is noise.
"""

from __future__ import annotations

import numpy as np
import scipy.linalg as la
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from ..errors import ConfigError, SolverError

DENSE_LIMIT = 800          # "auto" uses the dense solver up to this many DOF
METHODS = ("auto", "dense", "sparse")


def _dense(A) -> np.ndarray:
    return A.toarray() if sp.issparse(A) else np.asarray(A, float)


def default_shift(K, M, relative: float = 1e-6) -> float:
    """A shift σ = −relative·min(K_ii/M_ii) < 0 below every eigenvalue.

    Each K_ii/M_ii is a Rayleigh quotient, so min(K_ii/M_ii) ≥ λ₁ and K − σM is positive
    definite even with rigid-body modes. The dense solver uses relative = 10⁻⁴ (its eigenvalue
    error grows like ε·(λ + |σ|), but it needs |σ| not too small next to the elastic modes of a
    free structure); the sparse one 10⁻⁶: closer to λ₁ speeds Lanczos up, but with rigid-body
    modes a tiny |σ| makes (K − σM)⁻¹ so ill-conditioned that ARPACK returned spurious
    near-zero modes (10 % of random start vectors at 10⁻¹⁰ on a free portal frame).
    """
    kd, md = np.asarray(K.diagonal(), float), np.asarray(M.diagonal(), float)
    ok = (md > 0) & (kd > 0)
    return -relative * float((kd[ok] / md[ok]).min()) if ok.any() else -1.0


def _check(K, M, n_modes: int, method: str) -> int:
    if method not in METHODS:
        raise ConfigError(f"modal method {method!r}: use one of {list(METHODS)}.")
    n = K.shape[0]
    if K.shape != (n, n) or M.shape != (n, n):
        raise SolverError(f"K {K.shape} and M {M.shape} must be square of the same size.")
    if not 1 <= n_modes <= n:
        raise ConfigError(f"n_modes must be in 1…{n} (the model has {n} free DOF), got {n_modes}.")
    return n


def _mass_normalise(phi: np.ndarray, M) -> np.ndarray:
    return phi / np.sqrt(np.einsum("ik,ik->k", phi, M @ phi))


def _dense_shift_invert(K: np.ndarray, M: np.ndarray, k: int, sigma: float
                        ) -> tuple[np.ndarray, np.ndarray]:
    """Lowest k eigenpairs of K φ = λ M φ from the largest of M φ = μ (K − σM) φ, λ = σ + 1/μ.

    LAPACK's subset solver bounds eigenvalue errors by ε·(largest eigenvalue); solving the
    inverted problem makes the wanted eigenvalues the largest ones, so they keep full relative
    accuracy even on finely meshed (ill-conditioned) models.
    """
    n = K.shape[0]
    md = np.diag(M)
    d = 1.0 / np.sqrt(np.where(md > 0, md, 1.0))            # Jacobi scaling: unit mass diagonal
    Ms, Ks = M * d[:, None] * d[None, :], K * d[:, None] * d[None, :]
    try:
        mu, phi = la.eigh(Ms, Ks - sigma * Ms, subset_by_index=[n - k, n - 1], check_finite=False)
    except la.LinAlgError as exc:
        raise SolverError(f"dense eigensolver failed ({exc}): K − σM must be positive definite "
                          "and M positive semi-definite — check for free DOF without stiffness "
                          "or mass, negative properties, or pass a more negative sigma.") from None
    # μ ≈ 0: a motion without mass (M singular, e.g. two joint springs in series about one
    # axis with a massless link between them) — an infinite eigenvalue, not a mode: dropped
    finite = mu > 1e-12 * max(float(mu.max()), 0.0)
    mu, phi = mu[finite], phi[:, finite]
    lam = sigma + 1.0 / mu[::-1]
    return lam, _mass_normalise(d[:, None] * phi[:, ::-1], M)


def natural_frequencies(K, M, n_modes: int = 6, method: str = "auto",
                        sigma: float | None = None) -> tuple[np.ndarray, np.ndarray]:
    """The lowest ``n_modes`` natural frequencies and mass-normalised mode shapes.

    Args:
        K, M: (n, n) stiffness and mass (dense or scipy.sparse), symmetric, M positive definite.
        n_modes: number of modes k.
        method: ``"dense"``, ``"sparse"`` (shift-invert ARPACK) or ``"auto"`` (dense up to
            :data:`DENSE_LIMIT` DOF).
        sigma: shift σ ≤ 0 of the shift-invert solvers (default :func:`default_shift`).
    Returns:
        freqs_hz (k,) ascending, shapes (n, k) with φᵀMφ = 1 — fewer than k (dense solver)
        when M is singular and the wanted modes would include its massless motions (infinite
        eigenvalues: they have no natural frequency).
    Raises:
        SolverError: no convergence, or K − σM not positive definite.
    """
    n = _check(K, M, n_modes, method)
    use_dense = method == "dense" or (method == "auto" and (n <= DENSE_LIMIT or n_modes >= n - 1))
    if use_dense:
        s = default_shift(K, M, 1e-4) if sigma is None else float(sigma)
        lam, phi = _dense_shift_invert(_dense(K), _dense(M), n_modes, s)
    else:
        if n_modes >= n - 1:
            raise ConfigError(f"sparse eigensolver needs n_modes < n-1 ({n_modes} of {n}); "
                              "use method='dense'.")
        s = default_shift(K, M) if sigma is None else float(sigma)
        Ks, Ms = sp.csc_matrix(K), sp.csc_matrix(M)
        try:
            lu = spla.splu((Ks - s * Ms).tocsc())
            op = spla.LinearOperator(Ks.shape, matvec=lu.solve, dtype=float)
            v0 = np.random.default_rng(0).standard_normal(n)  # reproducible results
            lam, phi = spla.eigsh(Ks, k=n_modes, M=Ms, sigma=s, which="LM", OPinv=op, v0=v0)
        except (RuntimeError, spla.ArpackError) as exc:
            raise SolverError(f"sparse shift-invert eigensolver failed ({exc}); try "
                              "method='dense' for a small model or another sigma.") from None
        order = np.argsort(lam)
        lam, phi = lam[order], _mass_normalise(phi[:, order], Ms)
    freqs = np.sqrt(np.clip(lam, 0.0, None)) / (2.0 * np.pi)
    return freqs, phi

"""Tool-point response of one configuration: static compliance, modal shapes, receptance FRF.

All quantities are in world axes at the tool (tip) node, DOF order [u, v, w, θx, θy, θz]:

- :func:`static_compliance` — C (6, 6) with [δp; δθ] = C·[F; M] for a world wrench applied at
  the tool node (m/N, m/(N·m) = rad/N, rad/(N·m)); symmetric positive semi-definite;
- :func:`tool_modes` — the mass-normalised mode shapes at the tool, (n_modes, 6)
  (m/√kg, rad/√kg);
- :func:`receptance` — H(f) (n_f, 6, 6) complex by modal superposition with a modal damping
  ratio ζ, H(ω) = Σ_r φ_r φ_rᵀ / (ω_r² − ω² + 2iζω_rω), plus (by default) the residual
  flexibility of the modes left out, C − Σ_r φ_r φ_rᵀ/ω_r², so that H(0) = C exactly.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import scipy.linalg as la
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from ..errors import ConfigError, ModelError
from ..schema import at_least, greater_than
from .assembly import FEMatrices
from .modal import DENSE_LIMIT


@dataclass(frozen=True)
class FRFOptions:
    """Receptance settings: frequency axis (Hz), modal damping ratio, residual flexibility.

    A schema dataclass (:func:`pipeline.schema.parse`): nest it as ``frf: FRFOptions | None``
    in the modal options to read ``modal.frf: {f_min, f_max, n_frequencies, damping_ratio,
    residual}``.

    Attributes:
        f_min, f_max: frequency range (Hz); ``f_max`` ``None`` = 1.5 × the highest computed
            natural frequency over the configurations.
        n_frequencies: points of the axis (linear spacing).
        damping_ratio: ζ of every mode (fraction of critical), 0 ≤ ζ < 1.
        residual: add the residual flexibility of the truncated modes (H(0) = C).
    """

    f_min: float = field(default=0.0, metadata=at_least(0.0))
    f_max: float | None = field(default=None, metadata=greater_than(0.0))
    n_frequencies: int = field(default=200, metadata=at_least(2))
    damping_ratio: float = field(default=0.02, metadata=at_least(0.0))
    residual: bool = True

    def __post_init__(self) -> None:
        if not 0.0 <= self.damping_ratio < 1.0:
            raise ConfigError(f"modal.frf.damping_ratio: must lie in [0, 1), got {self.damping_ratio}.")
        if self.f_min < 0 or (self.f_max is not None and self.f_max <= self.f_min):
            raise ConfigError(f"modal.frf: need 0 <= f_min < f_max, got f_min={self.f_min}, "
                              f"f_max={self.f_max}.")
        if not isinstance(self.n_frequencies, int) or self.n_frequencies < 2:
            raise ConfigError(f"modal.frf.n_frequencies: an integer >= 2, got {self.n_frequencies!r}.")

    def axis(self, highest_hz: float) -> np.ndarray:
        """The frequency axis (n_frequencies,) in Hz."""
        f_max = self.f_max if self.f_max is not None else 1.5 * highest_hz
        return np.linspace(self.f_min, max(f_max, self.f_min + 1e-9), self.n_frequencies)


def static_compliance(mats: FEMatrices, rows: np.ndarray) -> np.ndarray:
    """C = R K⁻¹ Rᵀ (6, 6) for the tool rows R (6, n) (see :meth:`FEMatrices.node_rows`).

    Raises:
        ModelError: K singular (a mechanism or an unsupported structure).
    """
    K = mats.K
    try:
        if K.shape[0] <= DENSE_LIMIT:
            X = la.cho_solve(la.cho_factor(K.toarray() if sp.issparse(K) else K), rows.T)
        else:
            X = spla.splu(sp.csc_matrix(K)).solve(rows.T.copy())
    except (la.LinAlgError, RuntimeError) as exc:
        raise ModelError(f"tool compliance: K is singular or indefinite ({exc}); the structure "
                         "is a mechanism or not supported.") from None
    C = rows @ X
    return 0.5 * (C + C.T)


def tool_modes(rows: np.ndarray, phi: np.ndarray) -> np.ndarray:
    """Mode shapes at the tool (n_modes, 6) from mass-normalised shapes φ (n, n_modes)."""
    return (rows @ phi).T


def receptance(freqs_hz: np.ndarray, shapes: np.ndarray, f_axis: np.ndarray, zeta: float,
               compliance: np.ndarray | None = None) -> np.ndarray:
    """H (n_f, 6, 6) complex, m/N … rad/(N·m), at the frequencies ``f_axis`` (Hz).

    Args:
        freqs_hz: (k,) natural frequencies; shapes: (k, 6) mass-normalised tool shapes.
        zeta: modal damping ratio; compliance: static C (6, 6) for the residual flexibility
            of the modes left out (``None``: pure modal superposition).
    Modes at 0 Hz (rigid-body) are skipped.
    """
    w_r = 2.0 * np.pi * np.asarray(freqs_hz, float)
    keep = w_r > 0
    w_r, phi = w_r[keep], np.asarray(shapes, float)[keep]
    w = 2.0 * np.pi * np.asarray(f_axis, float)
    outer = np.einsum("ri,rj->rij", phi, phi)
    den = w_r[None, :] ** 2 - w[:, None] ** 2 + 2j * zeta * w_r[None, :] * w[:, None]
    H = np.einsum("fr,rij->fij", 1.0 / den, outer)
    if compliance is not None:
        H = H + (compliance - np.einsum("r,rij->ij", 1.0 / w_r**2, outer))[None]
    return H

"""SO(3) helpers for the orientation residual (compiled, usable from Python and ``@njit`` code).

The orientation residual of a tool rotation R against a target R_t is φ = log(R·R_tᵀ) (a
rotation vector in world axes, |φ| = the angle between them). With Ṙ = [ω]× R one has
φ̇ = J_l⁻¹(φ)·ω, so the residual's Jacobian is J_l⁻¹(φ)·J_ω (J_ω the angular rows of the
geometric Jacobian); near the solution J_l⁻¹ → I.
"""

from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True)
def so3_log(R):
    """Rotation vector φ (3,) with exp([φ]×) = R for a rotation matrix R (3, 3); |φ| ≤ π."""
    tr = R[0, 0] + R[1, 1] + R[2, 2]
    c = min(1.0, max(-1.0, 0.5 * (tr - 1.0)))
    w = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    s = 0.5 * np.sqrt(w[0] ** 2 + w[1] ** 2 + w[2] ** 2)  # sin θ
    theta = np.arctan2(s, c)
    if theta < 1e-6:
        return 0.5 * (1.0 + theta * theta / 6.0) * w
    if theta < np.pi - 1e-4:
        return (theta / (2.0 * s)) * w
    # near π: axis from the symmetric part, sign from the skew part
    k = 0
    if R[1, 1] > R[k, k]:
        k = 1
    if R[2, 2] > R[k, k]:
        k = 2
    axis = np.empty(3)
    for i in range(3):
        axis[i] = 0.5 * (R[i, k] + R[k, i]) - (c if i == k else 0.0)
    axis /= np.sqrt(axis[0] ** 2 + axis[1] ** 2 + axis[2] ** 2)
    if axis[0] * w[0] + axis[1] * w[1] + axis[2] * w[2] < 0.0:
        axis = -axis
    return theta * axis


@njit(cache=True)
def so3_left_jacobian_inv(phi):
    """J_l⁻¹(φ) (3, 3): maps angular velocity to the rate of the rotation vector φ (3,)."""
    theta = np.sqrt(phi[0] ** 2 + phi[1] ** 2 + phi[2] ** 2)
    if theta < 1e-5:
        coef = 1.0 / 12.0 + theta * theta / 720.0
    else:
        coef = 1.0 / (theta * theta) - (1.0 + np.cos(theta)) / (2.0 * theta * np.sin(theta))
    # I − ½[φ]× + coef·[φ]×², with [φ]×² = φφᵀ − θ²I (no small-matrix BLAS calls)
    out = np.empty((3, 3))
    for i in range(3):
        for j in range(3):
            out[i, j] = coef * phi[i] * phi[j]
        out[i, i] += 1.0 - coef * theta * theta
    out[0, 1] += 0.5 * phi[2]
    out[0, 2] -= 0.5 * phi[1]
    out[1, 0] -= 0.5 * phi[2]
    out[1, 2] += 0.5 * phi[0]
    out[2, 0] += 0.5 * phi[1]
    out[2, 1] -= 0.5 * phi[0]
    return out


@njit(cache=True)
def task_residual(T, jac, p_target, R_target, rows):
    """Task residual F and its Jacobian for the tool pose T (4, 4) with geometric Jacobian jac (6, n).

    Args:
        rows: 1 position only (F = p − p_t, 3 rows), 2 orientation only (F = log(R R_tᵀ)),
            3 both (6 rows: position then orientation).

    Returns:
        (F (m,), JF (m, n)).
    """
    n = jac.shape[1]
    m = 6 if rows == 3 else 3
    F = np.empty(m)
    JF = np.empty((m, n))
    k = 0
    if rows & 1:
        for i in range(3):
            F[i] = T[i, 3] - p_target[i]
            JF[i] = jac[i]
        k = 3
    if rows & 2:
        R = np.empty((3, 3))  # R·R_tᵀ
        for i in range(3):
            for j in range(3):
                R[i, j] = T[i, 0] * R_target[j, 0] + T[i, 1] * R_target[j, 1] + \
                    T[i, 2] * R_target[j, 2]
        phi = so3_log(R)
        Jinv = so3_left_jacobian_inv(phi)
        for i in range(3):
            F[k + i] = phi[i]
            for j in range(n):
                JF[k + i, j] = Jinv[i, 0] * jac[3, j] + Jinv[i, 1] * jac[4, j] + \
                    Jinv[i, 2] * jac[5, j]
    return F, JF

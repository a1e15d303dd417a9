"""Direction cosines of beam elements and the local → global rotation (docs/method.md §6.2).

Local x runs from node 1 to node 2; local z = normalised x × (P − node 1) for a reference point
P off the beam axis; local y = z × x (so P lies in the local x–y plane, on the +y side). When P is
(nearly) on the beam axis another P is chosen: node 1 plus the global axis least aligned with the
beam, so the result is always defined.
"""

from __future__ import annotations

import numpy as np

from ..errors import ModelError

DEFAULT_REFERENCE_POINT = np.array([0.0, 0.0, 10.0])   # the study's P
_COLLINEAR_TOL = 1e-8


def direction_cosines(p1: np.ndarray, p2: np.ndarray, ref: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Rotation matrices R (n, 3, 3), rows = local x, y, z in global axes, and lengths (n,).

    Args:
        p1, p2: (n, 3) node positions (m); ref: (n, 3) or (3,) reference points P (m).
    Raises:
        ModelError: an element of zero length.
    """
    d = np.asarray(p2, float) - np.asarray(p1, float)
    length = np.linalg.norm(d, axis=1)
    if np.any(length <= 0.0):
        k = int(np.argmin(length))
        raise ModelError(f"element {k} has zero length (both nodes at {p1[k].tolist()}); two "
                         "distinct nodes of a member coincide. Move one node or remove the member.")
    x = d / length[:, None]
    r = np.broadcast_to(np.asarray(ref, float), d.shape) - p1
    z = np.cross(x, r)
    zn = np.linalg.norm(z, axis=1)
    bad = zn <= _COLLINEAR_TOL * np.maximum(np.linalg.norm(r, axis=1), length)
    if np.any(bad):
        axis = np.argmin(np.abs(x[bad]), axis=1)
        z[bad] = np.cross(x[bad], np.eye(3)[axis])
        zn[bad] = np.linalg.norm(z[bad], axis=1)
    z /= zn[:, None]
    # re-orthogonalise: for P close to the axis, x × r loses digits (x·z ≈ eps·|r|/|z|)
    z -= np.einsum("ij,ij->i", z, x)[:, None] * x
    z /= np.linalg.norm(z, axis=1)[:, None]
    y = np.cross(z, x)
    return np.stack([x, y, z], axis=1), length


def rotation_12(R: np.ndarray) -> np.ndarray:
    """The (n, 12, 12) transformation holding R (n, 3, 3) four times on the diagonal."""
    T = np.zeros((R.shape[0], 12, 12))
    for k in range(4):
        T[:, 3 * k:3 * k + 3, 3 * k:3 * k + 3] = R
    return T


def to_global(local: np.ndarray, R: np.ndarray) -> np.ndarray:
    """Element matrices in global axes, Tᵀ · local · T, shapes (n, 12, 12)."""
    T = rotation_12(R)
    return np.transpose(T, (0, 2, 1)) @ local @ T

"""Structure checks before any stage runs: supported, connected, no stray coincident nodes,
no mechanism.

:func:`check_structure` places the structure at one configuration and raises
:class:`~pipeline.errors.ConfigError` (a user's model error, exit 2) with the reason and the fix:

- **coincident nodes**: two nodes at the same point that neither share an element nor a
  chain of couplings (an unmerged joint: give them one name);
- **connected**: the graph of elements and couplings has one component (a disconnected part
  would float);
- **rigid-body modes**: counted exactly from geometry — every connected beam assembly with
  positive section properties has exactly the 6 rigid-body motions [t + ω × x; ω], and the
  supports remove rank(B) of them, B being those motions at the fixed DOF (6·n_fixed × 6). More
  than 0 left is a mechanism (or an unsupported structure) and is refused unless
  ``free=True`` (free vibration asked for explicitly), which accepts exactly 6.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree

from ..errors import ConfigError
from .robot_structure import place
from .structure import DOF_NAMES, Structure

_COINCIDENT_TOL = 1e-9


def _graph(s: Structure) -> sp.csr_matrix:
    pairs = [tuple(e) for e in s.elements] + [(c.slave, c.master) for c in s.couplings]
    p = np.array(pairs, dtype=int).reshape(-1, 2)
    return sp.csr_matrix((np.ones(len(p)), (p[:, 0], p[:, 1])), shape=(s.n_nodes, s.n_nodes))


def rigid_body_modes(s: Structure, nodes: np.ndarray) -> int:
    """Number of rigid-body motions the supports leave (per connected part, summed)."""
    n_parts, label = connected_components(_graph(s), directed=False)
    total = 0
    scale = max(1.0, float(np.abs(nodes).max()))
    for part in range(n_parts):
        members = np.nonzero(label == part)[0]
        rows = []
        for node in members:
            x = (nodes[node] - nodes[members[0]]) / scale
            basis = np.zeros((6, 6))                 # columns: tx, ty, tz, ωx, ωy, ωz
            basis[:3, :3] = np.eye(3)
            basis[:3, 3:] = -np.array([[0, -x[2], x[1]], [x[2], 0, -x[0]], [-x[1], x[0], 0]])
            basis[3:, 3:] = np.eye(3)
            rows.append(basis[s.fixed[node]])
        B = np.vstack(rows) if rows else np.zeros((0, 6))
        rank = int(np.linalg.matrix_rank(B, tol=1e-9)) if B.size else 0
        total += 6 - rank
    return total


def check_structure(structure: Structure, q: np.ndarray | None = None, free: bool = False) -> int:
    """Refuse a structure that cannot give a meaningful static or modal result.

    Args:
        structure: the built structure; q: a configuration (n_joints,) for robot structures
            (e.g. the first task sample or the reference pose), ignored for frames.
        free: free vibration asked for explicitly (then exactly 6 rigid-body modes are fine).
    Returns:
        the number of rigid-body modes left by the supports (0, or 6 with ``free``).
    Raises:
        ConfigError: disconnected parts, unmerged coincident nodes, no supports or a mechanism.
    """
    s = structure
    if s.robot is not None and q is None:
        lo = np.where(np.isfinite(s.robot.lower), s.robot.lower, -np.pi)
        hi = np.where(np.isfinite(s.robot.upper), s.robot.upper, np.pi)
        q = np.clip(np.zeros(s.robot.n), lo, hi)
    nodes = place(s, q).nodes
    scale = max(1.0, float(np.abs(nodes).max()))
    linked = {tuple(sorted(map(int, e))) for e in s.elements}
    pairs = np.array([(c.slave, c.master) for c in s.couplings], dtype=int).reshape(-1, 2)
    _, chain = connected_components(sp.csr_matrix(
        (np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(s.n_nodes, s.n_nodes)),
        directed=False)                   # nodes joined by couplings (joints, rigid links)
    for a, b in sorted(cKDTree(nodes).query_pairs(_COINCIDENT_TOL * scale)):
        if (a, b) not in linked and chain[a] != chain[b]:
            raise ConfigError(f"structure {s.name!r}: nodes {s.node_names[a]!r} and "
                              f"{s.node_names[b]!r} coincide at {nodes[a].round(9).tolist()} but "
                              "are not joined; merge them (use one node name for both members) "
                              "or move one.")
    n_parts, label = connected_components(_graph(s), directed=False)
    if n_parts > 1:
        sizes = np.bincount(label)
        stray = [s.node_names[i] for i in np.nonzero(label != np.argmax(sizes))[0]][:8]
        raise ConfigError(f"structure {s.name!r} falls apart into {n_parts} disconnected parts; "
                          f"nodes {stray} are not connected to the rest. Connect them with a member "
                          "(or give a shared node one name).")
    modes = rigid_body_modes(s, nodes)
    if free:
        if modes != 6:
            raise ConfigError(f"structure {s.name!r}: free vibration needs a structure without "
                              f"supports ({modes} rigid-body modes instead of 6); remove "
                              "structure.supports.")
        return modes
    if not s.fixed.any():
        raise ConfigError(f"structure {s.name!r} has no supports: it would float (6 rigid-body "
                          "modes at 0 Hz). Add structure.supports (e.g. {<base node>: all}); "
                          f"accepted DOF names {list(DOF_NAMES)}, or ask for free vibration "
                          "explicitly.")
    if modes:
        raise ConfigError(f"structure {s.name!r}: the supports leave {modes} rigid-body mode(s) "
                          "(a mechanism); fix more DOF (e.g. supports: {<node>: all}) or add "
                          "members.")
    return modes

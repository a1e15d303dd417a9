"""A small reader of free-format MPS files (the NETLIB LP test set) into dense arrays.

Supports the sections NAME, ROWS, COLUMNS (integer MARKER lines are ignored), RHS, RANGES,
BOUNDS (UP, LO, FX, FR, MI, PL, BV) and ENDATA. The result is in the form :func:`linprog`
takes: min cᵀx + offset s.t. A_ub x ≤ b_ub, A_eq x = b_eq, lb ≤ x ≤ ub.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import ConfigError


@dataclass
class MPSProblem:
    """A dense LP read from MPS: min cᵀx + offset s.t. A_ub x ≤ b_ub, A_eq x = b_eq, bounds."""

    name: str
    c: np.ndarray
    A_ub: np.ndarray
    b_ub: np.ndarray
    A_eq: np.ndarray
    b_eq: np.ndarray
    lb: np.ndarray
    ub: np.ndarray
    offset: float
    columns: list[str]


def read_mps(path: str | Path) -> MPSProblem:
    """Read a free-format MPS file (first N row is the objective)."""
    path = Path(path)
    name = path.stem
    row_type: dict[str, str] = {}
    row_order: list[str] = []
    obj = None
    cols: dict[str, int] = {}
    entries: list[tuple[str, int, float]] = []
    rhs: dict[str, float] = {}
    ranges: dict[str, float] = {}
    bounds: list[tuple[str, str, float]] = []
    section = None
    for raw in path.read_text().splitlines():
        if not raw.strip() or raw.startswith("*"):
            continue
        if not raw[0].isspace():
            words = raw.split()
            section = words[0].upper()
            if section == "NAME" and len(words) > 1:
                name = words[1]
            if section == "ENDATA":
                break
            continue
        w = raw.split()
        if section == "ROWS":
            kind, r = w[0].upper(), w[1]
            if kind == "N":
                if obj is None:
                    obj = r
                row_type[r] = "N"
                continue
            row_type[r] = kind
            row_order.append(r)
        elif section == "COLUMNS":
            if len(w) >= 3 and w[1].strip("'").upper() == "MARKER":
                continue
            col = w[0]
            j = cols.setdefault(col, len(cols))
            for k in range(1, len(w) - 1, 2):
                entries.append((w[k], j, float(w[k + 1])))
        elif section in ("RHS", "RANGES"):
            pairs = w[1:] if len(w) % 2 == 1 else w
            target = rhs if section == "RHS" else ranges
            for k in range(0, len(pairs) - 1, 2):
                target[pairs[k]] = float(pairs[k + 1])
        elif section == "BOUNDS":
            kind = w[0].upper()
            if kind in ("FR", "MI", "PL", "BV"):
                bounds.append((kind, w[2] if len(w) >= 3 else w[-1], 0.0))
            else:
                bounds.append((kind, w[2], float(w[3])))
        else:
            raise ConfigError(f"{path}: unsupported MPS section {section!r}; only free-format "
                              "NAME/ROWS/COLUMNS/RHS/RANGES/BOUNDS/ENDATA files are read.")
    n = len(cols)
    index = {r: i for i, r in enumerate(row_order)}
    A = np.zeros((len(row_order), n))
    c = np.zeros(n)
    for r, j, v in entries:
        if r == obj:
            c[j] += v
        elif r in index:
            A[index[r], j] += v
    b = np.array([rhs.get(r, 0.0) for r in row_order])
    offset = -rhs.get(obj, 0.0) if obj is not None else 0.0
    ub_rows, ub_rhs, eq_rows, eq_rhs = [], [], [], []
    for i, r in enumerate(row_order):
        kind, rng = row_type[r], ranges.get(r)
        lo_r, hi_r = {"L": (-np.inf, b[i]), "G": (b[i], np.inf), "E": (b[i], b[i])}[kind]
        if rng is not None:
            if kind == "L":
                lo_r = b[i] - abs(rng)
            elif kind == "G":
                hi_r = b[i] + abs(rng)
            elif rng > 0:
                hi_r = b[i] + rng
            else:
                lo_r = b[i] + rng
        if lo_r == hi_r:
            eq_rows.append(A[i])
            eq_rhs.append(lo_r)
            continue
        if hi_r < np.inf:
            ub_rows.append(A[i])
            ub_rhs.append(hi_r)
        if lo_r > -np.inf:
            ub_rows.append(-A[i])
            ub_rhs.append(-lo_r)
    lb, ub = np.zeros(n), np.full(n, np.inf)
    for kind, col, v in bounds:
        j = cols[col]
        if kind == "UP":
            ub[j] = v
            if v < 0 and lb[j] == 0:
                lb[j] = -np.inf
        elif kind == "LO":
            lb[j] = v
        elif kind == "FX":
            lb[j] = ub[j] = v
        elif kind == "FR":
            lb[j], ub[j] = -np.inf, np.inf
        elif kind == "MI":
            lb[j] = -np.inf
        elif kind == "PL":
            ub[j] = np.inf
        elif kind == "BV":
            lb[j], ub[j] = 0.0, 1.0
    shape = (0, n)
    return MPSProblem(name=name, c=c,
                      A_ub=np.array(ub_rows).reshape(-1, n) if ub_rows else np.zeros(shape),
                      b_ub=np.array(ub_rhs), A_eq=np.array(eq_rows).reshape(-1, n)
                      if eq_rows else np.zeros(shape), b_eq=np.array(eq_rhs), lb=lb, ub=ub,
                      offset=offset, columns=list(cols))

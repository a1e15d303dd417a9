"""CSV files of the report: one column per curve (or table column), the unit in each header."""

from __future__ import annotations

import csv
from collections.abc import Sequence
from pathlib import Path

import numpy as np


def write_columns(path: Path, columns: Sequence[tuple[str, Sequence]]) -> Path:
    """Write ``columns`` ((header, values), …) side by side; shorter columns end in blanks.

    Headers carry their unit as ``"name (unit)"``; numbers are written with full precision
    (``repr``), so pandas reads back the plotted values exactly.
    """
    n = max((len(v) for _, v in columns), default=0)
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow([h for h, _ in columns])
        for i in range(n):
            w.writerow([_cell(v[i]) if i < len(v) else "" for _, v in columns])
    return path


def _cell(v) -> str:
    if isinstance(v, (float, np.floating)):
        return "" if not np.isfinite(v) else repr(float(v))
    if isinstance(v, (np.integer,)):
        return str(int(v))
    return str(v)

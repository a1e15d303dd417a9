"""The HDF5 result file (``result.h5``) of one run.

Layout and attribute names are a contract (ARCHITECTURE.md, "Result store"). Values are SI; every
dataset carries a ``units`` attribute. The file is written to a temporary name in the run
directory and renamed when complete, so a file named ``result.h5`` is never half-written.
"""

from __future__ import annotations

import json
import os
from collections.abc import Mapping
from dataclasses import dataclass, field
from datetime import datetime, timezone
from pathlib import Path
from typing import Any

import h5py
import numpy as np
import scipy.sparse as sp

RESULT_NAME = "result.h5"


@dataclass
class ResultData:
    """Everything a run stores, collected in memory by the runner (plain data).

    Attributes:
        datasets: HDF5 path → (array, units).
        sparse: HDF5 group path → (CSR matrix, units); stored as data/indices/indptr + shape.
        attrs: HDF5 path (``/`` = root) → {attribute: value}.
    """

    datasets: dict[str, tuple[np.ndarray, str]] = field(default_factory=dict)
    sparse: dict[str, tuple[sp.csr_matrix, str]] = field(default_factory=dict)
    attrs: dict[str, dict[str, Any]] = field(default_factory=dict)

    def add(self, path: str, value: Any, units: str) -> None:
        """Add a dataset at ``path`` with its ``units`` ("1" for dimensionless, "" for none)."""
        self.datasets[path] = (np.asarray(value), units)

    def add_sparse(self, path: str, matrix: Any, units: str) -> None:
        """Add a sparse matrix as a CSR group at ``path``."""
        self.sparse[path] = (sp.csr_matrix(matrix), units)

    def set_attrs(self, path: str, **values: Any) -> None:
        """Set attributes of the group/dataset at ``path`` (created if needed)."""
        self.attrs.setdefault(path, {}).update(values)


def _attr_value(value: Any) -> Any:
    if isinstance(value, (dict, list, tuple)) and not (
            isinstance(value, (list, tuple)) and all(isinstance(v, (int, float)) for v in value)):
        return json.dumps(value, default=str)
    if value is None:
        return "null"
    return value


def write_result(run_dir: Path, data: ResultData, status: str, error: str = "",
                 root_attrs: Mapping[str, Any] | None = None) -> Path:
    """Write ``run_dir/result.h5`` atomically (temporary file, then rename); returns its path."""
    run_dir = Path(run_dir)
    final = run_dir / RESULT_NAME
    tmp = run_dir / f".{RESULT_NAME}.{os.getpid()}.tmp"
    try:
        with h5py.File(tmp, "w") as f:
            for path, (arr, units) in data.datasets.items():
                if arr.dtype.kind in "UO":
                    arr = arr.astype(h5py.string_dtype())
                ds = f.create_dataset(path, data=arr)
                ds.attrs["units"] = units
            for path, (mat, units) in data.sparse.items():
                g = f.require_group(path)
                g.create_dataset("data", data=mat.data).attrs["units"] = units
                g.create_dataset("indices", data=mat.indices).attrs["units"] = "1"
                g.create_dataset("indptr", data=mat.indptr).attrs["units"] = "1"
                g.attrs["shape"] = mat.shape
                g.attrs["format"] = "csr"
                g.attrs["units"] = units
            for path, values in data.attrs.items():
                node = f if path == "/" else f.require_group(path) if path not in f else f[path]
                for k, v in values.items():
                    node.attrs[k] = _attr_value(v)
            for k, v in (root_attrs or {}).items():
                f.attrs[k] = _attr_value(v)
            f.attrs["status"] = status
            f.attrs["error"] = error
            f.attrs["created_utc"] = datetime.now(timezone.utc).isoformat(timespec="seconds")
        os.replace(tmp, final)
    finally:
        if tmp.exists():
            tmp.unlink()
    return final


def read_csr(group: h5py.Group) -> sp.csr_matrix:
    """Read a CSR group written by :func:`write_result`."""
    shape = tuple(int(s) for s in group.attrs["shape"])
    return sp.csr_matrix((group["data"][()], group["indices"][()], group["indptr"][()]), shape=shape)

"""The HDF5 result file (``result.h5``) of one run.

Layout and attribute names are a contract (docs/results.md): every dataset is declared in
:mod:`.result_schema`, and only declared datasets are written. Values are SI; every
dataset carries a ``units`` attribute that pint and UDUNITS parse (:mod:`.units`, from its
declaration), and named dimensions with coordinates (:mod:`.dims`), so ``xarray.open_dataset(path, group=…,
engine="h5netcdf")`` and pandas read it directly. Root attributes add the provenance
(:mod:`.provenance`): ``git_dirty``, ``overrides``, ``fingerprint``, and ``machine`` (also on
``/timing``, beside the seconds). The file is written to a temporary name in the run directory and
renamed when complete, so a file named ``result.h5`` is never half-written.
"""

from __future__ import annotations

import errno
import io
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

from ..machine import machine
from .dims import attach_dimensions
from .provenance import fingerprint, source_state
from .result_schema import DTYPE_KINDS, ROBOT_JOINT_TYPES, ROOT, TIMING, Dataset, lookup
from .space import check_free_space
from .units import unit_attrs

RESULT_NAME = "result.h5"


@dataclass
class ResultData:
    """Everything a run stores, collected in memory by the runner (plain data).

    Attributes:
        datasets: HDF5 path → (array, declaration).
        sparse: HDF5 group path → (CSR matrix, declaration); stored as data/indices/indptr + shape.
        attrs: HDF5 path (``/`` = root) → {attribute: value}.
    """

    datasets: dict[str, tuple[np.ndarray, Dataset]] = field(default_factory=dict)
    sparse: dict[str, tuple[sp.csr_matrix, Dataset]] = field(default_factory=dict)
    attrs: dict[str, dict[str, Any]] = field(default_factory=dict)

    def add(self, dataset: Dataset | str, value: Any) -> None:
        """Add ``value`` as the declared ``dataset`` (a declaration or its path; a list of
        strings for a ``str`` one, a sparse matrix for a ``csr`` one).

        Raises:
            KeyError: an undeclared path. ValueError: a ``{method}`` left unfilled, or a value
                whose number of axes or dtype kind differs from the declaration (a bug).
        """
        ds = dataset if isinstance(dataset, Dataset) else lookup(dataset)
        if "{" in ds.path:
            raise ValueError(f"{ds.path}: fill the path first (Dataset.at)")
        if ds.dtype == "csr":
            self.sparse[ds.path] = (sp.csr_matrix(value), ds)
            return
        arr = np.array(value, dtype=object) if isinstance(value, list) else np.asarray(value)
        if arr.ndim != len(ds.dims) or arr.dtype.kind not in DTYPE_KINDS[ds.dtype]:
            raise ValueError(f"{ds.path}: declared {ds.dtype} with dims {ds.dims}, got "
                             f"{arr.dtype} of shape {arr.shape} (pipeline/store/result_schema.py)")
        self.datasets[ds.path] = (arr, ds)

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


def _set_units(node: h5py.HLObject, ds: Dataset, joint_types: list[str] | None) -> None:
    """The ``units`` (``units_axis``) attributes of ``ds``'s declaration, and its note."""
    shape = node.shape if isinstance(node, h5py.Dataset) else ()
    attrs = unit_attrs(ds.units, shape, joint_types, ds.units_axis)
    if ds.note:
        attrs["description"] = ds.note
    for k, v in attrs.items():
        node.attrs[k] = np.array(v, dtype=h5py.string_dtype()) if isinstance(v, list) else v


def _joint_types(data: ResultData) -> list[str] | None:
    entry = data.datasets.get(ROBOT_JOINT_TYPES.path)
    return None if entry is None else [str(t) for t in entry[0].tolist()]


def provenance_attrs(run_dir: Path, root: Mapping[str, Any]) -> dict[str, Any]:
    """Root attributes that say where a result came from (see :mod:`.provenance`)."""
    state = source_state()
    out: dict[str, Any] = {"git_dirty": state["git_dirty"], "machine": machine(),
                           "overrides": list(root.get("overrides", []))}
    if not root.get("git_commit"):
        out["git_commit"] = state["git_commit"]
    if "config_yaml" in root:
        out["fingerprint"] = fingerprint(str(root["config_yaml"]), str(root.get("flexarm_version", "")))
    return out


#: bytes a result file needs beyond its arrays (HDF5 metadata, attributes, chunk indices)
_OVERHEAD = 256 * 1024


def result_size(data: ResultData, attrs: Mapping[str, Any]) -> int:
    """Estimated size of the result file of ``data`` (bytes; arrays plus attributes plus
    :data:`_OVERHEAD`)."""
    arrays = sum(a.nbytes for a, _ in data.datasets.values())
    arrays += sum(m.data.nbytes + m.indices.nbytes + m.indptr.nbytes
                  for m, _ in data.sparse.values())
    text = sum(len(str(v)) for v in attrs.values())
    text += sum(len(str(v)) for values in data.attrs.values() for v in values.values())
    return int(1.1 * (arrays + text)) + _OVERHEAD


def _fill(f: h5py.File, data: ResultData, root: Mapping[str, Any], status: str,
          error: str) -> None:
    types = _joint_types(data)
    for path, (arr, ds) in data.datasets.items():
        if arr.dtype.kind in "UO":
            arr = arr.astype(h5py.string_dtype())
        _set_units(f.create_dataset(path, data=arr), ds, types)
    for path, (mat, ds) in data.sparse.items():
        g = f.require_group(path)
        _set_units(g.create_dataset("data", data=mat.data), ds, types)
        g.create_dataset("indices", data=mat.indices).attrs["units"] = "1"
        g.create_dataset("indptr", data=mat.indptr).attrs["units"] = "1"
        g.attrs["shape"] = mat.shape
        g.attrs["format"] = "csr"
        _set_units(g, ds, types)
    for path, values in data.attrs.items():
        node = f if path == ROOT else f.require_group(path) if path not in f else f[path]
        for k, v in values.items():
            node.attrs[k] = _attr_value(v)
    for k, v in root.items():
        f.attrs[k] = _attr_value(v)
    attach_dimensions(f)
    f.attrs["status"] = status
    f.attrs["error"] = error
    f.attrs["created_utc"] = datetime.now(timezone.utc).isoformat(timespec="seconds")


def _save(final: Path, image: bytes) -> None:
    """Write ``image`` to a temporary name beside ``final``, then rename it into place."""
    tmp = final.with_name(f".{final.name}.{os.getpid()}.tmp")
    check_free_space(final.parent, len(image) + _OVERHEAD, final.name)
    try:
        with open(tmp, "wb") as out:
            out.write(image)
        os.replace(tmp, final)
    finally:
        tmp.unlink(missing_ok=True)


def mark_status(run_dir: Path, status: str, error: str) -> bool:
    """Set ``status`` and ``error`` of an existing ``run_dir/result.h5`` (the last checkpoint,
    when the final file could not be written), rewritten whole; False when that fails too."""
    final = Path(run_dir) / RESULT_NAME
    try:
        buffer = io.BytesIO(final.read_bytes())
        with h5py.File(buffer, "r+") as f:
            f.attrs["status"] = status
            f.attrs["error"] = error
        _save(final, buffer.getvalue())
        return True
    except (OSError, RuntimeError):
        return False


def write_result(run_dir: Path, data: ResultData, status: str, error: str = "",
                 root_attrs: Mapping[str, Any] | None = None) -> Path:
    """Write ``run_dir/result.h5`` atomically; returns its path.

    The file is built in memory (libhdf5 never writes to the disk: a full disk or a file-size
    limit cannot leave it crashing in a half-written file), then written under a temporary name
    and renamed.

    Raises:
        OSError: the folder has less free space than the file needs (checked against an
            estimate before anything is built, then against the exact size), or the write
            failed; no temporary file is left.
    """
    run_dir = Path(run_dir)
    final = run_dir / RESULT_NAME
    root = {**provenance_attrs(run_dir, root_attrs or {}), **(root_attrs or {})}
    timing = data.attrs.get(TIMING)
    if timing is not None:
        m = root["machine"]
        timing.update({"machine_cpu": m["cpu"], "machine_cores": m["cores"]})
    check_free_space(run_dir, result_size(data, root), RESULT_NAME)
    buffer = io.BytesIO()
    try:
        with h5py.File(buffer, "w") as f:
            _fill(f, data, root, status, error)
    except RuntimeError as exc:  # h5py's form of some HDF5 failures
        raise OSError(errno.EIO, f"HDF5 error building {final.name}: {exc}") from None
    _save(final, buffer.getvalue())
    return final


def read_csr(group: h5py.Group) -> sp.csr_matrix:
    """Read a CSR group written by :func:`write_result`."""
    shape = tuple(int(s) for s in group.attrs["shape"])
    return sp.csr_matrix((group["data"][()], group["indices"][()], group["indptr"][()]), shape=shape)

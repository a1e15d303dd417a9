"""Named dimensions of ``result.h5`` (HDF5 dimension scales), so xarray opens each group with
named dims and coordinates::

    xarray.open_dataset("result.h5", group="kinematics", engine="h5netcdf")

Each dataset's dims are those of its declaration (:mod:`.result_schema`); each group gets its
own coordinate datasets (HDF5 dimension scales) named by :data:`~.result_schema.DIMS`. A
dimension whose size differs from the group's existing coordinate of that name, or a dataset
not declared, gets generic ``<name>_dim<i>`` dims.
"""

from __future__ import annotations

from collections.abc import Callable

import h5py
import numpy as np

from .result_schema import (CON_T, CON_TIME, DIMS, KIN_TIME, KINEMATICS, ROBOT_JOINT_NAMES, TASK,
                            TASK_T, TRANSIENT_T, TRANSIENT_TIME, lookup)

_STR = h5py.string_dtype()
#: step times copied to a ``time`` coordinate of their group
_TIMED = ((TRANSIENT_T, TRANSIENT_TIME), (CON_T, CON_TIME))
#: group → the dataset named in the ``coordinates`` attribute of its other datasets
_COORDINATES = {TASK: TASK_T.name, KINEMATICS: KIN_TIME.name}


def _dims_of(path: str, shape: tuple[int, ...], f: h5py.File) -> tuple[str, ...]:
    parent, name = path.rsplit("/", 1)
    if parent in f and f[parent].attrs.get("format") == "csr":       # CSR members
        return (f"{parent.rsplit('/', 1)[1]}_{'ptr' if name == 'indptr' else 'nnz'}",)
    try:
        declared = lookup(path).dims
    except KeyError:
        declared = ()
    dims = tuple(("twist" if size == 6 else "axis") if d == "axis|twist" else d
                 for d, size in zip(declared, shape))
    return dims + tuple(f"{name}_dim{i}" for i in range(len(dims), len(shape)))


def _coordinate(dim: str, size: int, f: h5py.File) -> np.ndarray:
    names = ROBOT_JOINT_NAMES.path
    if dim == "joint" and names in f and len(f[names]) == size:
        return np.array(f[names][()], dtype=_STR)
    if dim == "axis" and size == 3:
        return np.array(["x", "y", "z"], dtype=_STR)
    if dim == "twist" and size == 6:
        return np.array(["vx", "vy", "vz", "wx", "wy", "wz"], dtype=_STR)
    if dim in ("response", "load", "component") and size == 6:
        return np.array(["x", "y", "z", "rx", "ry", "rz"], dtype=_STR)
    if dim == "dh_param" and size == 4:
        return np.array(["alpha", "a", "d", "theta"], dtype=_STR)
    if dim == "mode":
        return np.arange(1, size + 1)
    return np.arange(size)


def _scale(group: h5py.Group, dim: str, size: int, values: Callable[[], np.ndarray]) -> h5py.Dataset | None:
    if dim in group:
        ds = group[dim]
        if ds.shape != (size,):
            return None  # an inconsistent size: leave this axis unnamed rather than mislabel it
        if not ds.is_scale:
            ds.make_scale(dim)
        return ds
    ds = group.create_dataset(dim, data=values())
    ds.attrs["units"] = "s" if dim == "time" else ("" if ds.dtype.kind in "OSU" else "1")
    ds.make_scale(dim)
    return ds


def attach_dimensions(f: h5py.File) -> None:
    """Give every dataset of ``f`` named dimensions (creating the coordinate datasets)."""
    datasets: list[h5py.Dataset] = []
    f.visititems(lambda _, o: datasets.append(o) if isinstance(o, h5py.Dataset) else None)
    for t, time in _TIMED:
        if t.path in f and time.name not in f[time.group]:
            f[time.group].create_dataset(time.name, data=f[t.path][()]).attrs["units"] = time.units
    for ds in datasets:
        if ds.is_scale or ds.shape in ((), None):
            continue
        name = ds.name.rsplit("/", 1)[-1]
        if name in DIMS and ds.ndim == 1:
            continue
        dims = _dims_of(ds.name, ds.shape, f)
        for axis, (dim, size) in enumerate(zip(dims, ds.shape)):
            scale = _scale(ds.parent, dim, size, lambda d=dim, s=size: _coordinate(d, s, f))
            if scale is None:
                scale = _scale(ds.parent, f"{name}_dim{axis}", size, lambda s=size: np.arange(s))
            ds.dims[axis].attach_scale(scale)
    sample = f"{KINEMATICS}/sample"
    if sample in f and TASK_T.path in f and KIN_TIME.name not in f[KINEMATICS] \
            and f[TASK_T.path].shape == f[sample].shape:
        t = f[KINEMATICS].create_dataset(KIN_TIME.name, data=f[TASK_T.path][()])
        t.attrs["units"] = KIN_TIME.units
        t.dims[0].attach_scale(f[sample])
    for group, coord in _COORDINATES.items():
        if f"{group}/sample" in f:
            for ds in f[group].values():
                if isinstance(ds, h5py.Dataset) and not ds.is_scale and ds.ndim >= 1 \
                        and ds.name.rsplit("/", 1)[-1] != coord and coord in f[group]:
                    ds.attrs["coordinates"] = coord

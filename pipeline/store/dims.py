"""Named dimensions of ``result.h5`` (HDF5 dimension scales), so xarray opens each group with
named dims and coordinates::

    xarray.open_dataset("result.h5", group="kinematics", engine="h5netcdf")

Each group gets its own coordinate datasets (HDF5 dimension scales): ``sample`` (task sample
index), ``time`` (transient step times, s), ``joint`` (joint names), ``axis`` (x, y, z), ``twist``
(vx … wz), ``mode`` (1 …), ``config`` (modal configuration index), ``dof`` (free DOF index),
``node``, ``element``, ``row``/``col`` (4×4 or 3×3 matrices), ``dh_param``, ``constraint``;
``n_retained`` is its own coordinate. A dataset the rules below do not know gets generic ``<name>_dim<i>`` dims.
"""

from __future__ import annotations

from collections.abc import Callable

import h5py
import numpy as np

_STR = h5py.string_dtype()

# (group, dataset) → dims of each axis; "*" matches any dataset of the group
_RULES: dict[tuple[str, str], tuple[str, ...]] = {
    ("robot", "dh"): ("joint", "dh_param"),
    ("robot", "*"): ("joint",),
    ("task", "rotation"): ("sample", "row", "col"),
    ("task", "*"): ("sample", "axis"),
    ("kinematics", "tool_pose"): ("sample", "row", "col"),
    ("kinematics", "*"): ("sample", "joint"),
    ("modal", "frequencies_hz"): ("config", "mode"),
    ("modal", "tip"): ("config", "axis"),
    ("modal", "q"): ("config", "joint"),
    ("modal", "compliance"): ("config", "response", "load"),
    ("modal", "modes"): ("config", "mode", "component"),
    ("modal", "node_modes"): ("config", "mode", "node", "component"),
    ("modal", "frf"): ("config", "frf_hz", "response", "load"),
    ("transient", "t"): ("time",),
    ("transient", "tip_displacement"): ("time", "axis"),
    ("transient", "q"): ("time", "joint"),
    ("constrained", "t"): ("time",),
    ("constrained", "active"): ("time", "constraint"),
    ("constrained", "*"): ("time", "axis"),
    ("fe", "nodes"): ("node", "axis"),
    ("fe", "elements"): ("element", "end"),
    ("fe", "free_dofs"): ("dof",),
    ("reduction", "frequencies_hz"): ("n_retained", "mode"),
}
_SCALES = {"sample", "time", "joint", "axis", "twist", "mode", "config", "dof", "node", "element",
           "end", "row", "col", "dh_param", "n_retained", "constraint", "frf_hz", "response", "load", "component"}
_TIMED = ("transient", "constrained")  # groups whose ``t`` is copied to a ``time`` coordinate


def _dims_of(path: str, shape: tuple[int, ...]) -> tuple[str, ...]:
    parts = path.strip("/").split("/")
    group, name = parts[0], parts[-1]
    if parts[-2:-1] and parts[-2] in ("K", "M") and group == "fe":       # CSR members
        return (f"{parts[-2]}_{'ptr' if name == 'indptr' else 'nnz'}",)
    dims = _RULES.get((group, name)) or _RULES.get((group, "*"), ())
    dims = tuple(dims[: len(shape)])
    if group in ("task", "kinematics") and len(shape) == 2 and shape[1] == 6 and dims[1:] == ("axis",):
        dims = (dims[0], "twist")
    if len(dims) < len(shape):
        dims = dims + tuple(f"{name}_dim{i}" for i in range(len(dims), len(shape)))
    return dims


def _coordinate(dim: str, size: int, f: h5py.File) -> np.ndarray:
    if dim == "joint" and "/robot/joint_names" in f and len(f["/robot/joint_names"]) == size:
        return np.array(f["/robot/joint_names"][()], dtype=_STR)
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
    for group in _TIMED:
        if f"/{group}/t" in f and "time" not in f[group]:
            f[group].create_dataset("time", data=f[f"/{group}/t"][()]).attrs["units"] = "s"
    for ds in datasets:
        if ds.is_scale or ds.shape in ((), None):
            continue
        name = ds.name.rsplit("/", 1)[-1]
        if name in _SCALES and ds.ndim == 1:
            continue
        dims = _dims_of(ds.name, ds.shape)
        for axis, (dim, size) in enumerate(zip(dims, ds.shape)):
            scale = _scale(ds.parent, dim, size, lambda d=dim, s=size: _coordinate(d, s, f))
            if scale is None:
                scale = _scale(ds.parent, f"{name}_dim{axis}", size, lambda s=size: np.arange(s))
            ds.dims[axis].attach_scale(scale)
    if "/kinematics/sample" in f and "/task/t" in f and "time" not in f["/kinematics"] \
            and f["/task/t"].shape == f["/kinematics/sample"].shape:
        t = f["/kinematics"].create_dataset("time", data=f["/task/t"][()])
        t.attrs["units"] = "s"
        t.dims[0].attach_scale(f["/kinematics/sample"])
    for group in ("task", "kinematics"):
        if f"/{group}/sample" in f:
            coord = "t" if group == "task" else "time"
            for ds in f[group].values():
                if isinstance(ds, h5py.Dataset) and not ds.is_scale and ds.ndim >= 1 \
                        and ds.name.rsplit("/", 1)[-1] != coord and coord in f[group]:
                    ds.attrs["coordinates"] = coord

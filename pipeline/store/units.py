"""Unit attributes that pint and UDUNITS parse, from the unit spec of a dataset's declaration
(:mod:`.result_schema`).

Every dataset of ``result.h5`` has a ``units`` attribute. It is either one unit string
(``"rad"``, ``"m/s^2"``, ``"Hz"``, ``"1"`` for dimensionless numbers, ``""`` for text) or, when
the columns of the dataset differ (a Stanford arm's q mixes rad and m), an array with one unit per
column along the last axis, named by the ``units_axis`` attribute (a 6×6 array, ``units_axis =
"response,load"``, for the tool compliance and receptance). :func:`unit_attrs` turns a spec
("rad|m", "m/s (rows 0-2), rad/s (rows 3-5)", "rad,m,m,rad", …) into those attributes.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from typing import Any

import numpy as np

# "<revolute unit>|<prismatic unit>": one column per joint, chosen by the joint type
_JOINT_TYPED = re.compile(r"^\s*(?P<r>[^|()]+?)\s*\|\s*(?P<p>[^|()]+?)\s*(\(per joint type\))?\s*$")
_ROWS = re.compile(r"^\s*(?P<lin>\S+) \(rows 0-2\), (?P<ang>\S+) \(rows 3-5\)\s*$")


def joint_units(unit_r: str, unit_p: str, joint_types: Sequence[str]) -> list[str]:
    """Per-joint units: ``unit_r`` for revolute joints, ``unit_p`` for prismatic ones."""
    return [unit_p if t == "P" else unit_r for t in joint_types]


def _collapse(units: list[str], axis: str) -> dict[str, Any]:
    if len(set(units)) == 1:
        return {"units": units[0]}
    return {"units": units, "units_axis": axis}


def _pint_friendly(unit: str) -> str:
    return unit.replace("sqrt(kg)", "kg^0.5").strip()


def _blocks(units: str, shape: tuple[int, ...]) -> dict[str, Any] | None:
    """"A (0-2), B (3-5)[, mixed C]": translation/rotation blocks of a 6-vector (per last axis)
    or of a 6×6 matrix (last two axes; C for the mixed blocks, rotation rows by force columns
    in rad/N)."""
    if " (0-2), " not in units or " (3-5)" not in units:
        return None
    lin, rest = units.split(" (0-2), ", 1)
    ang, mixed = rest.split(" (3-5)", 1)
    lin, ang = _pint_friendly(lin), _pint_friendly(ang)
    mixed = mixed.strip().removeprefix(",").strip().removeprefix("mixed").strip()
    if mixed and len(shape) >= 2 and shape[-2:] == (6, 6):
        other = f"({ang})*({lin})/({mixed})"     # rad/N: rotation per force
        grid = [[lin if i < 3 and j < 3 else ang if i >= 3 and j >= 3 else
                 _pint_friendly(mixed) if i < 3 else other for j in range(6)] for i in range(6)]
        return {"units": grid, "units_axis": "response,load"}
    return _collapse([lin] * 3 + [ang] * 3, "component")


def unit_attrs(units: str, shape: tuple[int, ...], joint_types: Sequence[str] | None,
               units_axis: str = "") -> dict[str, Any]:
    """The attributes (``units`` and, where needed, ``units_axis``) of a dataset.

    Args:
        units: the declaration's unit spec (module docstring of :mod:`.result_schema`).
        shape: the dataset's shape (the last axis is the column axis of per-column units).
        joint_types: the robot's joint types ("R"/"P"), for joint-typed units; None if unknown.
        units_axis: the axis of a per-column list ``"a,b,…"``.
    """
    m = _JOINT_TYPED.match(units)
    if m:
        n = shape[-1] if shape else 0
        types = list(joint_types) if joint_types is not None and len(joint_types) == n else ["R"] * n
        return _collapse(joint_units(m["r"], m["p"], types), "joint")
    blocks = _blocks(units, shape)
    if blocks is not None:
        return blocks
    m = _ROWS.match(units)
    if m:
        if shape and shape[-1] == 3:     # a 3-D task: translation only
            return {"units": m["lin"]}
        return _collapse([m["lin"]] * 3 + [m["ang"]] * 3, "twist")
    if units_axis and "," in units:
        return {"units": [u.strip() for u in units.split(",")], "units_axis": units_axis}
    return {"units": units.strip()}


def unit_strings(value: Any) -> list[str]:
    """The unit strings of a ``units`` attribute value (one string or an array of them)."""
    if isinstance(value, (bytes, str)):
        return [value.decode() if isinstance(value, bytes) else value]
    flat = np.asarray(value, dtype=object).ravel().tolist()
    return [v.decode() if isinstance(v, bytes) else str(v) for v in flat]

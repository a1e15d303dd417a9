"""Beam cross-sections: area, second moments and torsion constant.

Local axes of a beam: x along the beam, y and z in the section plane. For every shape the
dimension ``b`` lies along local y and ``h`` along local z, so

- ``Iy`` = ∫ z² dA (bending about local y, deflection w),
- ``Iz`` = ∫ y² dA (bending about local z, deflection v),
- ``J``  = Saint-Venant torsion constant (used in the torsional stiffness G·J/L),
- ``Ip`` = polar moment Iy + Iz (used in the torsional rotary inertia ρ·Ip·L).

All lengths in m, areas in m², moments in m⁴. A section can also be given explicitly
(``A, Iy, Iz, J`` in the config, as docs/method.md §6.4 prints them for the T3R3).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field, make_dataclass
from typing import Any

import numpy as np

from ..errors import ConfigError
from ..schema import at_least, greater_than, known_kind, parse


@dataclass(frozen=True)
class Section:
    """Section properties (SI). ``Ip`` defaults to ``Iy + Iz``."""

    A: float
    Iy: float
    Iz: float
    J: float
    Ip: float | None = None

    @property
    def polar(self) -> float:
        """Polar moment (m⁴) for the torsional rotary inertia."""
        return self.Iy + self.Iz if self.Ip is None else self.Ip


def _check_hollow(outer: float, inner: float, shape: str) -> None:
    if not 0.0 <= inner < outer:
        raise ConfigError(f"section {shape}: need 0 <= inner < outer, got outer={outer}, "
                          f"inner={inner}; inner is the inside dimension (not the wall thickness).")


def solid_rectangle(b: float, h: float) -> Section:
    """Solid rectangle b (along y) × h (along z); J from the exact Saint-Venant series."""
    a, c = max(b, h), min(b, h)
    n = np.arange(1, 60, 2, dtype=float)
    series = np.sum(np.tanh(n * np.pi * a / (2 * c)) / n**5)
    J = a * c**3 / 3.0 * (1.0 - 192.0 / np.pi**5 * (c / a) * series)
    return Section(A=b * h, Iy=b * h**3 / 12.0, Iz=h * b**3 / 12.0, J=float(J))


def solid_circle(d: float) -> Section:
    """Solid circle of diameter ``d``."""
    i = np.pi * d**4 / 64.0
    return Section(A=np.pi * d**2 / 4.0, Iy=i, Iz=i, J=2.0 * i)


def hollow_circle(outer: float, inner: float) -> Section:
    """Tube of outer/inner diameters (J = polar moment, exact)."""
    _check_hollow(outer, inner, "hollow_circle")
    i = np.pi * (outer**4 - inner**4) / 64.0
    return Section(A=np.pi * (outer**2 - inner**2) / 4.0, Iy=i, Iz=i, J=2.0 * i)


def hollow_square(outer: float, inner: float) -> Section:
    """Square tube of outer/inner side lengths.

    J is Bredt's closed thin-walled formula on the wall's median line, J = t·b_m³
    (t wall thickness, b_m median side); give ``J`` explicitly for another value (docs/method.md §6.4
    uses the polar moment for the T3R3 upper arm).
    """
    _check_hollow(outer, inner, "hollow_square")
    i = (outer**4 - inner**4) / 12.0
    t, bm = (outer - inner) / 2.0, (outer + inner) / 2.0
    return Section(A=outer**2 - inner**2, Iy=i, Iz=i, J=t * bm**3)


def i_section(h: float, b: float, tf: float, tw: float) -> Section:
    """Doubly symmetric I shape: depth ``h`` along z, flange width ``b`` along y, flange
    thickness ``tf``, web thickness ``tw``; J by the thin open-section rule Σ l t³/3."""
    if not (0 < 2 * tf < h and 0 < tw <= b):
        raise ConfigError(f"section i_section: need 0 < 2·tf < h and 0 < tw <= b, got h={h}, "
                          f"b={b}, tf={tf}, tw={tw}.")
    hw = h - 2.0 * tf
    A = 2.0 * b * tf + hw * tw
    Iy = (b * h**3 - (b - tw) * hw**3) / 12.0
    Iz = (2.0 * tf * b**3 + hw * tw**3) / 12.0
    J = (2.0 * b * tf**3 + hw * tw**3) / 3.0
    return Section(A=A, Iy=Iy, Iz=Iz, J=J)


SHAPES = {
    "solid_rectangle": (solid_rectangle, ("b", "h")),
    "solid_circle": (solid_circle, ("d",)),
    "hollow_circle": (hollow_circle, ("outer", "inner")),
    "hollow_square": (hollow_square, ("outer", "inner")),
    "i_section": (i_section, ("h", "b", "tf", "tw")),
}

#: the explicit section values (each overrides the one computed from a shape) → unit
EXPLICIT = {"A": "m²", "Iy": "m⁴", "Iz": "m⁴", "J": "m⁴", "Ip": "m⁴"}


class _Explicit:
    """The cross-field check of a section given without a shape: A, Iy, Iz and J all given."""

    shape: str | None

    def check(self, where: str) -> None:
        """Refuse a section without a shape that misses one of A, Iy, Iz, J."""
        missing = [n for n in ("A", "Iy", "Iz", "J") if getattr(self, n) is None]
        if self.shape is None and missing:
            raise ConfigError(f"{where}: section needs A, Iy, Iz, J (m², m⁴) or a shape "
                              f"({sorted(SHAPES)}) with its dimensions; missing {missing}.")


def _schema(shape: str | None) -> type:
    """The schema of a section config: ``shape``, the shape's dimensions (m, required; an
    ``inner`` dimension may be 0) and the optional explicit values of :data:`EXPLICIT`."""
    dims = SHAPES[shape][1] if shape else ()
    fields = [("shape", str | None, field(default=None)),
              *((d, float, field(metadata=(at_least if d == "inner" else greater_than)(
                  0.0, unit="m"))) for d in dims),
              *((n, float | None, field(default=None, metadata=greater_than(0.0, unit=u)))
                for n, u in EXPLICIT.items())]
    name = "".join(p.title() for p in (shape or "explicit").split("_")) + "Section"
    return make_dataclass(name, fields, bases=(_Explicit,), frozen=True, kw_only=True)


#: shape name (None: explicit values only) → the schema of its section config
SCHEMAS = {shape: _schema(shape) for shape in (None, *SHAPES)}


def section_from_config(cfg: Mapping[str, Any], key: str) -> Section:
    """A :class:`Section` from ``{shape: <name>, <dims>}`` or explicit ``{A, Iy, Iz, J}``,
    parsed by the schema of its shape (:data:`SCHEMAS`).

    Explicit values override the computed ones (e.g. a shape plus ``J``).
    """
    if not isinstance(cfg, Mapping):
        raise ConfigError(f"{key}: a section must be a mapping, got {cfg!r}.")
    shape = None if cfg.get("shape") is None else known_kind(cfg, SHAPES, key, key="shape")
    spec = parse(SCHEMAS[shape], cfg, key)
    values: dict[str, float] = {}
    if shape is not None:
        fn, dims = SHAPES[shape]
        try:
            sec = fn(*(getattr(spec, d) for d in dims))
        except ConfigError as exc:
            raise ConfigError(f"{key}: {exc}") from None
        values = {"A": sec.A, "Iy": sec.Iy, "Iz": sec.Iz, "J": sec.J}
    values.update({n: getattr(spec, n) for n in EXPLICIT if getattr(spec, n) is not None})
    return Section(**values)

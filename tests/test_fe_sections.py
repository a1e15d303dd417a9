"""Section helpers against hand formulas, docs/method.md §6.4 values and pixel integration."""

from __future__ import annotations

import numpy as np
import pytest

from flexarm.pipeline.errors import ConfigError
from flexarm.pipeline.fe import sections as S


def _pixel_moments(mask, y, z, dA):
    """A, Iy = ∫z², Iz = ∫y² of a shape sampled on a grid."""
    return mask.sum() * dA, (mask * z**2).sum() * dA, (mask * y**2).sum() * dA


def _grid(width, height, pixel=1e-4):
    """Cell centres of a grid whose pixel edges fall on the shapes' (0.1 mm) dimensions."""
    ny, nz = round(width / pixel), round(height / pixel)
    ys = (np.arange(ny) + 0.5) * pixel - width / 2
    zs = (np.arange(nz) + 0.5) * pixel - height / 2
    y, z = np.meshgrid(ys, zs, indexing="ij")
    return y, z, pixel * pixel


def test_spec_t3r3_sections():
    sq = S.hollow_square(0.1524, 0.1143)
    assert sq.A == pytest.approx(0.01016, rel=1e-3)
    assert sq.Iy == pytest.approx(3.07295e-5, rel=1e-5) and sq.Iz == sq.Iy
    assert sq.polar == pytest.approx(6.14591e-5, rel=1e-5)
    c = S.hollow_circle(0.1524, 0.1143)
    assert c.A == pytest.approx(0.00798, rel=1e-3)
    assert c.Iy == pytest.approx(1.81e-5, rel=1e-3) and c.J == pytest.approx(3.62e-5, rel=1e-3)


@pytest.mark.parametrize("shape,args,extent", [
    ("solid_rectangle", (0.05, 0.12), (0.05, 0.12)),
    ("solid_circle", (0.1,), (0.1, 0.1)),
    ("hollow_circle", (0.15, 0.11), (0.15, 0.15)),
    ("hollow_square", (0.15, 0.11), (0.15, 0.15)),
    ("i_section", (0.2, 0.1, 0.0085, 0.0056), (0.1, 0.2)),  # dims on the 0.1 mm grid
])
def test_area_and_second_moments_by_pixels(shape, args, extent):
    y, z, dA = _grid(*extent)
    if shape == "solid_rectangle":
        mask = np.ones_like(y, bool)
    elif shape == "solid_circle":
        mask = y**2 + z**2 <= (args[0] / 2) ** 2
    elif shape == "hollow_circle":
        r2 = y**2 + z**2
        mask = (r2 <= (args[0] / 2) ** 2) & (r2 >= (args[1] / 2) ** 2)
    elif shape == "hollow_square":
        mask = ~((abs(y) < args[1] / 2) & (abs(z) < args[1] / 2))
    else:
        h, b, tf, tw = args
        mask = (abs(z) >= h / 2 - tf) | (abs(y) <= tw / 2)
    A, Iy, Iz = _pixel_moments(mask, y, z, dA)
    sec = S.SHAPES[shape][0](*args)
    tol = 2e-3
    assert sec.A == pytest.approx(A, rel=tol)
    assert sec.Iy == pytest.approx(Iy, rel=tol)
    assert sec.Iz == pytest.approx(Iz, rel=tol)


def test_torsion_constants_hand_formulas():
    # Saint-Venant coefficients k in J = k·a·b³ (Timoshenko & Goodier table)
    for ratio, k in ((1.0, 0.1406), (2.0, 0.229), (4.0, 0.281), (10.0, 0.312)):
        sec = S.solid_rectangle(ratio * 0.01, 0.01)
        assert sec.J == pytest.approx(k * ratio * 0.01 * 0.01**3, rel=3e-3)
    d = 0.08
    assert S.solid_circle(d).J == pytest.approx(np.pi * d**4 / 32)
    assert S.hollow_circle(0.1, 0.08).J == pytest.approx(np.pi * (0.1**4 - 0.08**4) / 32)
    # thin square tube: Bredt J = 4 A_m² t / perimeter
    b, t = 0.1, 0.002
    assert S.hollow_square(b + t, b - t).J == pytest.approx(4 * b**4 * t / (4 * b))
    h, bf, tf, tw = 0.2, 0.1, 0.0085, 0.0056
    assert S.i_section(h, bf, tf, tw).J == pytest.approx((2 * bf * tf**3 + (h - 2 * tf) * tw**3) / 3)


def test_section_from_config():
    sec = S.section_from_config({"shape": "hollow_square", "outer": 0.1524, "inner": 0.1143,
                                 "J": 6.14591e-5}, "s")
    assert sec.J == 6.14591e-5 and sec.A == pytest.approx(0.010161, rel=1e-4)
    sec = S.section_from_config({"A": 1e-3, "Iy": 1e-6, "Iz": 2e-6, "J": 3e-6}, "s")
    assert sec.polar == pytest.approx(3e-6)
    for bad in ({"A": 1e-3}, {"shape": "hexagon"}, {"shape": "hollow_circle", "outer": 0.1},
                {"shape": "hollow_circle", "outer": 0.1, "inner": 0.2},
                {"A": -1, "Iy": 1, "Iz": 1, "J": 1}):
        with pytest.raises(ConfigError):
            S.section_from_config(bad, "structure.sections.s")

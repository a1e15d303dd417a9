"""Beam sections are parsed by the schema of their shape (pipeline/fe/sections.py SCHEMAS):
each message names the key path, what is accepted and, for a near miss, the closest name."""

from __future__ import annotations

import pytest

from flexarm.pipeline.errors import ConfigError
from flexarm.pipeline.fe.sections import SCHEMAS, SHAPES, hollow_circle, section_from_config

KEY = "structure.sections.s"


@pytest.mark.parametrize("node, message", [
    ({"shape": "hollow_circl", "outer": 0.1, "inner": 0.05},
     f"{KEY}.shape: unknown shape 'hollow_circl'; accepted: solid_rectangle, solid_circle, "
     "hollow_circle, hollow_square, i_section (did you mean 'hollow_circle'?)"),
    ({"shape": "hollow_circle", "outer": 0.1}, f"{KEY}.inner: required key missing or null "
                                               "(a number, m)"),
    ({"shape": "hollow_circle", "outer": 0.1, "inner": -0.01}, f"{KEY}.inner: must be ≥ 0.0 (m)"),
    ({"shape": "hollow_circle", "outer": 0.1, "inner": 0.2}, "need 0 <= inner < outer"),
    ({"shape": "solid_circle", "d": 0.1, "dd": 1}, f"{KEY}.dd: unknown key (did you mean 'd'?)"),
    ({"shape": "solid_circle", "d": True}, f"{KEY}.d: expected a number > 0.0 (m), got True"),
    ({"A": 1e-3, "Iy": 1e-6}, f"{KEY}: section needs A, Iy, Iz, J (m², m⁴) or a shape"),
    ({"A": -1, "Iy": 1, "Iz": 1, "J": 1}, f"{KEY}.A: must be > 0.0 (m²), got -1.0"),
    ([1, 2], f"{KEY}: a section must be a mapping"),
])
def test_bad_section_named(node, message):
    with pytest.raises(ConfigError) as err:
        section_from_config(node, KEY)
    assert message in str(err.value)


def test_every_shape_has_a_schema_of_its_dimensions():
    for shape, (_, dims) in SHAPES.items():
        names = {f for f in SCHEMAS[shape].__dataclass_fields__}
        assert names == {"shape", *dims, "A", "Iy", "Iz", "J", "Ip"}


def test_shape_values_and_overrides():
    """Values from the closed-form section (an independent call), explicit ones override."""
    ref = hollow_circle(0.1, 0.06)
    sec = section_from_config({"shape": "hollow_circle", "outer": 0.1, "inner": 0.06,
                               "J": 1e-6}, KEY)
    assert (sec.A, sec.Iy, sec.Iz, sec.J) == (ref.A, ref.Iy, ref.Iz, 1e-6)
    sec = section_from_config({"A": 1e-3, "Iy": 1e-6, "Iz": 2e-6, "J": 3e-6, "Ip": "4e-6"}, KEY)
    assert sec.polar == 4e-6 and sec.Iz == 2e-6

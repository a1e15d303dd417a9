"""The config schema mechanism (pipeline/schema.py): one key check, typed fields with ranges
declared beside them, named-entry mappings — and the structure, task and plugin files on it."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Literal

import pytest

from flexarm.pipeline.errors import ConfigError
from flexarm.pipeline.schema import at_least, check_keys, greater_than, parse


@dataclass(frozen=True)
class Mass:
    mass: float = field(metadata=greater_than(0.0, finite=True))
    label: str = ""


@dataclass(frozen=True)
class Spec:
    count: int = field(default=1, metadata=at_least(1))
    mode: Literal["split", "added"] = "split"
    masses: dict[str, Mass] = field(default_factory=dict)
    extra: tuple[float | None, ...] | None = field(default=None, metadata=at_least(0.0))


def test_parse_fills_defaults_and_converts():
    spec = parse(Spec, {"count": 3, "masses": {"a": {"mass": 2}}, "extra": [1, None]}, "s")
    assert spec == Spec(3, "split", {"a": Mass(2.0)}, (1.0, None))
    assert isinstance(spec.masses["a"].mass, float)


@pytest.mark.parametrize("node, message", [
    ({"cuont": 2}, "s.cuont: unknown key (did you mean 'count'?); accepted keys: count, extra, "
                   "masses, mode."),
    ({"count": 0}, "s.count: must be ≥ 1, got 0."),
    ({"count": True}, "s.count: expected an integer ≥ 1, got True."),
    ({"mode": "splt"}, "s.mode: unknown value 'splt'; accepted: ['split', 'added'] (did you "
                       "mean 'split'?)."),
    ({"masses": [1]}, "s.masses: expected a mapping name: a mapping with keys mass, label, "
                      "got [1]."),
    ({"masses": {"tip": {}}}, "s.masses.tip.mass: required key missing or null (a number)"),
    ({"masses": {"tip": {"mass": math.inf}}}, "s.masses.tip.mass: must be finite and > 0.0, "
                                              "got inf."),
    ({"masses": {"tip": {"mass": 1, "lable": "x"}}}, "s.masses.tip.lable: unknown key (did you "
                                                     "mean 'label'?)"),
    ({"extra": [1.0, -2.0]}, "s.extra[1]: must be ≥ 0.0, got -2.0."),
])
def test_mistakes_name_the_key_the_value_and_what_is_accepted(node, message):
    with pytest.raises(ConfigError) as err:
        parse(Spec, node, "s")
    assert str(err.value).startswith(message), str(err.value)


def test_nan_is_outside_every_range():
    with pytest.raises(ConfigError, match="s.count"):
        check_range_of(Spec, "count", math.nan)
    with pytest.raises(ConfigError, match=r"s.extra\[0\]: must be ≥ 0.0, got nan"):
        parse(Spec, {"extra": [math.nan]}, "s")


def check_range_of(cls, name: str, value) -> None:
    from flexarm.pipeline.schema import check_range

    meta = next(f.metadata for f in cls.__dataclass_fields__.values() if f.name == name)
    check_range(value, meta, f"s.{name}")


def test_check_keys_gives_reasons_for_refused_keys_and_ignores_hydra_keys():
    check_keys({"_target_": "x", "a": 1}, ["a"], "n")
    check_keys([1, 2], ["a"], "n")              # not a mapping: the caller's type check
    with pytest.raises(ConfigError, match=r"^n.releases: not supported; use hinges\.$"):
        check_keys({"releases": 1}, ["a"], "n", {"releases": "use hinges"})
    with pytest.raises(ConfigError, match=r"^task.duraton: unknown key \(did you mean "
                                          r"'duration'\?\)"):
        check_keys({"duraton": 1}, ["duration", "dt"], "task")


def test_task_files_use_the_one_key_check():
    from flexarm.pipeline.tasks.build import task_from_config

    with pytest.raises(ConfigError, match=r"^task.positon: unknown key \(did you mean "
                                          r"'position'\?\); accepted keys: name, position, "
                                          r"rotation\.$"):
        task_from_config({"name": "pose", "positon": [1, 0, 0]})


# --- arrays, units, open ranges, cross-field checks, aliases, labels, kinds, files ----------

from typing import ClassVar  # noqa: E402

import numpy as np  # noqa: E402

from flexarm.pipeline.schema import (array, between, config_file, expects, finite,  # noqa: E402
                                     parse_kind)


def _unit_norm(v, where):
    n = float(np.linalg.norm(v))
    if n == 0:
        raise ConfigError(f"{where}: zero vector")
    return v / n


@dataclass(frozen=True, kw_only=True)
class Member:
    LABEL_KEY: ClassVar[str] = "name"
    name: str | None = None
    start: str = field(metadata={"key": "from"})
    length: float = field(default=1.0, metadata=greater_than(0.0, True, "m"))


@dataclass(frozen=True, kw_only=True)
class Part:
    REFUSED_KEYS: ClassVar[dict[str, str]] = {"releases": "use a hinge"}
    kind: Literal["part"] = "part"
    axis: array(3, layout="[x, y, z]", checks=(_unit_norm,)) = field(
        default_factory=lambda: np.array([0.0, 0.0, 1.0]))
    nu: float = field(default=0.3, metadata=between(-1.0, 0.5, open_low=True, open_high=True))
    lower: float = field(default=0.0, metadata=finite("deg"))
    upper: float = field(default=1.0, metadata=finite("deg"))
    counts: tuple[int, ...] = field(default=(), metadata=expects(
        lambda v: f"{int(v['upper'])} integers"))
    members: tuple[Member, ...] = ()

    def check(self, where: str) -> None:
        if self.lower > self.upper:
            raise ConfigError(f"{where}: lower {self.lower} > upper {self.upper}")


def test_arrays_are_shaped_finite_and_checked():
    part = parse(Part, {"axis": [0, 3, 4]}, "p")
    np.testing.assert_allclose(part.axis, [0.0, 0.6, 0.8])    # the check normalised it
    for value, message in [([1, 2], "p.axis: expected 3 numbers [x, y, z], got [1, 2] (shape 2)."),
                           ([1, math.nan, 0], "p.axis: NaN or infinite value"),
                           ("up", "p.axis: expected 3 numbers [x, y, z], got 'up'."),
                           ([True, 0, 0], "p.axis: expected 3 numbers"),
                           ([0, 0, 0], "p.axis: zero vector")]:
        with pytest.raises(ConfigError) as err:
            parse(Part, {"axis": value}, "p")
        assert str(err.value).startswith(message), str(err.value)
    assert parse(Part, {"axis": ["0", "0", "2.0e0"]}, "p").axis[2] == 1.0   # YAML 1.1 text


@pytest.mark.parametrize("node, message", [
    ({"nu": 0.5}, "p.nu: must be in (-1.0, 0.5), got 0.5."),
    ({"nu": -1}, "p.nu: must be in (-1.0, 0.5), got -1.0."),
    ({"lower": math.inf}, "p.lower: NaN or infinite value inf; give a finite number (deg)."),
    ({"lower": 2.0}, "p: lower 2.0 > upper 1.0"),
    ({"counts": "x", "upper": 4}, "p.counts: expected 4 integers, got 'x'."),
    ({"releases": True}, "p.releases: not supported; use a hinge."),
    ({"members": [{"name": "arm", "from": "a", "length": 0}]},
     "p.members[0] (arm).length: must be finite and > 0.0 (m), got 0.0."),
    ({"members": [{"start": "a"}]},      # the attribute's name is not a config key
     "p.members[0].start: unknown key; accepted keys: from, length, name."),
    ({"members": [{}]}, "p.members[0].from: required key missing or null (a string)"),
])
def test_units_open_ranges_checks_aliases_and_labels_in_messages(node, message):
    with pytest.raises(ConfigError) as err:
        parse(Part, node, "p")
    assert str(err.value).startswith(message), str(err.value)


def test_aliased_key_parses_and_nearly_open_range_accepts():
    part = parse(Part, {"nu": 0.4999, "members": [{"from": "a"}]}, "p")
    assert part.members[0].start == "a" and part.nu == 0.4999


def test_parse_kind_and_config_file():
    assert parse_kind({"part": Part}, {"kind": "part"}, "p").kind == "part"
    with pytest.raises(ConfigError, match=r"^p.kind: unknown kind 'prt'; accepted: part \(did "
                                          r"you mean 'part'\?\)\.$"):
        parse_kind({"part": Part}, {"kind": "prt"}, "p")
    with pytest.raises(ConfigError, match=r"^p.nu: must be in .* \[in part/x.yaml\]$"):
        with config_file("part/x.yaml", "p"):
            parse(Part, {"nu": 2}, "p")
    with pytest.raises(ConfigError, match=r"^q.nu: must be in .*got 2.0\.$"):   # another group
        with config_file("part/x.yaml", "p"):
            parse(Part, {"nu": 2}, "q")

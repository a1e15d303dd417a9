"""``links`` of a generated structure: its keys come from the robot (``links_schema``), entries
merge key by key over ``default`` and are parsed as a ``LinkMesh`` under their link's path."""

from __future__ import annotations

from dataclasses import fields

import pytest

from flexarm.pipeline.errors import ConfigError
from flexarm.pipeline.fe.generated import GeneratedSpec, _link_spec, links_schema
from flexarm.pipeline.schema import parse


def spec(links: dict) -> GeneratedSpec:
    return parse(GeneratedSpec, {"links": links}, "structure")


def test_link_names_follow_the_robot_size():
    assert [f.name for f in fields(links_schema(2))] == ["default", "link0", "link1", "link2"]
    with pytest.raises(ConfigError, match=r"structure\.links\.link3: unknown key \(did you mean "
                                          r"'link2'\?\); accepted keys: default, link0, link1"):
        _link_spec(spec({"link3": {"n_elements": 2}}), 1, 2)
    with pytest.raises(ConfigError, match=r"structure\.links\.lnk1: unknown key \(did you mean "
                                          r"'link1'\?\)"):
        _link_spec(spec({"lnk1": {}}), 1, 6)


def test_entries_merge_over_default_key_by_key():
    s = spec({"default": {"material": "alu", "n_elements": 3}, "link1": {"section": "tube"}})
    one, two = _link_spec(s, 1, 2), _link_spec(s, 2, 2)
    assert (one.section, one.material, one.n_elements) == ("tube", "alu", 3)
    assert (two.section, two.material, two.element_length) == ("default", "alu", 0.25)
    with pytest.raises(ConfigError, match=r"structure\.links\.link1\.sectoin: unknown key "
                                          r"\(did you mean 'section'\?\)"):
        _link_spec(spec({"link1": {"sectoin": "tube"}}), 1, 2)

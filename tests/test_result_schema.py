"""The result schema: one declaration per dataset, consistent with the stages and the docs."""

from __future__ import annotations

from pathlib import Path

import pytest

from flexarm.pipeline.stages import STAGES
from flexarm.pipeline.store import result_schema as rs

ROOT = Path(__file__).resolve().parents[1]
START = "tests/test_result_schema.py compares -->\n"
END = "<!-- end of the generated table -->"


def test_docs_table_is_the_schema():
    text = (ROOT / "docs" / "results.md").read_text()
    table = text[text.index(START) + len(START):text.index(END)]
    assert table == rs.markdown_table(), "regenerate: python -m flexarm.pipeline.store.result_schema"
    for path in ("/constrained/reaction", "/constrained/gap", "/constrained/status"):
        assert f"`{path}`" in table
    assert "`lcp`" in text
    dims = text[text.index("Dimensions ("):]
    assert all(f"`{d}`" in dims for d in rs.DIMS), [d for d in rs.DIMS if f"`{d}`" not in dims]


def test_declarations_are_consistent():
    paths = [d.path for d in rs.DATASETS]
    assert len(paths) == len(set(paths))
    for d in rs.DATASETS:
        assert d.written_by in STAGES or d.written_by == "flexarm", d.path
        assert d.dtype in rs.DTYPE_KINDS, d.path
        assert all(dim in rs.DIMS or dim == "axis|twist" for dim in d.dims), d.path
        assert d.path.startswith(d.group + "/") and d.description, d.path
    for stage in STAGES.values():          # a stage writes exactly what the schema says it does
        own = {d.pattern for d in rs.DATASETS if d.written_by == stage.name}
        assert own <= {*stage.writes, *stage.may_write}, stage.name


def test_lookup_fills_methods_and_names_the_group():
    assert rs.lookup("/reduction/cms/frequencies_hz").dims == ("n_retained", "mode")
    assert rs.lookup("/reduction/cms/frequencies_hz").path == "/reduction/cms/frequencies_hz"
    assert rs.REDUCTION_N_RETAINED.at("guyan").path == "/reduction/guyan/n_retained"
    with pytest.raises(KeyError, match="declared in /modal"):
        rs.lookup("/modal/nothing")
    with pytest.raises(ValueError, match="no {method}"):
        rs.KIN_Q.at("cms")

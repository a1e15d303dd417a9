"""``flexarm --help`` text: usage, every config group with exactly its options, the common keys
(each a real key of the composed config), the docs (files that exist)."""

from __future__ import annotations

from pathlib import Path

from flexarm.pipeline.help_text import COMMON_KEYS, DOCS, GROUPS, help_text
from flexarm.pipeline.registry import CONFIG_DIR
from flexarm.pipeline.reporting.runs import compose_config

ROOT = Path(__file__).resolve().parents[1]


def _group_line(text: str, group: str) -> str:
    lines = text.splitlines()
    i = next(k for k, line in enumerate(lines) if line.startswith(f"  {group} "))
    out = lines[i]
    for cont in lines[i + 1:]:
        if not cont.startswith(" " * 13):
            break
        out += " " + cont.strip()
    return out


def test_usage_groups_keys_and_docs():
    text = help_text(width=100)
    assert text.startswith("usage: flexarm ") and "--hydra-help" in text
    assert max(map(len, text.splitlines())) <= 100
    for group in GROUPS:
        listed = _group_line(text, group).split(None, 1)[1].replace(",", " ").split()
        on_disk = sorted(p.stem for p in (CONFIG_DIR / group).glob("*.yaml"))
        assert set(on_disk) <= set(listed), group          # entry points may add more
    assert "skyline_ldlt" in _group_line(text, "linsolver") and "cms" in _group_line(text, "reduction")
    assert len(COMMON_KEYS) == 5
    cfg = compose_config(["task=pose", "robot=urdf"])
    for key, _, _ in COMMON_KEYS:
        if key.startswith("hydra."):
            continue
        node = cfg
        for part in key.split("."):
            assert part in node, key                       # a key the config really has
            node = node[part]
    for path, _ in DOCS:
        assert (ROOT / path).is_file() and path in text


def test_flexarm_help_is_ours_and_hydra_help_is_hydras(tmp_path):
    from ._forked_cli import FORKED

    for flag in ("--help", "-h"):
        res = FORKED.run([flag], tmp_path)
        assert res.returncode == 0 and res.stdout == help_text(), res.stderr[-500:]
    res = FORKED.run(["--hydra-help"], tmp_path)
    assert res.returncode == 0 and "Hydra" in res.stdout and "usage: flexarm" not in res.stdout


def test_every_declared_stage_is_listed_in_order():
    from flexarm.pipeline.stages import STAGES

    text = help_text(width=100)
    section = text.index("\nstages (")
    starts = [text.index(f"\n  {name} ", section) for name in STAGES]
    assert starts == sorted(starts)
    assert "options transient.*, constrained.*" in " ".join(text.split())

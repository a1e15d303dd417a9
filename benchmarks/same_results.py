"""Are two runs' results the same? ``python benchmarks/same_results.py A B``.

A and B are two run folders (each holding ``result.h5``), two ``result.h5`` files, or two trees
of run folders (every ``result.h5`` below A is paired with the one at the same relative path
below B; ``--by-overrides``: the run of B with the same overrides, up to those that do not
change what is computed, e.g. ``+report.repeat=k``). Every dataset and every attribute of each
file is compared; for each dataset the script prints ``identical`` or the maximum absolute and relative difference (relative to
``max(|a|, |b|)`` elementwise), a shape/dtype change, or that it exists on one side only.

Not compared, because they change from one run to the next by design (listed by ``--ignored``):
timing datasets (:data:`TIMING_DATASET`) and provenance/time attributes
(:data:`IGNORED_ATTRS`). HDF5 dimension-scale references (``DIMENSION_LIST``,
``REFERENCE_LIST``) are compared as the names of the scales they point to.

Exit status: 0 when every pair is identical, 1 when anything differs, 2 for bad arguments.
"""

from __future__ import annotations

import argparse
import re
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import h5py
import numpy as np

RESULT_NAME = "result.h5"

#: dataset paths holding wall-clock seconds (everything under /timing, and ``*time_s``)
TIMING_DATASET = re.compile(r"(^|/)timing(/|$)|time_s$")

#: attributes that record where and when a file was written, not what it holds
IGNORED_ATTRS = frozenset({"created_utc", "git_commit", "git_dirty", "machine", "machine_cpu",
                           "machine_cores", "versions", "flexarm_version", "fingerprint"})

#: attributes compared as the names of the dimension scales they reference
_REFERENCE_ATTRS = frozenset({"DIMENSION_LIST", "REFERENCE_LIST"})


@dataclass(frozen=True)
class Difference:
    """How one dataset or attribute of B differs from A; ``identical`` when it does not."""

    path: str
    identical: bool
    text: str
    max_abs: float = 0.0
    max_rel: float = 0.0


def _is_ignored(path: str) -> bool:
    return bool(TIMING_DATASET.search(path))


def compare_values(path: str, a: Any, b: Any) -> Difference:
    """Compare two arrays (or scalars) elementwise; NaN equals NaN."""
    a, b = np.asarray(a), np.asarray(b)
    if a.shape != b.shape:
        return Difference(path, False, f"shape {a.shape} vs {b.shape}")
    numeric = a.dtype.kind in "biuf" and b.dtype.kind in "biuf"
    if not numeric:
        if a.dtype.kind != b.dtype.kind and {a.dtype.kind, b.dtype.kind} - {"O", "S", "U"}:
            return Difference(path, False, f"dtype {a.dtype} vs {b.dtype}")
        same = np.array([x == y for x, y in zip(a.ravel().tolist(), b.ravel().tolist())], bool)
        n = int(same.size - same.sum())
        return Difference(path, n == 0, "identical" if n == 0 else f"{n}/{same.size} elements differ")
    if a.dtype != b.dtype:
        return Difference(path, False, f"dtype {a.dtype} vs {b.dtype}")
    x, y = a.astype(np.float64), b.astype(np.float64)
    both_nan = np.isnan(x) & np.isnan(y)
    if np.array_equal(x[~both_nan], y[~both_nan]) and np.array_equal(np.isnan(x), np.isnan(y)):
        return Difference(path, True, "identical")
    diff = np.where(both_nan, 0.0, np.abs(x - y))
    scale = np.maximum(np.abs(x), np.abs(y))
    rel = np.divide(diff, scale, out=np.zeros_like(diff), where=scale > 0)
    max_abs = float(np.nanmax(np.where(np.isnan(diff), np.inf, diff)))
    max_rel = float(np.nanmax(np.where(np.isnan(rel), np.inf, rel)))
    n = int(np.count_nonzero(diff != 0))
    return Difference(path, False, f"max abs {max_abs:.3g}, max rel {max_rel:.3g} "
                                   f"({n}/{diff.size} elements)", max_abs, max_rel)


def _scale_names(node: h5py.HLObject, name: str) -> Any:
    if name == "DIMENSION_LIST":
        return [[s.name for s in dim.values()] for dim in node.dims]
    refs = node.attrs[name]
    return sorted((node.file[r[0]].name, int(r[1])) for r in refs)


def _neutral_config(text: Any) -> str:
    """``config_yaml`` without the keys :data:`NEUTRAL_OVERRIDE` names (report.repeat, progress)."""
    import yaml

    cfg = yaml.safe_load(text.decode() if isinstance(text, bytes) else str(text)) or {}
    cfg.pop("progress", None)
    if isinstance(cfg.get("report"), dict):
        cfg["report"].pop("repeat", None)
    return yaml.safe_dump(cfg, sort_keys=True)


def _attrs(node: h5py.HLObject, by_overrides: bool = False) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for k in node.attrs:
        if k in IGNORED_ATTRS or (by_overrides and k == "overrides"):
            continue
        out[k] = _scale_names(node, k) if k in _REFERENCE_ATTRS else node.attrs[k]
        if by_overrides and k == "config_yaml":
            out[k] = _neutral_config(out[k])
    return out


def _nodes(f: h5py.File) -> dict[str, h5py.HLObject]:
    nodes: dict[str, h5py.HLObject] = {"/": f}
    f.visititems(lambda name, obj: nodes.__setitem__("/" + name, obj))
    return nodes


def compare_files(a_path: Path, b_path: Path, by_overrides: bool = False) -> list[Difference]:
    """Every dataset and attribute difference between two result files (ignored ones skipped;
    ``by_overrides``: also the ``overrides`` attribute and the neutral keys of ``config_yaml``)."""
    out: list[Difference] = []
    with h5py.File(a_path, "r") as fa, h5py.File(b_path, "r") as fb:
        na, nb = _nodes(fa), _nodes(fb)
        for path in sorted(set(na) | set(nb)):
            if _is_ignored(path):
                continue
            if path not in nb or path not in na:
                out.append(Difference(path, False, "only in " + ("A" if path in na else "B")))
                continue
            a, b = na[path], nb[path]
            if isinstance(a, h5py.Dataset) != isinstance(b, h5py.Dataset):
                out.append(Difference(path, False, "dataset on one side, group on the other"))
                continue
            if isinstance(a, h5py.Dataset):
                out.append(compare_values(path, a[()], b[()]))
            aa, ab = _attrs(a, by_overrides), _attrs(b, by_overrides)
            for key in sorted(set(aa) | set(ab)):
                where = f"{path}@{key}"
                if key not in aa or key not in ab:
                    out.append(Difference(where, False, "only in " + ("A" if key in aa else "B")))
                elif isinstance(aa[key], list) and key in _REFERENCE_ATTRS:
                    same = aa[key] == ab[key]
                    out.append(Difference(where, same, "identical" if same else f"{aa[key]} vs {ab[key]}"))
                else:
                    out.append(compare_values(where, aa[key], ab[key]))
    return out


def pair_files(a: Path, b: Path) -> list[tuple[str, Path | None, Path | None]]:
    """(relative run folder, file below A, file below B) for every result file under A or B."""
    def files(root: Path) -> dict[str, Path]:
        if root.is_file():
            return {".": root}
        return {str(p.parent.relative_to(root)): p for p in sorted(root.rglob(RESULT_NAME))}

    fa, fb = files(a), files(b)
    return [(key, fa.get(key), fb.get(key)) for key in sorted(set(fa) | set(fb))]


#: overrides that do not change what a run computes (left out of the ``--by-overrides`` key)
NEUTRAL_OVERRIDE = re.compile(r"^\+?(report\.repeat|progress|hydra\.[\w.]+)=")


def overrides_key(path: Path) -> str:
    """The run's overrides (root attribute), sorted, without :data:`NEUTRAL_OVERRIDE` ones."""
    import json

    with h5py.File(path, "r") as f:
        raw = f.attrs.get("overrides", "[]")
    items = json.loads(raw.decode() if isinstance(raw, bytes) else str(raw))
    return " ".join(sorted(o for o in items if not NEUTRAL_OVERRIDE.match(o)))


def pair_by_overrides(a: Path, b: Path) -> list[tuple[str, Path | None, Path | None]]:
    """Like :func:`pair_files`, but runs are matched by :func:`overrides_key`; several runs of A
    with one key (repeats) are each compared with B's first run of that key."""
    def files(root: Path) -> dict[str, list[Path]]:
        out: dict[str, list[Path]] = {}
        for p in ([root] if root.is_file() else sorted(root.rglob(RESULT_NAME))):
            out.setdefault(overrides_key(p), []).append(p)
        return out

    fa, fb = files(a), files(b)
    pairs: list[tuple[str, Path | None, Path | None]] = []
    for key in sorted(set(fa) | set(fb)):
        first_b = fb.get(key, [None])[0]
        for pa in fa.get(key, [None]):
            pairs.append((f"[{key}] {pa.parent.name if pa else ''}", pa, first_b))
    return pairs


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("a", type=Path, help="baseline run folder, result.h5 or tree of run folders")
    parser.add_argument("b", type=Path, help="the run folder/file/tree compared with A")
    parser.add_argument("--all", action="store_true",
                        help="print identical datasets and attributes too (default: differences "
                             "and one line per identical file)")
    parser.add_argument("--by-overrides", action="store_true",
                        help="pair runs of two trees by their overrides (not their folder names)")
    parser.add_argument("--ignored", action="store_true", help="list what is not compared and exit")
    args = parser.parse_args(argv)
    if args.ignored:
        print(f"datasets matching {TIMING_DATASET.pattern!r}; attributes {sorted(IGNORED_ATTRS)}")
        return 0
    for p in (args.a, args.b):
        if not p.exists():
            print(f"{p}: no such file or directory", file=sys.stderr)
            return 2
    pairs = (pair_by_overrides if args.by_overrides else pair_files)(args.a, args.b)
    if not pairs:
        print(f"no {RESULT_NAME} under {args.a} or {args.b}", file=sys.stderr)
        return 2
    n_same = 0
    for key, fa, fb in pairs:
        if fa is None or fb is None:
            print(f"{key}: result.h5 only in {'A' if fa else 'B'}")
            continue
        diffs = compare_files(fa, fb, args.by_overrides)
        shown = diffs if args.all else [d for d in diffs if not d.identical]
        n_same += not any(not d.identical for d in diffs)
        print(f"{key}: {'identical' if not any(not d.identical for d in diffs) else 'DIFFERS'} "
              f"({sum(d.identical for d in diffs)}/{len(diffs)} datasets+attributes identical)")
        for d in shown:
            print(f"  {d.path}: {d.text}")
    print(f"{n_same}/{len(pairs)} result files identical")
    return 0 if n_same == len(pairs) else 1


if __name__ == "__main__":
    sys.exit(main())

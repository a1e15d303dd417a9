"""numba's cache files of a source folder: which are valid for the sources, and copying them.

numba keeps each cached function in ``__pycache__`` (or another cache folder) as an index
``<module>.<function>-<line>.py<XY>.nbi`` — a pickled numba version, then a pickled ``(source
stamp, {key: data file name})`` — and one data file ``….<n>.nbc`` per compiled signature (the
key holds the signature and the CPU name and features it was compiled for). An index is
*valid* here when it unpickles, was written by the running numba version, and its stamp equals
the current stamp of its source; its entries are the data files it names, each of which must
exist and pass the caller's integrity check (a truncated data file would make numba fail while
loading it). Data files of older stamps stay behind in a cache folder (numba numbers new ones
past them): only the valid ones are shipped or copied.

Used by setup.py (kernels shipped in the wheel) and by :mod:`flexarm._kernel_cache` (seeding the
user cache from them); nothing here imports numba, nor anything an index names.
"""

from __future__ import annotations

import builtins
import io
import os
import pickle
import shutil
import uuid
from collections.abc import Callable
from pathlib import Path

#: what a stamp function takes and gives: the source file -> its stamp
StampOf = Callable[[Path], object]


class _Stub:
    """Stands for any object of an index key (numba types, signatures) — never imported."""

    def __new__(cls, *args, **kwargs):  # noqa: ARG003
        return super().__new__(cls)

    def __init__(self, *args, **kwargs) -> None:  # noqa: ARG002
        pass

    def __setstate__(self, state) -> None:  # noqa: ARG002
        pass


class _StubUnpickler(pickle.Unpickler):
    """Reads an index without importing what its keys name: unpickling numba types imports the
    modules of their classes — possibly the very kernel module being imported right now."""

    def find_class(self, module: str, name: str):
        return getattr(builtins, name) if module == "builtins" else _Stub


def read_index(path: Path, version: str) -> tuple[object, dict] | None:
    """``(stamp, {key: data file name})`` of the index ``path`` written by numba ``version``
    (the keys as stubs); None when it is missing, unreadable or written by another version."""
    try:
        with open(path, "rb") as f:
            if pickle.load(f) != version:
                return None
            stamp, overloads = _StubUnpickler(io.BytesIO(f.read())).load()
    except Exception:  # noqa: BLE001 (any damage, e.g. truncated or foreign bytes: not valid)
        return None
    return (stamp, overloads) if isinstance(overloads, dict) else None


def source_of(index: Path, source_dir: Path) -> Path:
    """The source file an index belongs to (``<module>.py`` in ``source_dir``)."""
    return source_dir / (index.name.split(".", 1)[0] + ".py")


def valid_entry(index: Path, source_dir: Path, stamp_of: StampOf, version: str,
                intact: Callable[[Path], bool] = Path.is_file) -> list[Path] | None:
    """The data files of ``index`` if it is valid for its source in ``source_dir`` and it and
    each data file are ``intact``, else None."""
    source = source_of(index, source_dir)
    entry = read_index(index, version) if source.is_file() else None
    if entry is None or entry[0] != stamp_of(source):
        return None
    data = [index.with_name(name) for name in entry[1].values()]
    return data if all(map(intact, (index, *data))) else None


def valid_entries(cache_dir: Path, source_dir: Path, stamp_of: StampOf, version: str,
                  suffix: str = ".nbi") -> dict[Path, list[Path]]:
    """Valid index files of ``cache_dir`` (names ending in ``suffix``) for the sources in
    ``source_dir`` -> the data files they name."""
    found = {}
    for index in sorted(cache_dir.glob(f"*{suffix}")) if cache_dir.is_dir() else ():
        data = valid_entry(index, source_dir, stamp_of, version)
        if data is not None:
            found[index] = data
    return found


def copy_atomic(source: Path, target: Path) -> None:
    """Copy one file so that a concurrent reader sees the old or the new file, never a part."""
    tmp = target.with_name(f"{target.name}.tmp.{uuid.uuid4().hex[:12]}")
    try:
        shutil.copyfile(source, tmp)
        os.replace(tmp, target)
    finally:
        tmp.unlink(missing_ok=True)


def seed(shipped: Path, cache_dir: Path, source_dir: Path, stamp_of: StampOf, version: str,
         suffix: str, intact: Callable[[Path], bool] = Path.is_file) -> int:
    """Copy the valid shipped entries of ``shipped`` into ``cache_dir`` where the cache's own
    index of the same function is not valid (missing, stale, damaged); data files first, the
    index last. Returns the number of indices copied."""
    copied = 0
    for index in sorted(shipped.glob(f"*{suffix}")) if shipped.is_dir() else ():
        mine = cache_dir / index.name
        if mine.is_file() and mine.read_bytes() == index.read_bytes():
            continue  # seeded before
        own = read_index(mine, version)
        if own is not None and own[0] == stamp_of(source_of(index, source_dir)):
            continue  # the cache's own index is valid (and may hold more signatures)
        data = valid_entry(index, source_dir, stamp_of, version, intact)
        if data is None:
            continue
        for path in (*data, index):
            copy_atomic(path, cache_dir / path.name)
        copied += 1
    return copied

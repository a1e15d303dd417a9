"""Content stamp of a flexarm source file and of the flexarm modules it imports.

A compiled numba kernel embeds the kernels and global constants it reaches through its module's
imports, so a stamp that is to invalidate it must cover those modules too. :func:`source_stamp`
is the SHA-256 over the contents of one file and of every flexarm module reachable from it
through *top-level* imports (lines ``import …`` / ``from … import …`` at column 0; imports
inside functions are not seen by a kernel's globals and do not count). Contents, not file
times: the stamp of a file copied by ``pip install`` equals the stamp of its source in the
checkout, so kernels compiled when the wheel was built stay valid once installed.

Imports are read with a regular expression, not :mod:`ast` (about 20× faster; the closure is
computed at import time for every kernel module: ~8 ms of CPU for all of flexarm's): a matching
line inside a docstring only makes the stamp stricter; an indented top-level import (inside
``if``/``try``) is not seen — tests/test_source_stamp.py checks against ``ast`` that flexarm
has none but under ``if TYPE_CHECKING:`` (never run). Only the imported module itself counts,
not its parent packages' ``__init__`` (they would pull in the whole package). Nothing here
imports numba or flexarm.
"""

from __future__ import annotations

import functools
import hashlib
import os
import re
from collections.abc import Iterable, Sequence
from pathlib import Path

#: a top-level import statement: ``from <module> import <names>`` or ``import <modules>``
_IMPORT = re.compile(rb"\n(?:from[ \t]+(\.*[\w.]*)[ \t]+import[ \t]+(\([^)]*\)|[^\n]*)"
                     rb"|import[ \t]+([^\n]*))")
_NAME = re.compile(rb"[A-Za-z_]\w*(?:\.\w+)*")
_COMMENT = re.compile(rb"#[^\n]*")


def _names(text: bytes) -> list[str]:
    """The imported names of ``a.b as c, d`` (aliases dropped, comments and parentheses too)."""
    words = _NAME.findall(_COMMENT.sub(b"", text))
    return [w.decode() for i, w in enumerate(words)
            if w != b"as" and (i == 0 or words[i - 1] != b"as")]


def _module_file(base: Path, parts: Sequence[str]) -> Path | None:
    """``base/a/b.py`` or ``base/a/b/__init__.py`` for parts ``(a, b)``, if it exists."""
    path = base.joinpath(*parts)
    for candidate in ((path.with_name(path.name + ".py"),) if parts else ()) + (path / "__init__.py",):
        if candidate.is_file():
            return candidate
    return None


@functools.lru_cache(maxsize=None)
def _contents(path: Path) -> bytes:
    """The bytes of ``path``, read once per process (:func:`forget` reads again)."""
    return path.read_bytes()


def forget() -> None:
    """Drop what this process read (for a caller that edits sources and stamps again)."""
    _contents.cache_clear()
    _imported_files.cache_clear()
    _file_digest.cache_clear()


def imported_files(path: Path, roots: Sequence[Path], package: str = "flexarm") -> frozenset[Path]:
    """The files of the ``package`` modules that ``path`` imports at top level (not
    transitively). ``roots``: the folders ``package.<name>`` resolves in (its ``__path__``);
    relative imports resolve beside ``path``. ``from M import a`` counts ``M.a`` when that is a
    module, else ``M`` itself (where ``a`` is defined)."""
    return _imported_files(path, tuple(roots), package)


@functools.lru_cache(maxsize=None)
def _imported_files(path: Path, roots: tuple[Path, ...], package: str) -> frozenset[Path]:
    found: set[Path] = set()
    for hit in _IMPORT.finditer(b"\n" + _contents(path)):
        module, names, plain = hit.groups()
        if plain is not None:  # import a.b, c as d
            targets = [(0, n.split("."), []) for n in _names(plain)]
        else:
            dots = len(module) - len(module.lstrip(b"."))
            rest = module[dots:].decode()
            targets = [(dots, rest.split(".") if rest else [], _names(names))]
        for level, parts, words in targets:
            if level:
                bases = [path.parents[level - 1]]
            elif parts[0] == package:
                bases, parts = list(roots), parts[1:]
            else:
                continue
            for base in bases:
                subs = [_module_file(base, [*parts, w]) for w in words]
                found.update(f for f in subs if f is not None)
                if not words or None in subs:
                    own = _module_file(base, parts)
                    if own is not None:
                        found.add(own)
    found.discard(path)
    return frozenset(found)


def import_closure(path: Path, roots: Sequence[Path], package: str = "flexarm") -> set[Path]:
    """``path`` and every ``package`` file reachable from it through top-level imports."""
    seen, todo = {path}, [path]
    while todo:
        for other in imported_files(todo.pop(), roots, package):
            if other not in seen:
                seen.add(other)
                todo.append(other)
    return seen


def digest(files: Iterable[Path]) -> str:
    """SHA-256 (hex) over the contents of ``files``, independent of their names and order."""
    parts = sorted(_file_digest(f) for f in files)
    return hashlib.sha256(b"".join(parts)).hexdigest()


@functools.lru_cache(maxsize=None)
def _file_digest(path: Path) -> bytes:
    return hashlib.sha256(_contents(path)).digest()


def source_stamp(path: str | os.PathLike, roots: Sequence[str | os.PathLike],
                 package: str = "flexarm") -> str:
    """The stamp of ``path``: :func:`digest` of its :func:`import_closure` (64 hex digits)."""
    resolved = tuple(Path(r).resolve() for r in roots)
    return digest(import_closure(Path(path).resolve(), resolved, package))

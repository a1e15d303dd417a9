"""Where numba caches flexarm's compiled kernels, and when a cached kernel is valid.

:func:`register` puts :class:`FlexarmLocator` first in numba's list of cache locators; it
handles the kernels whose module is ``flexarm.*`` (every other package keeps numba's own
locators). For those kernels:

- **stamp**: :func:`flexarm._source_stamp.source_stamp` — SHA-256 over the kernel's source file
  and every flexarm module it imports (transitively), so editing a callee in another module
  recompiles its callers, and a file copied by ``pip install`` keeps the stamp it had when the
  wheel was built (numba's own stamp covers one file only; before numba 0.6x it was the file's
  modification time, which ``pip install`` resets);
- **place**: ``$NUMBA_CACHE_DIR/<folder>_<hash>`` when ``NUMBA_CACHE_DIR`` is set (empty-cache
  measurements); in a source checkout (editable install) the ``__pycache__`` beside the source,
  as numba does; installed from a wheel, the user cache ``$XDG_CACHE_HOME/flexarm/numba/
  <folder>_<hash>`` (default ``~/.cache/flexarm/numba``), never site-packages. There the
  kernels the wheel ships (``__pycache__`` beside the installed sources, see setup.py) are
  copied in, once, for every function whose own cached entry is missing or stale, if their
  bytes match the SHA-256 the installer recorded (the wheel's ``RECORD``): a damaged file is
  not copied (numba would fail loading it), its kernel compiles instead.

numba looks an entry up by signature, CPU name and CPU features, and drops an index written by
another numba version: on another CPU or numba version a shipped kernel is simply not found and
compiles on its first call (saved in the user cache), as without shipped kernels. When the cache
folder cannot be written this locator steps aside and numba's own locators apply.
"""

from __future__ import annotations

import base64
import functools
import hashlib
import importlib.metadata
import os
import sys
from pathlib import Path

import numba
from numba.core import caching, config

from ._kernel_files import seed
from ._source_stamp import source_stamp

#: the folders ``flexarm.<name>`` resolves in (``flexarm.__path__``), set by :func:`register`
_ROOTS: tuple[Path, ...] = ()
#: the user cache of an installed flexarm (None in a checkout), set by :func:`register`
_USER_CACHE: Path | None = None
#: the package whose kernels this locator handles (tests use a toy package)
_PACKAGE = "flexarm"
#: index files of this interpreter (``….py311.nbi``)
INDEX_SUFFIX = ".py%d%d%s.nbi" % (*sys.version_info[:2], getattr(sys, "abiflags", ""))


def stamp_of(path: str | os.PathLike) -> str:
    """The stamp of one flexarm source file (see :mod:`flexarm._source_stamp`); computed once
    per file and process (every kernel of a module asks for it at import)."""
    return _stamp(os.fspath(path), _ROOTS, _PACKAGE)


@functools.lru_cache(maxsize=None)
def _stamp(path: str, roots: tuple[Path, ...], package: str) -> str:
    return source_stamp(path, roots, package)


def cache_folder(py_file: str | os.PathLike) -> Path:
    """Where the kernels of ``py_file`` are cached (the rules of this module's docstring)."""
    subpath = caching._CacheLocator.get_suitable_cache_subpath(py_file)  # <folder>_<sha1>
    if config.CACHE_DIR:
        return Path(config.CACHE_DIR) / subpath
    if _USER_CACHE is None:
        return Path(os.path.dirname(py_file)) / "__pycache__"  # as numba's in-tree locator
    return _USER_CACHE / subpath


def location() -> str:
    """Where this process caches flexarm's kernels, for messages."""
    if config.CACHE_DIR:
        return config.CACHE_DIR
    return str(_USER_CACHE) if _USER_CACHE else "the __pycache__ folders beside the flexarm sources"


@functools.lru_cache(maxsize=None)
def _recorded() -> dict[Path, str]:
    """The installed files of the package -> their SHA-256 as its ``RECORD`` states it."""
    try:
        files = importlib.metadata.distribution(_PACKAGE).files or ()
    except importlib.metadata.PackageNotFoundError:
        return {}
    return {Path(f.locate()).resolve(): f.hash.value for f in files
            if f.hash is not None and f.hash.mode == "sha256"}


def intact(path: Path) -> bool:
    """Whether ``path`` holds the bytes the installer recorded for it."""
    expected = _recorded().get(path.resolve())
    if expected is None or not path.is_file():
        return False
    digest = base64.urlsafe_b64encode(hashlib.sha256(path.read_bytes()).digest()).rstrip(b"=")
    return digest.decode() == expected


@functools.lru_cache(maxsize=None)
def _seeded(source_dir: Path, cache_dir: Path) -> int:
    """Copy the shipped kernels of ``source_dir`` into ``cache_dir`` (once per process)."""
    return seed(source_dir / "__pycache__", cache_dir, source_dir, stamp_of, numba.__version__,
                INDEX_SUFFIX, intact)


class FlexarmLocator(caching._CacheLocator):
    """numba cache locator of flexarm's kernels (content stamp over the import closure)."""

    def __init__(self, py_func, py_file: str) -> None:
        self._py_file = py_file
        self._lineno = py_func.__code__.co_firstlineno
        self._cache_path = str(cache_folder(py_file))

    def get_cache_path(self) -> str:
        return self._cache_path

    def get_source_stamp(self) -> str:
        return stamp_of(self._py_file)

    def get_disambiguator(self) -> str:
        return str(self._lineno)

    @classmethod
    def from_function(cls, py_func, py_file: str):
        """A locator for a ``flexarm.*`` kernel whose cache folder is writable, else None."""
        if not _ROOTS or not str(getattr(py_func, "__module__", "")).startswith(_PACKAGE + ".") \
                or not os.path.isfile(py_file):
            return None
        self = cls(py_func, py_file)
        try:
            self.ensure_cache_path()
            if _USER_CACHE is not None and not config.CACHE_DIR:
                _seeded(Path(py_file).resolve().parent, Path(self._cache_path))
        except OSError:
            return None
        return self


def register(roots, user_cache: Path | None, package: str = "flexarm") -> None:
    """Use :class:`FlexarmLocator` first for the kernels of ``package``: ``roots`` are the
    folders of its ``__path__``; ``user_cache`` the cache folder of an installed package (None
    in a checkout: ``__pycache__`` beside the sources)."""
    global _ROOTS, _USER_CACHE, _PACKAGE
    _ROOTS, _USER_CACHE, _PACKAGE = tuple(Path(r).resolve() for r in roots), user_cache, package
    impl = getattr(caching, "CacheImpl", None) or caching._CacheImpl  # numba < 0.61: _CacheImpl
    if FlexarmLocator not in impl._locator_classes:
        impl._locator_classes.insert(0, FlexarmLocator)


def _register_flexarm() -> None:
    """Register for flexarm itself (on import: see flexarm/__init__.py)."""
    import flexarm

    register(flexarm.__path__, flexarm.KERNEL_CACHE)


_register_flexarm()

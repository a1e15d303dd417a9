"""Run a function once a given module has been imported, without importing it now.

``import flexarm`` must not import numba (1 s), yet numba's cache locators must be set before
the first flexarm kernel is decorated: :func:`call_after_import` runs the callback right away
when the module is already loaded, else as soon as its import finishes (a one-shot finder on
``sys.meta_path`` that wraps the module's loader).
"""

from __future__ import annotations

import importlib.abc
import importlib.machinery
import importlib.util
import sys
from collections.abc import Callable
from types import ModuleType

Callback = Callable[[ModuleType], None]


class _Loader(importlib.abc.Loader):
    """The module's own loader, then the callback."""

    def __init__(self, loader, callback: Callback) -> None:
        self._loader, self._callback = loader, callback

    def create_module(self, spec):
        return self._loader.create_module(spec)

    def exec_module(self, module: ModuleType) -> None:
        self._loader.exec_module(module)
        self._callback(module)

    def __getattr__(self, name: str):  # get_source, get_code, … of the wrapped loader
        return getattr(self._loader, name)


class _Finder(importlib.abc.MetaPathFinder):
    """Finds ``name`` with the other finders once, and wraps its loader."""

    def __init__(self, name: str, callback: Callback) -> None:
        self.name, self.callback = name, callback

    def find_spec(self, fullname, path, target=None):
        if fullname != self.name:
            return None
        sys.meta_path.remove(self)
        spec = importlib.util.find_spec(fullname)
        if spec is not None and spec.loader is not None:
            spec.loader = _Loader(spec.loader, self.callback)
        return spec


def call_after_import(name: str, callback: Callback) -> None:
    """``callback(module)`` once ``name`` is imported (now if it already is)."""
    if name in sys.modules:
        callback(sys.modules[name])
    elif not any(isinstance(f, _Finder) and f.name == name for f in sys.meta_path):
        sys.meta_path.insert(0, _Finder(name, callback))

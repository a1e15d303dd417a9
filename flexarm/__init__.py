"""flexarm — kinematic and dynamic analysis of flexible serial manipulators.

The installed distribution has one top-level import name, ``flexarm``:
``flexarm.pipeline`` (the core library and the runner), ``flexarm.plugins`` (the built-in
plugins) and ``flexarm.configs`` (the Hydra configs, package data). In a source checkout the
folders ``pipeline/``, ``plugins/`` and ``configs/`` sit at the repository root beside this
package; ``__path__`` is extended to the root so the same names import from the checkout.
"""

from __future__ import annotations

from pathlib import Path as _Path

_ROOT = _Path(__file__).resolve().parent.parent
if (_ROOT / "pipeline" / "__init__.py").is_file() and (_ROOT / "pyproject.toml").is_file():
    __path__.append(str(_ROOT))  # source checkout: flexarm.pipeline -> <root>/pipeline

from flexarm.pipeline import __version__  # noqa: E402

__all__ = ["__version__"]

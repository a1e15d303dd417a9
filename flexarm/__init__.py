"""flexarm — kinematic and dynamic analysis of flexible serial manipulators.

The installed distribution has one top-level import name, ``flexarm``:
``flexarm.pipeline`` (the core library and the runner), ``flexarm.plugins`` (the built-in
plugins) and ``flexarm.configs`` (the Hydra configs, package data). In a source checkout the
folders ``pipeline/``, ``plugins/`` and ``configs/`` sit at the repository root beside this
package; ``__path__`` is extended to the root so the same names import from the checkout.

The Python API (see :mod:`flexarm.api` and docs/configs.md, "Python API")::

    import flexarm
    robot = flexarm.build_robot("puma560")                     # RobotModel
    track = flexarm.solve_ik("puma560", "stepped_shaft")       # IKTrack (q, residual, …)
    path = flexarm.run(["robot=puma560", "task=stepped_shaft"], "out/puma")
    with flexarm.open_result(path) as res:
        q = res["/kinematics/q"]

numba's compiled kernels (:mod:`flexarm._kernel_cache`, registered before the first kernel
is defined): in a checkout cached in ``__pycache__`` beside the sources; installed, under the
user's cache folder (``$XDG_CACHE_HOME/flexarm/numba``, default ``~/.cache/flexarm/numba``),
never in site-packages; ``NUMBA_CACHE_DIR`` overrides both. A cached kernel is valid while its
module and every flexarm module it imports are unchanged (a content stamp), so a wheel built by
``make wheel`` ships the kernels it compiled: they are copied into the user cache on first use,
and a first run on the same CPU model with the same numba compiles nothing (elsewhere: about
2 min of CPU for the default job, once).
"""

from __future__ import annotations

import os as _os
import signal as _signal
import sys as _sys
from pathlib import Path as _Path

from ._after_import import call_after_import as _call_after_import


def _interrupted_while_starting(signum, frame) -> None:  # noqa: ARG001
    """SIGINT while the ``flexarm`` command imports its libraries: one line, exit 130 (the
    CLI hands SIGINT back to Python before it checks or runs anything)."""
    _os.write(2, b"flexarm: interrupted (SIGINT) while starting; nothing was run.\n")
    _os._exit(130)


if _Path(_sys.argv[0] if _sys.argv else "").name == "flexarm" \
        and _signal.getsignal(_signal.SIGINT) is _signal.default_int_handler:
    _signal.signal(_signal.SIGINT, _interrupted_while_starting)

_ROOT = _Path(__file__).resolve().parent.parent
CHECKOUT = (_ROOT / "pipeline" / "__init__.py").is_file() and (_ROOT / "pyproject.toml").is_file()
if CHECKOUT:
    __path__.append(str(_ROOT))  # source checkout: flexarm.pipeline -> <root>/pipeline


#: numba's cache of flexarm's kernels when installed (None in a checkout: ``__pycache__``)
KERNEL_CACHE = None if CHECKOUT else \
    _Path(_os.environ.get("XDG_CACHE_HOME") or _Path.home() / ".cache") / "flexarm" / "numba"


def _use_flexarm_cache_locator(_caching) -> None:
    """numba's cache locator for flexarm's kernels: importing the module registers it."""
    import flexarm._kernel_cache  # noqa: F401


_call_after_import("numba.core.caching", _use_flexarm_cache_locator)  # before any kernel

from flexarm.pipeline import __version__  # noqa: E402
from flexarm.pipeline.errors import ConfigError, FlexarmError, StageError  # noqa: E402

from .api import Result, build_robot, compose, open_result, plan, run, solve_ik  # noqa: E402

__all__ = ["__version__", "ConfigError", "FlexarmError", "StageError", "Result", "build_robot",
           "compose", "open_result", "plan", "run", "solve_ik"]

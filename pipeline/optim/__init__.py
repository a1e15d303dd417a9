"""LP and QP solvers. ``linprog`` is the one LP entry point with SciPy's arguments (methods
``simplex``, ``karmarkar``, ``highs``); the lower-level :func:`.simplex.linprog` stays for its
compiled callers."""

from .lp import LinprogResult, linprog, read_lp

__all__ = ["LinprogResult", "linprog", "read_lp"]

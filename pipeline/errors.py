"""Error types of flexarm.

Every mistake a user can make (a bad config value, an unknown plugin name, an unreachable
target) raises a :class:`FlexarmError` subclass whose message is one paragraph naming the
problem and the fix. The CLI prints that paragraph and exits with a non-zero code instead of
showing a traceback.
"""

from __future__ import annotations


class FlexarmError(Exception):
    """Base class of all user-facing errors (printed without a traceback by the CLI)."""


class ConfigError(FlexarmError):
    """A config value is missing, malformed or inconsistent (rejected before any stage runs)."""


class ModelError(FlexarmError):
    """A robot or structure model cannot be built from its description."""


class PluginNotFound(ConfigError):
    """A plugin name is unknown; the message lists the available names."""


class StageError(FlexarmError):
    """A stage failed while running (the result file is then marked ``status=failed``)."""


class SolverError(FlexarmError):
    """A numerical method cannot handle its input (e.g. Cholesky on an indefinite matrix)."""

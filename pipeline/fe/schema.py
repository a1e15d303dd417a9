"""Strict keys of structure files, on the project's schema checker.

Structure YAML files are small, hand-written and easy to mistype (``suports:``), and a dropped
key silently changes the physics (no supports = a free structure with 0 Hz "frequencies").
:func:`check_keys` refuses every key a schema does not list with the closest accepted key
(:func:`pipeline.schema.check_keys`); keys that other FE programs know but flexarm does not
implement (``releases``, ``rotary_inertia``) are refused with the reason.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from typing import Any

from ..errors import ConfigError
from ..schema import check_keys as _check_keys

#: keys refused with an explanation instead of a suggestion
NOT_SUPPORTED = {"releases": "member end releases are not supported (model a hinge as a joint "
                             "of a generated structure or split the frame)",
                 "rotary_inertia": "give rotary inertia as masses[].inertia (3 principal values "
                                   "or a 3×3 tensor, kg·m²)"}


def check_keys(cfg: Any, allowed: Iterable[str], key: str) -> None:
    """Raise :class:`ConfigError` if mapping ``cfg`` has a key outside ``allowed``.

    Args:
        cfg: the mapping to check (anything else is left to the caller's own checks).
        allowed: the accepted keys; key: dotted config path of ``cfg`` for the message.
    """
    if not isinstance(cfg, Mapping):
        return
    for name, why in NOT_SUPPORTED.items():
        if name in cfg and name not in allowed:
            raise ConfigError(f"{key}.{name}: not supported; {why}.")
    _check_keys(cfg, allowed, key)

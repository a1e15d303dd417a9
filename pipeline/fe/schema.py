"""Strict keys of structure files: an unknown key is refused with a suggestion.

Structure YAML files are small, hand-written and easy to mistype (``suports:``), and a dropped
key silently changes the physics (no supports = a free structure with 0 Hz "frequencies").
:func:`check_keys` refuses every key a schema does not list, names the closest accepted key
("did you mean") and lists them all.
"""

from __future__ import annotations

import difflib
from collections.abc import Iterable, Mapping
from typing import Any

from ..errors import ConfigError


def check_keys(cfg: Any, allowed: Iterable[str], key: str, hint: str = "") -> None:
    """Raise :class:`ConfigError` if mapping ``cfg`` has a key outside ``allowed``.

    Args:
        cfg: the mapping to check (anything else is left to the caller's own checks).
        allowed: the accepted keys.
        key: dotted config path of ``cfg`` used in the message (e.g. ``structure``).
        hint: an optional sentence appended to the message (e.g. why a key was removed).
    """
    if not isinstance(cfg, Mapping):
        return
    accepted = sorted(allowed)
    for name in cfg:
        if str(name) in accepted:
            continue
        lower = {a.lower(): a for a in accepted}
        close = difflib.get_close_matches(str(name).lower(), list(lower), n=1, cutoff=0.6)
        guess = f" Did you mean {lower[close[0]]!r}?" if close else ""
        raise ConfigError(f"{key}.{name}: unknown key.{guess} Accepted keys of {key}: "
                          f"{', '.join(accepted)}.{(' ' + hint) if hint else ''}")

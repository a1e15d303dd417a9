"""Typed options of the modal stage, parsed once from the ``modal`` config block.

``modal`` keys (defaults here, nowhere else)::

    modal:
      n_modes: 6              # modes per configuration
      max_configs: null       # null = every task sample; an int subsamples evenly
      method: auto            # auto | dense | sparse
      compliance: true        # 6×6 tool compliance per configuration (/modal/compliance)
      node_modes: false       # also the shapes at every node
      free: false             # free vibration (no supports; no compliance/FRF)
      frf: null               # or {f_min, f_max, n_frequencies, damping_ratio, residual}

:func:`modal_options` refuses unknown keys (with a suggestion) and bad values (ConfigError).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, fields
from typing import Any

from ..errors import ConfigError
from .modal import METHODS
from .response import FRFOptions
from .schema import check_keys


@dataclass(frozen=True)
class ModalOptions:
    """The modal stage's options (see the module docstring)."""

    n_modes: int = 6
    max_configs: int | None = None
    method: str = "auto"
    compliance: bool = True
    node_modes: bool = False
    free: bool = False
    frf: FRFOptions | None = None


def _positive_int(value: Any, key: str, allow_none: bool = False) -> int | None:
    if value is None and allow_none:
        return None
    if not isinstance(value, int) or isinstance(value, bool) or value < 1:
        raise ConfigError(f"{key}: expected {'null or ' if allow_none else ''}a positive integer, "
                          f"got {value!r}.")
    return value


def modal_options(cfg: Mapping[str, Any] | None) -> ModalOptions:
    """``modal`` config block → :class:`ModalOptions` (ConfigError naming the bad key)."""
    cfg = dict(cfg or {})
    check_keys(cfg, [f.name for f in fields(ModalOptions)], "modal")
    if cfg.get("method", "auto") not in METHODS:
        raise ConfigError(f"modal.method: {cfg['method']!r} is not one of {list(METHODS)}.")
    for flag in ("compliance", "node_modes", "free"):
        if flag in cfg and not isinstance(cfg[flag], bool):
            raise ConfigError(f"modal.{flag}: expected true or false, got {cfg[flag]!r}.")
    frf = cfg.get("frf")
    if frf is not None:
        if not isinstance(frf, Mapping):
            raise ConfigError(f"modal.frf: expected null or a mapping, got {frf!r}.")
        check_keys(frf, [f.name for f in fields(FRFOptions)], "modal.frf")
        try:
            frf = FRFOptions(**{k: (float(v) if k in ("f_min", "f_max", "damping_ratio")
                                    and v is not None else v) for k, v in frf.items()})
        except (TypeError, ValueError) as exc:
            raise ConfigError(f"modal.frf: {exc}") from None
    return ModalOptions(n_modes=_positive_int(cfg.get("n_modes", 6), "modal.n_modes"),
                        max_configs=_positive_int(cfg.get("max_configs"), "modal.max_configs",
                                                  allow_none=True),
                        method=str(cfg.get("method", "auto")),
                        compliance=cfg.get("compliance", True),
                        node_modes=cfg.get("node_modes", False), free=cfg.get("free", False),
                        frf=frf)

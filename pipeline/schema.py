"""Strict config schemas: typed dataclasses parsed from config mappings, checked once.

A schema is a (frozen) dataclass whose fields carry their type hints and, optionally, a range in
``field(metadata=...)``. :func:`parse` turns a config node (mapping or ``None``) into an
instance: unknown keys are refused with a "did you mean" and the list of accepted keys; values
are checked against their type (``bool`` is not an ``int``, an ``int`` is accepted for a
``float``), ``Literal`` choices and ranges. Every message names the dotted key, the bad value and
what is accepted, so the CLI can print it as a user mistake (exit 2).

Supported field types: ``bool``, ``int``, ``float``, ``str``, ``Literal[...]``, ``X | None``,
``tuple[X, ...]`` / ``list[X]``, ``dict[str, X]`` (named entries, e.g. ``link_masses``), nested
schema dataclasses and ``Any`` (passed through). Ranges sit beside each field
(``field(metadata=at_least(1))``); a range on a tuple or dict field applies to every entry.

Example::

    @dataclass(frozen=True)
    class ModalOptions:
        n_modes: int = field(default=6, metadata=at_least(1))

    parse(ModalOptions, {"n_mode": 8}, "modal")
    # ConfigError: modal.n_mode: unknown key (did you mean 'n_modes'?); accepted keys: n_modes.
"""

from __future__ import annotations

import dataclasses
import difflib
import math
import types
import typing
from collections.abc import Iterable, Mapping
from typing import Any, Literal, TypeVar, Union

from .errors import ConfigError

T = TypeVar("T")


def at_least(low: float, finite: bool = False) -> dict[str, Any]:
    """Field metadata: value ≥ ``low`` (and not ∞ when ``finite``)."""
    return {"min": low, "finite": finite}


def greater_than(low: float, finite: bool = False) -> dict[str, Any]:
    """Field metadata: value > ``low`` (and not ∞ when ``finite``)."""
    return {"min": low, "exclusive": True, "finite": finite}


def between(low: float, high: float) -> dict[str, Any]:
    """Field metadata: ``low`` ≤ value ≤ ``high``."""
    return {"min": low, "max": high}


def range_text(meta: Mapping[str, Any]) -> str:
    """The accepted range of field metadata in words (``"≥ 1"``, ``"> 0"``, ``"in [0, 9]"``,
    ``"finite and > 0"``)."""
    low, high = meta.get("min"), meta.get("max")
    if low is not None and high is not None:
        return f"in [{low}, {high}]"
    finite = "finite and " if meta.get("finite") else ""
    if low is not None:
        return f"{finite}{'>' if meta.get('exclusive') else '≥'} {low}"
    return f"≤ {high}" if high is not None else "any value"


def did_you_mean(key: str, accepted: Iterable[str]) -> str:
    """`` (did you mean 'x'?)`` for the closest accepted name, or ``""``."""
    close = difflib.get_close_matches(str(key), [str(a) for a in accepted], n=1, cutoff=0.6)
    return f" (did you mean {close[0]!r}?)" if close else ""


def check_keys(node: Any, accepted: Iterable[str], where: str,
               refused: Mapping[str, str] | None = None) -> None:
    """Refuse keys of the mapping ``node`` not in ``accepted`` (keys starting with ``_`` are
    Hydra's), naming the closest accepted key; a key of ``refused`` (key → why) that is not
    accepted is refused with its reason instead (e.g. a key other programs know). A ``node``
    that is not a mapping is left to the caller's own type check.

    Raises:
        ConfigError: ``<where>.<key>: unknown key (did you mean 'x'?); accepted keys: …``.
    """
    if not isinstance(node, Mapping):
        return
    accepted = sorted(set(accepted))
    prefix = f"{where}." if where else ""
    for key in node:
        if str(key).startswith("_") or key in accepted:
            continue
        if refused and key in refused:
            raise ConfigError(f"{prefix}{key}: not supported; {refused[key]}.")
        raise ConfigError(f"{prefix}{key}: unknown key{did_you_mean(key, accepted)}; accepted "
                          f"keys: {', '.join(accepted)}.")


def _describe(tp: Any) -> str:
    origin = typing.get_origin(tp)
    if origin is Literal:
        return " | ".join(repr(a) for a in typing.get_args(tp))
    if origin in (Union, types.UnionType):
        return " or ".join("null" if a is type(None) else _describe(a) for a in typing.get_args(tp))
    if origin in (tuple, list):
        return f"a list of {_describe(typing.get_args(tp)[0])}"
    if origin is dict:
        return f"a mapping name: {_describe(typing.get_args(tp)[1])}"
    if dataclasses.is_dataclass(tp):
        return f"a mapping with keys {', '.join(f.name for f in dataclasses.fields(tp))}"
    return {bool: "true or false", int: "an integer", float: "a number", str: "a string",
            Any: "any value"}.get(tp, getattr(tp, "__name__", str(tp)))


def _bad(where: str, value: Any, tp: Any) -> ConfigError:
    return ConfigError(f"{where}: expected {_describe(tp)}, got {value!r}.")


def _value(tp: Any, value: Any, where: str) -> Any:
    """``value`` checked and converted to the field type ``tp``."""
    if tp is Any:
        return value
    origin = typing.get_origin(tp)
    if origin in (Union, types.UnionType):
        args = typing.get_args(tp)
        if value is None and type(None) in args:
            return None
        options = [a for a in args if a is not type(None)]
        if len(options) == 1:  # X | None: X's own message is the most precise
            return _value(options[0], value, where)
        for arg in options:
            try:
                return _value(arg, value, where)
            except ConfigError:
                continue
        raise _bad(where, value, tp)
    if origin is Literal:
        choices = typing.get_args(tp)
        if value in choices:
            return value
        raise ConfigError(f"{where}: unknown value {value!r}; accepted: {list(choices)}"
                          f"{did_you_mean(value, map(str, choices))}.")
    if origin in (tuple, list):
        if isinstance(value, (str, bytes, Mapping)) or not isinstance(value, Iterable):
            raise _bad(where, value, tp)
        item = typing.get_args(tp)[0]
        return tuple(_value(item, v, f"{where}[{k}]") for k, v in enumerate(value))
    if origin is dict:
        if not isinstance(value, Mapping):
            raise _bad(where, value, tp)
        item = typing.get_args(tp)[1]
        return {str(k): _value(item, v, f"{where}.{k}") for k, v in value.items()}
    if dataclasses.is_dataclass(tp):
        return parse(tp, value, where)
    if tp is bool:
        if isinstance(value, bool):
            return value
    elif tp is int:
        if isinstance(value, int) and not isinstance(value, bool):
            return value
    elif tp is float:
        if isinstance(value, (int, float)) and not isinstance(value, bool):
            return float(value)
    elif tp is str:
        if isinstance(value, str):
            return value
    elif isinstance(value, tp):
        return value
    raise _bad(where, value, tp)


SIMPLE_TYPES = (bool, int, float, str)


def _is_simple(tp: Any) -> bool:
    origin = typing.get_origin(tp)
    if origin in (Union, types.UnionType):
        return all(a is type(None) or _is_simple(a) for a in typing.get_args(tp))
    return tp in SIMPLE_TYPES or origin is Literal


def checked_value(tp: Any, value: Any, where: str) -> Any:
    """``value`` checked against a type hint when it is a simple one (bool, int, float, str,
    Literal, their unions with None); any other hint passes the value through unchanged."""
    return _value(tp, value, where) if _is_simple(tp) else value


def check_range(value: Any, meta: Mapping[str, Any], where: str) -> None:
    """Refuse a number (or each number of a tuple) outside the range of field metadata
    ``meta`` (``min``, ``exclusive``, ``max``); ``None`` and non-numbers pass."""
    if isinstance(value, tuple):
        for k, v in enumerate(value):
            check_range(v, meta, f"{where}[{k}]")
        return
    if isinstance(value, dict):
        for k, v in value.items():
            check_range(v, meta, f"{where}.{k}")
        return
    if value is None or isinstance(value, bool) or not isinstance(value, (int, float)):
        return
    low, high = meta.get("min"), meta.get("max")
    if low is None and high is None:
        return
    below = low is not None and not (value > low if meta.get("exclusive") else value >= low)
    above = (high is not None and not value <= high) or (
        meta.get("finite", False) and not math.isfinite(value))
    if below or above:   # NaN is outside every range
        raise ConfigError(f"{where}: must be {range_text(meta)}, got {value!r}.")


def parse(cls: type[T], node: Mapping[str, Any] | None, where: str) -> T:
    """An instance of the schema dataclass ``cls`` from the config ``node``.

    Args:
        node: the config mapping (``None``: all defaults); keys starting with ``_`` are ignored.
        where: dotted key of ``node`` in the config, for messages (e.g. ``"transient"``).

    Raises:
        ConfigError: unknown key, missing required key, wrong type, choice or range.
    """
    node = {} if node is None else node
    if not isinstance(node, Mapping):
        raise _bad(where, node, cls)
    fields = {f.name: f for f in dataclasses.fields(cls) if f.init}
    prefix = f"{where}." if where else ""
    check_keys(node, fields, where)
    hints = typing.get_type_hints(cls)
    values = {}
    for name, f in fields.items():
        key = f"{prefix}{name}"
        if name not in node:
            if f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING:
                raise ConfigError(f"{key}: required key missing ({_describe(hints[name])}).")
            continue
        values[name] = _value(hints[name], node[name], key)
        check_range(values[name], f.metadata, key)
    return cls(**values)


def defaults(cls: type) -> dict[str, Any]:
    """The default value of every field of ``cls`` (for docs and the config-consistency test)."""
    out = {}
    for f in dataclasses.fields(cls):
        if f.default is not dataclasses.MISSING:
            out[f.name] = f.default
        elif f.default_factory is not dataclasses.MISSING:
            out[f.name] = f.default_factory()
    return out

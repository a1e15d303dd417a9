"""Strict config schemas: typed dataclasses parsed from config mappings, checked once.

A schema is a (frozen) dataclass whose fields carry their type hints and, optionally, a range in
``field(metadata=...)``. :func:`parse` turns a config node (mapping or ``None``) into an
instance: unknown keys are refused with a "did you mean" and the list of accepted keys; values
are checked against their type (``bool`` is not an ``int``, an ``int`` is accepted for a
``float``), ``Literal`` choices and ranges. Every message names the dotted key, the bad value and
what is accepted, so the CLI can print it as a user mistake (exit 2).

Supported field types: ``bool``, ``int``, ``float``, ``str``, ``Literal[...]``, ``X | None``,
``tuple[X, ...]`` / ``list[X]``, ``dict[str, X]`` (named entries, e.g. ``link_masses``), nested
schema dataclasses, numeric arrays of a declared shape (``Annotated[np.ndarray, Shape(3, 3)]``,
optionally followed by checks ``(array, where) -> array``, e.g. a rotation's orthonormality) and
``Any`` (passed through). Ranges and units sit beside each field
(``field(metadata=at_least(1))``, ``greater_than(0.0, unit="m")``); a range on a tuple, dict or
array field applies to every entry. Checks across fields (limits lower ≤ upper, one value per
joint) are the schema's ``check(self, where)`` method, called by :func:`parse` after the
fields. A config key that is a Python keyword is declared ``field(metadata={"key": "from"})``;
class attributes ``REFUSED_KEYS`` (key → why a key other programs know is refused) and
``LABEL_KEY`` (the key whose value names a list entry in messages) refine the messages.
:func:`parse_kind` picks the schema of a file by its ``kind`` key, :func:`config_file` adds the
file a mistake is in to its message, :func:`unparse` turns a parsed instance back into a node.

Example::

    @dataclass(frozen=True)
    class ModalOptions:
        n_modes: int = field(default=6, metadata=at_least(1))

    parse(ModalOptions, {"n_mode": 8}, "modal")
    # ConfigError: modal.n_mode: unknown key (did you mean 'n_modes'?); accepted keys: n_modes.
"""

from __future__ import annotations

import contextlib
import dataclasses
import difflib
import functools
import math
import types
import typing
from collections.abc import Callable, Iterable, Iterator, Mapping
from typing import Annotated, Any, Literal, TypeVar, Union

import numpy as np

from .errors import ConfigError

T = TypeVar("T")


def _meta(unit: str | None, **meta: Any) -> dict[str, Any]:
    return {**meta, "unit": unit} if unit else meta


def at_least(low: float, finite: bool = False, unit: str | None = None) -> dict[str, Any]:
    """Field metadata: value ≥ ``low`` (and not ∞ when ``finite``), in ``unit``."""
    return _meta(unit, min=low, finite=finite)


def greater_than(low: float, finite: bool = False, unit: str | None = None) -> dict[str, Any]:
    """Field metadata: value > ``low`` (and not ∞ when ``finite``), in ``unit``."""
    return _meta(unit, min=low, exclusive=True, finite=finite)


def between(low: float, high: float, open_low: bool = False, open_high: bool = False,
            unit: str | None = None) -> dict[str, Any]:
    """Field metadata: ``low`` ≤ value ≤ ``high`` (``<`` on an open side), in ``unit``."""
    return _meta(unit, min=low, max=high, exclusive=open_low, exclusive_max=open_high)


def finite(unit: str | None = None) -> dict[str, Any]:
    """Field metadata: any finite value (no NaN, no ±∞), in ``unit``."""
    return _meta(unit, finite=True)


def expects(describe: Callable[[Mapping[str, Any]], str]) -> dict[str, Any]:
    """Field metadata: what the field accepts in words, from the fields parsed before it (e.g.
    ``lambda v: f"{len(v['dh'])} numbers"``), for the message of a value of the wrong type."""
    return {"expects": describe}


def unit(name: str) -> dict[str, Any]:
    """Field metadata: the value's unit only (e.g. ``"m"``, ``"deg for R joints, m for P"``)."""
    return {"unit": name}


def range_text(meta: Mapping[str, Any]) -> str:
    """The accepted range of field metadata in words (``"≥ 1"``, ``"> 0"``, ``"in [0, 9]"``,
    ``"in (-1, 0.5)"``, ``"finite and > 0"``)."""
    low, high = meta.get("min"), meta.get("max")
    if low is not None and high is not None:
        return (f"in {'(' if meta.get('exclusive') else '['}{low}, {high}"
                f"{')' if meta.get('exclusive_max') else ']'}")
    finite_ = "finite and " if meta.get("finite") else ""
    if low is not None:
        return f"{finite_}{'>' if meta.get('exclusive') else '≥'} {low}"
    if high is not None:
        return f"{finite_}{'<' if meta.get('exclusive_max') else '≤'} {high}"
    return "finite" if meta.get("finite") else "any value"


@dataclasses.dataclass(frozen=True)
class Shape:
    """Marker of an array field: ``Annotated[np.ndarray, Shape(3, 3)]`` (``None`` = any length);
    ``layout`` names the entries in messages (e.g. ``"[alpha_deg, a_m, d_m, theta_deg]"``)."""

    dims: tuple[int | None, ...]
    layout: str = ""

    def __init__(self, *dims: int | None, layout: str = "") -> None:
        object.__setattr__(self, "dims", dims)
        object.__setattr__(self, "layout", layout)

    def describe(self) -> str:
        """``"3 numbers [x, y, z]"``, ``"a 3×3 array of numbers"``, ``"a list of numbers"``."""
        lay = f" {self.layout}" if self.layout else ""
        if len(self.dims) == 1:
            return f"{self.dims[0]} numbers{lay}" if self.dims[0] else f"a list of numbers{lay}"
        if len(self.dims) == 0:
            return f"a number{lay}"
        return f"a {'×'.join('N' if d is None else str(d) for d in self.dims)} array of numbers{lay}"


def array(*dims: int | None, layout: str = "",
          checks: tuple[Callable[[np.ndarray, str], np.ndarray], ...] = ()) -> Any:
    """The type of a finite float array field of shape ``dims`` (see :class:`Shape`), each of
    ``checks`` applied after the conversion (a check returns the array, maybe normalised, or
    raises :class:`ConfigError` naming ``where``)."""
    return Annotated[np.ndarray, Shape(*dims, layout=layout), *checks]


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
    if origin is Annotated:
        shape = next((a for a in tp.__metadata__ if isinstance(a, Shape)), None)
        return shape.describe() if shape else _describe(typing.get_args(tp)[0])
    if origin is Literal:
        return " | ".join(repr(a) for a in typing.get_args(tp))
    if origin in (Union, types.UnionType):
        args = typing.get_args(tp)
        text = " or ".join(_describe(a) for a in args if a is not type(None))
        return f"{text} or null" if type(None) in args else text
    if origin in (tuple, list):
        args = typing.get_args(tp)
        if len(args) != 2 or args[1] is not Ellipsis:
            return f"a list of {len(args)} entries ({', '.join(map(_describe, args))})"
        item = _describe(args[0])
        return f"a list of ({item})" if " or " in item else f"a list of {item}"
    if origin is dict:
        item = typing.get_args(tp)[1]
        return "a mapping" if item is Any else f"a mapping name: {_describe(item)}"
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
    if origin is Annotated:
        return _annotated(tp, value, where)
    if origin in (Union, types.UnionType):
        args = typing.get_args(tp)
        if value is None and type(None) in args:
            return None
        options = [a for a in args if a is not type(None)]
        if len(options) == 1:  # X | None: X's own message is the most precise
            return _value(options[0], value, where)
        errors = []
        for arg in options:
            try:
                return _value(arg, value, where)
            except ConfigError as exc:
                errors.append((arg, exc))
        # the message of the option of the value's own kind (a list for a list) says most
        same_kind = [exc for arg, exc in errors if _is_list_type(arg) == _is_list(value)
                     and (not _is_simple(arg) or typing.get_origin(arg) is Literal)]
        raise same_kind[0] if len(same_kind) == 1 else _bad(where, value, tp)
    if origin is Literal:
        choices = typing.get_args(tp)
        if value in choices:
            return value
        raise ConfigError(f"{where}: unknown value {value!r}; accepted: {list(choices)}"
                          f"{did_you_mean(value, map(str, choices))}.")
    if origin in (tuple, list):
        if isinstance(value, (str, bytes, Mapping)) or not isinstance(value, Iterable):
            raise _bad(where, value, tp)
        args = typing.get_args(tp)
        if len(args) == 2 and args[1] is Ellipsis:
            return tuple(_value(args[0], v, _entry(where, k, args[0], v))
                         for k, v in enumerate(value))
        value = list(value)
        if len(value) != len(args):
            raise _bad(where, value, tp)
        return tuple(_value(a, v, f"{where}[{k}]") for k, (a, v) in enumerate(zip(args, value)))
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
        number = _number_text(value)
        if number is not None:
            return number
    elif tp is str:
        if isinstance(value, str):
            return value
    elif isinstance(value, tp):
        return value
    raise _bad(where, value, tp)


def _number_text(value: Any) -> float | None:
    """A number written as text (YAML 1.1 reads ``2.0e11`` as a string), else None."""
    if not isinstance(value, str):
        return None
    try:
        return float(value)
    except ValueError:
        return None


def _entry(where: str, k: int, tp: Any, value: Any) -> str:
    """The key path of list entry ``k``: ``where[k]``, with the entry's name when its schema
    declares ``LABEL_KEY`` (``structure.members[0] (upper_arm)``)."""
    label = getattr(tp, "LABEL_KEY", None) if dataclasses.is_dataclass(tp) else None
    if label and isinstance(value, Mapping) and value.get(label) is not None:
        return f"{where}[{k}] ({value[label]})"
    return f"{where}[{k}]"


def _is_list(value: Any) -> bool:
    return isinstance(value, Iterable) and not isinstance(value, (str, bytes, Mapping))


def _is_list_type(tp: Any) -> bool:
    """Whether the field type ``tp`` takes a list (a tuple/list or an array of ≥ 1 dimension)."""
    origin = typing.get_origin(tp)
    if origin is Annotated:
        shape = next((a for a in tp.__metadata__ if isinstance(a, Shape)), None)
        return bool(shape.dims) if shape else _is_list_type(typing.get_args(tp)[0])
    return origin in (tuple, list)


def _annotated(tp: Any, value: Any, where: str) -> Any:
    """An ``Annotated`` field: a finite float array of its :class:`Shape`, then its checks."""
    base, *extras = typing.get_args(tp)
    shape = next((a for a in extras if isinstance(a, Shape)), None)
    if shape is None:
        value = _value(base, value, where)
    else:
        value = _float_array(value, shape, where)
    for check in extras:
        if callable(check) and not isinstance(check, Shape):
            value = check(value, where)
    return value


def _float_array(value: Any, shape: Shape, where: str) -> np.ndarray:
    """``value`` as a float array of ``shape`` with finite entries (``bool`` entries refused)."""
    if value is None or isinstance(value, (str, bytes, Mapping, bool)):
        raise ConfigError(f"{where}: expected {shape.describe()}, got {value!r}.")
    try:
        arr = np.array(value, dtype=float)
        if any(isinstance(v, bool) for v in np.asarray(value, dtype=object).ravel()):
            raise ValueError("not a number")
    except (TypeError, ValueError):
        raise ConfigError(f"{where}: expected {shape.describe()}, got {value!r} (entries must be "
                          "plain numbers).") from None
    if arr.ndim != len(shape.dims) or any(d is not None and d != n
                                          for d, n in zip(shape.dims, arr.shape)):
        raise ConfigError(f"{where}: expected {shape.describe()}, got {value!r} (shape "
                          f"{'×'.join(map(str, arr.shape)) or 'scalar'}).")
    if not np.all(np.isfinite(arr)):
        raise ConfigError(f"{where}: NaN or infinite value in {value!r}; give finite numbers.")
    return arr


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
    if not (meta.get("min") is not None or meta.get("max") is not None or meta.get("finite")):
        return
    if isinstance(value, np.ndarray):
        value = value.tolist() if value.ndim else float(value)
    if isinstance(value, (tuple, list)):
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
        if meta.get("finite") and not math.isfinite(value):
            raise ConfigError(f"{where}: NaN or infinite value {value!r}; give a finite number"
                              f"{_in_unit(meta)}.")
        return
    below = low is not None and not (value > low if meta.get("exclusive") else value >= low)
    above = (high is not None and not (value < high if meta.get("exclusive_max")
                                       else value <= high)) or (
        meta.get("finite", False) and not math.isfinite(value))
    if below or above:   # NaN is outside every range
        raise ConfigError(f"{where}: must be {range_text(meta)}{_in_unit(meta)}, got {value!r}.")


def _in_unit(meta: Mapping[str, Any]) -> str:
    return f" ({meta['unit']})" if meta.get("unit") else ""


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
    fields = {f.metadata.get("key", f.name): f for f in dataclasses.fields(cls) if f.init}
    prefix = f"{where}." if where else ""
    check_keys(node, fields, where, getattr(cls, "REFUSED_KEYS", None))
    hints = _hints(cls)
    values = {}
    for name, f in fields.items():   # name: the config key (metadata "key", else the field's)
        key = f"{prefix}{name}"
        required = f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING
        if name not in node or (required and node[name] is None and not _nullable(hints[f.name])):
            if required:
                unit_ = f", {f.metadata['unit']}" if f.metadata.get("unit") else ""
                raise ConfigError(f"{key}: required key missing or null "
                                  f"({_describe(hints[f.name])}{unit_}); set it in "
                                  f"the config file or on the command line ({key}=...).")
            continue
        try:
            values[f.name] = _value(hints[f.name], node[name], key)
        except ConfigError as exc:
            raise _with_range(exc, f, hints[f.name], key, node[name], values) from None
        check_range(values[f.name], f.metadata, key)
    out = cls(**values)
    check = getattr(out, "check", None)
    if callable(check):
        check(where)
    return out


def _with_range(exc: ConfigError, f: dataclasses.Field, tp: Any, key: str, value: Any,
                values: Mapping[str, Any]) -> ConfigError:
    """The type error ``exc`` of field ``f`` itself (not of an entry) with what the field
    accepts: its ``expects`` text, or its range (``expected an integer ≥ 1``) and unit."""
    if not str(exc).startswith(f"{key}: expected"):
        return exc
    meta = f.metadata
    if meta.get("expects"):
        what = meta["expects"](values)
    elif _plain_number(tp) and ("min" in meta or "max" in meta):
        what = f"{_describe(_plain_number(tp))} {range_text(meta)}"
        what += " or null" if _nullable(tp) else ""
    else:
        return exc
    return ConfigError(f"{key}: expected {what}{_in_unit(meta)}, got {value!r}.")


def _plain_number(tp: Any) -> Any:
    """``int`` or ``float`` when ``tp`` is one of them (or it or None), else None."""
    args = [a for a in typing.get_args(tp) if a is not type(None)] if _nullable(tp) else [tp]
    return args[0] if len(args) == 1 and args[0] in (int, float) else None


@functools.lru_cache(maxsize=None)
def _hints(cls: type) -> dict[str, Any]:
    """The evaluated field types of the schema ``cls`` (once per class: a lattice parses
    thousands of members)."""
    return typing.get_type_hints(cls, include_extras=True)


def _nullable(tp: Any) -> bool:
    return typing.get_origin(tp) in (Union, types.UnionType) and type(None) in typing.get_args(tp)


def parse_kind(schemas: Mapping[str, type], node: Any, where: str, default: str | None = None,
               key: str = "kind") -> Any:
    """The instance of ``schemas[node[key]]`` parsed from ``node`` (``default`` when the key is
    absent); an unknown kind is refused with the known ones and a "did you mean"."""
    if not isinstance(node, Mapping):
        raise ConfigError(f"{where}: expected a mapping with {key}: "
                          f"{' | '.join(schemas)}, got {node!r}.")
    return parse(schemas[known_kind(node, schemas, where, default, key)], node, where)


def known_kind(node: Mapping, accepted: Iterable[str], where: str, default: str | None = None,
               key: str = "kind") -> str:
    """``node[key]`` (``default`` when absent) if it is one of ``accepted``; anything else (an
    unknown name, a list, a number) is refused with the accepted ones and a "did you mean"."""
    kind = node.get(key, default)
    if not isinstance(kind, str) or kind not in accepted:
        raise ConfigError(f"{where}.{key}: unknown {key} {kind!r}; accepted: "
                          f"{', '.join(accepted)}{did_you_mean(kind, accepted)}.")
    return kind


@contextlib.contextmanager
def config_file(file: str | None, group: str) -> Iterator[None]:
    """Name ``file`` (e.g. ``"robot/puma560.yaml"``) in every :class:`ConfigError` raised inside
    about a key of ``group`` (`` [in robot/puma560.yaml]`` after a message starting with
    ``robot``); ``None`` leaves messages as they are."""
    try:
        yield
    except ConfigError as exc:
        text = str(exc)
        if file is None or not text.startswith(group) or f"[in {file}]" in text:
            raise
        raise type(exc)(f"{text} [in {file}]") from None


def unparse(obj: Any) -> Any:
    """The config node of a parsed schema instance (the inverse of :func:`parse`: config keys,
    nested schemas as mappings), e.g. to hand a checked entry to another builder."""
    if dataclasses.is_dataclass(obj) and not isinstance(obj, type):
        return {f.metadata.get("key", f.name): unparse(getattr(obj, f.name))
                for f in dataclasses.fields(obj) if f.init}
    if isinstance(obj, tuple):
        return [unparse(v) for v in obj]
    if isinstance(obj, dict):
        return {k: unparse(v) for k, v in obj.items()}
    return obj


def defaults(cls: type) -> dict[str, Any]:
    """The default value of every field of ``cls`` (for docs and the config-consistency test)."""
    out = {}
    for f in dataclasses.fields(cls):
        if f.default is not dataclasses.MISSING:
            out[f.name] = f.default
        elif f.default_factory is not dataclasses.MISSING:
            out[f.name] = f.default_factory()
    return out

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
from collections.abc import Callable, Iterable, Iterator, Mapping, Sequence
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


def per_joint(meta: Mapping[str, Any] | None = None) -> dict[str, Any]:
    """Field metadata: one entry per robot joint (counted by the builder that knows the robot,
    e.g. :func:`pipeline.ik.config.build_ik`), besides ``meta`` (a range, a unit)."""
    return {**(meta or {}), "per_joint": True}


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


Converter = Callable[[Any, str], Any]


def _value(tp: Any, value: Any, where: str) -> Any:
    """``value`` checked and converted to the field type ``tp``."""
    return _converter(tp)(value, where)


def _converter(tp: Any) -> Converter:
    """The check-and-convert function ``(value, where) -> value`` of the field type ``tp``,
    built once per type (a lattice parses thousands of members of the same schema)."""
    try:
        return _cached_converter(tp)
    except TypeError:   # an unhashable type hint: built for this call
        return _build_converter(tp)


@functools.lru_cache(maxsize=None)
def _cached_converter(tp: Any) -> Converter:
    return _build_converter(tp)


def _build_converter(tp: Any) -> Converter:  # noqa: C901 - one branch per kind of type
    if tp is Any:
        return lambda value, where: value
    origin = typing.get_origin(tp)
    if origin is Annotated:
        return _annotated_converter(tp)
    if origin in (Union, types.UnionType):
        return _union_converter(tp)
    if origin is Literal:
        choices = typing.get_args(tp)

        def literal(value: Any, where: str) -> Any:
            if value in choices:
                return value
            raise ConfigError(f"{where}: unknown value {value!r}; accepted: {list(choices)}"
                              f"{did_you_mean(value, map(str, choices))}.")
        return literal
    if origin in (tuple, list):
        return _sequence_converter(tp)
    if origin is dict:
        item = _converter(typing.get_args(tp)[1])

        def mapping(value: Any, where: str) -> Any:
            if not isinstance(value, Mapping):
                raise _bad(where, value, tp)
            return {str(k): item(v, f"{where}.{k}") for k, v in value.items()}
        return mapping
    if dataclasses.is_dataclass(tp):
        return lambda value, where: parse(tp, value, where)
    return _scalar_converter(tp)


def _union_converter(tp: Any) -> Converter:
    args = typing.get_args(tp)
    nullable = type(None) in args
    options = [a for a in args if a is not type(None)]
    if len(options) == 1:  # X | None: X's own message is the most precise
        only = _converter(options[0])
        return lambda value, where: None if value is None and nullable else only(value, where)
    tries = [(_converter(a), _is_list_type(a), _is_simple(a) and typing.get_origin(a) is not Literal)
             for a in options]

    def union(value: Any, where: str) -> Any:
        if value is None and nullable:
            return None
        errors = []
        for convert, list_type, simple in tries:
            try:
                return convert(value, where)
            except ConfigError as exc:
                errors.append((list_type, simple, exc))
        # the message of the option of the value's own kind (a list for a list) says most
        same_kind = [exc for list_type, simple, exc in errors
                     if list_type == _is_list(value) and not simple]
        raise same_kind[0] if len(same_kind) == 1 else _bad(where, value, tp)
    return union


def _sequence_converter(tp: Any) -> Converter:
    args = typing.get_args(tp)
    if len(args) == 2 and args[1] is Ellipsis:
        item, item_tp = _converter(args[0]), args[0]
        label = getattr(item_tp, "LABEL_KEY", None) if dataclasses.is_dataclass(item_tp) else None

        def entry(where: str, k: int, value: Any) -> str:
            if label and isinstance(value, Mapping) and value.get(label) is not None:
                return f"{where}[{k}] ({value[label]})"
            return f"{where}[{k}]"

        def variadic(value: Any, where: str) -> Any:
            if isinstance(value, (str, bytes, Mapping)) or not isinstance(value, Iterable):
                raise _bad(where, value, tp)
            return tuple(item(v, entry(where, k, v)) for k, v in enumerate(value))
        return variadic
    items = [_converter(a) for a in args]

    def fixed(value: Any, where: str) -> Any:
        if isinstance(value, (str, bytes, Mapping)) or not isinstance(value, Iterable):
            raise _bad(where, value, tp)
        value = list(value)
        if len(value) != len(items):
            raise _bad(where, value, tp)
        return tuple(c(v, f"{where}[{k}]") for k, (c, v) in enumerate(zip(items, value)))
    return fixed


def _scalar_converter(tp: Any) -> Converter:
    if tp is bool:
        def accept(value: Any) -> Any:
            return value if isinstance(value, bool) else _REFUSED
    elif tp is int:
        def accept(value: Any) -> Any:
            return value if isinstance(value, int) and not isinstance(value, bool) else _REFUSED
    elif tp is float:
        def accept(value: Any) -> Any:
            if isinstance(value, (int, float)) and not isinstance(value, bool):
                return float(value)
            number = _number_text(value)
            return _REFUSED if number is None else number
    elif tp is str:
        def accept(value: Any) -> Any:
            return value if isinstance(value, str) else _REFUSED
    else:
        def accept(value: Any) -> Any:
            return value if isinstance(value, tp) else _REFUSED

    def scalar(value: Any, where: str) -> Any:
        out = accept(value)
        if out is _REFUSED:
            raise _bad(where, value, tp)
        return out
    return scalar


_REFUSED = object()


def _number_text(value: Any) -> float | None:
    """A number written as text (YAML 1.1 reads ``2.0e11`` as a string), else None."""
    if not isinstance(value, str):
        return None
    try:
        return float(value)
    except ValueError:
        return None


def _is_list(value: Any) -> bool:
    return isinstance(value, Iterable) and not isinstance(value, (str, bytes, Mapping))


def _is_list_type(tp: Any) -> bool:
    """Whether the field type ``tp`` takes a list (a tuple/list or an array of ≥ 1 dimension)."""
    origin = typing.get_origin(tp)
    if origin is Annotated:
        shape = next((a for a in tp.__metadata__ if isinstance(a, Shape)), None)
        return bool(shape.dims) if shape else _is_list_type(typing.get_args(tp)[0])
    return origin in (tuple, list)


def _annotated_converter(tp: Any) -> Converter:
    """An ``Annotated`` field: a finite float array of its :class:`Shape`, then its checks."""
    base, *extras = typing.get_args(tp)
    shape = next((a for a in extras if isinstance(a, Shape)), None)
    checks = [c for c in extras if callable(c) and not isinstance(c, Shape)]
    first = _converter(base) if shape is None else \
        (lambda value, where: _float_array(value, shape, where))

    def annotated(value: Any, where: str) -> Any:
        value = first(value, where)
        for check in checks:
            value = check(value, where)
        return value
    return annotated


def _float_array(value: Any, shape: Shape, where: str) -> np.ndarray:
    """``value`` as a float array of ``shape`` with finite entries (``bool`` entries refused)."""
    if value is None or isinstance(value, (str, bytes, Mapping, bool)):
        raise ConfigError(f"{where}: expected {shape.describe()}, got {value!r}.")
    try:
        arr = np.array(value, dtype=float)
        if _has_bool(value):
            raise ValueError("not a number")
    except (TypeError, ValueError):
        raise ConfigError(f"{where}: expected {shape.describe()}, got {value!r} (entries must be "
                          "plain numbers).") from None
    if arr.ndim != len(shape.dims) or any(d is not None and d != n
                                          for d, n in zip(shape.dims, arr.shape)):
        raise ConfigError(f"{where}: expected {shape.describe()}, got {value!r} (shape "
                          f"{'×'.join(map(str, arr.shape)) or 'scalar'}).")
    if not np.isfinite(arr).all():
        raise ConfigError(f"{where}: NaN or infinite value in {value!r}; give finite numbers.")
    return arr


def _has_bool(value: Any) -> bool:
    """Whether a (nested) list or array holds a ``bool`` (``true`` is not the number 1)."""
    if isinstance(value, (list, tuple)):
        return any(type(v) not in (float, int) and _has_bool(v) for v in value)
    if isinstance(value, np.ndarray):
        return value.dtype.kind == "b" or (value.dtype.kind == "O"
                                           and any(map(_has_bool, value.ravel())))
    return isinstance(value, bool)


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


def schema_type(tp: Any) -> Any:
    """The type :func:`parse` checks a value of the type hint ``tp`` against (e.g. a plugin
    constructor's parameter): ``tp`` when parse supports it, ``Sequence[X]`` as
    ``tuple[X, ...]``, any other hint (a class, a protocol) as ``Any`` (passed through)."""
    origin = typing.get_origin(tp)
    if origin in (Union, types.UnionType):
        args = tuple(schema_type(a) for a in typing.get_args(tp))
        return Any if Any in args else Union[args]
    if origin in (Sequence, list) or (origin is tuple and typing.get_args(tp)[-1:] == (...,)):
        return tuple[schema_type(typing.get_args(tp)[0]), ...]  # type: ignore[misc]
    if origin is dict and typing.get_args(tp)[0] is str:
        return dict[str, schema_type(typing.get_args(tp)[1])]  # type: ignore[misc]
    if (tp is Any or tp is type(None) or _is_simple(tp) or origin in (Annotated, tuple)
            or dataclasses.is_dataclass(tp)):
        return tp
    return Any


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
    plan = _plan(cls)
    if any(key not in plan.accepted for key in node):   # a key to refuse, or Hydra's _keys
        check_keys(node, plan.accepted, where, plan.refused)
    prefix = f"{where}." if where else ""
    values = {}
    for f in plan.fields:
        if f.key not in node or (f.required and node[f.key] is None and not f.nullable):
            if f.required:
                key = f"{prefix}{f.key}"
                unit_ = f", {f.field.metadata['unit']}" if f.field.metadata.get("unit") else ""
                raise ConfigError(f"{key}: required key missing or null "
                                  f"({_describe(f.type)}{unit_}); set it in "
                                  f"the config file or on the command line ({key}=...).")
            continue
        key, value = f"{prefix}{f.key}", node[f.key]
        try:
            values[f.field.name] = f.convert(value, key)
        except ConfigError as exc:
            raise _with_range(exc, f.field, f.type, key, value, values) from None
        if f.ranged:
            check_range(values[f.field.name], f.field.metadata, key)
    out = cls(**values)
    if plan.check:
        out.check(where)  # type: ignore[attr-defined]
    return out


class _Field(typing.NamedTuple):
    key: str                  # the config key (metadata "key", else the field's name)
    field: dataclasses.Field
    type: Any
    convert: Converter
    required: bool
    nullable: bool
    ranged: bool              # metadata declares a range or finiteness


class _Plan(typing.NamedTuple):
    fields: tuple[_Field, ...]
    accepted: frozenset[str]
    refused: Mapping[str, str] | None
    check: bool


@functools.lru_cache(maxsize=None)
def _plan(cls: type) -> _Plan:
    """What :func:`parse` needs of the schema ``cls``, worked out once per class (a lattice
    parses thousands of members)."""
    hints = typing.get_type_hints(cls, include_extras=True)
    fields = []
    for f in dataclasses.fields(cls):
        if not f.init:
            continue
        meta = f.metadata
        fields.append(_Field(
            meta.get("key", f.name), f, hints[f.name], _converter(hints[f.name]),
            f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING,
            _nullable(hints[f.name]),
            meta.get("min") is not None or meta.get("max") is not None or bool(meta.get("finite"))))
    return _Plan(tuple(fields), frozenset(f.key for f in fields),
                 getattr(cls, "REFUSED_KEYS", None), callable(getattr(cls, "check", None)))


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

"""Plugin discovery and instantiation: the catalogue of every plugin of every kind.

Built-in plugins are the YAML files of ``configs/<kind>/`` (each naming its class in
``_target_``). Third-party packages register plugins through the entry-point group
``flexarm.plugins``: an entry point named ``<kind>.<name>`` whose value is ``module:Class`` makes
``<kind>=<name>`` selectable on the command line without copying any YAML (it is stored in
Hydra's ConfigStore as ``{_target_: module.Class}`` plus the class's optional
``flexarm_defaults`` dict). For example, in the plugin package's ``pyproject.toml``::

    [project.entry-points."flexarm.plugins"]
    "ik.my_solver" = "my_package.ik:MySolver"

:func:`plugins` is the one list the runner, the conformance suites and the benchmarks read: adding
a plugin is one module plus one config (or entry point), and nothing else names it. It is read
once per process (:func:`refresh` reads it again). A third-party plugin that fails to import, or
an entry point with a malformed name, fails only the runs that select it: the plugin stays listed
with its error (:attr:`Plugin.error`), which :func:`instantiate_plugin` raises.
"""
from __future__ import annotations

import dataclasses
import functools
import importlib
import importlib.metadata
import inspect
import typing
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import yaml
from hydra.core.config_store import ConfigStore

from .errors import ConfigError, PluginNotFound
from .protocols import PLUGIN_KINDS
from .schema import did_you_mean, parse, schema_type

ENTRY_POINT_GROUP = "flexarm.plugins"
PLUGIN_GROUPS = tuple(PLUGIN_KINDS)
CONFIG_DIR = Path(__file__).resolve().parents[1] / "configs"


@dataclasses.dataclass(frozen=True)
class Plugin:
    """One selectable plugin: ``<kind>=<name>`` builds ``node`` (``_target_`` + arguments).

    ``origin`` is the YAML file or ``"entry point <name> = <value>"``; ``error`` says why a
    third-party plugin cannot be built (import failure), ``None`` when it can.
    """

    kind: str
    name: str
    node: Mapping[str, Any]
    origin: str
    error: str | None = None

    @property
    def target(self) -> str:
        """The ``_target_`` of the config node (``module.Class``)."""
        return str(self.node.get("_target_", ""))


def _target_of(value: str) -> str:
    module, _, attr = value.partition(":")
    return f"{module}.{attr}" if attr else module


def _entry_point_plugin(ep: importlib.metadata.EntryPoint) -> Plugin | None:
    """The plugin of one ``flexarm.plugins`` entry point (its class imported for its
    ``flexarm_defaults``), or ``None`` when its name is not ``<kind>.<name>``."""
    kind, _, name = ep.name.partition(".")
    if kind not in PLUGIN_GROUPS or not name:
        return None
    node: dict[str, Any] = {"_target_": _target_of(ep.value)}
    origin = f"entry point {ep.name} = {ep.value}"
    try:
        defaults = getattr(ep.load(), "flexarm_defaults", None)
    except Exception as exc:  # noqa: BLE001 - third-party code: fail only the runs selecting it
        return Plugin(kind, name, node, origin,
                      f"plugin {ep.name!r} from entry point {ep.value!r} fails to import: "
                      f"{type(exc).__name__}: {exc}")
    if isinstance(defaults, Mapping):
        node.update(defaults)
    return Plugin(kind, name, node, origin)


class _Catalog(typing.NamedTuple):
    plugins: dict[str, dict[str, Plugin]]   # kind → name → plugin
    targets: dict[str, dict[str, str]]      # kind → registered _target_ → plugin name
    malformed: tuple[str, ...]              # entry points not named <kind>.<name>


@functools.cache
def _catalog() -> _Catalog:
    """Every plugin of every kind, read once per process (:func:`refresh`)."""
    found: dict[str, dict[str, Plugin]] = {kind: {} for kind in PLUGIN_GROUPS}
    targets: dict[str, dict[str, str]] = {kind: {} for kind in PLUGIN_GROUPS}
    malformed = []
    entry_points = [_entry_point_plugin(ep) or f"{ep.name} = {ep.value}"
                    for ep in importlib.metadata.entry_points(group=ENTRY_POINT_GROUP)]
    built_in = [Plugin(kind, path.stem, yaml.safe_load(path.read_text()) or {}, str(path))
                for kind in PLUGIN_GROUPS for path in sorted((CONFIG_DIR / kind).glob("*.yaml"))]
    for plugin in entry_points + built_in:   # a built-in config wins over an entry point's name
        if isinstance(plugin, str):
            malformed.append(plugin)
            continue
        found[plugin.kind][plugin.name] = plugin
        if plugin.target:
            targets[plugin.kind][plugin.target] = plugin.name
    return _Catalog({k: dict(sorted(v.items())) for k, v in found.items()}, targets,
                    tuple(malformed))


def refresh() -> None:
    """Read the configs and entry points again (after installing a plugin in this process)."""
    _catalog.cache_clear()


def plugins(kind: str) -> dict[str, Plugin]:
    """name → :class:`Plugin` of every plugin of ``kind``, sorted by name: the built-in YAML
    files of ``configs/<kind>/`` and the entry points ``<kind>.<name>``."""
    return dict(_catalog().plugins[kind])


def plugin_nodes(kind: str, variants: Mapping[str, list[Mapping[str, Any]]] | None = None
                 ) -> dict[str, dict[str, Any]]:
    """name → config node of every plugin of ``kind`` (what the conformance suites and the
    benchmarks run), plus ``name:key=value`` variants: option overrides of the plugins named in
    ``variants`` (a name without such a plugin is skipped), sorted by name."""
    nodes = {name: dict(p.node) for name, p in plugins(kind).items()}
    out = dict(nodes)
    for name, overrides in (variants or {}).items():
        for extra in overrides if name in nodes else ():
            label = ",".join(f"{k}={v}" for k, v in extra.items())
            out[f"{name}:{label}"] = {**nodes[name], **extra}
    return dict(sorted(out.items()))


def malformed_entry_points() -> tuple[str, ...]:
    """``name = value`` of the ``flexarm.plugins`` entry points not named ``<kind>.<name>``
    (ignored: no run can select them; named in the registry's messages)."""
    return _catalog().malformed


def register_entry_point_plugins() -> list[str]:
    """Store every entry-point plugin in Hydra's ConfigStore; returns their ``<kind>.<name>``.

    A plugin whose import fails is stored too (as its bare ``_target_``): selecting it fails
    that run with the import error, every other run is unaffected.
    """
    store = ConfigStore.instance()
    names = []
    for kind in PLUGIN_GROUPS:
        for plugin in plugins(kind).values():
            if not plugin.origin.startswith("entry point"):
                continue
            store.store(group=kind, name=plugin.name, node=dict(plugin.node))
            names.append(f"{kind}.{plugin.name}")
    return names


def available(group: str) -> list[str]:
    """Names selectable in ``group``: built-in YAML files plus entry-point plugins (config
    groups that are not plugin kinds, e.g. ``structure``: their YAML files)."""
    if group in PLUGIN_GROUPS:
        return list(plugins(group))
    return sorted(p.stem for p in (CONFIG_DIR / group).glob("*.yaml"))


def registered_targets(group: str) -> dict[str, str]:
    """``_target_`` strings a config of ``group`` may name → the plugin name: the targets of
    the built-in YAML files and the entry points of the group. Nothing else is ever imported."""
    return dict(_catalog().targets[group])


def check_target(group: str, target: Any) -> None:
    """Refuse a ``_target_`` of a ``group`` node that is not a registered plugin of it.

    Raises:
        PluginNotFound: naming the registered targets and plugin names.
    """
    targets = registered_targets(group)
    if not isinstance(target, str) or target not in targets:
        ignored = malformed_entry_points()
        raise PluginNotFound(
            f"{group}._target_={target!r} is not a registered {group} plugin"
            f"{did_you_mean(target, targets)}; a config may only name the plugins of its kind "
            f"({', '.join(sorted(targets))}). Available {group} plugins: "
            f"{', '.join(available(group))}. Register a third-party class through the "
            f"'{ENTRY_POINT_GROUP}' entry-point group" + (
                f" (ignored, not named '<kind>.<name>': {', '.join(ignored)})" if ignored else "")
            + ".")


def _plugin_class(group: str, target: str) -> type:
    """The registered class ``target`` of ``group``, with the kind's optional abilities mixed
    in when it does not derive from them; refused (never imported) when not registered."""
    check_target(group, target)
    broken = [p.error for p in plugins(group).values() if p.target == target and p.error]
    if broken:
        raise PluginNotFound(f"{group}: {broken[0]}. Available {group} plugins: "
                             f"{', '.join(available(group))}.")
    module, _, attr = target.rpartition(".")
    try:
        cls = getattr(importlib.import_module(module), attr)
    except Exception as exc:  # noqa: BLE001 - third-party code fails only the runs selecting it
        raise PluginNotFound(f"{group}: cannot load plugin {target!r} ({type(exc).__name__}: "
                             f"{exc}). Available {group} plugins: "
                             f"{', '.join(available(group))}.") from None
    if not isinstance(cls, type):
        raise ConfigError(f"{group}: {target!r} is not a class.")
    defaults = PLUGIN_KINDS[group][1]
    return cls if issubclass(cls, defaults) else type(cls.__name__, (cls, defaults), {})


class Parameter(typing.NamedTuple):
    """A constructor keyword: its type hint (``Any`` when unknown), its default
    (``inspect.Parameter.empty``: required) and, for a dataclass field, its metadata (range,
    unit: :mod:`pipeline.schema`)."""

    hint: Any
    default: Any
    metadata: Mapping[str, Any]


def _field_default(f: dataclasses.Field) -> Any:
    if f.default is not dataclasses.MISSING:
        return f.default
    if f.default_factory is not dataclasses.MISSING:
        return f.default_factory()
    return inspect.Parameter.empty


def constructor_parameters(cls: type) -> tuple[dict[str, Parameter], bool]:
    """The keyword parameters of ``cls``'s constructor, following ``**kwargs`` passed on to
    base classes; the flag says whether some ``__init__`` takes arbitrary keywords of its own
    (then names cannot be checked)."""
    params: dict[str, Parameter] = {}
    for klass in cls.__mro__:
        init = vars(klass).get("__init__")
        if init is None or klass is object:
            continue
        fields = {f.name: f for f in dataclasses.fields(klass)} \
            if dataclasses.is_dataclass(klass) else {}
        try:  # dataclass constructors: the fields' hints
            hints = typing.get_type_hints(klass if fields else init, include_extras=True)
        except Exception:  # unresolvable annotations: check names only
            hints = {}
        signature = inspect.signature(init).parameters
        for name, p in signature.items():
            if name == "self" or p.kind not in (p.KEYWORD_ONLY, p.POSITIONAL_OR_KEYWORD):
                continue
            f = fields.get(name)
            params.setdefault(name, Parameter(
                hints.get(name, Any), p.default if f is None else _field_default(f),
                {} if f is None else f.metadata))
        if not any(p.kind is p.VAR_KEYWORD for p in signature.values()):
            return params, False
    return params, True


@functools.cache
def _arguments_schema(cls: type) -> tuple[type, bool]:
    """The schema (:func:`pipeline.schema.parse`) of ``cls``'s constructor keywords: each
    parameter's :func:`~pipeline.schema.schema_type`, required when it has no default, with a
    dataclass field's range; and whether the constructor takes arbitrary keywords too."""
    params, open_ended = constructor_parameters(cls)
    specs = [(name, schema_type(p.hint), dataclasses.field(
        metadata=p.metadata, **({} if p.default is inspect.Parameter.empty else {"default": None})))
        for name, p in params.items()]
    return dataclasses.make_dataclass(f"{cls.__name__}Arguments", specs, frozen=True,
                                      kw_only=True), open_ended


def _checked_arguments(group: str, cls: type, kwargs: Mapping[str, Any]) -> dict[str, Any]:
    """``kwargs`` parsed by the schema of ``cls``'s constructor (:func:`_arguments_schema`):
    unknown names refused with a "did you mean" (unless the constructor takes any keyword),
    required ones demanded, values checked against their types and declared ranges."""
    schema, open_ended = _arguments_schema(cls)
    known = {f.name for f in dataclasses.fields(schema)}
    parsed = parse(schema, {k: v for k, v in kwargs.items() if k in known or not open_ended},
                   group)
    return {k: getattr(parsed, k) if k in known else v for k, v in kwargs.items()}


def instantiate_plugin(group: str, cfg: Mapping[str, Any], protocol: type | None = None,
                       reserved: tuple[str, ...] = ()) -> Any:
    """Build the plugin of ``group`` from its config node, check it implements the kind's
    protocol and validate its arguments (:meth:`~pipeline.protocols.PluginDefaults.validate`).

    ``_target_`` must be a registered class of ``group`` (:func:`registered_targets`); it is
    refused before anything is imported or called otherwise. The other keys of the node are the
    constructor's keyword arguments; ``reserved`` ones are options the caller reads from the
    node itself, passed on only to a constructor that declares them.

    Raises:
        PluginNotFound: ``_target_`` missing, not registered or not importable.
        ConfigError: unknown or rejected constructor arguments, or a failed validation.
    """
    node = dict(cfg) if isinstance(cfg, Mapping) else {}
    if not isinstance(cfg, dict):
        from omegaconf import DictConfig, OmegaConf

        if isinstance(cfg, DictConfig):
            node = OmegaConf.to_container(cfg, resolve=True)  # type: ignore[assignment]
    target = node.pop("_target_", None)
    if not target:
        raise PluginNotFound(f"{group}: the selected config has no _target_; available "
                             f"{group} plugins: {', '.join(available(group))}.")
    cls = _plugin_class(group, str(target))
    declared = constructor_parameters(cls)[0] if reserved else {}
    kwargs = {k: v for k, v in node.items()
              if not k.startswith("_") and (k not in reserved or k in declared)}
    kwargs = _checked_arguments(group, cls, kwargs)
    try:
        plugin = cls(**kwargs)
    except ConfigError:
        raise
    except (TypeError, ValueError) as exc:
        raise ConfigError(f"{group}: plugin {target!r} rejects its config: {exc}") from None
    protocol = protocol or PLUGIN_KINDS[group][0]
    if not isinstance(plugin, protocol):
        raise ConfigError(f"{group}: {target!r} does not implement {protocol.__name__} "
                          f"(see pipeline/protocols.py).")
    plugin.validate()
    return plugin

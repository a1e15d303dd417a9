"""Plugin discovery and instantiation.

Built-in plugins are the YAML files of ``configs/<group>/``. Third-party packages register
plugins through the entry-point group ``flexarm.plugins``: an entry point named
``<group>.<name>`` whose value is ``module:Class`` makes ``<group>=<name>`` selectable on the
command line without copying any YAML (it is stored in Hydra's ConfigStore as
``{_target_: module.Class}`` plus the class's optional ``flexarm_defaults`` dict). For example,
in the plugin package's ``pyproject.toml``::

    [project.entry-points."flexarm.plugins"]
    "ik.my_solver" = "my_package.ik:MySolver"
"""

from __future__ import annotations

import importlib.metadata
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from hydra.core.config_store import ConfigStore

from .errors import ConfigError, PluginNotFound

ENTRY_POINT_GROUP = "flexarm.plugins"
PLUGIN_GROUPS = ("ik", "rates", "linsolver", "reduction")
CONFIG_DIR = Path(__file__).resolve().parents[1] / "configs"


def _entry_points() -> list[importlib.metadata.EntryPoint]:
    return list(importlib.metadata.entry_points(group=ENTRY_POINT_GROUP))


def register_entry_point_plugins() -> list[str]:
    """Store every ``flexarm.plugins`` entry point in Hydra's ConfigStore; returns their names.

    Raises:
        ConfigError: an entry point whose name is not ``<group>.<name>`` of a plugin group.
    """
    store = ConfigStore.instance()
    names = []
    for ep in _entry_points():
        group, _, name = ep.name.partition(".")
        if group not in PLUGIN_GROUPS or not name:
            raise ConfigError(f"entry point {ep.name!r} = {ep.value!r} (group {ENTRY_POINT_GROUP}): "
                              f"its name must be '<group>.<name>' with group one of "
                              f"{list(PLUGIN_GROUPS)}.")
        module, _, attr = ep.value.partition(":")
        node: dict[str, Any] = {"_target_": f"{module}.{attr}" if attr else module}
        try:
            defaults = getattr(ep.load(), "flexarm_defaults", None)
        except Exception as exc:  # a broken third-party package must not hide the others
            raise ConfigError(f"plugin {ep.name!r} from entry point {ep.value!r} fails to import: "
                              f"{exc}") from None
        if isinstance(defaults, Mapping):
            node.update(defaults)
        store.store(group=group, name=name, node=node)
        names.append(ep.name)
    return names


def available(group: str) -> list[str]:
    """Names selectable in ``group``: built-in YAML files plus entry-point plugins."""
    names = {p.stem for p in (CONFIG_DIR / group).glob("*.yaml")}
    names |= {ep.name.partition(".")[2] for ep in _entry_points() if ep.name.startswith(group + ".")}
    return sorted(names)


def instantiate_plugin(group: str, cfg: Mapping[str, Any], protocol: type,
                       reserved: tuple[str, ...] = ()) -> Any:
    """Build the plugin of ``group`` from its config node and check it implements ``protocol``.

    Args:
        reserved: keys of the node that are options of the pipeline, not constructor arguments.

    Raises:
        PluginNotFound: ``_target_`` missing or not importable (lists the available names).
        ConfigError: the constructor rejects the arguments.
    """
    from hydra.errors import InstantiationException
    from hydra.utils import instantiate
    from omegaconf import OmegaConf

    node = OmegaConf.to_container(cfg, resolve=True) if not isinstance(cfg, dict) else dict(cfg)
    for key in reserved:
        node.pop(key, None)
    target = node.get("_target_")
    if not target:
        raise PluginNotFound(f"{group}: the selected config has no _target_; available "
                             f"{group} plugins: {', '.join(available(group))}.")
    try:
        plugin = instantiate(node, _convert_="all")
    except InstantiationException as exc:
        cause = exc.__cause__ or exc
        if isinstance(cause, (ImportError, AttributeError)) or "Error locating target" in str(exc):
            raise PluginNotFound(f"{group}: cannot load plugin {target!r} ({cause}). Available "
                                 f"{group} plugins: {', '.join(available(group))}.") from None
        if isinstance(cause, ConfigError):
            raise cause from None
        raise ConfigError(f"{group}: plugin {target!r} rejects its config: {cause}") from None
    if not isinstance(plugin, protocol):
        raise ConfigError(f"{group}: {target!r} does not implement {protocol.__name__} "
                          f"(see pipeline/protocols.py).")
    return plugin

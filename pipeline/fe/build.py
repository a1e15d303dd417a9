"""Build a :class:`~pipeline.fe.structure.Structure` from its config (``configs/structure/*.yaml``).

The one factory of the four structure kinds (the schema of each: its module):

- ``kind: frame`` — nodes in world coordinates (:mod:`pipeline.fe.structure`);
- ``kind: robot`` — nodes on robot links, placed by forward kinematics
  (:mod:`pipeline.fe.robot_structure`);
- ``kind: lattice`` — a parametric space-frame boom expanded into a frame
  (:mod:`pipeline.fe.lattice`);
- ``kind: generated`` — the link skeleton of any robot (:mod:`pipeline.fe.generated`).

The kind modules import the base module, never this one; nothing imports back.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any

from ..errors import ConfigError
from ..robot.model import RobotModel
from ..schema import config_file, known_kind
from .generated import generated_structure_from_config
from .lattice import lattice_structure_from_config
from .robot_structure import robot_structure_from_config
from .structure import Structure, frame_structure_from_config

#: kind → (builder(cfg, robot, max_dofs), whether it needs the robot model)
BUILDERS: dict[str, tuple[Callable[[Mapping, Any, int | None], Structure], bool]] = {
    "frame": (lambda cfg, robot, max_dofs: frame_structure_from_config(cfg, max_dofs), False),
    "robot": (lambda cfg, robot, max_dofs: robot_structure_from_config(cfg, robot,
                                                                       max_dofs=max_dofs), True),
    "lattice": (lambda cfg, robot, max_dofs: lattice_structure_from_config(cfg, max_dofs), False),
    "generated": (generated_structure_from_config, True),
}


def structure_from_config(cfg: Mapping, robot: RobotModel | None = None,
                          max_dofs: int | None = None, file: str | None = None) -> Structure:
    """Build a :class:`Structure` from a ``structure`` config (``kind: frame`` by default).

    Args:
        cfg: the plain mapping of ``configs/structure/<name>.yaml`` (OmegaConf containers are
            converted by the caller or accepted as mappings).
        robot: the robot model the nodes follow (``kind: robot`` and ``generated``).
        max_dofs: size budget (``limits.max_free_dofs``): a mesh of more DOF (6 per node,
            estimated from the counts and lengths) is refused before it is built; None = any.
        file: the file ``cfg`` came from (e.g. ``structure/t3r3.yaml``), named in messages.

    Raises:
        ConfigError: malformed values; ModelError: inconsistent structure (unknown node,
        section or material, zero-length element, free node …).
    """
    with config_file(file, "structure"):
        if not isinstance(cfg, Mapping):
            raise ConfigError(f"structure: expected a mapping, got {type(cfg).__name__}.")
        kind = known_kind(cfg, BUILDERS, "structure", "frame")
        build, needs_robot = BUILDERS[kind]
        if needs_robot and robot is None:
            raise ConfigError(f"structure {cfg.get('name', '')!r} is kind: {kind}; it needs the "
                              "robot model (pass robot=...), or use a kind: frame structure.")
        return build(cfg, robot, max_dofs)

"""A necessary condition for reachability: the sphere no tool position can leave.

Every joint moves the rest of the chain rigidly about (revolute) or along (prismatic) its own
axis, so the tool point stays within Σ (link offsets) + Σ (prismatic strokes) of the first joint's
origin, whatever q. Targets outside that sphere are unreachable and are refused by the plan
before any stage runs (targets inside it may still be out of the joint limits: the IK says so).
"""

from __future__ import annotations

import numpy as np

from .model import RobotModel


def reach_sphere(robot: RobotModel) -> tuple[np.ndarray, float]:
    """Centre (3,) m in world axes and radius (m) of the sphere the tool point cannot leave;
    radius ``inf`` when a prismatic joint has no finite stroke."""
    model = robot.pin_model
    first = robot.base[:3, :3] @ np.asarray(model.jointPlacements[1].translation) + robot.base[:3, 3]
    radius = sum(float(np.linalg.norm(model.jointPlacements[i].translation))
                 for i in range(2, model.njoints))
    radius += float(np.linalg.norm(model.frames[robot.tool_frame_id].placement.translation))
    prismatic = ~robot.revolute
    stroke = np.maximum(np.abs(robot.lower[prismatic]), np.abs(robot.upper[prismatic]))
    return first, radius + float(np.sum(stroke))


def beyond_reach(robot: RobotModel, positions: np.ndarray, tol: float = 1e-9) -> np.ndarray:
    """Indices of the rows of ``positions`` (N, 3), m, outside the reach sphere."""
    centre, radius = reach_sphere(robot)
    dist = np.linalg.norm(np.asarray(positions, float) - centre, axis=1)
    return np.flatnonzero(dist > radius * (1.0 + tol) + tol)

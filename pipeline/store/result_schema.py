"""The layout of ``result.h5``, declared once: every dataset's path, dtype, dims, unit and meaning.

The stages write through these declarations (:meth:`~pipeline.store.hdf5.ResultData.add`
takes a :class:`Dataset`), the store derives each dataset's ``units`` attributes
(:mod:`.units`) and named dimensions (:mod:`.dims`) from them, and every reader (report,
``flexarm-compare``, ``flexarm.open_result``, the figures) names datasets by the constants here.
docs/results.md's table is :func:`markdown_table` (a test compares them).

Units are written in the store's unit language (:func:`.units.unit_attrs`): one unit
(``"m/s^2"``, ``"1"`` dimensionless, ``""`` text), ``"rad|m"`` (per joint: revolute | prismatic),
``"m/s (rows 0-2), rad/s (rows 3-5)"`` (a twist; 3 columns: the first unit),
``"A (0-2), B (3-5)[, mixed C]"`` (translation/rotation blocks), or ``"a,b,…"`` (one unit per
column along ``units_axis``). A path part ``{method}`` is filled by :meth:`Dataset.at`.
"""

from __future__ import annotations

import fnmatch
from dataclasses import dataclass, replace

#: dtype kinds a declaration may name → numpy ``dtype.kind`` letters accepted for it
DTYPE_KINDS = {"float": "f", "int": "iu", "bool": "b", "str": "OUS", "complex": "c",
               "csr": "f"}


@dataclass(frozen=True)
class Dataset:
    """One dataset (or CSR group) of ``result.h5``.

    Attributes:
        path: HDF5 path, e.g. ``/kinematics/q`` (``{method}``: filled by :meth:`at`).
        dtype: ``float``, ``int``, ``bool``, ``str``, ``complex`` or ``csr`` (a sparse matrix
            group: ``data``, ``indices``, ``indptr``, attribute ``shape``).
        dims: one named dimension per axis (``axis|twist``: ``twist`` when 6 long, else ``axis``).
        units: the unit spec (module docstring).
        description: what it holds (docs/results.md).
        note: text written as the dataset's ``description`` attribute ("" = none).
        units_axis: the axis name of a per-column unit list ``"a,b,…"``.
        written_by: the stage that writes it (``flexarm`` for coordinates the store adds).
        optional: written only in some runs (e.g. rates of timed tasks).
    """

    path: str
    dtype: str
    dims: tuple[str, ...]
    units: str
    description: str
    written_by: str
    note: str = ""
    units_axis: str = ""
    optional: bool = False

    @property
    def group(self) -> str:
        """The path of the group holding it (``/kinematics``)."""
        return self.path.rsplit("/", 1)[0]

    @property
    def name(self) -> str:
        """The last path part (the variable name in xarray): ``q``."""
        return self.path.rsplit("/", 1)[1]

    @property
    def pattern(self) -> str:
        """The path with ``{method}`` as ``*`` (matches every filled path)."""
        return self.path.replace("{method}", "*")

    def at(self, method: str) -> Dataset:
        """The declaration with its ``{method}`` part filled."""
        if "{method}" not in self.path:
            raise ValueError(f"{self.path} has no {{method}} part")
        return replace(self, path=self.path.replace("{method}", method))


def _d(path: str, dtype: str, dims: tuple[str, ...], units: str, description: str,
       stage: str, **kw: object) -> Dataset:
    return Dataset(path, dtype, dims, units, description, stage, **kw)  # type: ignore[arg-type]


# ----------------------------------------------------------------------------- groups
ROOT = "/"
ROBOT = "/robot"
TASK = "/task"
KINEMATICS = "/kinematics"
FE = "/fe"
MODAL = "/modal"
REDUCTION = "/reduction"
TRANSIENT = "/transient"
CONSTRAINED = "/constrained"
TIMING = "/timing"

#: group → its attributes (docs/results.md)
GROUP_ATTRS = {
    ROBOT: "name, n_joints, source, convention",
    TASK: "name, n_samples, timed",
    FE: "n_free_dofs, structure",
    TRANSIENT: "dt, n_steps, beta, gamma",
    CONSTRAINED: "method, lp_method",
    TIMING: "seconds per stage (<stage>_s, compile_s), per-solve median/max, machine_cpu, "
            "machine_cores",
}

# ----------------------------------------------------------------------------- robot
ROBOT_JOINT_TYPES = _d("/robot/joint_types", "str", ("joint",), "", "R (revolute) or P (prismatic)", "flexarm")
ROBOT_JOINT_NAMES = _d("/robot/joint_names", "str", ("joint",), "", "joint names", "flexarm")
ROBOT_LOWER = _d("/robot/lower", "float", ("joint",), "rad|m", "lower joint limits", "flexarm")
ROBOT_UPPER = _d("/robot/upper", "float", ("joint",), "rad|m", "upper joint limits", "flexarm")
ROBOT_DH = _d("/robot/dh", "float", ("joint", "dh_param"), "rad,m,m,rad",
              "DH table alpha, a, d, theta (DH robots)", "flexarm", units_axis="dh_param",
              optional=True)

# ----------------------------------------------------------------------------- task
TASK_T = _d("/task/t", "float", ("sample",), "s", "sample times", "task")
TASK_POSITION = _d("/task/position", "float", ("sample", "axis"), "m", "target positions", "task")
TASK_VELOCITY = _d("/task/velocity", "float", ("sample", "axis|twist"),
                   "m/s (rows 0-2), rad/s (rows 3-5)", "target velocity (twist for 6-D tasks)",
                   "task")
TASK_ACCELERATION = _d("/task/acceleration", "float", ("sample", "axis|twist"),
                       "m/s^2 (rows 0-2), rad/s^2 (rows 3-5)", "target acceleration", "task")
TASK_ROTATION = _d("/task/rotation", "float", ("sample", "row", "col"), "1",
                   "target orientations (6-D tasks)", "task", optional=True)
TASK_LABELS = _d("/task/labels", "str", ("sample",), "", "sample labels", "task", optional=True)

# ----------------------------------------------------------------------------- kinematics
KIN_Q = _d("/kinematics/q", "float", ("sample", "joint"), "rad|m", "joint positions", "kinematics")
KIN_RESIDUAL = _d("/kinematics/residual", "float", ("sample",), "m", "position IK residual",
                  "kinematics")
KIN_ITERATIONS = _d("/kinematics/iterations", "int", ("sample",), "1", "IK iterations",
                    "kinematics")
KIN_SUCCESS = _d("/kinematics/success", "bool", ("sample",), "1", "IK converged", "kinematics")
KIN_SOLVE_TIME = _d("/kinematics/solve_time_s", "float", ("sample",), "s", "IK seconds per sample",
                    "kinematics")
KIN_MESSAGES = _d("/kinematics/messages", "str", ("sample",), "", "IK messages", "kinematics")
KIN_TOOL_POSE = _d("/kinematics/tool_pose", "float", ("sample", "row", "col"), "m",
                   "tool pose at q (4x4 homogeneous)", "kinematics", note="4x4 homogeneous")
KIN_QD = _d("/kinematics/qd", "float", ("sample", "joint"), "rad/s|m/s", "joint rates (timed tasks)",
            "kinematics", optional=True)
KIN_QDD = _d("/kinematics/qdd", "float", ("sample", "joint"), "rad/s^2|m/s^2",
             "joint accelerations (timed tasks)", "kinematics", optional=True)
KIN_RESIDUAL_VELOCITY = _d("/kinematics/residual_velocity", "float", ("sample",), "m/s",
                           "rate residual", "kinematics", optional=True)
KIN_RESIDUAL_ACCELERATION = _d("/kinematics/residual_acceleration", "float", ("sample",), "m/s^2",
                               "acceleration residual", "kinematics", optional=True)
KIN_RATES_SUCCESS = _d("/kinematics/rates_success", "bool", ("sample",), "1",
                       "rate solve succeeded", "kinematics", optional=True)
KIN_RATES_SOLVE_TIME = _d("/kinematics/rates_solve_time_s", "float", ("sample",), "s",
                          "rate solve seconds per sample", "kinematics", optional=True)
KIN_TIME = _d("/kinematics/time", "float", ("sample",), "s", "task time (coordinate)", "flexarm",
              optional=True)

# ----------------------------------------------------------------------------- fe
FE_NODES = _d("/fe/nodes", "float", ("node", "axis"), "m", "FE node positions (reference "
              "configuration)", "modal")
FE_ELEMENTS = _d("/fe/elements", "int", ("element", "end"), "1", "element end nodes", "modal",
                 note="node indices")
FE_FREE_DOFS = _d("/fe/free_dofs", "int", ("dof",), "1", "free DOF (global indices)", "modal",
                  note="global DOF indices")
FE_K = _d("/fe/K", "csr", ("dof", "dof"), "N/m,N,N*m", "stiffness matrix (CSR)", "modal",
          units_axis="dof_pair")
FE_M = _d("/fe/M", "csr", ("dof", "dof"), "kg,kg*m,kg*m^2", "mass matrix (CSR)", "modal",
          units_axis="dof_pair")

# ----------------------------------------------------------------------------- modal
MODAL_FREQUENCIES = _d("/modal/frequencies_hz", "float", ("config", "mode"), "Hz",
                       "natural frequencies (NaN beyond the model's modes)", "modal")
MODAL_TIP = _d("/modal/tip", "float", ("config", "axis"), "m", "tool/tip node positions", "modal")
MODAL_Q = _d("/modal/q", "float", ("config", "joint"), "rad|m", "configurations analysed", "modal")
MODAL_MODES = _d("/modal/modes", "float", ("config", "mode", "component"),
                 "m/sqrt(kg) (0-2), rad/sqrt(kg) (3-5)", "mass-normalised tool mode shapes",
                 "modal")
MODAL_COMPLIANCE = _d("/modal/compliance", "float", ("config", "response", "load"),
                      "m/N (0-2), rad/(N*m) (3-5), mixed m/(N*m)", "6x6 tool compliance",
                      "modal", optional=True)
MODAL_NODE_MODES = _d("/modal/node_modes", "float", ("config", "mode", "node", "component"),
                      "m/sqrt(kg) (0-2), rad/sqrt(kg) (3-5)", "mode shapes at every node",
                      "modal", optional=True)
MODAL_FRF = _d("/modal/frf", "complex", ("config", "frf_hz", "response", "load"),
               "m/N (0-2), rad/(N*m) (3-5), mixed m/(N*m)",
               "tool receptance (attr damping_ratio)", "modal", optional=True)
MODAL_FRF_HZ = _d("/modal/frf_hz", "float", ("frf_hz",), "Hz", "receptance frequencies", "modal",
                  optional=True)

# ----------------------------------------------------------------------------- reduction
REDUCTION_N_RETAINED = _d("/reduction/{method}/n_retained", "int", ("n_retained",), "1",
                          "reduced model sizes", "reduction")
REDUCTION_FREQUENCIES = _d("/reduction/{method}/frequencies_hz", "float", ("n_retained", "mode"),
                           "Hz", "frequencies of the reduced models", "reduction",
                           note="NaN where the model has fewer modes: coordinates, or motions "
                                "with mass")

# ----------------------------------------------------------------------------- transient
TRANSIENT_T = _d("/transient/t", "float", ("time",), "s", "Newmark step times", "transient")
TRANSIENT_TIP = _d("/transient/tip_displacement", "float", ("time", "axis"), "m",
                   "elastic tip displacement, global X, Y, Z", "transient")
TRANSIENT_Q = _d("/transient/q", "float", ("time", "joint"), "rad|m", "joint values at the steps",
                 "transient")
TRANSIENT_TIME = _d("/transient/time", "float", ("time",), "s", "step times (coordinate)",
                    "flexarm")

# ----------------------------------------------------------------------------- constrained
_CON = "constrained"
CON_T = _d("/constrained/t", "float", ("time",), "s", "Newmark step times", _CON)
CON_TIP = _d("/constrained/tip_displacement", "float", ("time", "axis"), "m",
             "tip displacement with the constraints", _CON)
CON_FREE_TIP = _d("/constrained/free_tip_displacement", "float", ("time", "axis"), "m",
                  "tip displacement without them", _CON)
CON_RESIDUAL_NORM = _d("/constrained/residual_norm", "float", ("time",), "N",
                       "1-norm of A1 u - b", _CON, note="1-norm of A1 u - b")
CON_REACTION = _d("/constrained/reaction", "float", ("time", "constraint_row"), "N",
                  "mean contact force per constraint row (attr labels)", _CON,
                  note="mean contact force per row")
CON_REACTION_TIP = _d("/constrained/reaction_tip", "float", ("time", "axis"), "N",
                      "contact force at the tip", _CON)
CON_ACTIVE = _d("/constrained/active", "bool", ("time", "constraint"), "1",
                "constraint active (attr labels)", _CON)
CON_PRIMAL_RESIDUAL = _d("/constrained/primal_residual", "float", ("time",), "1",
                         "certificate: relative primal residual", _CON, note="relative")
CON_DUAL_RESIDUAL = _d("/constrained/dual_residual", "float", ("time",), "1",
                       "certificate: relative dual residual", _CON, note="relative")
CON_GAP = _d("/constrained/gap", "float", ("time",), "1", "certificate: relative gap", _CON,
             note="relative")
CON_POLISHED = _d("/constrained/polished", "bool", ("time",), "1", "step polished", _CON)
CON_STATUS = _d("/constrained/status", "str", ("time",), "",
                "step status (initial, free, optimal, …)", _CON)
CON_TIME = _d("/constrained/time", "float", ("time",), "s", "step times (coordinate)", "flexarm")

#: every declared dataset, in file order
DATASETS: tuple[Dataset, ...] = tuple(v for v in dict(globals()).values() if isinstance(v, Dataset))

#: the dimension names (coordinates the store adds to each group that uses them)
DIMS: dict[str, str] = {
    "sample": "task sample index", "time": "step times (s)", "joint": "joint names",
    "axis": "x, y, z", "twist": "vx, vy, vz, wx, wy, wz", "mode": "mode number 1 …",
    "config": "modal configuration index", "dof": "free DOF index", "node": "node index",
    "element": "element index", "end": "element end 0, 1", "row": "matrix row",
    "col": "matrix column", "dh_param": "alpha, a, d, theta", "n_retained": "reduced size",
    "constraint": "inequality constraint row", "constraint_row": "every constraint row "
    "(inequalities, then equalities)", "frf_hz": "receptance frequency (Hz)",
    "response": "x, y, z, rx, ry, rz", "load": "x, y, z, rx, ry, rz",
    "component": "x, y, z, rx, ry, rz",
}


def lookup(path: str) -> Dataset:
    """The declaration of ``path`` (a ``{method}`` part matches any name).

    Raises:
        KeyError: the path is not declared (name the declared ones of its group).
    """
    for ds in DATASETS:
        if ds.path == path or ("{" in ds.path and fnmatch.fnmatch(path, ds.pattern)):
            return ds if ds.path == path else replace(ds, path=path)
    group = path.rsplit("/", 1)[0]
    known = [d.path for d in DATASETS if d.group == group]
    raise KeyError(f"{path}: not a declared result dataset (pipeline/store/result_schema.py); "
                   f"declared in {group}: {known}")


def written_by(stage: str, optional: bool | None = None) -> tuple[str, ...]:
    """The path patterns stage ``stage`` writes (``optional``: only those, or only the others)."""
    return tuple(d.pattern for d in DATASETS if d.written_by == stage
                 and (optional is None or d.optional == optional))


def _cell(text: str) -> str:
    return text.replace("|", "\\|")


def markdown_table() -> str:
    """docs/results.md's table of every dataset (path, dtype, dims, units, stage, description)."""
    rows = ["| path | dtype | dims | units | written by | description |",
            "| --- | --- | --- | --- | --- | --- |"]
    for d in DATASETS:
        units = f"`{_cell(d.units)}`" if d.units else "(text)"
        if d.units_axis:
            units += f" per `{d.units_axis}`"
        extra = " (some runs)" if d.optional else ""
        rows.append(f"| `{d.path}` | {d.dtype} | {_cell(', '.join(d.dims))} | {units} | "
                    f"{d.written_by} | {d.description}{extra} |")
    return "\n".join(rows) + "\n"


if __name__ == "__main__":
    print(markdown_table(), end="")

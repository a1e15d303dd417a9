"""Flexible-link finite elements (docs/method.md §6): beam frames, sparse assembly, loads, modal, Newmark.

Modules (one job each):

- :mod:`~pipeline.fe.sections` — cross-section properties (hollow square/circle, solid, I);
- :mod:`~pipeline.fe.element` — 12×12 Euler–Bernoulli stiffness and consistent mass (local);
- :mod:`~pipeline.fe.transform` — direction cosines with a reference point, local → global;
- :mod:`~pipeline.fe.structure` — the :class:`Structure` and the ``structure`` config schema
  (``kind: frame``); :mod:`~pipeline.fe.robot_structure` — ``kind: robot`` (nodes on links);
  :mod:`~pipeline.fe.lattice` — ``kind: lattice`` (parametric space-frame boom, 10⁴–10⁵ DOF);
  :mod:`~pipeline.fe.generated` — ``kind: generated`` (the link skeleton of any DH/URDF robot);
- :mod:`~pipeline.fe.coupling` — joint springs, prismatic joints and rigid links as exact
  multi-point constraints (K = TᵀKT + diag(k));
- strict keys ("did you mean"): :func:`pipeline.schema.check_keys`; :mod:`~pipeline.fe.check` —
  :func:`check_structure` (supports, connectivity, coincident nodes, mechanisms);
- :mod:`~pipeline.fe.assembly` — :class:`FEModel` / :func:`assemble` → :class:`FEMatrices`;
- :mod:`~pipeline.fe.loads` — gravity and inertia loads through point Jacobians;
- :mod:`~pipeline.fe.modal` — :func:`natural_frequencies` (dense or sparse shift-invert);
- :mod:`~pipeline.fe.newmark` — Newmark β/γ with Rayleigh damping and energy balance;
- :mod:`~pipeline.fe.static` — static deflection with a clear error for missing supports;
- :mod:`~pipeline.fe.response` — tool compliance, tool mode shapes, receptance FRF
  (:class:`FRFOptions`, a schema dataclass for ``modal.frf``);
  :mod:`~pipeline.fe.maps` — stiffness figures of compliance maps (directional, weakest);
- :mod:`~pipeline.fe.stages` — what the runner calls (:func:`modal_stage`,
  :func:`transient_stage`, :func:`fe_reference`);
- :mod:`~pipeline.fe.verify` — the verification suite (``python -m flexarm.pipeline.fe.verify``);
- :mod:`~pipeline.fe.reference_poses` — closed-form elbow-up T3R3 poses for checks/benchmarks.
"""

from .assembly import FEMatrices, FEModel, assemble, fe_model
from .build import structure_from_config
from .check import check_structure
from .modal import natural_frequencies
from .response import FRFOptions
from .stages import ModalResult, TransientResult, fe_reference, modal_stage, transient_stage
from .structure import Structure

__all__ = ["FEMatrices", "FEModel", "FRFOptions", "ModalResult", "Structure", "TransientResult",
           "assemble", "check_structure", "fe_model", "fe_reference", "modal_stage",
           "natural_frequencies", "structure_from_config", "transient_stage"]

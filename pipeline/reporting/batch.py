"""The report's stale runs in one process (``python -m flexarm.pipeline.reporting.batch SPEC``).

Each run goes through :func:`flexarm.run` (the CLI's folder: ``result.h5``, ``result.mcap``,
``.hydra/``, ``flexarm.log``), one after the other in this process, so the interpreter, Hydra and
numba's cached kernels load once instead of once per run. A timing table's repeats are the same
computation executed again in this process (:func:`run_spec`): only their ``/timing``
attributes are kept, in the side-car ``report_run.json`` (``timing``: one dict per execution,
the first is the stored result's), after checking that every repeat gave the stored numbers.

SPEC is a JSON file: a list of ``{"overrides", "config", "run_dir", "repeats", "fingerprint"}``
(``config``: the composed config of ``overrides``, which the repeats run without composing
again; the first execution composes ``overrides`` for its ``.hydra/`` record); OUTCOMES
(the second argument) gets one JSON line per run: ``{"run_dir", "error"}`` (``error`` null when
the run is usable).
"""

from __future__ import annotations

import json
import sys
import tempfile
from pathlib import Path
from typing import Any, TextIO

import h5py
import numpy as np

from ..errors import FlexarmError
from ..store.hdf5 import RESULT_NAME
from ..store.result_schema import TIMING

SIDE_CAR = "report_run.json"
#: result statuses a report can draw from: ``partial`` runs (some samples failed) keep every
#: array; the figure or table says so in its caption
USABLE = ("complete", "partial")


def _timing(result: Path) -> dict[str, float]:
    """The numeric ``/timing`` attributes (s, and machine counts) of a stored result."""
    with h5py.File(result, "r") as f:
        return {k: float(v) for k, v in f[TIMING].attrs.items()
                if np.issubdtype(np.asarray(v).dtype, np.number)}


def _run_once(config: list[str] | dict[str, Any], run_dir: Path) -> dict[str, float]:
    """Run ``config`` (overrides, or a composed config) into ``run_dir`` (:func:`flexarm.run`);
    its ``/timing``. Raises FlexarmError unless the result is usable."""
    import flexarm

    try:
        flexarm.run(config, run_dir)
    except FlexarmError as exc:
        result = run_dir / RESULT_NAME
        if not result.is_file():
            raise
        with h5py.File(result, "r") as f:
            if str(f.attrs.get("status", "?")) not in USABLE:
                raise FlexarmError(f"{exc} (run dir {run_dir})") from None
    return _timing(run_dir / RESULT_NAME)


def differing_numbers(a: Path, b: Path) -> list[str]:
    """Numeric datasets of two results that differ (NaN = NaN), timing data excluded (``/timing``
    and every dataset named ``*time_s``: wall-clock measurements)."""
    out: list[str] = []
    with h5py.File(a, "r") as fa, h5py.File(b, "r") as fb:
        def visit(name: str, obj: Any) -> None:
            if not isinstance(obj, h5py.Dataset) or obj.dtype.kind not in "biufc":
                return
            if name.startswith("timing") or name.endswith("time_s"):
                return
            other = fb.get(name)
            if other is None or not np.array_equal(obj[()], other[()], equal_nan=True):
                out.append("/" + name)
        fa.visititems(visit)
    return out


def run_spec(spec: dict[str, Any]) -> None:
    """Run one job of the report and its timing repeats; write the side-car when all are usable.

    Raises:
        FlexarmError: the run failed, or a repeat gave numbers other than the stored run's
            (then the computation is not repeatable and its timing repeats are not one run).
    """
    overrides, run_dir = list(spec["overrides"]), Path(spec["run_dir"])
    run_dir.mkdir(parents=True, exist_ok=True)
    (run_dir / SIDE_CAR).unlink(missing_ok=True)
    n = int(spec.get("repeats", 1))
    print(f"report: running {' '.join(overrides)} -> {run_dir}"
          + (f" ({n} timed executions)" if n > 1 else ""), file=sys.stderr, flush=True)
    timing = [_run_once(overrides, run_dir)]
    for i in range(1, n):
        with tempfile.TemporaryDirectory(dir=run_dir, prefix=".repeat-") as tmp:
            timing.append(_run_once(spec.get("config") or overrides, Path(tmp)))
            changed = differing_numbers(run_dir / RESULT_NAME, Path(tmp) / RESULT_NAME)
        if changed:
            raise FlexarmError(f"run {' '.join(overrides)}: execution {i + 1} of {n} gave other "
                               f"numbers than the first in {', '.join(changed[:5])}: not repeatable, "
                               "so its timing repeats are not the same computation.")
    (run_dir / SIDE_CAR).write_text(json.dumps(
        {"overrides": overrides, "fingerprint": spec["fingerprint"], "timing": timing}, indent=1))


def run_specs(specs: list[dict[str, Any]], outcomes: TextIO | None = None) -> dict[str, str]:
    """Run every spec (a failure does not stop the others); run_dir → error of the failed ones.
    ``outcomes`` gets one JSON line per spec as it ends."""
    errors: dict[str, str] = {}
    for spec in specs:
        try:
            run_spec(spec)
        except FlexarmError as exc:
            errors[spec["run_dir"]] = str(exc)
        if outcomes is not None:
            outcomes.write(json.dumps({"run_dir": spec["run_dir"],
                                       "error": errors.get(spec["run_dir"])}) + "\n")
            outcomes.flush()
    return errors


def main(argv: list[str] | None = None) -> int:
    """``batch SPEC OUTCOMES``: run SPEC's jobs, one JSON line per job into OUTCOMES."""
    args = sys.argv[1:] if argv is None else argv
    if len(args) != 2:
        print("usage: python -m flexarm.pipeline.reporting.batch SPEC.json OUTCOMES.jsonl",
              file=sys.stderr)
        return 2
    with open(args[1], "w") as fh:
        run_specs(json.loads(Path(args[0]).read_text()), fh)
    return 0


if __name__ == "__main__":
    sys.exit(main())

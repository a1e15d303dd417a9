"""Per-kernel numba compile time of one ``flexarm`` run (issue 20: where a first run's time goes).

Runs the CLI in this process with a listener on numba's ``numba:compile`` events and writes,
per compiled signature, the *exclusive* CPU seconds (its own compile minus the nested compiles
of the callees it triggered while typing) and the inclusive ones. CPU seconds
(``time.process_time``), not wall: on the shared 2-core machine wall time is several times an
idle machine's, while a compile is single-threaded.

Point ``NUMBA_CACHE_DIR`` at a fresh, empty folder to measure a cold run (never delete a shared
cache for this)::

    NUMBA_CACHE_DIR=$(mktemp -d) python -m benchmarks.compile_profile out.json -- robot=urdf

``python -m benchmarks.compile_profile --show out.json [--top 40]`` prints the table of a saved
profile, grouped by module.
"""

from __future__ import annotations

import argparse
import atexit
import json
import sys
import time
from collections import defaultdict
from pathlib import Path


def _record(path: Path) -> None:
    """Register the listener; the profile is written when the process exits."""
    from numba.core import event

    stack: list[list] = []   # [name, module, args, t_start, child_seconds]
    rows: list[dict] = []

    class _Listener(event.Listener):
        def on_start(self, ev: event.Event) -> None:
            data = ev.data or {}
            func = getattr(data.get("dispatcher"), "py_func", None)
            stack.append([getattr(func, "__qualname__", "?"), getattr(func, "__module__", "?"),
                          str(data.get("args", "")), time.process_time(), 0.0])

        def on_end(self, ev: event.Event) -> None:
            name, module, args, t0, child = stack.pop()
            total = time.process_time() - t0
            if stack:
                stack[-1][4] += total
            rows.append({"name": name, "module": module, "args": args, "inclusive_s": total,
                         "exclusive_s": total - child, "depth": len(stack)})

    event.register("numba:compile", _Listener())
    t_start = time.process_time()

    def _write() -> None:
        path.write_text(json.dumps({"argv": sys.argv, "cpu_s": time.process_time() - t_start,
                                    "kernels": rows}, indent=1))

    atexit.register(_write)


def show(path: Path, top: int = 40) -> None:
    """Print a saved profile: per-module totals, then the ``top`` signatures."""
    data = json.loads(path.read_text())
    rows = [r for r in data["kernels"] if r["module"].startswith("flexarm")]
    others = [r for r in data["kernels"] if not r["module"].startswith("flexarm")]
    total = sum(r["exclusive_s"] for r in data["kernels"])
    print(f"{path}: {len(rows)} flexarm signatures compiled, {total:.1f} CPU s compiling "
          f"(numba helpers {sum(r['exclusive_s'] for r in others):.1f} s), process "
          f"{data['cpu_s']:.1f} CPU s")
    per_module: dict[str, list[float]] = defaultdict(lambda: [0, 0.0])
    for r in rows:
        per_module[r["module"]][0] += 1
        per_module[r["module"]][1] += r["exclusive_s"]
    for module, (n, s) in sorted(per_module.items(), key=lambda kv: -kv[1][1]):
        print(f"  {s:7.1f} s  {n:3d}  {module}")
    print("top signatures (exclusive CPU s):")
    for r in sorted(rows, key=lambda r: -r["exclusive_s"])[:top]:
        print(f"  {r['exclusive_s']:7.2f} s  {r['module'].rsplit('.', 1)[-1]}.{r['name']}"
              f"  {r['args'][:90]}")


def main() -> None:
    if len(sys.argv) > 1 and sys.argv[1] == "--show":
        ap = argparse.ArgumentParser()
        ap.add_argument("--show", type=Path, required=True)
        ap.add_argument("--top", type=int, default=40)
        args = ap.parse_args()
        show(args.show, args.top)
        return
    if len(sys.argv) < 2:
        raise SystemExit(__doc__)
    out = Path(sys.argv[1]).resolve()
    overrides = sys.argv[3:] if sys.argv[2:3] == ["--"] else sys.argv[2:]
    _record(out)
    from flexarm.pipeline import cli

    sys.argv = ["flexarm", *overrides]
    cli.main()


if __name__ == "__main__":
    main()

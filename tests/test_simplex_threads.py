"""Results of the simplex and the QP do not depend on the BLAS thread count.

Each case runs in a fresh interpreter with OPENBLAS_NUM_THREADS/OMP_NUM_THREADS = 1, 2 and 4
(the variables are read when numpy loads, so a subprocess is the only way to vary them) and
prints the iteration count, the objective's bits and a hash of the solution's bits. The same
iterations and bit-identical iterates mean the same pivot / active-set path. The NETLIB problems
are the ones whose pivot path changed with two threads before the kernels were made BLAS-free.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]

SCRIPT = r"""
import hashlib, json, sys
import numpy as np
from benchmarks._maros import load
from flexarm.pipeline.optim.mps import read_mps
from flexarm.pipeline.optim.qp import solve_qp
from flexarm.pipeline.optim.simplex import linprog

def digest(status, iterations, fun, x):
    return [int(status), int(iterations), float(fun).hex(), hashlib.sha1(np.asarray(x).tobytes()).hexdigest()]

out = {}
for name in ["israel", "sc205", "boeing2", "lotfi"]:
    p = read_mps(sys.argv[1] + f"/netlib/{name}.mps")
    r = linprog(p.c, p.A_ub if p.A_ub.shape[0] else None, p.b_ub if p.A_ub.shape[0] else None,
                p.A_eq if p.A_eq.shape[0] else None, p.b_eq if p.A_eq.shape[0] else None, p.lb, p.ub)
    out[name] = digest(r.status, r.iterations, r.fun, r.x)
for name in ["CVXQP1_S", "QSHARE2B", "QPCBLEND", "HS118"]:
    P, q, _, G, h, A, b, lb, ub = load(name)
    r = solve_qp(P, q, G, h, A, b, lb, ub)
    out[name] = digest(r.status, r.iterations, r.fun, r.x)
print(json.dumps(out))
"""


def run(threads: int) -> dict:
    env = dict(os.environ, OPENBLAS_NUM_THREADS=str(threads), OMP_NUM_THREADS=str(threads),
               MKL_NUM_THREADS=str(threads), PYTHONPATH=str(ROOT))
    done = subprocess.run([sys.executable, "-c", SCRIPT, str(ROOT / "tests" / "data")], env=env,
                          capture_output=True, text=True, timeout=600, cwd=ROOT)
    assert done.returncode == 0, done.stderr[-2000:]
    return json.loads(done.stdout.strip().splitlines()[-1])


@pytest.fixture(scope="module")
def single():
    return run(1)


@pytest.mark.parametrize("threads", [2, 4])
def test_same_iterates_whatever_the_thread_count(single, threads):
    many = run(threads)
    assert set(many) == set(single)
    for name, ref in single.items():
        assert ref[0] == 0, f"{name}: status {ref[0]}"
        assert many[name] == ref, f"{name}: {threads} threads {many[name]} vs 1 thread {ref}"

"""Many arrays as one byte record: the prepared arguments of a compiled call, unboxed at once.

numba unboxes every array argument of a call from Python on its own (about 0.1 µs each on the
2-core EPYC): the 21 arrays of a prepared IK solve (kinematics, tool, constraints, limits,
options) cost more per call than the solve's result arrays. :func:`pack` copies them once, at
prepare time, into one uint8 array; inside compiled code :func:`f64_1`, :func:`f64_2`,
:func:`f64_3`, :func:`i64_1` and :func:`bool_1` return field ``i`` as a C-contiguous view of it
(the same numba type as the array itself: the kernels it is passed to are not compiled again).

Layout: a header of ``HEAD`` int64 per field — byte offset, byte length, shape (up to 3
dimensions) — then each field's bytes, 8-byte aligned.
"""

from __future__ import annotations

from array import array
from collections.abc import Sequence

import numpy as np
from numba import njit

HEAD = 5  # int64 per field in the header: offset, bytes, d0, d1, d2
#: accessor name: (dtype, dimensions) of the arrays it reads
_KINDS = {"f1": (np.dtype(np.float64), 1), "f2": (np.dtype(np.float64), 2),
          "f3": (np.dtype(np.float64), 3), "i1": (np.dtype(np.int64), 1),
          "b1": (np.dtype(np.bool_), 1)}


def pack(arrays: Sequence[np.ndarray], kinds: Sequence[str]) -> np.ndarray:
    """One uint8 record (a fresh, writable array) holding copies of ``arrays``; ``kinds[i]``
    names the accessor that reads field i (``"f1"``, ``"f2"``, ``"f3"``: float64 of 1–3
    dimensions, ``"i1"``: int64, ``"b1"``: bool; scalars as 1-element arrays). Raises
    ValueError when an array's dtype or dimensions are not its kind's (no silent conversion)."""
    if len(arrays) != len(kinds):
        raise ValueError(f"record.pack: {len(arrays)} arrays but {len(kinds)} kinds")
    head = []
    chunks = []
    offset = 8 * HEAD * len(arrays)
    for i, (a, kind) in enumerate(zip(arrays, kinds)):
        dtype, ndim = _KINDS[kind]
        if not isinstance(a, np.ndarray):
            raise ValueError(f"record.pack: field {i} is a {type(a).__name__}, not an array")
        if a.dtype != dtype or a.ndim != ndim:
            raise ValueError(f"record.pack: field {i} is {a.dtype} with {a.ndim} dimension(s); "
                             f"kind {kind!r} is {dtype} with {ndim}")
        raw = np.ascontiguousarray(a).tobytes()
        head += [offset, len(raw), *a.shape, *(0,) * (HEAD - 2 - ndim)]
        chunks.append(raw + bytes(-len(raw) % 8))
        offset += len(chunks[-1])
    raw = array("q", head).tobytes() + b"".join(chunks)
    return np.frombuffer(bytearray(raw), np.uint8)


@njit(cache=True, inline="always")
def _field(rec, i):
    """(bytes of field ``i``, its header row (HEAD,))."""
    h = rec[8 * HEAD * i:8 * HEAD * (i + 1)].view(np.int64)
    return rec[h[0]:h[0] + h[1]], h


@njit(cache=True, inline="always")
def f64_1(rec, i):
    """Field ``i`` as a (d0,) float64 view."""
    return _field(rec, i)[0].view(np.float64)


@njit(cache=True, inline="always")
def f64_2(rec, i):
    """Field ``i`` as a (d0, d1) float64 view."""
    raw, h = _field(rec, i)
    return raw.view(np.float64).reshape((h[2], h[3]))


@njit(cache=True, inline="always")
def f64_3(rec, i):
    """Field ``i`` as a (d0, d1, d2) float64 view."""
    raw, h = _field(rec, i)
    return raw.view(np.float64).reshape((h[2], h[3], h[4]))


@njit(cache=True, inline="always")
def i64_1(rec, i):
    """Field ``i`` as a (d0,) int64 view."""
    return _field(rec, i)[0].view(np.int64)


@njit(cache=True, inline="always")
def bool_1(rec, i):
    """Field ``i`` as a (d0,) bool view."""
    return _field(rec, i)[0].view(np.bool_)

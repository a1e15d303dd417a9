"""The command line every benchmark shares: ``--quick`` for a short smoke run."""

from __future__ import annotations

import argparse
import warnings


def bench_settings(description: str, argv: list[str] | None = None) -> tuple[bool, int, float]:
    """Parse ``--quick``, silence warnings; returns (quick, repeats, min_time in s)."""
    ap = argparse.ArgumentParser(description=description)
    ap.add_argument("--quick", action="store_true", help="short smoke run")
    args = ap.parse_args(argv)
    warnings.simplefilter("ignore")
    return args.quick, *((3, 0.01) if args.quick else (9, 0.1))

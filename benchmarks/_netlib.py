"""The NETLIB LPs in tests/data/netlib (see the README.txt there): paths and published optima."""

from __future__ import annotations

from pathlib import Path

DATA = Path(__file__).resolve().parents[1] / "tests" / "data" / "netlib"
# published optima (netlib readme); scagr7: the corrected value, see the README note
PUBLISHED = {"afiro": -4.6475314286e2, "sc50a": -6.4575077059e1, "sc50b": -7.0e1,
             "adlittle": 2.2549496316e5, "blend": -3.0812149846e1, "kb2": -1.7499001299e3,
             "recipe": -2.666160e2, "sc105": -5.2202061212e1, "share2b": -4.1573224074e2,
             "stocfor1": -4.1131976219e4, "scagr7": -2.3313898243e6, "sc205": -5.2202061212e1,
             "lotfi": -2.5264706062e1, "boeing2": -3.1501872802e2, "israel": -8.9664482186e5,
             "share1b": -7.6589318579e4}

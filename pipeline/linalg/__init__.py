"""Linear-algebra kernels shared by the linear-solver and reduction plugins.

- :mod:`.checks` — input validation (square, symmetric, finite, right-hand-side shapes);
- :mod:`.triangular` — compiled triangular solves on full storage;
- :mod:`.dense_ldlt`, :mod:`.dense_cholesky` — compiled full-storage factorizations;
- :mod:`.skyline` — profile (skyline) storage and the active-column LDLᵀ;
- :mod:`.householder` — Householder QR and least squares;
- :mod:`.condensation` — static condensation and master-DOF ranking (Guyan, Craig–Bampton).
"""

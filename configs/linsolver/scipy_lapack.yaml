_target_: flexarm.plugins.linsolver.scipy_lapack.ScipyLapack
assume: auto              # auto | spd | general
pivot_tol: 1.0e-12

_target_: flexarm.plugins.linsolver.cholesky.Cholesky
pivot_tol: 1.0e-12        # refuse a squared pivot <= pivot_tol * |A_jj|
check_symmetry: true

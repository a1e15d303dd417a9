_target_: flexarm.plugins.linsolver.ldlt.LDLT
pivot_tol: 1.0e-12        # refuse |d_j| <= pivot_tol * |A_jj|
check_symmetry: true

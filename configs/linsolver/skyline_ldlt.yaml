_target_: flexarm.plugins.linsolver.skyline_ldlt.SkylineLDLT
pivot_tol: 1.0e-12        # refuse |d_j| <= pivot_tol * |A_jj| (singular: missing supports)
check_symmetry: true
ordering: natural         # natural | rcm (reverse Cuthill-McKee renumbering: smaller profile)

_target_: flexarm.plugins.linsolver.qr.QR
rank_tol: 1.0e-12         # refuse |R_kk| <= rank_tol * ||A[:, k]|| (rank deficiency)

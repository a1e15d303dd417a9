_target_: flexarm.plugins.reduction.guyan.Guyan
n_retained: 8             # master DOF (the study: 8…15)
selection: ratio          # ratio (one K_ii/M_ii ranking, as in the study) | iterative

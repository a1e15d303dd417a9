_target_: flexarm.plugins.reduction.none.NoReduction
n_retained: null          # ignored: the full model

_target_: flexarm.plugins.reduction.cms.CraigBampton
n_retained: 8             # interface DOF + fixed-interface modes (the study: 8…15)
n_modes: null             # fixed-interface modes r; null: n_retained - |interface|, or n_retained // 2 without an interface

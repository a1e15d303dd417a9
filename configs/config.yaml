# flexarm — the primary config. Groups and keys are a contract (docs/configs.md).
# Units at the config level: m and degrees; everything stored is SI.
defaults:
  - robot: t3r3
  - task: plate
  - ik: sla
  - rates: qp
  - linsolver: skyline_ldlt
  - reduction: none
  - optional structure: ${robot}   # the FE data of the robot's links, when it has one
  - _self_
  - optional experiment: null      # one per regenerated table/figure (configs/experiment/)

# Which stages run, in pipeline order: task, kinematics, modal, reduction, transient, constrained.
# null = every stage the selected task, robot and structure support.
stages: null

allow_unreachable: false # true: continue past unreachable task samples (the result is partial)

modal:
  n_modes: 6
  max_configs: 100       # configurations analysed, evenly spread over the task (null = every sample)
  compliance: true       # 6x6 tool compliance per configuration (/modal/compliance)
  node_modes: false      # mode shapes at every node too (/modal/node_modes)
  free: false            # free vibration on purpose (no supports; rigid-body modes at 0 Hz)
  frf: null              # tool receptance, e.g. {f_min: 0, f_max: null, n_frequencies: 200, damping_ratio: 0.02, residual: true}

transient:
  dt: 0.01495            # s, Newmark time step (the study's)
  n_steps: null          # null = as many steps as fit in the task duration
  beta: 0.25             # average acceleration (the study writes alpha)
  gamma: 0.5
  damping: null          # e.g. {modes: [1, 2], ratios: [0.02, 0.02]} (Rayleigh)
  update_matrices: true  # re-assemble M(q), K(q) at every step
  gravity: true
  inertia: true
  load_fit_degree: null  # the study's option: fit the loads by a polynomial in time
  initial: rest          # rest (u = u' = 0, the study) | static (start from the static sag)

constrained:             # stages=[…, constrained]: Newmark steps with added linear constraints
  constraints: []        # e.g. [{target: tip, axis: z, lower: -0.001}] (m); {target: dof, index, lower, upper}; {target: row, a: [...], b, kind: le|eq}
  method: l1             # l1 (LP on the residual) | bounded_ls (bounded least squares)
  lp_method: highs       # highs | simplex | karmarkar (method l1)
  tol: 1.0e-9            # activity tolerance (m, rad)

progress: true           # progress bars on stderr for long stages

limits:                  # size budgets checked before any stage runs (raise them on purpose)
  max_samples: 200000
  max_free_dofs: 300000
  max_transient_steps: 100000
  max_memory_gb: 8.0

hydra:
  run:
    dir: runs/${now:%Y-%m-%d}/${now:%H-%M-%S}
  sweep:
    dir: runs/multirun/${now:%Y-%m-%d}/${now:%H-%M-%S}
    subdir: ${hydra.job.num}
  job:
    name: flexarm
    chdir: false
  callbacks:
    sweep_summary:       # one line per multirun: n complete / partial / refused / failed
      _target_: flexarm.pipeline.sweep.SweepSummary

# Steel cantilever, 2 m, solid rectangle 50 mm (y) × 100 mm (z), clamped at the root.
# Benchmark for Euler–Bernoulli frequencies (λL = 1.875104, 4.694091, …), axial and torsion
# modes and the static tip deflection P·L³/(3EI). Schema: pipeline/fe/structure.py.
name: cantilever
kind: frame
reference_point: [0, 0, 10]     # local y = global Z for the beam along X
refine: 1
materials:
  steel: {E: 2.0e11, rho: 7800, nu: 0.3}
sections:
  bar: {shape: solid_rectangle, b: 0.05, h: 0.1}
nodes:
  root: [0, 0, 0]
  tip: [2.0, 0, 0]
members:
  - {name: beam, from: root, to: tip, section: bar, material: steel, n_elements: 20}
supports:
  root: all
tip: tip

# The cantilever of cantilever.yaml with a 78 kg tip mass (= ρAL, mass ratio 1), translational
# DOF only. Frequency equation: 1 + cos λ cosh λ − (M/ρAL)·λ(sin λ cosh λ − cos λ sinh λ) = 0.
name: cantilever_tip_mass
kind: frame
reference_point: [0, 0, 10]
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
masses:
  - {node: tip, mass: 78.0}
supports:
  root: all
tip: tip

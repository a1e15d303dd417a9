# Aluminium space-frame boom: square section 0.5 m, 4 tube longerons, battens, face diagonals and
# one section diagonal per station, clamped at the root, 10 kg tip mass. 1 element per member:
# 24 free DOF per bay (n_bays 417 → 10,008 DOF; 4167 → 100,008). Schema: pipeline/fe/lattice.py.
name: lattice_boom
kind: lattice
n_bays: 40                      # 20 m boom, 960 free DOF
bay_length: 0.5                 # m
width: 0.5                      # m, between longeron axes
cells: 1                        # cells per section side (1 = four longerons)
root: clamped
refine: 1
materials:
  aluminium: {E: 6.9e10, rho: 2700, nu: 0.33}
sections:
  chord: {shape: hollow_circle, outer: 0.05, inner: 0.044}
  lacing: {shape: hollow_circle, outer: 0.03, inner: 0.026}
members:
  longeron: {section: chord, material: aluminium, n_elements: 1}
  batten: {section: lacing, material: aluminium, n_elements: 1}
  diagonal: {section: lacing, material: aluminium, n_elements: 1}
  section_diagonal: {section: lacing, material: aluminium, n_elements: 1}
tip_mass: 10.0                  # kg, split over the four tip joints

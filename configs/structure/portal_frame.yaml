# Steel portal frame: two 3 m columns (IPE-like I section) and a 4 m beam, clamped feet.
# A 3-D frame benchmark (sway mode, beam bending, out-of-plane modes). Columns are vertical, so
# P = (0, 0, 10) is collinear with them: the direction cosines pick another reference point.
name: portal_frame
kind: frame
reference_point: [0, 0, 10]
refine: 1
materials:
  steel: {E: 2.1e11, rho: 7850, nu: 0.3}
sections:
  ipe200: {shape: i_section, h: 0.2, b: 0.1, tf: 0.0085, tw: 0.0056}
nodes:
  foot_left: [0, 0, 0]
  top_left: [0, 0, 3.0]
  top_right: [4.0, 0, 3.0]
  foot_right: [4.0, 0, 0]
members:
  - {name: column_left, from: foot_left, to: top_left, section: ipe200, material: steel,
     n_elements: 8, ref_point: [0, 10, 1.5]}
  - {name: beam, from: top_left, to: top_right, section: ipe200, material: steel, n_elements: 10}
  - {name: column_right, from: foot_right, to: top_right, section: ipe200, material: steel,
     n_elements: 8, ref_point: [4.0, 10, 1.5]}
supports:
  foot_left: all
  foot_right: all
tip: top_right

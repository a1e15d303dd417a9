# Generated link structure of ANY robot (DH or URDF): structure=generated.
# The beam skeleton follows the kinematic model (pipeline/fe/generated.py has the full schema):
# DH links are d along z then a along x, URDF links the joint-origin translations; the tool
# point ends the last link. Nodes: base, j<i> (joint i), j<i>_out, c<i> (DH corners), tool.
# Overrides (contract): structure.joint_stiffness=[k1,…,kn] (N·m/rad for R, N/m for P; null or
# omitted = rigid joints; "stated" = the robot preset's stated_joint_stiffness below),
# structure.rigid_links=true (no beams: rigid, massless links plus the robot's own inertials).
# Effective values: presets.default <- presets.<robot name> <- the non-null keys at the top.
# All values below are project choices unless a source is named.
name: null
kind: generated
materials: null
sections: null
links: null                  # {default|link<i>: {section, material, n_elements|element_length}}
joint_stiffness: null
joint_stiffness_other: null  # per joint null or [tx, ty, tz, rx, ry, rz] in the joint frame
rigid_links: null            # null = false
inertials: null              # auto (URDF / robot inertials) | none
link_masses: null            # DH robots: {link<i>: {mass, com, inertia}} in link i's frame
motor_masses: null           # [m1, …, mn] kg at the joint points
payload: null                # {mass, offset, inertia} in the tool frame
beam_mass: null              # null = split: a link with its own inertial (URDF, link_masses)
                             # shares it with its beams (its mass counted once) | added
reference_point: null        # null = section axes fixed in each link
supports: null               # null = {base: all}
refine: null
nodes: null                  # extra nodes / members / masses in the kind: robot format
members: null
masses: null
tip: null                    # null = tool

presets:
  default:
    materials:
      steel: {E: 2.0e11, rho: 7800, nu: 0.3}
      aluminium: {E: 7.0e10, rho: 2700, nu: 0.33}
    sections:
      default: {shape: hollow_circle, outer: 0.1, inner: 0.08}
    links:
      default: {section: default, material: steel, element_length: 0.25}

  # The study's T3R3 model (docs/method.md §6.4, reference Table 3.1): reproduces configs/structure/
  # t3r3.yaml node for node (tests/test_fe_generated.py checks K and M to round-off).
  t3r3:
    reference_point: [0, 0, 10]
    inertials: none
    materials:
      aluminium: {E: 6.894e10, rho: 2700, nu: 0.3}
    sections:
      upper_arm: {A: 0.01016, Iy: 3.07295e-5, Iz: 3.07295e-5, J: 6.14591e-5}
      forearm: {A: 0.00798, Iy: 1.81e-5, Iz: 1.81e-5, J: 3.62e-5}
    links:
      link2: {section: upper_arm, material: steel, n_elements: 4}
      link3: {section: forearm, material: aluminium, n_elements: 6}
    nodes:
      motor_end: {link: 3, point: [-1.6617, 0, 0]}
    members:
      - {name: rear_extension, from: j3, to: motor_end, link: 3, section: forearm,
         material: aluminium, n_elements: 1}
    masses:
      - {node: j3, mass: 25.0}
      - {node: motor_end, mass: 25.0}
      - {node: tool, mass: 25.0}
    stated_joint_stiffness: [2.0e6, 2.0e6, 1.0e6, 2.0e5, 2.0e5, 1.0e5]

  # PUMA-560: link masses, centres and inertias of Armstrong, Khatib & Burdick (1986), "The
  # explicit dynamic model and inertial parameters of the PUMA 560 arm", ICRA (modified-DH link
  # frames, as tabulated in Corke's Robotics Toolbox mdl_puma560akb). Sections and joint
  # stiffnesses are project choices (cast-aluminium arm, geared joints ~1e4-1e5 N·m/rad).
  puma560:
    inertials: none
    link_masses:
      link1: {mass: 0.0, com: [0, 0, 0], inertia: [0, 0, 0.35]}
      link2: {mass: 17.4, com: [0.068, 0.006, -0.016], inertia: [0.13, 0.524, 0.539]}
      link3: {mass: 4.8, com: [0, -0.070, 0.014], inertia: [0.066, 0.0125, 0.086]}
      link4: {mass: 0.82, com: [0, 0, -0.019], inertia: [1.8e-3, 1.8e-3, 1.3e-3]}
      link5: {mass: 0.34, com: [0, 0, 0], inertia: [0.3e-3, 0.3e-3, 0.4e-3]}
      link6: {mass: 0.09, com: [0, 0, 0.032], inertia: [0.15e-3, 0.15e-3, 0.04e-3]}
    sections:
      upper_arm: {shape: hollow_square, outer: 0.12, inner: 0.105}
      forearm: {shape: hollow_circle, outer: 0.08, inner: 0.07}
    links:
      default: {section: forearm, material: aluminium, element_length: 0.1}
      link2: {section: upper_arm}
    stated_joint_stiffness: [8.0e4, 8.0e4, 4.0e4, 1.0e4, 1.0e4, 5.0e3]

  # Stanford arm: the prismatic boom's travel is a rigid connection (its compliance is the
  # joint-3 axial spring); the revolute joints carry the flexibility. Project choices.
  stanford:
    inertials: none
    link_masses:             # project choices of the order of the original arm's links
      link1: {mass: 9.0, com: [0, 0.02, -0.1], inertia: [0.28, 0.26, 0.07]}
      link2: {mass: 5.0, com: [0, 0, 0], inertia: [0.11, 0.02, 0.10]}
      link3: {mass: 4.3, com: [0, 0, -0.3], inertia: [0.25, 0.25, 0.006]}
      link4: {mass: 1.1, com: [0, 0, 0], inertia: [0.002, 0.001, 0.001]}
      link5: {mass: 0.6, com: [0, 0, 0], inertia: [0.003, 0.003, 0.0004]}
      link6: {mass: 0.5, com: [0, 0, 0.05], inertia: [0.013, 0.013, 0.0003]}
    sections:
      default: {shape: hollow_circle, outer: 0.1, inner: 0.085}
    stated_joint_stiffness: [5.0e4, 5.0e4, 2.0e6, 1.0e4, 1.0e4, 5.0e3]

  # Seven-DOF Stanford arm (prismatic base + the Stanford arm): the Stanford values shifted by
  # one link, a 20 kg carriage on the base slide. Project choices.
  stanford7:
    inertials: none
    link_masses:
      link1: {mass: 20.0, com: [0, 0, 0], inertia: [0.5, 0.5, 0.5]}
      link2: {mass: 9.0, com: [0, 0.02, -0.1], inertia: [0.28, 0.26, 0.07]}
      link3: {mass: 5.0, com: [0, 0, 0], inertia: [0.11, 0.02, 0.10]}
      link4: {mass: 4.3, com: [0, 0, -0.3], inertia: [0.25, 0.25, 0.006]}
      link5: {mass: 1.1, com: [0, 0, 0], inertia: [0.002, 0.001, 0.001]}
      link6: {mass: 0.6, com: [0, 0, 0], inertia: [0.003, 0.003, 0.0004]}
      link7: {mass: 0.5, com: [0, 0, 0.05], inertia: [0.013, 0.013, 0.0003]}
    sections:
      default: {shape: hollow_circle, outer: 0.1, inner: 0.085}
    stated_joint_stiffness: [2.0e6, 5.0e4, 5.0e4, 2.0e6, 1.0e4, 1.0e4, 5.0e3]

  # CESAR 7-DOF arm: steel tubes, project choices.
  cesar7:
    inertials: none
    link_masses:             # project choices: centres at the link frames, diagonal inertias
      link1: {mass: 0.0, com: [0, 0, 0], inertia: [0, 0, 0.5]}
      link2: {mass: 12.0, com: [0, 0, 0], inertia: [0.3, 0.3, 0.1]}
      link3: {mass: 10.0, com: [0, 0, 0], inertia: [0.4, 0.4, 0.05]}
      link4: {mass: 8.0, com: [0, 0, 0], inertia: [0.05, 0.3, 0.3]}
      link5: {mass: 2.0, com: [0, 0, 0], inertia: [0.01, 0.01, 0.01]}
      link6: {mass: 1.5, com: [0, 0, 0], inertia: [0.01, 0.01, 0.01]}
      link7: {mass: 1.0, com: [0, 0, 0], inertia: [0.005, 0.005, 0.005]}
    sections:
      default: {shape: hollow_circle, outer: 0.12, inner: 0.1}
    links:
      default: {section: default, material: steel, element_length: 0.15}
    stated_joint_stiffness: [1.0e5, 1.0e5, 8.0e4, 6.0e4, 2.0e4, 2.0e4, 1.0e4]

  # UR5 (example-robot-data URDF): its own inertials; aluminium tubes (project choice: ~90 mm
  # upper arm and forearm tubes); joint stiffness of the order of Harmonic Drive CSF
  # gears of sizes 14-32 (catalogue torsional stiffness K3 ~ 0.5-5e4 N·m/rad), project choice.
  ur5:
    sections:
      default: {shape: hollow_circle, outer: 0.09, inner: 0.082}
    links:
      default: {section: default, material: aluminium, element_length: 0.2}
    stated_joint_stiffness: [5.0e4, 5.0e4, 3.0e4, 1.0e4, 1.0e4, 1.0e4]

  # Franka Emika Panda (example-robot-data URDF): its own inertials; aluminium castings
  # approximated by tubes (project choice); joint stiffness a project choice of the same order.
  panda:
    sections:
      default: {shape: hollow_circle, outer: 0.11, inner: 0.1}
    links:
      default: {section: default, material: aluminium, element_length: 0.2}
    stated_joint_stiffness: [3.0e4, 3.0e4, 3.0e4, 2.0e4, 1.0e4, 1.0e4, 1.0e4]

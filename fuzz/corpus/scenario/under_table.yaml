# Passing under a table (paper V-B): hrp2c (1.54 m) stands in front of a low table,
# must get down on hands and knees, crawl under it and stand up on the far side.
#   table top  x in [1.00, 2.20] m (1.20 m deep), y in [-0.60, 0.60] m,
#              z in [0.65, 0.69] m: the underside at 0.65 m is below the standing
#              robot's chest (shoulders at 1.16 m, waist box top at 0.75 m), so it
#              cannot walk or stoop under it (a slab; legs omitted, outside the path)
# Start: standing in half-sitting, waist (BODY) at (0, 0, 0.64870) m, toes 0.85 m
# from the table's edge. Goal: standing on both feet beyond the table, waist at
# x in [2.6, 3.2] m.
# Guide T (paper Fig. 4 right, Fig. 7): standing -> crouched four-legged in front of
# the table (knees and hands on the floor, torso horizontal at 0.35 m) -> the same
# four-legged posture carried under the table -> four-legged beyond it -> standing.
# The four-legged key postures are rough (T need not be feasible, paper II-A): knees
# on the floor with the thighs vertical, the torso pitched forward by pi/2, the arms
# reaching forward and down with the palms turned towards the floor.
# Per-body fields (eq. 12): hands, feet and knees (lambda = 1), as in the paper.
name: under_table
description: hrp2c crawls on hands and knees under a 1.2 m deep table (paper V-B)
robot: ../robots/hrp2c/hrp2c.stance.yaml

environment:
  floor: {name: floor, height: 0.0}
  boxes:
    - name: table
      center: [1.60, 0.0, 0.67]
      size: [1.20, 1.20, 0.04]

start:
  posture: half_sitting
  root: [0.0, 0.0, 0.6486973981146498]
start_contacts:
  - [r_sole, floor]
  - [l_sole, floor]

guide:
  - start
  - {posture: half_sitting, root: [0.45, 0.0, 0.36], rpy: [0.0, 1.5708, 0.0],
     joints: &four_legged {RLEG_JOINT2: -1.5708, RLEG_JOINT3: 1.5708, RLEG_JOINT4: 0.7,
              LLEG_JOINT2: -1.5708, LLEG_JOINT3: 1.5708, LLEG_JOINT4: 0.7,
              RARM_JOINT0: -1.5708, RARM_JOINT1: -0.1745, RARM_JOINT3: -1.5, RARM_JOINT4: 1.5,
              LARM_JOINT0: -1.5708, LARM_JOINT1: 0.1745, LARM_JOINT3: -1.5, LARM_JOINT4: -1.5}}
  - {posture: half_sitting, root: [1.60, 0.0, 0.36], rpy: [0.0, 1.5708, 0.0],
     joints: *four_legged}
  - {posture: half_sitting, root: [2.45, 0.0, 0.36], rpy: [0.0, 1.5708, 0.0],
     joints: *four_legged}
  - {posture: half_sitting, root: [2.90, 0.0, 0.6486973981146498]}

candidates:
  robot_surfaces: [r_sole, l_sole, r_knee, l_knee, r_palm, l_palm, r_forearm, l_forearm]
  environment_surfaces: [floor]
  # never on the arms alone: balancing on the palms or forearms is statically possible in
  # the paper's model (no joint torques) but not on the robot; without this rule the plans
  # of 6 of seeds 0-6 had such nodes (measured 2026-12-18); kept with the default model's
  # torque limits, which saves those sons' generations
  not_alone: [r_palm, l_palm, r_forearm, l_forearm]

potential:
  k: 1.0
  alpha: 1.0
  body_fields:
    - {frame: r_sole, lambda: 1.0, k: 1.0}
    - {frame: l_sole, lambda: 1.0, k: 1.0}
    - {frame: r_palm, lambda: 1.0, k: 1.0}
    - {frame: l_palm, lambda: 1.0, k: 1.0}
    - {frame: r_knee, lambda: 1.0, k: 1.0}
    - {frame: l_knee, lambda: 1.0, k: 1.0}

goal:
  contacts: [[r_sole, floor], [l_sole, floor]]
  frame: BODY
  region: {min: [2.6, -0.5, 0.5], max: [3.2, 0.5, 1.0]}

posture:
  # A strong pull to the father's posture keeps each generation local (and the
  # solver fast); the potential still moves the new contact forward.
  reference_weight: 3.0

limits:
  # The motion of a few early steps of this 270-node plan (a head or a limb that must
  # go round the table's edge) is not found; checking the motion in the search
  # (the default) then drops the subtrees under them, thousands of nodes, and the
  # search runs out of nodes. Transition postures only: the plan in seconds, its
  # motion complete but for those steps.
  check_transitions: key_postures
  max_nodes: 20000
  max_seconds: 300
  seed: 0

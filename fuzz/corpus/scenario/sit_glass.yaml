# Sitting on a chair at a table while holding a filled glass vertical in the right
# hand (paper V-A). hrp2c (1.54 m) starts standing 1.5 m from the chair; the chair
# stands between the robot and the table, with a narrow gap between the seat's front
# edge and the table. The robot has to walk around the chair, get into the gap
# (feet under the table top, waist between seat and table) and sit down.
#   chair seat  x in [1.50, 1.90] m, y in [-0.225, 0.225] m, a solid block from the
#               floor to the seat at z = 0.42 m (a stool: no backrest). The paper's
#               chair is about 0.45 m; on hrp2c the hip axis is 0.08 m above the
#               buttocks and the legs are 0.30 + 0.30 + 0.105 m, so at 0.45 m the thighs
#               must slope so steeply to reach the floor with flat soles that the thigh
#               capsule (radius 0.055 m) crosses the seat's front edge within the 0.01 m
#               margin: no seated posture exists (measured with the posture generator);
#               at 0.42 m one does.
#   table top   x in [2.20, 3.00] m, y in [-0.50, 0.50] m, z in [0.68, 0.72] m
#               (top at 0.72 m; a slab, legs omitted)
#   gap         0.30 m between the seat's front edge and the table's edge
# Start: waist (BODY) at (0, 0, 0.64870) m, half-sitting with the right forearm held
# forward so that the glass (tool `glass`, on the right palm) is exactly vertical.
# Task: keep_vertical glass (eq. 10), for every witness posture.
# Goal: sitting: buttocks on the seat, both feet on the floor.
# Guide T: walk to the chair's left, along it, sidestep into the gap, sit.
name: sit_glass
description: hrp2c walks to a chair at a table and sits down holding a glass vertical (paper V-A)
robot: ../robots/hrp2c/hrp2c.stance.yaml

environment:
  floor: {name: floor, height: 0.0}
  boxes:
    - name: chair
      center: [1.70, 0.0, 0.21]
      size: [0.40, 0.45, 0.42]
      surfaces: [{name: seat, face: +z, inset: 0.01, friction: 0.7}]
    - name: table
      center: [2.60, 0.0, 0.70]
      size: [0.80, 1.00, 0.04]
      surfaces: [{name: table_top, face: +z, inset: 0.02, friction: 0.7}]

start:
  posture: half_sitting
  root: [0.0, 0.0, 0.6486973981146498]
  # Upper arm hanging (rolled out 0.1745 rad as in half-sitting), forearm forward; the
  # wrist yaw undoes the roll, so the glass axis (the hand's x) is exactly vertical.
  joints: &glass_forward {RARM_JOINT0: 0.0, RARM_JOINT3: -1.5707963267948966, RARM_JOINT4: -0.1745}
start_contacts:
  - [r_sole, floor]
  - [l_sole, floor]

guide:
  - start
  - {posture: half_sitting, root: [1.10, 0.60, 0.6486973981146498],
     joints: *glass_forward}
  - {posture: half_sitting, root: [2.05, 0.60, 0.6486973981146498],
     joints: *glass_forward}
  - {posture: half_sitting, root: [2.05, 0.0, 0.6486973981146498],
     joints: *glass_forward}
  # seated: a witness of the goal set found with the posture generator (rounded)
  - {posture: half_sitting, root: [1.87, 0.0, 0.50],
     joints: {RLEG_JOINT2: -1.2233, RLEG_JOINT3: 1.4424, RLEG_JOINT4: -0.2191,
              LLEG_JOINT2: -1.2233, LLEG_JOINT3: 1.4424, LLEG_JOINT4: -0.2191,
              RARM_JOINT0: -0.498, RARM_JOINT1: -0.1837, RARM_JOINT2: 0.0053, RARM_JOINT3: -1.0697,
              RARM_JOINT4: -0.1639, RARM_JOINT5: 0.0011, LARM_JOINT1: 0.1896}}

tasks:
  - keep_vertical: {tool: glass, min_up: 0.5}

# The right hand holds the glass; the left hand may help anywhere, but never holds the
# robot alone (the paper's model has no joint torques to forbid it; kept with the default
# model's torque limits, which saves those sons' generations); the thighs and the
# buttocks only on the seat (as in the paper's plan). On the floor or the table top they
# were tried 3942 times in a 1234-node search and never held: half its time.
candidates:
  pairs: [[r_sole, floor], [r_sole, seat], [r_sole, table_top],
          [l_sole, floor], [l_sole, seat], [l_sole, table_top],
          [l_palm, floor], [l_palm, seat], [l_palm, table_top],
          [r_thigh, seat], [l_thigh, seat], [buttocks, seat]]
  not_alone: [l_palm]

potential:
  # Progress along T weighs a quarter of the distance to it: with k = 1 the search was
  # drawn to postures far along T but far from it (standing on the table, on one palm),
  # and 6 of 14 seeds took 1000-6000 nodes; with 0.25 seeds 0-13 plan in 195-316 nodes.
  # (Under the table, k = 1 is the faster.)
  k: 0.25
  alpha: 1.0
  body_fields:   # feet and hands (paper IV), and the buttocks, which the goal puts on the seat
    - {frame: r_sole, lambda: 1.0, k: 1.0}
    - {frame: l_sole, lambda: 1.0, k: 1.0}
    - {frame: r_palm, lambda: 1.0, k: 1.0}
    - {frame: l_palm, lambda: 1.0, k: 1.0}
    - {frame: buttocks, lambda: 1.0, k: 1.0}

goal:
  contacts: [[buttocks, seat], [r_sole, floor], [l_sole, floor]]

posture:
  # A strong pull to the father's posture keeps each generation local (and the
  # solver fast); the potential still moves the new contact forward.
  reference_weight: 3.0

limits:
  max_nodes: 6000
  max_seconds: 120
  seed: 0

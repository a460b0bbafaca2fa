# Walking on flat ground (paper II-A: the planner's basic use): hrp2c starts in its
# half-sitting posture on both feet and walks 2.0 m forward.
# Dimensions: floor at z = 0; start waist (BODY) at (0, 0, 0.64870) m, the half-sitting
# height that puts both soles flat on the floor; goal: both feet on the floor with the
# waist at x in [1.9, 2.3] m, |y| <= 0.3 m.
# default.yaml is the same walk over 1.2 m (the quick-start).
name: walk_flat
description: hrp2c walks 2.0 m forward on flat ground
robot: ../robots/hrp2c/hrp2c.stance.yaml

environment:
  floor: {name: floor, height: 0.0}

start:
  posture: half_sitting
  root: [0.0, 0.0, 0.6486973981146498]
start_contacts:
  - [r_sole, floor]
  - [l_sole, floor]

guide:    # T: the half-sitting posture carried 2.0 m forward
  - start
  - {posture: half_sitting, root: [2.0, 0.0, 0.6486973981146498]}

candidates:
  robot_surfaces: [r_sole, l_sole]
  environment_surfaces: [floor]

potential:
  k: 1.0
  alpha: 1.0
  body_fields:
    - {frame: r_sole, lambda: 1.0, k: 1.0}
    - {frame: l_sole, lambda: 1.0, k: 1.0}

goal:
  contacts: [[r_sole, floor], [l_sole, floor]]
  frame: BODY
  region: {min: [1.9, -0.3, 0.0], max: [2.3, 0.3, 2.0]}

posture:
  # A strong pull to the father's posture keeps each generation local (and the
  # solver fast); the potential still moves the new contact forward.
  reference_weight: 3.0

limits:
  max_nodes: 4000
  max_seconds: 60
  seed: 0

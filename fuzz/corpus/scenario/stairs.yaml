# Climbing stairs: three rises of 0.15 m, each tread 0.30 m deep (run), up to a
# 0.80 m deep landing; 1.0 m wide. Each step is a solid box from the floor to its tread.
#   step_1   x in [0.35, 0.65] m, tread at z = 0.15 m
#   step_2   x in [0.65, 0.95] m, tread at z = 0.30 m
#   landing  x in [0.95, 1.75] m, top   at z = 0.45 m
#   all      y in [-0.5, 0.5] m; treads inset 5 mm (foot 0.23 m long on a 0.29 m tread)
# Start: half-sitting on both feet, waist at (0, 0, 0.64870) m, toes 0.2 m from step_1.
# Goal: both feet on the landing.
name: stairs
description: hrp2c climbs three 0.15 m steps onto a landing
robot: ../robots/hrp2c/hrp2c.stance.yaml

environment:
  floor: {name: floor, height: 0.0}
  boxes:
    - name: step_1
      center: [0.50, 0.0, 0.075]
      size: [0.30, 1.0, 0.15]
      surfaces: [{name: step_1_tread, face: +z, inset: 0.005, friction: 0.7}]
    - name: step_2
      center: [0.80, 0.0, 0.15]
      size: [0.30, 1.0, 0.30]
      surfaces: [{name: step_2_tread, face: +z, inset: 0.005, friction: 0.7}]
    - name: landing
      center: [1.35, 0.0, 0.225]
      size: [0.80, 1.0, 0.45]
      surfaces: [{name: landing_top, face: +z, inset: 0.005, friction: 0.7}]

start:
  posture: half_sitting
  root: [0.0, 0.0, 0.6486973981146498]
start_contacts:
  - [r_sole, floor]
  - [l_sole, floor]

guide:    # T: half-sitting standing on each tread in turn (soles at the tread's centre)
  - start
  - {posture: half_sitting, root: [0.471, 0.0, 0.7986973981146498]}
  - {posture: half_sitting, root: [0.771, 0.0, 0.9486973981146498]}
  - {posture: half_sitting, root: [1.25, 0.0, 1.0986973981146497]}

candidates:
  robot_surfaces: [r_sole, l_sole]
  environment_surfaces: [floor, step_1_tread, step_2_tread, landing_top]

potential:
  k: 1.0
  alpha: 1.0
  body_fields:
    - {frame: r_sole, lambda: 1.0, k: 1.0}
    - {frame: l_sole, lambda: 1.0, k: 1.0}

goal:
  contacts: [[r_sole, landing_top], [l_sole, landing_top]]

posture:
  # A strong pull to the father's posture keeps each generation local (and the
  # solver fast); the potential still moves the new contact forward.
  reference_weight: 3.0

limits:
  max_nodes: 2000
  max_seconds: 30
  seed: 0

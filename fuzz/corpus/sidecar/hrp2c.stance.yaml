# stance sidecar for hrp2c.urdf: collision shapes, contact surfaces, tools, postures.
# Format: see robots/README.md. Lengths in metres, angles in radians, shapes in the
# frame of the URDF link they name.
robot: hrp2c
urdf: hrp2c.urdf

collision:
  - link: BODY           # waist: hip housings and the buttocks plate
    box: {center: [-0.01, 0, 0.01], rpy: [0, 0, 0], size: [0.22, 0.28, 0.18]}
  - link: CHEST_LINK1    # torso, one capsule across the shoulders' inner ends
    capsule: {a: [-0.03, -0.08, 0.17], b: [-0.03, 0.08, 0.17], radius: 0.14}
  - link: HEAD_LINK1
    sphere: {center: [0.02, 0, 0.115], radius: 0.115}
  - link: RLEG_LINK2     # thigh
    capsule: {a: [0, 0, -0.03], b: [0, 0, -0.27], radius: 0.055}
  - link: RLEG_LINK3     # shank
    capsule: {a: [0, 0, -0.03], b: [0, 0, -0.25], radius: 0.05}
  - link: RLEG_LINK3     # knee pad; its front face is the knee contact surface
    box: {center: [0.085, 0, -0.02], rpy: [0, 0, 0], size: [0.07, 0.08, 0.08]}
  - link: RLEG_LINK5     # foot, offset 1 cm outward; its bottom face is the sole
    box: {center: [0.02, -0.01, -0.0725], rpy: [0, 0, 0], size: [0.23, 0.13, 0.065]}
  - link: LLEG_LINK2
    capsule: {a: [0, 0, -0.03], b: [0, 0, -0.27], radius: 0.055}
  - link: LLEG_LINK3
    capsule: {a: [0, 0, -0.03], b: [0, 0, -0.25], radius: 0.05}
  - link: LLEG_LINK3     # knee pad; its front face is the knee contact surface
    box: {center: [0.085, 0, -0.02], rpy: [0, 0, 0], size: [0.07, 0.08, 0.08]}
  - link: LLEG_LINK5
    box: {center: [0.02, 0.01, -0.0725], rpy: [0, 0, 0], size: [0.23, 0.13, 0.065]}
  - link: RARM_LINK2     # upper arm
    capsule: {a: [0, 0, -0.04], b: [0, 0, -0.22], radius: 0.05}
  - link: RARM_LINK3     # forearm
    capsule: {a: [0, 0, -0.03], b: [0, 0, -0.22], radius: 0.045}
  - link: RARM_LINK5     # hand; the palm is its -x face (normal across the wrist pitch axis)
    box: {center: [0, 0, -0.08], rpy: [0, 0, 0], size: [0.07, 0.06, 0.14]}
  - link: RHAND_LINK0    # gripper finger
    box: {center: [0, 0, -0.04], rpy: [0, 0, 0], size: [0.02, 0.02, 0.08]}
  - link: LARM_LINK2
    capsule: {a: [0, 0, -0.04], b: [0, 0, -0.22], radius: 0.05}
  - link: LARM_LINK3
    capsule: {a: [0, 0, -0.03], b: [0, 0, -0.22], radius: 0.045}
  - link: LARM_LINK5     # the palm is its -x face
    box: {center: [0, 0, -0.08], rpy: [0, 0, 0], size: [0.07, 0.06, 0.14]}
  - link: LHAND_LINK0
    box: {center: [0, 0, -0.04], rpy: [0, 0, 0], size: [0.02, 0.02, 0.08]}

self_collision:
  exclude_adjacent: true
  exclude:
    - [BODY, RLEG_LINK2]          # thigh tops sit inside the waist box
    - [BODY, LLEG_LINK2]
    - [BODY, CHEST_LINK1]         # torso over waist, kept apart by the chest joints' limits
    - [RLEG_LINK3, RLEG_LINK5]    # shank and foot meet at the ankle
    - [LLEG_LINK3, LLEG_LINK5]
    - [RARM_LINK3, RARM_LINK5]    # forearm and hand overlap at the wrist
    - [LARM_LINK3, LARM_LINK5]

contact_surfaces:   # polygons in the frame's xy-plane, CCW seen from +z (the outward normal)
  - name: r_sole     # r_sole's y axis points to the robot's right (frame rolled by pi)
    frame: r_sole
    polygon: [[0.135, -0.055], [0.135, 0.075], [-0.095, 0.075], [-0.095, -0.055]]
  - name: l_sole
    frame: l_sole
    polygon: [[0.135, -0.075], [0.135, 0.055], [-0.095, 0.055], [-0.095, -0.075]]
  - name: r_palm
    frame: r_palm
    polygon: [[0.03, -0.025], [0.03, 0.025], [-0.03, 0.025], [-0.03, -0.025]]
  - name: l_palm
    frame: l_palm
    polygon: [[0.03, -0.025], [0.03, 0.025], [-0.03, 0.025], [-0.03, -0.025]]
  - name: r_knee
    frame: r_knee
    polygon: [[0.03, -0.03], [0.03, 0.03], [-0.03, 0.03], [-0.03, -0.03]]
  - name: l_knee
    frame: l_knee
    polygon: [[0.03, -0.03], [0.03, 0.03], [-0.03, 0.03], [-0.03, -0.03]]
  - name: r_thigh    # underside of the thigh when sitting; frame x runs up the thigh
    frame: r_thigh
    polygon: [[0.10, -0.035], [0.10, 0.035], [-0.10, 0.035], [-0.10, -0.035]]
  - name: l_thigh
    frame: l_thigh
    polygon: [[0.10, -0.035], [0.10, 0.035], [-0.10, 0.035], [-0.10, -0.035]]
  - name: r_forearm  # underside of the forearm when it is held forward; x along the forearm
    frame: r_forearm
    polygon: [[0.07, -0.03], [0.07, 0.03], [-0.07, 0.03], [-0.07, -0.03]]
  - name: l_forearm
    frame: l_forearm
    polygon: [[0.07, -0.03], [0.07, 0.03], [-0.07, 0.03], [-0.07, -0.03]]
  - name: buttocks
    frame: buttocks
    polygon: [[0.06, -0.10], [0.06, 0.10], [-0.06, 0.10], [-0.06, -0.10]]

tools:
  - name: glass      # held against the right palm; vertical when the forearm points forward
    frame: r_glass
    axis: [0, 0, 1]

postures:
  half_sitting:
    RLEG_JOINT2: -0.4538
    RLEG_JOINT3: 0.8727
    RLEG_JOINT4: -0.4189
    LLEG_JOINT2: -0.4538
    LLEG_JOINT3: 0.8727
    LLEG_JOINT4: -0.4189
    RARM_JOINT0: 0.2618
    RARM_JOINT1: -0.1745
    RARM_JOINT3: -0.5236
    RHAND_JOINT0: 0.1
    LARM_JOINT0: 0.2618
    LARM_JOINT1: 0.1745
    LARM_JOINT3: -0.5236
    LHAND_JOINT0: 0.1
  root_height: 0.6487

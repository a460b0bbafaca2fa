# stance sidecar for wide3.urdf (format: robots/README.md). Shapes are in the frame of
# the URDF link they name; "battery" is a fixed link merged into TORSO by the loader.
robot: wide3
urdf: wide3.urdf

collision:
  - link: PELVIS
    box: {center: [0, 0, 0], rpy: [0, 0, 0], size: [0.20, 0.30, 0.16]}
  - link: TORSO
    capsule: {a: [-0.02, -0.06, 0.22], b: [-0.02, 0.06, 0.22], radius: 0.15}
  - link: battery
    box: {center: [0, 0, 0], rpy: [0, 0, 0], size: [0.08, 0.25, 0.20]}
  - link: HEAD
    sphere: {center: [0.02, 0, 0.10], radius: 0.12}
  - link: R_HIP_P_LINK
    capsule: {a: [0, 0, -0.03], b: [0, 0, -0.33], radius: 0.065}
  - link: R_KNEE_LINK
    capsule: {a: [0, 0, -0.03], b: [0, 0, -0.32], radius: 0.055}
  - link: R_ANKLE_R_LINK
    box: {center: [0.03, 0, -0.065], rpy: [0, 0, 0], size: [0.25, 0.14, 0.05]}
  - link: L_HIP_P_LINK
    capsule: {a: [0, 0, -0.03], b: [0, 0, -0.33], radius: 0.065}
  - link: L_KNEE_LINK
    capsule: {a: [0, 0, -0.03], b: [0, 0, -0.32], radius: 0.055}
  - link: L_ANKLE_R_LINK
    box: {center: [0.03, 0, -0.065], rpy: [0, 0, 0], size: [0.25, 0.14, 0.05]}
  - link: R_SHOULDER_Y_LINK
    capsule: {a: [0, 0, -0.04], b: [0, 0, -0.26], radius: 0.05}
  - link: R_ELBOW_P_LINK
    capsule: {a: [0, 0, 0], b: [0, 0, -0.08], radius: 0.045}
  - link: R_ELBOW_Y_LINK
    capsule: {a: [0, 0, 0], b: [0, 0, -0.16], radius: 0.04}
  - link: R_WRIST_Y_LINK
    box: {center: [0, 0, -0.07], rpy: [0, 0, 0], size: [0.06, 0.08, 0.14]}
  - link: R_FINGER_LINK
    box: {center: [0, 0, -0.03], rpy: [0, 0, 0], size: [0.02, 0.03, 0.06]}
  - link: L_SHOULDER_Y_LINK
    capsule: {a: [0, 0, -0.04], b: [0, 0, -0.26], radius: 0.05}
  - link: L_ELBOW_P_LINK
    capsule: {a: [0, 0, 0], b: [0, 0, -0.08], radius: 0.045}
  - link: L_ELBOW_Y_LINK
    capsule: {a: [0, 0, 0], b: [0, 0, -0.16], radius: 0.04}
  - link: L_WRIST_Y_LINK
    box: {center: [0, 0, -0.07], rpy: [0, 0, 0], size: [0.06, 0.08, 0.14]}
  - link: L_FINGER_LINK
    box: {center: [0, 0, -0.03], rpy: [0, 0, 0], size: [0.02, 0.03, 0.06]}

self_collision:
  exclude_adjacent: true
  exclude:
    - [PELVIS, R_HIP_P_LINK]         # thigh tops inside the pelvis box
    - [PELVIS, L_HIP_P_LINK]
    - [PELVIS, TORSO]                # kept apart by the waist joints' limits
    - [R_KNEE_LINK, R_ANKLE_R_LINK]  # meet at the ankle
    - [L_KNEE_LINK, L_ANKLE_R_LINK]
    - [R_ELBOW_Y_LINK, R_WRIST_Y_LINK]  # meet at the wrist
    - [L_ELBOW_Y_LINK, L_WRIST_Y_LINK]

contact_surfaces:
  - name: r_sole
    frame: r_sole
    polygon: [[0.155, -0.07], [0.155, 0.07], [-0.095, 0.07], [-0.095, -0.07]]
  - name: l_sole
    frame: l_sole
    polygon: [[0.155, -0.07], [0.155, 0.07], [-0.095, 0.07], [-0.095, -0.07]]
  - name: r_palm
    frame: r_palm
    polygon: [[0.03, -0.04], [0.03, 0.04], [-0.03, 0.04], [-0.03, -0.04]]
  - name: l_palm
    frame: l_palm
    polygon: [[0.03, -0.04], [0.03, 0.04], [-0.03, 0.04], [-0.03, -0.04]]
  - name: r_knee
    frame: r_knee
    polygon: [[0.03, -0.03], [0.03, 0.03], [-0.03, 0.03], [-0.03, -0.03]]
  - name: l_knee
    frame: l_knee
    polygon: [[0.03, -0.03], [0.03, 0.03], [-0.03, 0.03], [-0.03, -0.03]]
  - name: r_thigh
    frame: r_thigh
    polygon: [[0.12, -0.04], [0.12, 0.04], [-0.12, 0.04], [-0.12, -0.04]]
  - name: l_thigh
    frame: l_thigh
    polygon: [[0.12, -0.04], [0.12, 0.04], [-0.12, 0.04], [-0.12, -0.04]]
  - name: r_forearm
    frame: r_forearm
    polygon: [[0.06, -0.025], [0.06, 0.025], [-0.06, 0.025], [-0.06, -0.025]]
  - name: l_forearm
    frame: l_forearm
    polygon: [[0.06, -0.025], [0.06, 0.025], [-0.06, 0.025], [-0.06, -0.025]]
  - name: buttocks
    frame: buttocks
    polygon: [[0.06, -0.11], [0.06, 0.11], [-0.06, 0.11], [-0.06, -0.11]]

tools:
  - name: glass
    frame: r_glass
    axis: [0, 0, 1]

postures:
  half_sitting:
    R_HIP_P: -0.3
    R_KNEE: 0.6
    R_ANKLE_P: -0.3
    L_HIP_P: -0.3
    L_KNEE: 0.6
    L_ANKLE_P: -0.3
    R_SHOULDER_P: 0.2
    R_SHOULDER_R: -0.15
    R_ELBOW_P: -0.5
    L_SHOULDER_P: 0.2
    L_SHOULDER_R: 0.15
    L_ELBOW_P: -0.5
  root_height: 0.851859445

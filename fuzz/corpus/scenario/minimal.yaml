# A small valid scenario; the bad_*.yaml files each break one thing of it.
name: minimal
robot: ../../../robots/hrp2c/hrp2c.stance.yaml
environment:
  floor: {name: floor, height: 0.0}
  boxes:
    - name: step
      center: [0.8, 0.0, 0.1]
      size: [0.4, 0.6, 0.2]
      surfaces: [{name: step_top, face: +z, inset: 0.01, friction: 0.6}]
start:
  posture: half_sitting
  root: [0.0, 0.0, 0.6486973981146498]
start_contacts: [[r_sole, floor], [l_sole, floor]]
guide:
  - start
  - {posture: half_sitting, root: [0.8, 0.0, 0.8486973981146498], yaw: 0.1}
goal:
  contacts: [[r_sole, step_top], [l_sole, step_top]]

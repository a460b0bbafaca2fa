# The same robot, the arm's shapes replaced by a capsule; base and tip from the URDF.
robot: urdf_shapes
urdf: urdf_shapes.urdf
collision:
  - link: arm
    capsule: {a: [0, 0, 0.05], b: [0, 0, 0.3], radius: 0.035}

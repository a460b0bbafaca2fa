# urdf_shapes with adjacent links checked, and an SRDF that excludes base / arm (through
# the tip, merged into the arm) and names two postures, one of which the sidecar gives too.
robot: urdf_shapes
urdf: ../../collision/data/urdf_shapes.urdf
srdf: urdf_shapes.srdf
self_collision:
  exclude_adjacent: false
postures:
  lowered: {shoulder: -0.25}
  root_height: 0.3

# The robot of urdf_shapes.urdf with no collision list: its shapes are the URDF's own.
robot: urdf_shapes
urdf: urdf_shapes.urdf

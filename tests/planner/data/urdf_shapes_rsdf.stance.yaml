# urdf_shapes with its shapes from the URDF and its contact surfaces from RSDF files.
robot: urdf_shapes
urdf: ../../collision/data/urdf_shapes.urdf
rsdf: rsdf

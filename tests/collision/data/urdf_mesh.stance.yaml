# A robot whose URDF gives a mesh collision: an error until meshes are read.
robot: urdf_shapes
urdf: urdf_mesh.urdf

find_package(urdfdom REQUIRED)

stance_add_module(kinematics
  SOURCES
    src/argument_check.cpp
    src/spatial.cpp
    src/model.cpp
    src/batch_sincos.cpp
    src/forward_kinematics.cpp
    src/jacobians.cpp
    src/center_of_mass.cpp
    src/static_torques.cpp
    src/configuration.cpp
    src/reach.cpp
    src/urdf_loader.cpp
  PUBLIC_DEPS Eigen3::Eigen
  PRIVATE_DEPS urdfdom::urdfdom_model)

find_package(urdfdom REQUIRED)

stance_add_test(kinematics_tests LABEL kinematics
  SOURCES
    spatial_test.cpp
    batch_sincos_test.cpp
    forward_kinematics_test.cpp
    jacobian_test.cpp
    center_of_mass_test.cpp
    static_torques_test.cpp
    configuration_test.cpp
    reach_test.cpp
    urdf_loader_test.cpp
    allocation_test.cpp
    argument_check_test.cpp
  DEPS stance::kinematics urdfdom::urdfdom_model)

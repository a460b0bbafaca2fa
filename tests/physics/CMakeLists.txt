# The physics check against MuJoCo (label physics).
stance_add_test(physics_tests LABEL physics
  SOURCES physics_test.cpp
  DEPS stance::physics ${STANCE_MUJOCO_LIBRARY})
target_include_directories(physics_tests PRIVATE ${STANCE_MUJOCO_INCLUDE_DIR})

# The physics check against MuJoCo (label physics).
stance_add_test(physics_tests LABEL physics
  SOURCES physics_test.cpp
  DEPS stance::physics ${STANCE_MUJOCO_LIBRARY})
target_include_directories(physics_tests PRIVATE ${STANCE_MUJOCO_INCLUDE_DIR})

add_test(NAME Physics.SimulateCommandLine
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/simulate_cli_test.sh $<TARGET_FILE:stance> ${PROJECT_SOURCE_DIR})
set_tests_properties(Physics.SimulateCommandLine PROPERTIES LABELS physics TIMEOUT 600
                     PASS_REGULAR_EXPRESSION "stance simulate CLI: ok")

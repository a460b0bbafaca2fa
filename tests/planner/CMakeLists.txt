stance_add_test(posture_tests LABEL posture
  SOURCES
    posture_generator_test.cpp
    posture_jacobian_test.cpp
    posture_allocation_test.cpp
    posture_catalogue_test.cpp
    balance_margin_test.cpp
  DEPS stance::formats)

# Scenario and plan files (written by the scenario work; built once present).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/scenario_test.cpp AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/plan_writer_test.cpp)
  stance_add_test(planner_io_tests LABEL planner
    SOURCES
      scenario_test.cpp
      rsdf_test.cpp
      srdf_test.cpp
      plan_writer_test.cpp
    DEPS stance::formats yaml-cpp)
endif()

stance_add_test(planner_tests LABEL planner
  SOURCES
    planner_test.cpp
    potential_test.cpp
    job_queue_test.cpp
    thread_pool_test.cpp
    posture_batch_test.cpp
    son_candidates_test.cpp
    nodes_by_surfaces_test.cpp
    motion_test.cpp
    scenario_builder_test.cpp
  DEPS stance::formats)

# stance plan stopped by SIGINT and SIGTERM: a clean exit, nothing written.
add_test(NAME Planner.PlanCommandInterrupted
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plan_signal_test.sh $<TARGET_FILE:stance> ${PROJECT_SOURCE_DIR})
set_tests_properties(Planner.PlanCommandInterrupted PROPERTIES LABELS planner TIMEOUT 300)

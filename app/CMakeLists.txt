# The stance command (build/stance), on the libraries; nothing below it includes it.
# view and figures come with the viewer (STANCE_BUILD_VIEWER), simulate with
# the physics check (STANCE_BUILD_PHYSICS).
find_package(CLI11 2.1 REQUIRED CONFIG)
add_executable(stance main.cpp plan_command.cpp export_command.cpp robot_command.cpp reproduce_command.cpp
                      signal_stop.cpp data_directory.cpp)
target_link_libraries(stance PRIVATE stance::formats CLI11::CLI11)
if(TARGET stance_viewer)
  target_sources(stance PRIVATE view_commands.cpp reproduce_figures.cpp)
  target_link_libraries(stance PRIVATE stance::viewer stance::figures)
  target_compile_definitions(stance PRIVATE STANCE_WITH_VIEWER)
endif()
if(TARGET stance_physics)
  target_sources(stance PRIVATE simulate_command.cpp)
  target_link_libraries(stance PRIVATE stance::physics)
  target_compile_definitions(stance PRIVATE STANCE_WITH_PHYSICS)
endif()
target_compile_definitions(stance PRIVATE STANCE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                          STANCE_VERSION="${PROJECT_VERSION}")
set_target_properties(stance PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
stance_target_options(stance)
install(TARGETS stance RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The data it ships, in the source tree's layout (data_directory.hpp).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/robots ${PROJECT_SOURCE_DIR}/scenarios
        DESTINATION ${CMAKE_INSTALL_DATADIR}/stance)

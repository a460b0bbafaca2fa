# The stance command (build/stance), on the libraries; nothing below it includes it.
find_package(CLI11 2.1 REQUIRED CONFIG)
add_executable(stance main.cpp plan_command.cpp export_command.cpp view_commands.cpp simulate_command.cpp
                      reproduce_command.cpp signal_stop.cpp)
target_link_libraries(stance PRIVATE stance::planner stance::viewer stance::physics CLI11::CLI11)
target_compile_definitions(stance PRIVATE STANCE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                          STANCE_VERSION="${PROJECT_VERSION}")
set_target_properties(stance PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
stance_target_options(stance)
install(TARGETS stance RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

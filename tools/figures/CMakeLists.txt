# The paper's figures from plans (`stance figures`, `stance reproduce --figures`):
# a tool of the stance program on the viewer, not one of the installed libraries.
# The filmstrip is drawn by the viewer page in headless Chromium, the exploration
# scatter by exploration_scatter.py with Debian's matplotlib.
find_package(nlohmann_json 3.10 REQUIRED)

add_library(stance_figures STATIC
  src/figures.cpp
  src/run_program.cpp
  src/temporary_directory.cpp)
add_library(stance::figures ALIAS stance_figures)
target_include_directories(stance_figures PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                          PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(stance_figures PUBLIC stance::viewer PRIVATE nlohmann_json::nlohmann_json)
stance_target_options(stance_figures)

install(FILES exploration_scatter.py DESTINATION ${CMAKE_INSTALL_DATADIR}/stance/tools/figures)

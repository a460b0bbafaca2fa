find_package(nlohmann_json 3.10 REQUIRED)

# The glass fixture plan, shared by the suites and the browser test.
add_library(stance_viewer_fixture STATIC fixture_plan.cpp)
target_link_libraries(stance_viewer_fixture PUBLIC stance::formats)
target_compile_definitions(stance_viewer_fixture PRIVATE STANCE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
stance_target_options(stance_viewer_fixture)

stance_add_test(viewer_tests LABEL viewer
  SOURCES
    viewer_test_support.cpp
    plan_file_test.cpp
    view_scene_test.cpp
    viewer_page_test.cpp
    figures_test.cpp
  DEPS stance::viewer stance::figures stance_viewer_fixture nlohmann_json::nlohmann_json)

add_executable(viewer_fixture_plan fixture_plan_main.cpp)
target_link_libraries(viewer_fixture_plan PRIVATE stance_viewer_fixture)
stance_target_options(viewer_fixture_plan)

# The page in headless Chromium: drawn, playable, no console error.
add_test(NAME Viewer.BrowserPlaysPlan
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.sh $<TARGET_FILE:stance>
                 $<TARGET_FILE:viewer_fixture_plan> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/browser)
set_tests_properties(Viewer.BrowserPlaysPlan PROPERTIES LABELS viewer TIMEOUT 600 SKIP_RETURN_CODE 77)

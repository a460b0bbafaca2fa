# The stance command line (app/).
add_test(NAME App.CommandLine COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:stance> ${PROJECT_SOURCE_DIR})
set_tests_properties(App.CommandLine PROPERTIES LABELS app TIMEOUT 600)

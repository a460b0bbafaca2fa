# The stance command line (app/), with the commands this build has.
set(commands plan export robot reproduce)
if(TARGET stance_viewer)
  list(APPEND commands view figures)
endif()
if(TARGET stance_physics)
  list(APPEND commands simulate)
endif()
string(REPLACE ";" "," commands "${commands}")
add_test(NAME App.CommandLine
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:stance> ${PROJECT_SOURCE_DIR} ${commands})
set_tests_properties(App.CommandLine PROPERTIES LABELS app TIMEOUT 600)

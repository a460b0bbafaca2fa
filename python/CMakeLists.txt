# The Python module `stance` (pybind11, Debian's pybind11-dev), for Debian's python3:
# its numpy and pytest are the ones the tests use. Installed under
# lib/python3.X/dist-packages, on that interpreter's path for the /usr/local prefix.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 REQUIRED CONFIG)

pybind11_add_module(stance_python stance_module.cpp)
set_target_properties(stance_python PROPERTIES OUTPUT_NAME _stance
                                               LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/stance)
target_link_libraries(stance_python PRIVATE stance::formats)
target_compile_definitions(stance_python PRIVATE STANCE_VERSION="${PROJECT_VERSION}")
stance_target_options(stance_python)
# The package beside the module in the build tree, so that PYTHONPATH=build/python works.
configure_file(stance/__init__.py ${PROJECT_BINARY_DIR}/python/stance/__init__.py COPYONLY)

set(STANCE_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where the Python package is installed, relative to the prefix")
install(TARGETS stance_python LIBRARY DESTINATION ${STANCE_PYTHON_INSTALL_DIR}/stance)
install(FILES stance/__init__.py DESTINATION ${STANCE_PYTHON_INSTALL_DIR}/stance)

if(STANCE_BUILD_TESTS)
  add_test(NAME Python.Bindings
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(Python.Bindings PROPERTIES LABELS python TIMEOUT 600
                       ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;STANCE_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()

# The Python module's tests (pytest, Debian's python3-pytest), run by CTest as one test.
# The module is imported from the build tree (PYTHONPATH); the command line and the data
# directory are passed by environment variables, never found by relative paths.
if(NOT TARGET gaitcont_python OR NOT TARGET gaitcont_cli)
  return()
endif()

add_test(NAME python_tests
         COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(python_tests PROPERTIES
  ENVIRONMENT "PYTHONPATH=$<TARGET_FILE_DIR:gaitcont_python>/..;GAITCONT_CLI=$<TARGET_FILE:gaitcont_cli>;GAITCONT_DATA_DIR=${PROJECT_SOURCE_DIR}/data;GAITCONT_SOURCE_DIR=${PROJECT_SOURCE_DIR};MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1"
  TIMEOUT 300 LABELS python)
# The example's compass-gait plugin built in the tree (tests/plugin), for test_plugin.py.
if(TARGET compass_gait_plugin)
  add_dependencies(gaitcont_python compass_gait_plugin wrong_abi_plugin)
  set_property(TEST python_tests APPEND PROPERTY ENVIRONMENT
    "GAITCONT_TEST_PLUGIN=$<TARGET_FILE:compass_gait_plugin>"
    "GAITCONT_WRONG_ABI_PLUGIN=$<TARGET_FILE:wrong_abi_plugin>")
endif()

# The installed package end to end: `cmake --install` of this build into a temporary prefix,
# the out-of-tree example (examples/own_model) configured and built against it with
# find_package, and the installed command line and Python package loading its plugin.
# Everything it writes is under ${CMAKE_CURRENT_BINARY_DIR}/work (removed first), except the
# install_manifest.txt that every `cmake --install` leaves in the build directory.
if(NOT TARGET gaitcont_cli)
  return()
endif()
set(python_dir "")
if(TARGET gaitcont_python)
  set(python_dir ${GAITCONT_PYTHON_INSTALL_DIR})
endif()
add_test(NAME install_and_plugin
         COMMAND ${CMAKE_COMMAND}
           -DBUILD_DIR=${PROJECT_BINARY_DIR}
           -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
           -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
           -DCXX=${CMAKE_CXX_COMPILER}
           -DGENERATOR=${CMAKE_GENERATOR}
           -DPYTHON_DIR=${python_dir}
           -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
set_tests_properties(install_and_plugin PROPERTIES TIMEOUT 600 LABELS slow)

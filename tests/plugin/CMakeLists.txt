# The model registry and plugins: the example's compass-gait plugin built in the tree, plugins
# that must be refused (no entry point, other headers, a taken name), and the command line's
# and the Python module's loading of them.
function(gaitcont_add_test_plugin name)
  add_library(${name} MODULE ${ARGN})
  target_link_libraries(${name} PRIVATE gaitcont::gaitcont)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  gaitcont_set_warnings(${name})
endfunction()

gaitcont_add_test_plugin(compass_gait_plugin ${PROJECT_SOURCE_DIR}/examples/own_model/compass_gait_plugin.cc)
gaitcont_add_test_plugin(throwing_plugin throwing_plugin.cc)
# Neither links the library: they name none of its symbols.
add_library(no_entry_plugin MODULE no_entry_plugin.cc)
add_library(wrong_abi_plugin MODULE wrong_abi_plugin.cc)
set_target_properties(no_entry_plugin wrong_abi_plugin PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

gaitcont_add_test(plugin_test plugin_test.cc)
add_dependencies(plugin_test compass_gait_plugin throwing_plugin no_entry_plugin wrong_abi_plugin)
target_include_directories(plugin_test PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(plugin_test PRIVATE
  GAITCONT_TEST_PLUGIN="$<TARGET_FILE:compass_gait_plugin>"
  GAITCONT_THROWING_PLUGIN="$<TARGET_FILE:throwing_plugin>"
  GAITCONT_NO_ENTRY_PLUGIN="$<TARGET_FILE:no_entry_plugin>"
  GAITCONT_WRONG_ABI_PLUGIN="$<TARGET_FILE:wrong_abi_plugin>")

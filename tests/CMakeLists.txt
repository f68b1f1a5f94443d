include(GoogleTest)

# gaitcont_add_test(NAME SOURCES...): a GoogleTest program discovered by CTest, with the data
# directory and the command-line binary reached through compile definitions.
function(gaitcont_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE gaitcont::gaitcont gaitcont::studies GTest::gtest_main GTest::gmock
                                        nlohmann_json::nlohmann_json)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    GAITCONT_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
    GAITCONT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(TARGET gaitcont_cli)
    add_dependencies(${name} gaitcont_cli)
    target_compile_definitions(${name} PRIVATE GAITCONT_CLI="$<TARGET_FILE:gaitcont_cli>")
  endif()
  gaitcont_set_warnings(${name})
  gaitcont_pch(${name} tests ${GAITCONT_PCH_COMMON} <filesystem> <gtest/gtest.h> <gmock/gmock.h>
               <nlohmann/json.hpp>)
  gtest_discover_tests(${name} TEST_PREFIX "${name}." DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 600)
endfunction()

add_subdirectory(model)
add_subdirectory(sim)
add_subdirectory(poincare)
add_subdirectory(classic)
add_subdirectory(continuation)
add_subdirectory(optimize)
if(TARGET gaitcont_cli)
  add_subdirectory(cli)
endif()
# Suites that live in their own folders and bring their own conditions.
foreach(suite scan python robustness fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${suite}/CMakeLists.txt)
    add_subdirectory(${suite})
  endif()
endforeach()

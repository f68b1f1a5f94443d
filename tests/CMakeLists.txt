include(GoogleTest)

# gaitcont_add_test(NAME SOURCES... [ONE_PROCESS] [LABELS LABEL...]): a GoogleTest program
# run by CTest, with the data directory and the command-line binary reached through compile
# definitions.
# - Each test case is its own CTest test (run in parallel), unless ONE_PROCESS: then the
#   program runs once, as one CTest test, so that a fixture computed in SetUpTestSuite (the
#   Fig. 10 study) is computed once rather than once per case.
# - Labels (`ctest -L fast`, `-LE slow`): `fast` unless LABELS says otherwise; `slow` marks
#   programs whose cases take over 10 s each in Release on 2 cores, `mpi` those that run mpirun.
function(gaitcont_add_test name)
  cmake_parse_arguments(ARG "ONE_PROCESS" "" "LABELS" ${ARGN})
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE gaitcont::gaitcont gaitcont::studies GTest::gtest_main
                                        GTest::gmock nlohmann_json::nlohmann_json)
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
  set(labels ${ARG_LABELS})
  if(NOT labels)
    set(labels fast)
  endif()
  if(ARG_ONE_PROCESS)
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES TIMEOUT 600 LABELS "${labels}")
  else()
    gtest_discover_tests(${name} TEST_PREFIX "${name}." DISCOVERY_TIMEOUT 120
                         PROPERTIES TIMEOUT 600 LABELS "${labels}")
  endif()
endfunction()

# The architecture's rules (layers include one way; small files): scripts/check-architecture.py.
add_test(NAME architecture_check
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check-architecture.py ${PROJECT_SOURCE_DIR})
set_tests_properties(architecture_check PROPERTIES LABELS fast)
# Every tracked C++ file formatted as .clang-format says (clang-format-14): scripts/check-format.sh.
add_test(NAME format_check COMMAND /bin/bash ${PROJECT_SOURCE_DIR}/scripts/check-format.sh)
set_tests_properties(format_check PROPERTIES LABELS fast)

add_subdirectory(model)
add_subdirectory(sim)
add_subdirectory(poincare)
add_subdirectory(classic)
add_subdirectory(continuation)
add_subdirectory(optimize)
add_subdirectory(io)
if(TARGET gaitcont_cli)
  add_subdirectory(cli)
endif()
# Suites that live in their own folders and bring their own conditions.
foreach(suite scan analysis plugin python robustness fuzz install)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${suite}/CMakeLists.txt)
    add_subdirectory(${suite})
  endif()
endforeach()

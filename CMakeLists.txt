cmake_minimum_required(VERSION 3.25)
project(gaitcont VERSION 0.2.0
        DESCRIPTION "Limit cycles, stability and continuation of walking robots with impacts"
        LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GAITCONT_BUILD_APPS "Build the gaitcont command line" ${PROJECT_IS_TOP_LEVEL})
option(GAITCONT_BUILD_TESTS "Build the test suites" ${PROJECT_IS_TOP_LEVEL})
option(GAITCONT_BUILD_BENCH "Build the Google Benchmark programs" ${PROJECT_IS_TOP_LEVEL})
option(GAITCONT_BUILD_PYTHON "Build the Python module (pybind11, /usr/bin/python3)" ${PROJECT_IS_TOP_LEVEL})
option(GAITCONT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GAITCONT_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; make fuzz)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(GaitcontWarnings)
include(GaitcontDependencies)
include(GaitcontPch)

# The sanitizer tree (make asan, make fuzz): ASan + UBSan for everything we compile. With
# GAITCONT_FUZZ as well (clang), the same tree also builds the libFuzzer programs of
# tests/fuzz, so the fuzzers reuse the sanitized library instead of a third build of it.
if(GAITCONT_SANITIZE OR GAITCONT_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

if(GAITCONT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GAITCONT_FUZZ needs clang (CXX=clang++): libFuzzer is clang's")
  endif()
  # Coverage instrumentation for the library's parsers and the fuzz targets (lib/CMakeLists.txt,
  # tests/fuzz/CMakeLists.txt); the fuzz programs link libFuzzer's main. The test programs
  # and the command line are not instrumented: the library's coverage callbacks resolve to
  # the sanitizer runtime's no-op defaults there.
  set(GAITCONT_FUZZ_COVERAGE -fsanitize=fuzzer-no-link)
endif()

add_subdirectory(lib)
if(GAITCONT_BUILD_APPS)
  add_subdirectory(apps)
endif()
if(GAITCONT_BUILD_PYTHON AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/python/CMakeLists.txt)
  add_subdirectory(python)
endif()
if(GAITCONT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GAITCONT_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# The package for find_package(gaitcont 0.2 CONFIG) (docs/plugins.md): gaitcont::gaitcont and
# gaitcont::studies, their dependencies found again by find_dependency.
include(CMakePackageConfigHelpers)
set(GAITCONT_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/gaitcont)
install(EXPORT gaitcontTargets NAMESPACE gaitcont:: DESTINATION ${GAITCONT_CMAKE_DIR})
configure_package_config_file(cmake/gaitcontConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/gaitcontConfig.cmake INSTALL_DESTINATION ${GAITCONT_CMAKE_DIR})
# 0.x: a minor version may change the interface (and the plugin ABI).
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/gaitcontConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/gaitcontConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/gaitcontConfigVersion.cmake
        DESTINATION ${GAITCONT_CMAKE_DIR})

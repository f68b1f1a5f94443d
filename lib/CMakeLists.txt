# Sources by folder, one folder per layer (scripts/check-architecture.py has their order); a glob per
# folder (CONFIGURE_DEPENDS) so that new model, continuation and optimisation files are picked
# up without editing this list.
file(GLOB GAITCONT_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/src/common/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/src/model/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/src/sim/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/src/poincare/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/src/continuation/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/src/optimize/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/src/scan/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/src/io/*.cc)
add_library(gaitcont ${GAITCONT_SOURCES})
add_library(gaitcont::gaitcont ALIAS gaitcont)
# Position-independent so that the Python module (python/) can link the same static library.
set_target_properties(gaitcont PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(gaitcont PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_features(gaitcont PUBLIC cxx_std_20)
# Model and simulation headers use Eigen, ceres/jet.h, odeint and fmt, and io/json.h names
# nlohmann-json's types (json_fwd.hpp): public dependencies.
target_link_libraries(gaitcont
  PUBLIC Eigen3::Eigen Ceres::ceres Boost::headers fmt::fmt nlohmann_json::nlohmann_json
  PRIVATE yaml-cpp NLopt::nlopt_cxx)
target_compile_definitions(gaitcont PUBLIC GAITCONT_VERSION="${PROJECT_VERSION}")
gaitcont_set_warnings(gaitcont)
gaitcont_pch(gaitcont lib ${GAITCONT_PCH_COMMON} <nlohmann/json.hpp>)
if(GAITCONT_FUZZ)
  # libFuzzer's coverage guidance for the parsers only. Instrumenting the whole library (every
  # comparison in the integrator's loops traced) made the sanitizer tree's test suite some 60
  # times slower than the Release one (the Fig. 10 study: 1.5 s -> 100 s per test).
  set_source_files_properties(src/io/parameter_settings.cc src/common/input_file.cc
                              src/model/parameter.cc
                              PROPERTIES COMPILE_OPTIONS "${GAITCONT_FUZZ_COVERAGE}"
                                         SKIP_PRECOMPILE_HEADERS ON)
endif()

# The paper's studies (Fig. 10), above the generic core: a library of their own, so that
# nothing in the core can depend on them.
file(GLOB GAITCONT_STUDIES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/studies/*.cc)
add_library(gaitcont_studies ${GAITCONT_STUDIES_SOURCES})
add_library(gaitcont::studies ALIAS gaitcont_studies)
set_target_properties(gaitcont_studies PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(gaitcont_studies PUBLIC gaitcont PRIVATE nlohmann_json::nlohmann_json)
# The figure helpers shared with io/ (CSV records, gnuplot scripts) are private to the library.
target_include_directories(gaitcont_studies PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/io)
gaitcont_set_warnings(gaitcont_studies)
# No precompiled header: the library group's is built with the core's private definitions
# (NLopt's), which differ, and two sources do not pay for one of their own.

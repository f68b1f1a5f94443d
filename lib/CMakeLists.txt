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
  ${CMAKE_CURRENT_SOURCE_DIR}/src/analysis/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/src/io/*.cc)
# A shared library: the command line, the Python module and every model plugin
# (docs/plugins.md) then share one copy of the process-wide state (the model registry, the
# stop flag of common/interrupt.h), and a plugin links gaitcont::gaitcont as any consumer does.
# -fno-semantic-interposition: calls inside the library bind locally (as in the static
# library), nothing interposes the library's own functions.
add_library(gaitcont SHARED ${GAITCONT_SOURCES})
add_library(gaitcont::gaitcont ALIAS gaitcont)
set_target_properties(gaitcont PROPERTIES VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_compile_options(gaitcont PRIVATE -fno-semantic-interposition)
# The header with the version (no compile definition leaks to consumers).
configure_file(include/gaitcont/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/gaitcont/version.h
               @ONLY)
target_include_directories(gaitcont PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(gaitcont PUBLIC cxx_std_20)
# Model and simulation headers use Eigen, ceres/jet.h, odeint and fmt, and io/json.h names
# nlohmann-json's types (json_fwd.hpp): public dependencies.
target_link_libraries(gaitcont
  PUBLIC Eigen3::Eigen Ceres::ceres Boost::headers fmt::fmt nlohmann_json::nlohmann_json
  PRIVATE yaml-cpp NLopt::nlopt_cxx ${CMAKE_DL_LIBS})
gaitcont_set_warnings(gaitcont)
gaitcont_pch(gaitcont lib ${GAITCONT_PCH_COMMON} <nlohmann/json.hpp>)
# The models' maps are instantiated here, their variational equations on ceres::Jet: GCC
# leaves Eigen's small fixed-size assignment loops of the Jets' derivative parts out of line
# (EIGEN_STRONG_INLINE is plain `inline` on GCC), a call per Jet operation. Forced inline in
# this file only (docs/performance.md).
set_source_files_properties(src/models.cc PROPERTIES
  COMPILE_DEFINITIONS "EIGEN_STRONG_INLINE=inline __attribute__((always_inline))"
  SKIP_PRECOMPILE_HEADERS ON)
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
set_target_properties(gaitcont_studies PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME studies)
target_link_libraries(gaitcont_studies PUBLIC gaitcont PRIVATE nlohmann_json::nlohmann_json)
# The figure helpers shared with io/ (CSV records, gnuplot scripts) are private to the library.
target_include_directories(gaitcont_studies PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/io)
gaitcont_set_warnings(gaitcont_studies)
# No precompiled header: the library group's is built with the core's private definitions
# (NLopt's), which differ, and two sources do not pay for one of their own.

# The installed package (cmake/gaitcontConfig.cmake.in): the libraries, the public headers (the
# generated version.h among them) as gaitcont::gaitcont and gaitcont::studies.
install(TARGETS gaitcont gaitcont_studies EXPORT gaitcontTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/gaitcont DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.h")
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/gaitcont/version.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/gaitcont)

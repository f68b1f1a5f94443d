# One file per subcommand under gaitcont/ (globbed, CONFIGURE_DEPENDS).
file(GLOB GAITCONT_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gaitcont/*.cc)
add_executable(gaitcont_cli ${GAITCONT_CLI_SOURCES})
set_target_properties(gaitcont_cli PROPERTIES OUTPUT_NAME gaitcont)
target_link_libraries(gaitcont_cli PRIVATE gaitcont::gaitcont gaitcont::studies CLI11::CLI11 fmt::fmt)
gaitcont_set_warnings(gaitcont_cli)
gaitcont_pch(gaitcont_cli cli ${GAITCONT_PCH_COMMON} <CLI/CLI.hpp>)

# MPI for `gaitcont scan` under mpirun (optional; cmake/GaitcontMPI.cmake).
include(${PROJECT_SOURCE_DIR}/cmake/GaitcontMPI.cmake)
gaitcont_link_mpi(gaitcont_cli)

# Installed next to the library: found through a relative RPATH, so that a prefix can be moved.
file(RELATIVE_PATH GAITCONT_BIN_TO_LIB /prefix/${CMAKE_INSTALL_BINDIR} /prefix/${CMAKE_INSTALL_LIBDIR})
set_target_properties(gaitcont_cli PROPERTIES INSTALL_RPATH "$ORIGIN/${GAITCONT_BIN_TO_LIB}")
install(TARGETS gaitcont_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

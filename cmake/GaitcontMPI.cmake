# Optional MPI for `gaitcont scan` across ranks (Debian: libopenmpi-dev, openmpi-bin).
# Only the command line links MPI; the library stays free of it. Without MPI the command line
# runs on threads and refuses to be started by mpirun with several ranks.
option(GAITCONT_WITH_MPI "Build gaitcont scan with MPI when MPI is found" ON)
set(GAITCONT_HAVE_MPI OFF)
if(GAITCONT_WITH_MPI)
  find_package(MPI COMPONENTS CXX QUIET)
  if(MPI_CXX_FOUND)
    set(GAITCONT_HAVE_MPI ON)
    message(STATUS "gaitcont: MPI found (${MPI_CXX_LIBRARY_VERSION_STRING}): scan runs under mpirun")
  else()
    message(STATUS "gaitcont: MPI not found: scan runs on threads only")
  endif()
endif()

# gaitcont_link_mpi(TARGET): MPI for the target, and GAITCONT_HAVE_MPI defined, when found.
function(gaitcont_link_mpi target)
  if(GAITCONT_HAVE_MPI)
    target_link_libraries(${target} PRIVATE MPI::MPI_CXX)
    target_compile_definitions(${target} PRIVATE GAITCONT_HAVE_MPI=1)
  endif()
endfunction()

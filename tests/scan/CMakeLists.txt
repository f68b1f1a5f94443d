# scan tests: the library (grid, scan, checkpoint, heat maps) and the command line (threads,
# MPI, resume, bad input).
gaitcont_add_test(scan_test scan_test.cc)
gaitcont_add_test(scan_finder_test scan_finder_test.cc)
if(TARGET gaitcont_cli)
  gaitcont_add_test(scan_cli_test scan_cli_test.cc)
endif()
if(TARGET gaitcont_cli)
  gaitcont_add_test(scan_mpi_test scan_mpi_test.cc LABELS mpi)
endif()
gaitcont_add_test(scan_anticipation_test scan_anticipation_test.cc)
gaitcont_add_test(scan_anticipation_full_test scan_anticipation_test.cc LABELS slow)
target_compile_definitions(scan_anticipation_full_test PRIVATE GAITCONT_FULL_MAP)

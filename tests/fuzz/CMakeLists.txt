# Fuzz targets of the parameter parsers (issue 8). With GAITCONT_FUZZ (clang; `make fuzz`)
# they are libFuzzer programs; in every other build the seed corpus is replayed through the
# same entry points as a CTest regression test.
set(GAITCONT_FUZZ_TARGETS parameter_file set)
set(parameter_file_SOURCE parameter_file_fuzz.cc)
set(set_SOURCE set_assignment_fuzz.cc)
foreach(t ${GAITCONT_FUZZ_TARGETS})
  if(GAITCONT_FUZZ)
    add_executable(${t}_fuzz ${${t}_SOURCE})
    target_link_options(${t}_fuzz PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(${t}_fuzz ${${t}_SOURCE} replay_main.cc)
    add_test(NAME fuzz_corpus_${t}
             COMMAND ${t}_fuzz ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t})
  endif()
  target_link_libraries(${t}_fuzz PRIVATE gaitcont::gaitcont)
  gaitcont_set_warnings(${t}_fuzz)
endforeach()

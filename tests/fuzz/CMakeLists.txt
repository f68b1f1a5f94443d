# Fuzz targets of the parameter parsers. In every build the seed corpus is replayed
# through the entry points as a CTest regression test (<target>_replay); with GAITCONT_FUZZ
# (clang, the sanitizer tree of `make asan` / `make fuzz`) the same sources are also linked as
# libFuzzer programs (<target>_fuzz).
set(GAITCONT_FUZZ_TARGETS parameter_file set)
set(parameter_file_SOURCE parameter_file_fuzz.cc)
set(set_SOURCE set_assignment_fuzz.cc)
foreach(t ${GAITCONT_FUZZ_TARGETS})
  add_executable(${t}_replay ${${t}_SOURCE} replay_main.cc)
  target_link_libraries(${t}_replay PRIVATE gaitcont::gaitcont)
  gaitcont_set_warnings(${t}_replay)
  add_test(NAME fuzz_corpus_${t}
           COMMAND ${t}_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t})
  if(GAITCONT_FUZZ)
    add_executable(${t}_fuzz ${${t}_SOURCE})
    target_compile_options(${t}_fuzz PRIVATE ${GAITCONT_FUZZ_COVERAGE})
    target_link_options(${t}_fuzz PRIVATE -fsanitize=fuzzer)
    target_link_libraries(${t}_fuzz PRIVATE gaitcont::gaitcont)
    gaitcont_set_warnings(${t}_fuzz)
  endif()
endforeach()

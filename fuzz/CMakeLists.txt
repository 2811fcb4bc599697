# libFuzzer targets (clang only): configure with -DGDA_FUZZ=ON and
# CMAKE_CXX_COMPILER=clang++; the top-level CMakeLists must add this folder
# when GDA_FUZZ is on. Run e.g. ./gda_parser_fuzzer -max_total_time=30.
if(GDA_FUZZ AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  foreach(target lexicon_reader parser)
    add_executable(gda_${target}_fuzzer ${target}_fuzzer.cc)
    target_compile_options(gda_${target}_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(gda_${target}_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(gda_${target}_fuzzer PRIVATE gda_parser)
  endforeach()
  # The study-log reader (gda import-study), one target per reader of outside files.
  add_executable(gda_study_log_fuzzer study_log_fuzz.cc)
  target_compile_options(gda_study_log_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(gda_study_log_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(gda_study_log_fuzzer PRIVATE gda_learning)
endif()

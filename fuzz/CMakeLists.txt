# libFuzzer targets (clang only): scripts/fuzz.sh MINUTES configures build-fuzz
# with -DGDA_FUZZ=ON and clang++, which (top-level CMakeLists) instruments the
# libraries too, not only these harnesses. Seed corpora are in fuzz/corpus/<name>.
if(GDA_FUZZ AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  # name, harness source, library it exercises
  set(GDA_FUZZERS
      "lexicon_reader lexicon_reader_fuzzer.cc gda_parser"
      "parser parser_fuzzer.cc gda_parser"
      "study_log study_log_fuzz.cc gda_learning"
      "dialog_messages dialog_messages_fuzz.cc gda_dialog")
  foreach(spec ${GDA_FUZZERS})
    separate_arguments(parts UNIX_COMMAND "${spec}")
    list(GET parts 0 name)
    list(GET parts 1 source)
    list(GET parts 2 lib)
    add_executable(gda_${name}_fuzzer ${source})
    target_compile_options(gda_${name}_fuzzer PRIVATE -fsanitize=fuzzer)
    target_link_options(gda_${name}_fuzzer PRIVATE -fsanitize=fuzzer)
    target_link_libraries(gda_${name}_fuzzer PRIVATE ${lib})
  endforeach()
endif()

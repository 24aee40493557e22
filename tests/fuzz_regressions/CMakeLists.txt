# Inputs the fuzzers (fuzz/, scripts/fuzz) once crashed on, kept as tests:
# every file under <target>/ here, and every seed in fuzz/corpus/<target>/,
# must parse or be refused with donut::Error. Plain g++ build, no libFuzzer.
set(fuzz_regression_libs donut_engine)
set(fuzz_regression_defs "")
if(TARGET donut_input AND EXISTS ${PROJECT_SOURCE_DIR}/input/bindings_file.h)
  list(APPEND fuzz_regression_libs donut_input)
  list(APPEND fuzz_regression_defs DONUT_FUZZ_WITH_INPUT=1)
endif()
donut_add_tests(fuzz_regression_tests KIND pure SOURCES fuzz_regressions_test.cpp LIBS ${fuzz_regression_libs})
target_compile_definitions(fuzz_regression_tests PRIVATE
  DONUT_FUZZ_REGRESSIONS_DIR="${CMAKE_CURRENT_SOURCE_DIR}" DONUT_FUZZ_CORPUS_DIR="${PROJECT_SOURCE_DIR}/fuzz/corpus"
  ${fuzz_regression_defs})

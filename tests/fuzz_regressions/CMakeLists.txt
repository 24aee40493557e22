# Inputs the fuzzers (fuzz/, scripts/fuzz) once crashed on, kept as tests:
# every file under <target>/ here, and every seed in fuzz/corpus/<target>/,
# must parse or be refused with donut::Error. Plain g++ build, no libFuzzer.
set(fuzz_regression_libs donut_engine)
set(fuzz_regression_defs "")
if(TARGET donut_editor_input AND EXISTS ${PROJECT_SOURCE_DIR}/input/bindings_file.h)
  list(APPEND fuzz_regression_libs donut_editor_input)
  list(APPEND fuzz_regression_defs DONUT_FUZZ_WITH_INPUT=1)
endif()
# The targets past the parsers, and fuzz_net, run here as plain functions
# (their invariants abort on failure) over their seeds and regressions.
set(fuzz_regression_sources fuzz_regressions_test.cpp ${PROJECT_SOURCE_DIR}/fuzz/fuzz_surface.cpp
  ${PROJECT_SOURCE_DIR}/fuzz/fuzz_net.cpp)
set_source_files_properties(${PROJECT_SOURCE_DIR}/fuzz/fuzz_surface.cpp PROPERTIES
  COMPILE_DEFINITIONS LLVMFuzzerTestOneInput=fuzzSurfaceInput)
set_source_files_properties(${PROJECT_SOURCE_DIR}/fuzz/fuzz_net.cpp PROPERTIES
  COMPILE_DEFINITIONS LLVMFuzzerTestOneInput=fuzzNetInput)
if(TARGET donut_editor)
  list(APPEND fuzz_regression_sources ${PROJECT_SOURCE_DIR}/fuzz/fuzz_editor.cpp)
  list(APPEND fuzz_regression_libs donut_editor)
  list(APPEND fuzz_regression_defs DONUT_FUZZ_WITH_EDITOR=1)
  set_source_files_properties(${PROJECT_SOURCE_DIR}/fuzz/fuzz_editor.cpp PROPERTIES
    COMPILE_DEFINITIONS LLVMFuzzerTestOneInput=fuzzEditorInput)
endif()
donut_add_tests(fuzz_regression_tests KIND pure SOURCES ${fuzz_regression_sources} LIBS ${fuzz_regression_libs})
target_include_directories(fuzz_regression_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(fuzz_regression_tests PRIVATE
  DONUT_FUZZ_REGRESSIONS_DIR="${CMAKE_CURRENT_SOURCE_DIR}" DONUT_FUZZ_CORPUS_DIR="${PROJECT_SOURCE_DIR}/fuzz/corpus"
  ${fuzz_regression_defs})

# The benchmark's evaluators agree with each other and with the exact
# formula, and donut-bench runs (one quick pass, no timing assertions).
# Only with Google Benchmark, like benchmarks/ (added after tests/, so the
# targets below are resolved at generate time).
find_package(benchmark QUIET)
if(NOT DONUT_BENCHMARKS OR NOT benchmark_FOUND)
  return()
endif()

set(bench_pure_sources parallel_cpu_evaluator_test.cpp patch_major_test.cpp)
if(DONUT_OPENSUBDIV_MISSING STREQUAL "")
  list(APPEND bench_pure_sources osd_patches_test.cpp)
endif()
if(TARGET donut_cad AND TARGET donut_reference)  # donut-bench's OpenCASCADE rows (benchmarks/CMakeLists.txt)
  list(APPEND bench_pure_sources occt_peer_test.cpp)
endif()
donut_add_tests(bench_pure_tests KIND pure SOURCES ${bench_pure_sources} LIBS donut_bench_evaluators)
donut_add_tests(bench_gl_tests KIND gl SOURCES evaluators_agree_test.cpp LIBS donut_bench_evaluators)

# One row of every benchmark kind donut-bench lists, at its cheapest size, plus
# a size over the memory budget (skipped with its message): judged by exit
# status and output, and failing on a kind with no row run (quick_pass.cmake
# says what a kind is and what each check is for).
add_test(NAME gl.donut_bench_quick_pass
         COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:donut-bench> -P ${CMAKE_CURRENT_SOURCE_DIR}/quick_pass.cmake)
set_tests_properties(gl.donut_bench_quick_pass PROPERTIES LABELS gl TIMEOUT 120)

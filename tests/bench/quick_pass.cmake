# gl.donut_bench_quick_pass: donut-bench once over every benchmark kind at the
# smallest size, judged by its exit status AND its output (ctest's
# PASS_REGULAR_EXPRESSION alone would ignore the exit status):
#   - exit 0 (donut-bench exits 1 when the evaluators disagree);
#   - the agreement line is there and not FAILED;
#   - the production row ran at N = 17;
#   - every skipped row is skipped for the size over the memory budget, the one
#     skip this filter asks for: a wrong-result skip fails the test.
# cmake -DBENCH=path/to/donut-bench -P quick_pass.cmake
execute_process(
  COMMAND "${BENCH}" --benchmark_min_time=0.001 --benchmark_repetitions=1
          "--benchmark_filter=patches:16/N:17/|patches:4096/N:65/"
  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(out "${out}${err}")  # Google Benchmark prints its context on stderr
message("${out}")
if(NOT status EQUAL 0)
  message(FATAL_ERROR "donut-bench exited with ${status}")
endif()
if(NOT out MATCHES "agreement: [0-9]+ evaluators checked" OR out MATCHES "agreement: [^\n]*FAILED")
  message(FATAL_ERROR "donut-bench printed no passing agreement line")
endif()
if(NOT out MATCHES "\nevaluate/gpu_production/patches:16/N:17/[^\n]*vertices_per_second")
  message(FATAL_ERROR "the production row at N = 17 did not run")
endif()
string(REGEX MATCHALL "ERROR OCCURRED: '[^\n]*" skips "${out}")
list(LENGTH skips skipCount)
if(skipCount EQUAL 0)
  message(FATAL_ERROR "the size over the memory budget was not refused")
endif()
foreach(skip IN LISTS skips)
  if(NOT skip MATCHES "skipped: tessellation level 65 is above the maximum")
    message(FATAL_ERROR "a row was skipped for another reason: ${skip}")
  endif()
endforeach()

# gl.donut_bench_quick_pass: donut-bench once over one row of every benchmark
# kind it has, each at its cheapest size, plus the sizes over the memory
# budget; judged by its exit status AND its output (ctest's
# PASS_REGULAR_EXPRESSION alone would ignore the exit status):
#   - exit 0 (donut-bench exits 1 when the evaluators disagree);
#   - the agreement line is there and not FAILED;
#   - the production row ran at N = 17;
#   - every skipped row is skipped for the size over the memory budget, the one
#     skip this pass asks for: a wrong-result skip fails the test;
#   - every kind donut-bench lists ran one row, without a skip: a kind is a
#     row's name up to its parameters, its first two '/'-separated parts or
#     fewer where a key:value part comes first (evaluate/gpu_production,
#     store_roof/gl, adaptive/screen_orbit, edit/selection, frame/editor_1280x720,
#     tuning/gpu_production, preset/occt_d1, mesh/occt_brepmesh). The kinds are read from the binary
#     (--benchmark_list_tests), so a kind added to donut-bench that none of the
#     patterns below reaches fails here, named; and a pattern that picks two
#     rows of one kind fails too (one is the point, and it keeps the pass short).
#
# cmake -DBENCH=path/to/donut-bench [-DEXTRA_EXCLUDE=REGEX] -P quick_pass.cmake
# EXTRA_EXCLUDE (a CMake regex) leaves the rows it matches out of the pass: for
# checking that the test then fails naming their kind (scripts/mutation-check).

cmake_minimum_required(VERSION 3.22)  # string(JSON), IN_LIST

# The cheapest row of each kind (CMake regexes over the listed names).
set(row_patterns
  "^[a-z_]+/[^/]+/patches:16/N:17/"         # store_roof/*, evaluate/*, frame/production+surface_*, edit/one_point
  "^frame/editor_[0-9x]+/patches:16/N:9/"    # the editor's frame at its lowest level
  "^edit/selection/patches:4096/points:16/"  # the smallest selection (the net is the issue's 64 x 64)
  "^adaptive/[a-z_]+/default_4x4/"           # adaptive/* (CPU, GPU, screen_pass, screen_orbit) on the seed's net
  "^tuning/gpu_production/group:4/workgroups:16/patches:16/"
  "^preset/[a-z_0-9]+/net:torus/N:17/"       # preset/* (OpenCASCADE's D1 beside donut's evaluators) on the exact torus
  "^mesh/[a-z_]+/net:donut/D:0.05/")          # mesh/* (OpenCASCADE's BRepMesh, donut's adaptive mesh) at the coarse D
# Over the memory budget: each refused with its message, no time spent.
set(over_budget_pattern "/patches:4096/N:65/")

# The kind of a row name (see above).
function(row_kind name out)
  string(REPLACE "/" ";" parts "${name}")
  set(kind "")
  set(count 0)
  foreach(part IN LISTS parts)
    if(part MATCHES ":" OR count EQUAL 2)
      break()
    endif()
    if(kind STREQUAL "")
      set(kind "${part}")
    else()
      set(kind "${kind}/${part}")
    endif()
    math(EXPR count "${count} + 1")
  endforeach()
  set(${out} "${kind}" PARENT_SCOPE)
endfunction()

# Every row donut-bench has, and so every kind.
execute_process(COMMAND "${BENCH}" --benchmark_list_tests=true
                RESULT_VARIABLE status OUTPUT_VARIABLE listing ERROR_VARIABLE listing_err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "donut-bench --benchmark_list_tests exited with ${status}:\n${listing_err}")
endif()
string(REGEX MATCHALL "[^\n]+" all_rows "${listing}")
set(kinds "")
set(selected "")
foreach(row IN LISTS all_rows)
  row_kind("${row}" kind)
  list(APPEND kinds "${kind}")
  set(pick FALSE)
  foreach(pattern IN LISTS row_patterns over_budget_pattern)
    if(row MATCHES "${pattern}")
      set(pick TRUE)
    endif()
  endforeach()
  if(pick AND DEFINED EXTRA_EXCLUDE AND NOT EXTRA_EXCLUDE STREQUAL "" AND row MATCHES "${EXTRA_EXCLUDE}")
    set(pick FALSE)
  endif()
  if(pick)
    list(APPEND selected "${row}")
  endif()
endforeach()
list(REMOVE_DUPLICATES kinds)
list(LENGTH all_rows row_count)
list(LENGTH kinds kind_count)
if(kind_count EQUAL 0)
  message(FATAL_ERROR "donut-bench listed no benchmarks:\n${listing}")
endif()
if(selected STREQUAL "")
  message(FATAL_ERROR "no row of donut-bench matches the quick pass's patterns")
endif()

# The filter: exactly the selected names (Google Benchmark takes a POSIX extended regex).
set(alternatives "")
foreach(row IN LISTS selected)
  string(REGEX REPLACE "([][.+*?()|{}^$\\])" "\\\\\\1" escaped "${row}")
  list(APPEND alternatives "${escaped}")
endforeach()
list(JOIN alternatives "|" filter)

set(tmp_dir /tmp)
if(DEFINED ENV{TMPDIR} AND IS_DIRECTORY "$ENV{TMPDIR}")
  set(tmp_dir "$ENV{TMPDIR}")
endif()
string(RANDOM LENGTH 8 tag)
set(json_file "${tmp_dir}/donut_bench_quick_pass.${tag}.json")
execute_process(
  COMMAND "${BENCH}" --benchmark_min_time=0.001 --benchmark_repetitions=1 "--benchmark_filter=^(${filter})$"
          "--benchmark_out=${json_file}" --benchmark_out_format=json
  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(out "${out}${err}")  # Google Benchmark prints its context on stderr
message("${out}")
set(json "")
if(EXISTS "${json_file}")
  file(READ "${json_file}" json)
  file(REMOVE "${json_file}")
endif()
if(NOT status EQUAL 0)
  message(FATAL_ERROR "donut-bench exited with ${status}")
endif()
if(NOT out MATCHES "agreement: [0-9]+ evaluators checked" OR out MATCHES "agreement: [^\n]*FAILED")
  message(FATAL_ERROR "donut-bench printed no passing agreement line")
endif()
if(NOT out MATCHES "\nevaluate/gpu_production/patches:16/N:17/[^\n]*vertices_per_second")
  message(FATAL_ERROR "the production row at N = 17 did not run")
endif()

# What ran (from --benchmark_out): skips and the rows of each kind.
string(JSON run_count ERROR_VARIABLE json_error LENGTH "${json}" benchmarks)
if(json_error)
  message(FATAL_ERROR "donut-bench wrote no readable --benchmark_out: ${json_error}")
endif()
set(over_budget_skips 0)
set(covered "")
set(report "")
math(EXPR last "${run_count} - 1")
foreach(i RANGE ${last})
  string(JSON name GET "${json}" benchmarks ${i} name)
  string(JSON skipped ERROR_VARIABLE no_error GET "${json}" benchmarks ${i} error_occurred)
  if(NOT no_error AND skipped)
    string(JSON why GET "${json}" benchmarks ${i} error_message)
    if(NOT name MATCHES "${over_budget_pattern}" OR NOT why MATCHES "^skipped: tessellation level 65 is above the maximum")
      message(FATAL_ERROR "a row was skipped for another reason: ${name}: ${why}")
    endif()
    math(EXPR over_budget_skips "${over_budget_skips} + 1")
  else()
    row_kind("${name}" kind)
    if(kind IN_LIST covered)
      message(FATAL_ERROR "the quick pass ran two rows of the kind ${kind} (one is enough): ${name} and an earlier one")
    endif()
    list(APPEND covered "${kind}")
    string(APPEND report "\n  ${kind}: ${name}")
  endif()
endforeach()
if(over_budget_skips EQUAL 0)
  message(FATAL_ERROR "the size over the memory budget was not refused")
endif()
set(missing "")
foreach(kind IN LISTS kinds)
  if(NOT kind IN_LIST covered)
    list(APPEND missing "${kind}")
  endif()
endforeach()
list(LENGTH covered covered_count)
if(missing)
  list(JOIN missing ", " missing_text)
  message(FATAL_ERROR "the quick pass ran no row of these benchmark kinds (of ${kind_count} that donut-bench lists): "
                      "${missing_text}")
endif()
message("quick pass: ${covered_count} of ${kind_count} kinds (${row_count} rows listed), one row each, "
        "and ${over_budget_skips} rows over the memory budget refused:${report}")

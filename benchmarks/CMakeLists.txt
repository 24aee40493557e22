# donut-bench (Google Benchmark) and the evaluators it times. The evaluator
# library is shared with tests/bench, which checks that they agree.
add_library(donut_bench_evaluators STATIC
  agreement.cpp bench_nets.cpp cpu_evaluators.cpp evaluator_registry.cpp gpu_evaluators.cpp osd_evaluators.cpp
  storage_kernel_evaluator.cpp store_roof.cpp)
target_include_directories(donut_bench_evaluators PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(donut_bench_evaluators PUBLIC donut_passes donut_engine donut_testing donut_program_support PRIVATE fmt::fmt donut_warnings)
if(TARGET donut_reference)
  target_link_libraries(donut_bench_evaluators PRIVATE donut_reference)
  target_compile_definitions(donut_bench_evaluators PRIVATE DONUT_BENCH_WITH_REFERENCE)
endif()

# OpenSubdiv's rows (cmake/DonutOpenSubdiv.cmake): built, or skipped with the reason.
if(DONUT_OPENSUBDIV_MISSING STREQUAL "")
  target_sources(donut_bench_evaluators PRIVATE osd_patches.cpp)
  target_link_libraries(donut_bench_evaluators PUBLIC donut_opensubdiv)
  target_compile_definitions(donut_bench_evaluators PUBLIC DONUT_BENCH_WITH_OPENSUBDIV)
else()
  target_compile_definitions(donut_bench_evaluators PRIVATE DONUT_BENCH_OPENSUBDIV_MISSING="${DONUT_OPENSUBDIV_MISSING}")
endif()

# OpenCASCADE's rows (cmake/DonutOcct.cmake, cad/occt_surface.h; their deviation is the reference's sampler):
# only where both are built. One translation unit sees OCCT's heavy headers: occt_peer.cpp.
if(TARGET donut_cad AND TARGET donut_reference)
  target_sources(donut_bench_evaluators PRIVATE occt_peer.cpp)
  target_link_libraries(donut_bench_evaluators PRIVATE donut_cad donut_reference)
  target_compile_definitions(donut_bench_evaluators PUBLIC DONUT_BENCH_WITH_OCCT)
endif()

add_executable(donut-bench bench_main.cpp bench_session.cpp tuning_sweep.cpp editor_frame.cpp edit_benchmarks.cpp nurbs_benchmarks.cpp
  adaptive_benchmarks.cpp adaptive_gpu_benchmarks.cpp)
target_link_libraries(donut-bench PRIVATE donut_bench_evaluators donut_editor_app benchmark::benchmark fmt::fmt donut_warnings)
if(TARGET donut_cad AND TARGET donut_reference)
  target_sources(donut-bench PRIVATE occt_benchmarks.cpp)
endif()
set_target_properties(donut-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# The full-frame benchmark draws with the surface pass and the bump texture.
target_sources(donut_bench_evaluators PRIVATE full_frame.cpp)

# Code for tests, benchmarks and fuzzers only: nets made to be hard or big
# (sample_nets.h) and the CPU reference renderer (reference_render.h). Built
# beside them, never installed: the package's include/donut/ holds no header
# of it (issue 34).
add_library(donut_testing STATIC sample_nets.cpp reference_render.cpp)
target_link_libraries(donut_testing PUBLIC donut_engine PRIVATE donut_warnings)
target_include_directories(donut_testing PUBLIC ${PROJECT_SOURCE_DIR})

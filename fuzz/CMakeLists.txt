# libFuzzer targets, one per parser of outside data plus two past the parsers
# (fuzz_surface, fuzz_editor) (-DDONUT_FUZZ=ON with
# clang; cmake/DonutSanitizers.cmake instruments the libraries). Run them with
# scripts/fuzz; seed corpora are in fuzz/corpus/<target>/.
function(donut_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set_property(GLOBAL APPEND PROPERTY DONUT_FUZZ_TARGETS ${name})
endfunction()

donut_add_fuzzer(fuzz_net SOURCES fuzz_net.cpp LIBS donut_engine)
donut_add_fuzzer(fuzz_render_config SOURCES fuzz_render_config.cpp LIBS donut_engine)
donut_add_fuzzer(fuzz_bump_png SOURCES fuzz_bump_png.cpp LIBS donut_engine)
# Past the parsers: evaluation, mesh and writers; the editor core.
donut_add_fuzzer(fuzz_surface SOURCES fuzz_surface.cpp LIBS donut_engine)
if(TARGET donut_editor)
  donut_add_fuzzer(fuzz_editor SOURCES fuzz_editor.cpp LIBS donut_editor donut_testing)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_bindings.cpp)
  donut_add_fuzzer(fuzz_bindings SOURCES fuzz_bindings.cpp LIBS donut_editor_input)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_trace.cpp)
  donut_add_fuzzer(fuzz_trace SOURCES fuzz_trace.cpp LIBS donut_editor_input)
endif()

# `cmake --build build-fuzz --target donut_fuzzers` builds only these.
get_property(donut_fuzz_targets GLOBAL PROPERTY DONUT_FUZZ_TARGETS)
add_custom_target(donut_fuzzers DEPENDS ${donut_fuzz_targets})

# Test executables are Catch2 v2; every TEST_CASE becomes its own ctest test.
# Pure tests (no GL, no display) are prefixed "pure." and labelled `pure`; tests
# that need an OpenGL context are prefixed "gl." and labelled `gl`, so
# `ctest -L pure` or `ctest -R '^gl\.'` pick one kind.
# Tests that open the exports with outside tools (the glTF-Validator, Blender,
# three.js in Chromium; tests/interop/) are prefixed "interop." and labelled
# `interop`: `ctest -L interop`.
add_library(donut_test_main STATIC support/test_main.cpp)
target_link_libraries(donut_test_main PUBLIC Catch2::Catch2 donut_engine donut_testing)
target_include_directories(donut_test_main PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(donut_test_main PUBLIC
  DONUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" DONUT_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/output)

# donut_add_tests(NAME KIND pure|gl SOURCES ... LIBS ...)
function(donut_add_tests name)
  cmake_parse_arguments(ARG "" "KIND" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE donut_test_main donut_warnings ${ARG_LIBS})
  # --warn NoTests: a test whose name the discovery mangled (Catch2 2.13's
  # CatchAddTests splits a name at each ';', catchorg/Catch2#2674) runs
  # nothing; without it that would pass.
  # DONUT_GL_DEBUG=1: every `donut` a test starts runs as with --gl-debug, so
  # any GL error or KHR_debug warning fails it (app/cli_common.cpp).
  catch_discover_tests(${name} TEST_PREFIX "${ARG_KIND}." EXTRA_ARGS --warn NoTests
                       PROPERTIES LABELS ${ARG_KIND} ENVIRONMENT DONUT_GL_DEBUG=1
                       WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endfunction()

add_subdirectory(engine)

foreach(dir IN ITEMS layers gl input reference app fuzz_regressions render_cpu faults render editor bench interchange interop analysis cad)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

# The figures' scripts keep every attempt (issue 35): each records a run that
# exits 0, 1 or 2, fails or is stopped, against a fake measured program (no
# timing is judged).
foreach(script IN ITEMS frame-goal bench-repeat)
  add_test(NAME "pure.${script}: every run leaves its record" COMMAND ${PROJECT_SOURCE_DIR}/scripts/${script} --self-test)
  set_tests_properties("pure.${script}: every run leaves its record" PROPERTIES LABELS pure TIMEOUT 60)
endforeach()

# Two small programs that use donut only as a package (docs/api.md):
#   donut-example-cpu  load a net, evaluate it on the CPU, print area and volume,
#                      optionally write an OBJ; links donut::engine alone (no GL).
#   donut-example-gl   headless EGL context, the compute pass, read back, compared
#                      with the CPU evaluator; exits 1 when they disagree.
# Built on their own against an installed donut (scripts/test does):
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=<prefix>
# or inside donut's own build, against its targets.
cmake_minimum_required(VERSION 3.22)
project(donut_examples LANGUAGES CXX)

if(NOT TARGET donut::engine)
  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  find_package(donut 0.3 CONFIG REQUIRED COMPONENTS gl)
endif()

add_executable(donut-example-cpu cpu_surface.cpp)
target_link_libraries(donut-example-cpu PRIVATE donut::engine)
# The package's version, as find_package found it (the library has no version call: that is the programs').
target_compile_definitions(donut-example-cpu PRIVATE DONUT_EXAMPLE_PACKAGE_VERSION="${donut_VERSION}")

add_executable(donut-example-gl gl_surface.cpp)
target_link_libraries(donut-example-gl PRIVATE donut::gl)
# The shaders of the donut it was built against; --shader-dir or $DONUT_SHADER_DIR override.
target_compile_definitions(donut-example-gl PRIVATE DONUT_EXAMPLE_SHADER_DIR="${donut_DATA_DIR}/shaders")
if(TARGET donut_warnings)  # inside donut's own build: its warnings
  target_link_libraries(donut-example-cpu PRIVATE donut_warnings)
  target_link_libraries(donut-example-gl PRIVATE donut_warnings)
endif()

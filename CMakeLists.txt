cmake_minimum_required(VERSION 3.22)
project(donut VERSION 0.3.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# A default build type only for donut's own build; under add_subdirectory the
# parent project decides.
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type")
endif()

option(DONUT_WITH_VTK "Build the VTK reference tessellation and mesh checks" ON)
option(DONUT_REQUIRE_VTK "Fail to configure when VTK is missing (scripts/test sets it)" OFF)
# The same for what other tests need; without these they are left out with a
# warning (tests/editor/CMakeLists.txt, tests/bench/CMakeLists.txt).
option(DONUT_REQUIRE_BENCHMARK "Fail to configure when Google Benchmark is missing: donut-bench and its tests (scripts/test sets it)" OFF)
option(DONUT_REQUIRE_XVFB "Fail to configure when xvfb-run is missing: the windowed editor tests (scripts/test sets it)" OFF)
option(DONUT_REQUIRE_XDOTOOL "Fail to configure when xdotool is missing: the real-window key tests (scripts/test sets it)" OFF)
option(DONUT_REQUIRE_XLIB "Fail to configure when Xlib is missing: the test of what the window shows (scripts/test sets it)" OFF)
option(DONUT_WITH_OCCT "Build the exact CAD exchange (STEP, IGES) and donut-bench's OpenCASCADE rows" ON)
option(DONUT_REQUIRE_OCCT "Fail to configure when OpenCASCADE is missing (scripts/test sets it)" OFF)
option(DONUT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# Tests, donut-bench and the fuzzers are donut's own: off when donut is
# included in another project with add_subdirectory.
option(DONUT_TESTS "Build the tests (needs Catch2 2.13)" ${PROJECT_IS_TOP_LEVEL})
option(DONUT_EXAMPLES "Build examples/ against donut's own targets" ${PROJECT_IS_TOP_LEVEL})
option(DONUT_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(DONUT_BENCHMARKS "Build donut-bench (needs Google Benchmark)" ${PROJECT_IS_TOP_LEVEL})

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(DonutWarnings)
include(DonutSanitizers)
include(GNUInstallDirs)
include(DonutPackage)

find_package(glm REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(glfw3 3.3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
include(DonutGlad)
include(DonutStb)
include(DonutSpng)
if(DONUT_BENCHMARKS)
  include(DonutOpenSubdiv)
endif()

# The binaries find shaders/, config/ and assets/ at run time in
# <their dir>/../share/donut/ (installed) or <their dir>/share/donut/ (here):
# app/data_dirs.h. The build tree links them to the sources, so edited
# shaders take effect without a rebuild.
set(DONUT_DATA_DIRS shaders config assets)
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/share/donut)
foreach(dir IN LISTS DONUT_DATA_DIRS)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${dir} ${PROJECT_BINARY_DIR}/share/donut/${dir} SYMBOLIC)
endforeach()

add_subdirectory(engine)
add_subdirectory(input)
add_subdirectory(passes)
add_subdirectory(render)
add_subdirectory(testing)  # tests, benchmarks and fuzzers only; never installed
if(DONUT_WITH_VTK)
  find_package(VTK 9 QUIET COMPONENTS CommonCore CommonDataModel FiltersCore FiltersGeneral
               FiltersModeling FiltersPoints IOXML IOPLY)
  if(VTK_FOUND)
    message(STATUS "donut: VTK ${VTK_VERSION} found: building the reference tessellation and checks")
    add_subdirectory(reference)
  elseif(DONUT_REQUIRE_VTK)
    message(FATAL_ERROR "donut: VTK 9 not found (install libvtk9-dev, scripts/setup does): the reference checks are required here")
  else()
    message(WARNING "donut: VTK 9 not found (install libvtk9-dev): `donut check`, .vtp/.ply export and the VTK tests are left out")
    set(DONUT_WITH_VTK OFF)
  endif()
endif()
include(DonutOcct)  # donut::occt (OpenCASCADE's libraries) where found: cad/ and donut-bench's rows
if(DONUT_HAVE_OCCT)
  add_subdirectory(cad)  # STEP / IGES exchange (issue 38); the app links it
endif()
add_subdirectory(editor)
add_subdirectory(app)
add_subdirectory(tools)
if(DONUT_EXAMPLES)
  set(donut_DATA_DIR ${PROJECT_BINARY_DIR}/share/donut)  # what find_package(donut) gives
  add_subdirectory(examples)
endif()

if(DONUT_TESTS)
  include(CTest)
endif()
if(DONUT_TESTS AND BUILD_TESTING)
  find_package(Catch2 2.13 REQUIRED)
  include(Catch)
  add_subdirectory(tests)
endif()

if(DONUT_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(benchmarks)
  elseif(DONUT_REQUIRE_BENCHMARK)
    message(FATAL_ERROR "donut: Google Benchmark not found (install libbenchmark-dev, scripts/setup does): donut-bench and its tests are required here")
  else()
    message(WARNING "donut: Google Benchmark not found (install libbenchmark-dev): donut-bench is left out")
  endif()
elseif(DONUT_REQUIRE_BENCHMARK)
  message(FATAL_ERROR "donut: DONUT_REQUIRE_BENCHMARK is ON but DONUT_BENCHMARKS is OFF: donut-bench would be left out")
endif()

if(DONUT_FUZZ AND PROJECT_IS_TOP_LEVEL)
  add_subdirectory(fuzz)
endif()

donut_install_package()

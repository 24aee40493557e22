# OpenSubdiv (optional): its evaluators become donut-bench rows next to
# donut's (benchmarks/osd_evaluators.h). Defines the interface target
# donut_opensubdiv and sets DONUT_OPENSUBDIV_MISSING to "" when it is there,
# else to why not (the osd_* rows are then skipped with that reason).
#
# Not find_package(OpenSubdiv): Debian 12's libosd-dev 3.5.0 ships an
# OpenSubdivTargets.cmake that names libosdCPU.a and libosdGPU.a, which the
# package does not install, and CMake stops with a fatal error on that. The
# headers and shared libraries are found directly, and what this OpenSubdiv
# was built with (OpenMP, GLSL compute) is found by linking against it.
option(DONUT_WITH_OPENSUBDIV "Benchmark OpenSubdiv's evaluators in donut-bench when OpenSubdiv is found" ON)
set(DONUT_OPENSUBDIV_MISSING "")
if(NOT DONUT_WITH_OPENSUBDIV)
  set(DONUT_OPENSUBDIV_MISSING "configured with -DDONUT_WITH_OPENSUBDIV=OFF")
else()
  find_path(DONUT_OSD_INCLUDE_DIR opensubdiv/version.h)
  find_library(DONUT_OSD_CPU_LIBRARY osdCPU)
  find_library(DONUT_OSD_GPU_LIBRARY osdGPU)
  if(NOT EXISTS "${DONUT_OSD_INCLUDE_DIR}/opensubdiv/version.h" OR NOT EXISTS "${DONUT_OSD_CPU_LIBRARY}"
     OR NOT EXISTS "${DONUT_OSD_GPU_LIBRARY}")
    string(CONCAT DONUT_OPENSUBDIV_MISSING "OpenSubdiv was not found at configure time (opensubdiv/version.h, "
                                          "libosdCPU, libosdGPU; Debian: libosd-dev, which scripts/setup installs)")
  endif()
endif()

if(DONUT_OPENSUBDIV_MISSING STREQUAL "")
  file(STRINGS ${DONUT_OSD_INCLUDE_DIR}/opensubdiv/version.h _donut_osd_version
       REGEX "#define OPENSUBDIV_VERSION_(MAJOR|MINOR|PATCH) ")
  string(REGEX REPLACE "[^0-9;]*([0-9]+)" "\\1." DONUT_OSD_VERSION "${_donut_osd_version}")
  string(REPLACE ";" "" DONUT_OSD_VERSION "${DONUT_OSD_VERSION}")
  string(REGEX REPLACE "\\.$" "" DONUT_OSD_VERSION "${DONUT_OSD_VERSION}")
  if(DONUT_OSD_VERSION VERSION_LESS 3.4)
    set(DONUT_OPENSUBDIV_MISSING "OpenSubdiv ${DONUT_OSD_VERSION} was found; 3.4 or later is needed")
  endif()
endif()

if(DONUT_OPENSUBDIV_MISSING STREQUAL "")
  include(CheckCXXSourceCompiles)
  set(CMAKE_REQUIRED_INCLUDES ${DONUT_OSD_INCLUDE_DIR})
  set(CMAKE_REQUIRED_LIBRARIES ${DONUT_OSD_GPU_LIBRARY} ${DONUT_OSD_CPU_LIBRARY})
  set(CMAKE_REQUIRED_QUIET ON)
  check_cxx_source_compiles("#include <opensubdiv/far/patchTableFactory.h>
    #include <opensubdiv/osd/cpuEvaluator.h>
    int main() { OpenSubdiv::Far::PatchTableFactory::Options o(0); (void)o; OpenSubdiv::Osd::CpuEvaluator::Synchronize(nullptr); }"
    DONUT_OSD_LINKS)
  check_cxx_source_compiles("#include <opensubdiv/osd/ompEvaluator.h>
    int main() { OpenSubdiv::Osd::OmpEvaluator::SetNumThreads(1); }" DONUT_OSD_HAS_OPENMP)
  check_cxx_source_compiles("#include <GL/gl.h>
    #include <opensubdiv/osd/glComputeEvaluator.h>
    int main() { delete new OpenSubdiv::Osd::GLComputeEvaluator(); }" DONUT_OSD_HAS_GLSL_COMPUTE)
  unset(CMAKE_REQUIRED_INCLUDES)
  unset(CMAKE_REQUIRED_LIBRARIES)
  unset(CMAKE_REQUIRED_QUIET)
  if(NOT DONUT_OSD_LINKS)
    string(CONCAT DONUT_OPENSUBDIV_MISSING "OpenSubdiv ${DONUT_OSD_VERSION} was found (${DONUT_OSD_CPU_LIBRARY}) but "
                                          "a program using its Far and Osd::CpuEvaluator does not build against it")
  endif()
endif()

if(DONUT_OPENSUBDIV_MISSING STREQUAL "")
  add_library(donut_opensubdiv INTERFACE)
  target_include_directories(donut_opensubdiv SYSTEM INTERFACE ${DONUT_OSD_INCLUDE_DIR})
  target_link_libraries(donut_opensubdiv INTERFACE ${DONUT_OSD_GPU_LIBRARY} ${DONUT_OSD_CPU_LIBRARY})
  set(_donut_osd_has "")
  foreach(feature OPENMP GLSL_COMPUTE)
    if(DONUT_OSD_HAS_${feature})
      target_compile_definitions(donut_opensubdiv INTERFACE DONUT_OSD_HAS_${feature})
      string(APPEND _donut_osd_has " ${feature} yes")
    else()
      string(APPEND _donut_osd_has " ${feature} no (that row is skipped)")
    endif()
  endforeach()
  message(STATUS "donut: OpenSubdiv ${DONUT_OSD_VERSION} found (${DONUT_OSD_CPU_LIBRARY}):${_donut_osd_has}; "
                 "donut-bench gets the osd_* rows")
else()
  message(STATUS "donut: OpenSubdiv not used: ${DONUT_OPENSUBDIV_MISSING}; donut-bench's osd_* rows are skipped")
endif()

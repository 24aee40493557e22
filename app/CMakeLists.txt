# The `donut` executable: the editor and the command-line commands.

# What the programs share and a library does not need (issue 34): the
# terminal's progress line, the data folders beside the executable, and
# the version (PROJECT_VERSION and `git describe` at configure time). The
# benchmarks link it too.
find_package(Git QUIET)
set(DONUT_GIT_DESCRIBE "")
if(GIT_FOUND AND EXISTS ${PROJECT_SOURCE_DIR}/.git)
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE DONUT_GIT_DESCRIBE OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
endif()
configure_file(donut_version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/donut_version.h @ONLY)
add_library(donut_program_support STATIC progress.cpp data_dirs.cpp version.cpp)
target_include_directories(donut_program_support PUBLIC ${PROJECT_SOURCE_DIR}
                           PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(donut_program_support PUBLIC donut_base PRIVATE fmt::fmt donut_warnings)

add_library(donut_cli STATIC cli_common.cpp mesh_writers.cpp export_command.cpp render_command.cpp)
target_include_directories(donut_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(donut_cli PUBLIC donut_passes donut_render donut_program_support CLI11::CLI11 PRIVATE donut_warnings)
# With VTK: `donut check` and .vtp / .ply export (reference/).
if(TARGET donut_reference)
  target_sources(donut_cli PRIVATE check_command.cpp)
  target_link_libraries(donut_cli PRIVATE donut_reference)
  target_compile_definitions(donut_cli PUBLIC DONUT_WITH_REFERENCE=1)
else()
  target_compile_definitions(donut_cli PUBLIC DONUT_WITH_REFERENCE=0)
endif()

# With OpenCASCADE: STEP / IGES export and --net (cad/, issue 38).
if(TARGET donut_cad)
  target_link_libraries(donut_cli PUBLIC donut_cad)
  target_compile_definitions(donut_cli PUBLIC DONUT_WITH_OCCT=1)
else()
  target_compile_definitions(donut_cli PUBLIC DONUT_WITH_OCCT=0)
endif()

add_executable(donut main.cpp editor_command.cpp)
target_link_libraries(donut PRIVATE donut_cli donut_editor_app donut_warnings)
set_target_properties(donut PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

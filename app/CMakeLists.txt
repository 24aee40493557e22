# The `donut` executable: the editor and the command-line commands.
add_library(donut_cli STATIC cli_common.cpp mesh_writers.cpp export_command.cpp render_command.cpp)
target_include_directories(donut_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(donut_cli PUBLIC donut_passes donut_render CLI11::CLI11 PRIVATE donut_warnings)
# With VTK: `donut check` and .vtp / .ply export (reference/).
if(TARGET donut_reference)
  target_sources(donut_cli PRIVATE check_command.cpp)
  target_link_libraries(donut_cli PRIVATE donut_reference)
  target_compile_definitions(donut_cli PUBLIC DONUT_WITH_REFERENCE=1)
else()
  target_compile_definitions(donut_cli PUBLIC DONUT_WITH_REFERENCE=0)
endif()

add_executable(donut main.cpp editor_command.cpp)
target_link_libraries(donut PRIVATE donut_cli donut_editor_app donut_warnings)
set_target_properties(donut PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

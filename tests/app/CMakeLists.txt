# Tests of the `donut` command line: they run the real binary headless.
donut_add_tests(app_tests KIND gl SOURCES export_command_test.cpp adaptive_export_test.cpp extreme_nets_test.cpp render_command_test.cpp bindings_legend_test.cpp install_layout_test.cpp progress_line_test.cpp LIBS donut_engine donut_program_support)
target_compile_definitions(app_tests PRIVATE DONUT_BINARY="$<TARGET_FILE:donut>")
add_dependencies(app_tests donut)
if(TARGET donut_reference)
  target_compile_definitions(app_tests PRIVATE DONUT_TEST_WITH_CHECK=1)
endif()
# The registry of export formats, without GL (app/mesh_writers.h), and what
# the programs share: data folders and the progress line.
donut_add_tests(app_format_tests KIND pure SOURCES mesh_formats_test.cpp data_dirs_test.cpp progress_test.cpp
                LIBS donut_cli)

# The exact CAD exchange (cad/, issue 38): only where OpenCASCADE is found.
# Judged by the independent NURBS reference (reference/), so VTK too.
if(TARGET donut_cad AND TARGET donut_reference)
  donut_add_tests(cad_tests KIND pure SOURCES occt_surface_test.cpp cad_file_test.cpp cad_cli_test.cpp
                  LIBS donut_cad donut_reference)
  # The CLI's cases run the real binary (no GL: STEP and IGES need none).
  target_compile_definitions(cad_tests PRIVATE DONUT_BINARY="$<TARGET_FILE:donut>")
  add_dependencies(cad_tests donut)
endif()

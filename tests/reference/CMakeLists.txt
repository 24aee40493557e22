# Only with VTK (the top level adds reference/ only when VTK 9 is found).
if(TARGET donut_reference)
  donut_add_tests(reference_tests KIND pure
    SOURCES bspline_reference_test.cpp nurbs_engine_test.cpp knot_insertion_test.cpp mesh_checks_test.cpp surface_diagnosis_test.cpp vtk_export_test.cpp
            nurbs_reference_test.cpp nurbs_grid_test.cpp net_mesh_test.cpp nurbs_checks_test.cpp cpu_nurbs_evaluators_test.cpp
            nurbs_presets_test.cpp
            curvature_test.cpp
            net_refine_nurbs_test.cpp
            nurbs_adaptive_test.cpp
            nurbs_convergence_test.cpp
    LIBS donut_reference VTK::IOXML VTK::IOPLY nlohmann_json::nlohmann_json)
  # `donut check --curvature` (reference/curvature_checks.h), and K, H in the exports.
  donut_add_tests(curvature_check_tests KIND pure SOURCES curvature_check_test.cpp LIBS donut_reference)
  if(TARGET donut)
    donut_add_tests(curvature_check_gl_tests KIND gl SOURCES gl_curvature_check_test.cpp gl_crease_sides_test.cpp
                      LIBS donut_reference donut_passes donut_testing nlohmann_json::nlohmann_json VTK::IOXML fmt::fmt)
    target_compile_definitions(curvature_check_gl_tests PRIVATE DONUT_BINARY="$<TARGET_FILE:donut>")
    add_dependencies(curvature_check_gl_tests donut)
  endif()
  # The GPU compute pass against the reference (headless EGL).
  if(TARGET donut_passes)
    donut_add_tests(reference_gl_tests KIND gl SOURCES gl_reference_test.cpp gl_nurbs_pass_test.cpp gl_nurbs_adaptive_pass_test.cpp LIBS donut_reference donut_passes)
  endif()
  # `donut check`, the real binary.
  if(TARGET donut)
    donut_add_tests(reference_cli_tests KIND gl SOURCES check_command_test.cpp nurbs_cli_test.cpp
                      LIBS donut_reference nlohmann_json::nlohmann_json)
    target_compile_definitions(reference_cli_tests PRIVATE DONUT_BINARY="$<TARGET_FILE:donut>")
    add_dependencies(reference_cli_tests donut)
  endif()
endif()

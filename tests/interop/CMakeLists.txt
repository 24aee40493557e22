# Checks of the exports with the real tools (issue 22): the Khronos
# glTF-Validator and three.js (node, tools/interop/ installed by scripts/setup
# from its lock file), Blender and Chromium. Labelled `interop`, not `gl`:
# the sanitizer stage does not run them again. About a minute in all.
# Blender's volume is compared with `donut check`'s, which needs VTK.
if(NOT TARGET donut_reference)
  return()
endif()
donut_add_tests(interop_tests KIND interop SOURCES interop_test.cpp LIBS donut_engine)
target_compile_definitions(interop_tests PRIVATE DONUT_BINARY="$<TARGET_FILE:donut>")
add_dependencies(interop_tests donut)

# FreeCAD (freecadcmd) on the STEP / IGES exports and FreeCAD's shapes in
# donut (issue 38): one test, one freecadcmd run; only with OpenCASCADE.
find_program(DONUT_FREECADCMD freecadcmd)
if(TARGET donut_cad AND DONUT_FREECADCMD)
  donut_add_tests(freecad_tests KIND interop SOURCES freecad_test.cpp LIBS donut_engine)
  target_compile_definitions(freecad_tests PRIVATE DONUT_BINARY="$<TARGET_FILE:donut>")
  add_dependencies(freecad_tests donut)
elseif(TARGET donut_cad AND DONUT_REQUIRE_OCCT)
  # scripts/test requires OpenCASCADE, and with it the check by a real CAD system.
  message(FATAL_ERROR "donut: freecadcmd not found (install freecad, scripts/setup does): the FreeCAD test of STEP / IGES is required with DONUT_REQUIRE_OCCT")
elseif(TARGET donut_cad)
  message(WARNING "donut: freecadcmd not found (install freecad, scripts/setup does): the FreeCAD test of STEP / IGES is left out")
endif()

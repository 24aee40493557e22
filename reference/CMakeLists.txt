# The VTK reference tessellation, the mesh checks of `donut check` and the
# .vtp / .ply writers. Only built when VTK 9 is found (see the top level).
add_library(donut_reference STATIC
  bspline_reference.cpp poly_data.cpp mesh_checks.cpp surface_diagnosis.cpp check_report.cpp vtk_export.cpp adaptive_check.cpp
  nurbs_reference.cpp nurbs_checks.cpp curvature_checks.cpp)
target_include_directories(donut_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(donut_reference
  PUBLIC donut_engine VTK::CommonCore VTK::CommonDataModel
  PRIVATE VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersModeling VTK::IOXML
          nlohmann_json::nlohmann_json fmt::fmt donut_warnings)
vtk_module_autoinit(TARGETS donut_reference MODULES ${VTK_LIBRARIES})

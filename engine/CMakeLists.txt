# The engine core: control net, B-spline maths, files, meshes, CPU evaluators.
# No GL. Installed as donut::engine (cmake/DonutPackage.cmake).
# The base layer, under everything else: donut::Error (error.h, header only),
# the Logger (log.h) and whole-file reads and atomic writes (atomic_file.h:
# readFile, writeFileAtomically). Installed as donut::base; donut::input
# links it and nothing else of the engine. The files stay in engine/ until
# the engine is split into layer folders.
add_library(donut_base STATIC atomic_file.cpp log.cpp)
add_library(donut::base ALIAS donut_base)
set_target_properties(donut_base PROPERTIES EXPORT_NAME base)
donut_public_includes(donut_base)
target_link_libraries(donut_base PRIVATE fmt::fmt)
donut_private_warnings(donut_base)

add_library(donut_engine STATIC
  image.cpp png_reader.cpp control_net.cpp cpu_evaluator.cpp net_file.cpp
  surface_mesh.cpp tessellation_limits.cpp parallel_cpu_evaluator.cpp edit_region.cpp robust_normal.cpp
  bump_gradient.cpp draw_level.cpp surface_error.cpp bump_image.cpp orbit_camera.cpp
  render_config.cpp scene_style.cpp shading.cpp surface_raycast.cpp net_revision.cpp
  adaptive_levels.cpp adaptive_topology.cpp adaptive_mesh.cpp adaptive_sampling.cpp adaptive_screen.cpp net_refine.cpp
  texture_seam.cpp pbr_material.cpp normal_map.cpp gltf_writer.cpp mtl_writer.cpp stl_writer.cpp)
add_library(donut::engine ALIAS donut_engine)
set_target_properties(donut_engine PROPERTIES EXPORT_NAME engine)
donut_public_includes(donut_engine)
target_link_libraries(donut_engine PUBLIC donut_base glm::glm fmt::fmt
                      PRIVATE nlohmann_json::nlohmann_json donut_stb donut_spng)
donut_private_warnings(donut_engine)
# parallel_cpu_evaluator.cpp runs its rows on std::jthread.
find_package(Threads REQUIRED)
target_link_libraries(donut_engine PUBLIC Threads::Threads)

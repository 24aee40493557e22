# The engine core: control net, B-spline maths, files, meshes. No GL.
add_library(donut_engine STATIC
  atomic_file.cpp image.cpp png_reader.cpp control_net.cpp cpu_evaluator.cpp log.cpp net_file.cpp surface_mesh.cpp
  tessellation_limits.cpp parallel_cpu_evaluator.cpp edit_region.cpp robust_normal.cpp
  bump_gradient.cpp draw_level.cpp sample_nets.cpp surface_error.cpp bump_image.cpp orbit_camera.cpp reference_render.cpp
  render_config.cpp shading.cpp surface_raycast.cpp adaptive_levels.cpp adaptive_topology.cpp adaptive_mesh.cpp adaptive_screen.cpp)
target_include_directories(donut_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(donut_engine PUBLIC glm::glm fmt::fmt PRIVATE nlohmann_json::nlohmann_json donut_stb donut_spng donut_warnings)
target_compile_definitions(donut_engine PUBLIC GLM_FORCE_XYZW_ONLY)
# parallel_cpu_evaluator.cpp runs its rows on std::jthread.
find_package(Threads REQUIRED)
target_link_libraries(donut_engine PUBLIC Threads::Threads)

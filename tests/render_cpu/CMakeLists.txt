# CPU halves of the renderer: bump texture, config, shading, camera, ray cast.
donut_add_tests(render_cpu_tests KIND pure SOURCES
  bump_image_test.cpp bump_pattern_test.cpp orbit_camera_test.cpp reference_render_test.cpp render_config_test.cpp
  shading_test.cpp bump_gradient_test.cpp
  surface_raycast_test.cpp
  LIBS donut_bump_pattern donut_stb)

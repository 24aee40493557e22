donut_add_tests(gl_tests KIND gl SOURCES context_test.cpp program_test.cpp cached_layer_test.cpp evaluate_pass_test.cpp evaluate_partial_test.cpp surface_pass_test.cpp singular_render_test.cpp golden_image_test.cpp draw_level_render_test.cpp adaptive_pass_test.cpp open_surface_render_test.cpp
  LIBS donut_passes)
donut_add_tests(passes_pure_tests KIND pure SOURCES device_tuning_test.cpp LIBS donut_passes)

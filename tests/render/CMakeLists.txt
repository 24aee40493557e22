# The render layer's frame policies (render/): pure tests, no GL. The scene
# renderer is tested through `donut render` (tests/gl, tests/golden) and the
# editor's GL tests.
donut_add_tests(render_tests KIND pure SOURCES
  layer_plan_test.cpp hud_pace_test.cpp ui_mouse_mask_test.cpp window_present_test.cpp
  LIBS donut_render)

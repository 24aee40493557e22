# The editor: pure tests of the core driven through the input layer, and
# GL tests running the real `donut` binary on replays (headless EGL, and one
# in a window under Xvfb) and in a window under Xvfb driven by xdotool.
donut_add_tests(editor_tests KIND pure SOURCES
  editor_mouse_test.cpp editor_keyboard_gamepad_test.cpp editor_document_test.cpp editor_autosave_test.cpp
  editor_camera_test.cpp editor_events_test.cpp editor_limits_test.cpp frame_stats_test.cpp
  editor_selection_test.cpp editor_transform_test.cpp picking_symmetry_scale_test.cpp window_layout_test.cpp
  layer_plan_test.cpp ui_mouse_mask_test.cpp hud_pace_test.cpp window_present_test.cpp
  LIBS donut_editor nlohmann_json::nlohmann_json)

donut_add_tests(editor_gl_tests KIND gl SOURCES editor_replay_gl_test.cpp editor_editing_replay_gl_test.cpp editor_session_gl_test.cpp
  editor_xdotool_gl_test.cpp editor_soak_gl_test.cpp LIBS donut_editor nlohmann_json::nlohmann_json)
add_dependencies(editor_gl_tests donut)
donut_add_tests(editor_renderer_gl_tests KIND gl SOURCES editor_renderer_gl_test.cpp LIBS donut_editor_app)
target_compile_definitions(editor_gl_tests PRIVATE DONUT_BINARY="$<TARGET_FILE:donut>")
find_program(DONUT_XVFB_RUN xvfb-run)
if(DONUT_XVFB_RUN)
  target_compile_definitions(editor_gl_tests PRIVATE DONUT_XVFB_RUN="${DONUT_XVFB_RUN}")
else()
  message(WARNING "donut: xvfb-run not found (install xvfb): the windowed editor smoke test is left out")
endif()
find_program(DONUT_XDOTOOL xdotool)
find_package(X11)
if(DONUT_XDOTOOL)
  target_compile_definitions(editor_gl_tests PRIVATE DONUT_XDOTOOL="${DONUT_XDOTOOL}")
  # What the X server shows of the window, for the test of frames that present their view alone.
  if(X11_FOUND)
    add_executable(donut_x_capture x_capture.cpp)
    target_link_libraries(donut_x_capture PRIVATE X11::X11 donut_warnings)
    add_dependencies(editor_gl_tests donut_x_capture)
    target_compile_definitions(editor_gl_tests PRIVATE DONUT_X_CAPTURE="$<TARGET_FILE:donut_x_capture>")
  else()
    message(WARNING "donut: Xlib not found (scripts/setup installs libx11-dev): the test of what the window shows is left out")
  endif()
else()
  message(WARNING "donut: xdotool not found (scripts/setup installs it): the real-window key tests are left out")
endif()

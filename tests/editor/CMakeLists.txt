# The editor: pure tests of the core driven through the input layer, and
# GL tests running the real `donut` binary on replays (headless EGL, and one
# in a window under Xvfb) and in a window under Xvfb driven by xdotool.
donut_add_tests(editor_tests KIND pure SOURCES
  editor_mouse_test.cpp editor_keyboard_gamepad_test.cpp editor_document_test.cpp editor_autosave_test.cpp
  editor_camera_test.cpp editor_events_test.cpp editor_limits_test.cpp frame_stats_test.cpp
  editor_selection_test.cpp editor_transform_test.cpp editor_parts_test.cpp picking_symmetry_scale_test.cpp window_layout_test.cpp
  editor_nurbs_test.cpp editor_analysis_test.cpp
  LIBS donut_editor nlohmann_json::nlohmann_json)

# The session's parts with logic (editor/app/): pure, no GL, no window.
donut_add_tests(editor_session_tests KIND pure SOURCES session_parts_test.cpp LIBS donut_editor_app donut_imgui)

donut_add_tests(editor_gl_tests KIND gl SOURCES editor_replay_gl_test.cpp editor_editing_replay_gl_test.cpp editor_session_gl_test.cpp
  editor_xdotool_gl_test.cpp editor_soak_gl_test.cpp LIBS donut_editor donut_render nlohmann_json::nlohmann_json)
add_dependencies(editor_gl_tests donut)
donut_add_tests(editor_renderer_gl_tests KIND gl SOURCES editor_renderer_gl_test.cpp editor_probe_gl_test.cpp LIBS donut_editor_app)
target_compile_definitions(editor_gl_tests PRIVATE DONUT_BINARY="$<TARGET_FILE:donut>")
# Each tool missing leaves its tests out with a warning; with its
# DONUT_REQUIRE_* (scripts/test sets them) configuring fails instead. A path
# given or cached that is no longer there counts as missing.
function(donut_test_tool_missing found require what)
  if(found)
    return()
  endif()
  if(${require})
    message(FATAL_ERROR "donut: ${what} are required here (${require})")
  endif()
  message(WARNING "donut: ${what} are left out")
endfunction()

find_program(DONUT_XVFB_RUN xvfb-run)
if(DONUT_XVFB_RUN AND EXISTS "${DONUT_XVFB_RUN}")
  target_compile_definitions(editor_gl_tests PRIVATE DONUT_XVFB_RUN="${DONUT_XVFB_RUN}")
  set(xvfb_found TRUE)
endif()
donut_test_tool_missing("${xvfb_found}" DONUT_REQUIRE_XVFB
  "xvfb-run not found (install xvfb, scripts/setup does): the windowed editor smoke test and the real-window key tests")
find_program(DONUT_XDOTOOL xdotool)
if(DONUT_XDOTOOL AND EXISTS "${DONUT_XDOTOOL}")
  target_compile_definitions(editor_gl_tests PRIVATE DONUT_XDOTOOL="${DONUT_XDOTOOL}")
  set(xdotool_found TRUE)
endif()
donut_test_tool_missing("${xdotool_found}" DONUT_REQUIRE_XDOTOOL
  "xdotool not found (install xdotool, scripts/setup does): the real-window key tests")
# What the X server shows of the window, for the test of frames that present their view alone.
find_package(X11)
if(X11_FOUND)
  if(xdotool_found)
    add_executable(donut_x_capture x_capture.cpp)
    target_link_libraries(donut_x_capture PRIVATE X11::X11 donut_warnings)
    add_dependencies(editor_gl_tests donut_x_capture)
    target_compile_definitions(editor_gl_tests PRIVATE DONUT_X_CAPTURE="$<TARGET_FILE:donut_x_capture>")
  endif()
endif()
donut_test_tool_missing("${X11_FOUND}" DONUT_REQUIRE_XLIB
  "Xlib not found (install libx11-dev, scripts/setup does): the test of what the window shows and its capture tool")

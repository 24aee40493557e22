# The interactive editor. donut_editor is the pure core (document, commands,
# picking, symmetry, undo, autosave; driven by the input layer's actions, no
# GL, no devices); donut_editor_app is the session (input source, frame
# loop, window and headless front ends) with the overlay and ImGui, drawing
# through the render layer (render/: donut_render, shared with `donut render`).
# donut_editor_input (input/) is the editor's vocabulary: its actions and its
# built-in bindings.
add_subdirectory(input)

add_library(donut_editor STATIC
  core/autosave.cpp core/display_settings.cpp core/edit_history.cpp core/editor.cpp core/editor_input.cpp
  core/frame_stats.cpp core/picking.cpp core/symmetry.cpp core/selection.cpp core/proportional.cpp core/transform.cpp
  core/gesture.cpp core/view_geometry.cpp core/window_layout.cpp core/point_size.cpp
  core/editor_document.cpp core/editor_view.cpp core/level_policy.cpp core/pick_cache.cpp
  core/selection_controller.cpp core/gesture_controller.cpp core/analysis_view.cpp core/surface_probe.cpp)
target_include_directories(donut_editor PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(donut_editor PUBLIC donut_engine donut_editor_input PRIVATE fmt::fmt donut_warnings)

# Debian's libimgui-dev (1.86) ships imgui with its GLFW and OpenGL 3 backends.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
add_library(donut_imgui INTERFACE)
target_link_libraries(donut_imgui INTERFACE PkgConfig::IMGUI glfw ${CMAKE_DL_LIBS})
# SYSTEM: warnings in ImGui's headers are not ours.
target_include_directories(donut_imgui SYSTEM INTERFACE ${IMGUI_INCLUDE_DIRS})

add_library(donut_editor_app STATIC app/editor_panel.cpp app/editor_panel_editing.cpp app/editor_renderer.cpp app/ui_layer.cpp
  app/editor_session.cpp app/session_input.cpp app/frame_loop.cpp app/frame_pacer.cpp app/frame_timer.cpp
  app/stop_signals.cpp app/imgui_scope.cpp app/window_front_end.cpp app/headless_front_end.cpp)
target_link_libraries(donut_editor_app PUBLIC donut_editor donut_render donut_input_glfw PRIVATE donut_imgui fmt::fmt donut_warnings)

# The interactive editor. donut_editor is the pure core (document, commands,
# picking, symmetry, undo, autosave; driven by the input layer's actions, no
# GL, no devices); donut_scene draws the donut (shared with `donut render`);
# donut_editor_app is the window / headless loop with the overlay and ImGui.
add_library(donut_editor STATIC
  core/autosave.cpp core/display_settings.cpp core/edit_history.cpp core/editor.cpp core/editor_input.cpp
  core/picking.cpp core/symmetry.cpp)
target_include_directories(donut_editor PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(donut_editor PUBLIC donut_engine donut_input PRIVATE fmt::fmt donut_warnings)

# The render layer: what is drawn and when. SceneRenderer (the compute pass,
# the surface and adaptive passes and the bump map from a camera and a
# style), shared by the editor and `donut render`; the frame policies of a
# window: which cached UI windows to draw again (layer_plan), when the HUD
# takes its numbers (hud_pace), what a frame presents (window_present) and
# which mouse input the panel takes (ui_mouse_mask). It knows no editor
# document: the policies are pure (no GL, no ImGui), the scene renderer
# draws through passes/.
add_library(donut_render STATIC scene_renderer.cpp layer_plan.cpp hud_pace.cpp ui_mouse_mask.cpp analysis_legend.cpp)
target_include_directories(donut_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(donut_render PUBLIC donut_passes donut_input PRIVATE donut_warnings)

#pragma once
// frame/editor_1280x720/patches:16/N:L: the editor's whole frame as
// the window loop draws it (editor/app/editor_renderer.h): the surface at
// the device's level of detail and multisampling, and the control net
// overlay, while the camera orbits; glFinish inside the timing. What the
// HUD's frame time is made of, less ImGui and the window's present.
// frame/editor_1280x720/patches:16/N:33/held_move/shading:MODE: the same
// frame while Up is held on point 0, in gold (shaded), zebra and gaussian.
namespace donut::bench {

void registerEditorFrameBenchmarks();

}  // namespace donut::bench

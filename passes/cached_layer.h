#pragma once
// A layer that changes rarely but is shown every frame (the editor's ImGui
// panel and HUD): drawn into a texture of its own only where its content
// changed, and blended over each frame inside the rectangles it covers
// (copied where it is opaque: a copy costs less than a blend there). On a
// software rasteriser the panel's thousands of small glyph triangles cost
// more than the donut; a textured rectangle costs a fraction of that.
// The layer holds premultiplied colour (what ImGui's blending leaves on a
// transparent target) and is composited with (ONE, ONE_MINUS_SRC_ALPHA).
#include "passes/gl/object.h"
#include "passes/gl/program.h"
#include "passes/gl/texture.h"
#include "passes/pixel_rect.h"

#include <string>
#include <vector>

namespace donut {

struct CachedLayerDesc {
    std::string label = "cached layer";
    std::string shaderDir;
};

class CachedLayer {
public:
    explicit CachedLayer(const CachedLayerDesc& desc);
    // Its program (program_test compiles it).
    static gl::ProgramDesc programDesc(const CachedLayerDesc& desc);

    // Binds the layer's framebuffer at width x height (reallocating on a new
    // size) and clears it to transparent: draw the content next.
    void beginRedraw(int width, int height);
    // Binds the layer's framebuffer and clears only `regions` to transparent:
    // draw what covers them next (the rest of the layer is kept).
    void beginPartialRedraw(const std::vector<PixelRect>& regions);
    // Blends the layer's `rect` over the framebuffer `target` (same size).
    void composite(GLuint target, const PixelRect& rect) const;
    // Copies the layer's `rect` into `target`: for where the layer is opaque,
    // the same pixels as composite() gives.
    void copy(GLuint target, const PixelRect& rect) const;
    bool sized(int width, int height) const { return texture_ && texture_.width() == width && texture_.height() == height; }

private:
    std::string label_;
    gl::Program program_;
    gl::VertexArrayName vertexArray_;
    gl::Texture2D texture_;
    gl::FramebufferName framebuffer_;
};

}  // namespace donut

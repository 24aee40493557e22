#pragma once
// The whole shading chain on the CPU, pixel by pixel: the independent
// reference the GL renderer is tested against. Per pixel: ray through the
// pixel (OrbitCamera::pixelRay), nearest exact surface hit (SurfaceRaycaster),
// position and tangents to eye space by the view matrix (rigid, so tangents
// transform like points without translation and t_u x t_v stays the normal),
// texture coordinate bumpTexCoord, slopes bumpGradient, normal bumpedNormal
// (formula (4); with bump off or no texture: normalize(t_u x t_v)), colour
// phong() with V = normalize(-P_eye). The normal is signed outward
// (netOrientation), as the renderer does for nets whose t_u x t_v points in;
// an open surface's (a clamped direction) is turned to face the eye.
#include "engine/scene/bump_image.h"
#include "engine/scene/orbit_camera.h"
#include "engine/scene/render_config.h"
#include "engine/scene/shading.h"
#include "engine/scene/surface_raycast.h"

#include <cstdint>
#include <optional>
#include <vector>

namespace donut {

struct ShadedSample {
    SurfaceHit hit;
    glm::vec3 normalEye{0.0f};  // unit, after bump mapping
    glm::vec3 colour{0.0f};     // unclamped Phong sum
};

class ReferenceRenderer {
public:
    // bump may be null or empty (= no bump); it must outlive the renderer.
    ReferenceRenderer(const ControlNet& net, const RenderConfig& config, const HeightField* bump,
                      int level = SurfaceRaycaster::defaultLevel);

    // Nothing where the pixel sees the background.
    std::optional<ShadedSample> shadePixel(const OrbitCamera& camera, glm::vec2 pixel, int width, int height) const;

    // RGB8, rows top-down, one ray through each pixel centre, colours clamped
    // to 0..1 and rounded to the nearest of 0..255 (as an RGBA8 framebuffer).
    std::vector<std::uint8_t> renderRgb8(const OrbitCamera& camera, int width, int height) const;

private:
    ControlNet net_;
    RenderConfig config_;
    const HeightField* bump_;
    SurfaceRaycaster caster_;
    float orientation_;
    PhongTerms phongTerms_;  // formed once, as the surface pass does per draw
};

}  // namespace donut

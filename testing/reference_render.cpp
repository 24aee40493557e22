#include "testing/reference_render.h"

#include "engine/mesh/surface_mesh.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

#include <cmath>

namespace donut {

ReferenceRenderer::ReferenceRenderer(const ControlNet& net, const RenderConfig& config, const HeightField* bump,
                                     int level)
    : net_(net), config_(config), bump_(bump), caster_(net, level), orientation_(netOrientation(net)),
      phongTerms_(phongTerms(config.light, config.material)) {}

std::optional<ShadedSample> ReferenceRenderer::shadePixel(const OrbitCamera& camera, glm::vec2 pixel, int width,
                                                          int height) const {
    const auto hit = caster_.cast(camera.pixelRay(pixel, width, height));
    if (!hit) return std::nullopt;
    const glm::mat4 view = camera.view();
    const glm::vec3 P(view * glm::vec4(glm::vec3(hit->position), 1.0f));
    const glm::vec3 tu(view * glm::vec4(glm::vec3(hit->tangentU), 0.0f));
    const glm::vec3 tv(view * glm::vec4(glm::vec3(hit->tangentV), 0.0f));
    glm::vec2 slope(0.0f);
    if (config_.bump.enabled && bump_ && !bump_->empty()) {
        const glm::vec2 st = bumpTexCoord(hit->patch, float(hit->u), float(hit->v), net_.rows(), net_.cols());
        slope = bumpGradient(*bump_, st, net_.rows(), net_.cols(), config_.bump.strength);
    }
    ShadedSample sample{*hit, orientation_ * bumpedNormal(tu, tv, slope.x, slope.y), {}};
    // An open surface is lit on the side that faces the eye (surface.frag).
    const bool open = net_.uDirection().closure == Closure::clamped || net_.vDirection().closure == Closure::clamped;
    if (open && glm::dot(sample.normalEye, -P) < 0.0f) sample.normalEye = -sample.normalEye;
    sample.colour = phong(phongTerms_, sample.normalEye, glm::normalize(-P));
    return sample;
}

std::vector<std::uint8_t> ReferenceRenderer::renderRgb8(const OrbitCamera& camera, int width, int height) const {
    std::vector<std::uint8_t> image(std::size_t(width) * std::size_t(height) * 3);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const auto sample = shadePixel(camera, {float(x) + 0.5f, float(y) + 0.5f}, width, height);
            const glm::vec3 c = glm::clamp(sample ? sample->colour : config_.background, 0.0f, 1.0f);
            for (int k = 0; k < 3; ++k)
                image[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * 3 + std::size_t(k)] =
                    std::uint8_t(std::lround(c[k] * 255.0f));
        }
    return image;
}

}  // namespace donut

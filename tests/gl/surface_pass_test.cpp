#include "engine/shading.h"
#include "engine/surface_raycast.h"
#include "render_scene.h"

#include <glm/geometric.hpp>

#include <cmath>

using namespace donut;

namespace {

struct PixelSample {
    int x, y;
    SurfaceHit hit;
};

// Pixels whose ray and all four neighbours' rays hit the surface (so the
// pixel is not on a silhouette, where a tessellation and the exact surface
// cover different pixels), on a regular lattice.
std::vector<PixelSample> interiorPixels(const test::RenderScene& scene, int step) {
    const SurfaceRaycaster raycaster(scene.net);
    std::vector<PixelSample> samples;
    for (int y = step / 2; y < scene.height; y += step)
        for (int x = step / 2; x < scene.width; x += step) {
            const auto hit = raycaster.cast(scene.camera.pixelRay({x + 0.5f, y + 0.5f}, scene.width, scene.height));
            if (!hit || !hit->refined) continue;
            bool interior = true;
            for (auto [dx, dy] : {std::pair{2, 0}, {-2, 0}, {0, 2}, {0, -2}}) {
                const auto near = raycaster.cast(scene.camera.pixelRay({x + dx + 0.5f, y + dy + 0.5f}, scene.width, scene.height));
                // Same sheet of the surface (not a hit on a part further behind).
                interior = interior && near && std::abs(near->distance - hit->distance) < 0.5;
            }
            if (interior) samples.push_back({x, y, *hit});
        }
    return samples;
}

glm::vec3 eyeDirection(const glm::mat4& view, const glm::dvec3& v) { return glm::mat3(view) * glm::vec3(v); }

glm::vec3 pixelColour(const Image& image, int x, int y) {
    const auto* p = image.pixel(x, y);
    return glm::vec3(p[0], p[1], p[2]) / 255.0f;
}

float maxChannelDifference(glm::vec3 a, glm::vec3 b) {
    const glm::vec3 d = glm::abs(a - b);
    return std::max(d.x, std::max(d.y, d.z));
}

// A smooth periodic height field: slopes change slowly, so a pixel's
// interpolated texture coordinate and the exact hit's see the same gradient.
HeightField smoothField() {
    HeightField field{bumpWidth, bumpHeight, std::vector<float>(std::size_t(bumpWidth) * bumpHeight)};
    for (int y = 0; y < bumpHeight; ++y)
        for (int x = 0; x < bumpWidth; ++x) {
            const double s = (x + 0.5) / bumpWidth, t = (y + 0.5) / bumpHeight;
            field.values[std::size_t(y) * bumpWidth + std::size_t(x)] =
                float(0.5 + 0.25 * std::sin(2 * M_PI * 6 * s) * std::sin(2 * M_PI * 3 * t));
        }
    return field;
}

}  // namespace

TEST_CASE("render: Phong shading matches the CPU reference at interior pixels", "[render]") {
    test::GlErrorGuard guard;
    test::RenderScene scene;
    const auto params = scene.params(false);
    const Image image = scene.render(params);
    const auto samples = interiorPixels(scene, 7);
    REQUIRE(samples.size() > 100);
    float worst = 0.0f;
    for (const auto& s : samples) {
        const glm::vec3 tu = eyeDirection(params.view, s.hit.tangentU), tv = eyeDirection(params.view, s.hit.tangentV);
        const glm::vec3 normal = params.orientation * glm::normalize(glm::cross(tu, tv));
        const glm::vec3 eyePoint = glm::vec3(params.view * glm::vec4(glm::vec3(s.hit.position), 1.0f));
        const glm::vec3 expected = glm::clamp(phong(params.light, params.material, normal, glm::normalize(-eyePoint)),
                                              glm::vec3(0.0f), glm::vec3(1.0f));
        const float diff = maxChannelDifference(expected, pixelColour(image, s.x, s.y));
        worst = std::max(worst, diff);
    }
    INFO(samples.size() << " pixels, worst channel difference " << worst * 255.0f << "/255");
    // The pixel is shaded from the N = 48 tessellation's interpolated
    // tangents, the reference from the exact surface; 3/255 covers that and
    // 8-bit rounding (measured: under 1/255 on llvmpipe).
    CHECK(worst <= 3.0f / 255.0f);
}

TEST_CASE("render: with the headlight, the highlight sits where the normal faces the camera", "[render]") {
    test::GlErrorGuard guard;
    test::RenderScene scene(0.0f, 20.0f);
    const auto params = scene.params(false);
    const Image image = scene.render(params);
    int bestX = 0, bestY = 0;
    float best = -1.0f;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const glm::vec3 c = pixelColour(image, x, y);
            if (c.x + c.y + c.z > best) best = c.x + c.y + c.z, bestX = x, bestY = y;
        }
    const SurfaceRaycaster raycaster(scene.net);
    const auto hit = raycaster.cast(scene.camera.pixelRay({bestX + 0.5f, bestY + 0.5f}, scene.width, scene.height));
    REQUIRE(hit);
    const glm::vec3 normal = params.orientation * glm::normalize(glm::cross(eyeDirection(params.view, hit->tangentU),
                                                                            eyeDirection(params.view, hit->tangentV)));
    const glm::vec3 toEye = glm::normalize(-glm::vec3(params.view * glm::vec4(glm::vec3(hit->position), 1.0f)));
    // The light is (0,0,1) in eye space; the brightest pixel has N close to
    // both L and V (R.V = 1 needs N halfway between them).
    const glm::vec3 halfway = glm::normalize(toEye + params.light.direction);
    INFO("brightest pixel (" << bestX << ", " << bestY << "), N.H = " << glm::dot(normal, halfway));
    CHECK(glm::dot(normal, halfway) > 0.995f);
}

TEST_CASE("render: a constant bump texture gives exactly the unbumped image", "[render][bump]") {
    test::GlErrorGuard guard;
    test::RenderScene scene;
    const Image flat = scene.render(scene.params(false));
    HeightField constant{bumpWidth, bumpHeight, std::vector<float>(std::size_t(bumpWidth) * bumpHeight, 0.5f)};
    scene.surface.setBumpMap(&constant);
    const Image bumped = scene.render(scene.params(true, 5.0f));
    CHECK(bumped.rgba == flat.rgba);
}

TEST_CASE("render: bump on and off differ exactly where the texture has slope", "[render][bump]") {
    test::GlErrorGuard guard;
    test::RenderScene scene;
    // Height ramps up in s in [0.25, 0.5] (one quarter of the ring) and is
    // flat elsewhere.
    HeightField ramp{bumpWidth, bumpHeight, std::vector<float>(std::size_t(bumpWidth) * bumpHeight)};
    for (int y = 0; y < bumpHeight; ++y)
        for (int x = 0; x < bumpWidth; ++x) {
            const double s = (x + 0.5) / bumpWidth;
            ramp.values[std::size_t(y) * bumpWidth + std::size_t(x)] = float(std::clamp((s - 0.25) / 0.25, 0.0, 1.0));
        }
    const Image off = scene.render(scene.params(false));
    scene.surface.setBumpMap(&ramp);
    const Image on = scene.render(scene.params(true, 2.0f));
    int slopedDiffer = 0, sloped = 0, flatDiffer = 0, flat = 0;
    for (const auto& s : interiorPixels(scene, 5)) {
        const double ringParam = (s.hit.patch.row + s.hit.u) / scene.net.rows();
        const bool differs = maxChannelDifference(pixelColour(on, s.x, s.y), pixelColour(off, s.x, s.y)) > 2.0f / 255.0f;
        if (ringParam > 0.28 && ringParam < 0.47) ++sloped, slopedDiffer += differs;
        if (ringParam > 0.53 || ringParam < 0.22) ++flat, flatDiffer += differs;
    }
    INFO(slopedDiffer << "/" << sloped << " sloped pixels differ, " << flatDiffer << "/" << flat << " flat pixels differ");
    REQUIRE(sloped > 20);
    REQUIRE(flat > 20);
    CHECK(slopedDiffer >= int(0.9 * sloped));
    CHECK(flatDiffer == 0);
}

TEST_CASE("render: the shader's perturbed normal equals formula (4) on the CPU", "[render][bump]") {
    test::GlErrorGuard guard;
    test::RenderScene scene;
    const HeightField field = smoothField();
    const float strength = 2.0f;  // |N| = |t_u x t_v| is ~20 here: tilts of ~0.3
    scene.surface.setBumpMap(&field);
    auto params = scene.params(true, strength);
    params.shading = SurfaceShading::normals;  // colour = N' * 0.5 + 0.5
    const Image image = scene.render(params);
    float worst = 0.0f;
    float largestTilt = 0.0f;
    const auto samples = interiorPixels(scene, 7);
    REQUIRE(samples.size() > 100);
    for (const auto& s : samples) {
        const glm::vec3 tu = eyeDirection(params.view, s.hit.tangentU), tv = eyeDirection(params.view, s.hit.tangentV);
        const glm::vec2 st = bumpTexCoord(s.hit.patch, float(s.hit.u), float(s.hit.v), scene.net.rows(), scene.net.cols());
        const glm::vec2 g = bumpGradient(field, st, scene.net.rows(), scene.net.cols(), strength);
        const glm::vec3 expected = params.orientation * bumpedNormal(tu, tv, g.x, g.y);
        const glm::vec3 unbumped = params.orientation * glm::normalize(glm::cross(tu, tv));
        largestTilt = std::max(largestTilt, glm::length(expected - unbumped));
        worst = std::max(worst, maxChannelDifference(expected * 0.5f + 0.5f, pixelColour(image, s.x, s.y)));
    }
    INFO("worst channel difference " << worst * 255.0f << "/255, largest tilt " << largestTilt);
    CHECK(largestTilt > 0.2f);  // the bump really moves the normals...
    CHECK(worst <= 3.0f / 255.0f);  // ...and exactly as formula (4) says (8-bit rounding + tessellation)
}

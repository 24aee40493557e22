#include "engine/mesh/texture_seam.h"

#include <glm/common.hpp>

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace donut {

namespace {

float wrap(double x) {
    const double f = x - std::floor(x);
    return f < 1.0 ? float(f) : 0.0f;  // rounding can give 1 for -1e-17
}

class SeamSplitter {
public:
    SeamSplitter(const std::vector<glm::vec2>& wrapped, TextureWrap wrap, TextureSeam& seam) : seam_(seam), wrap_(wrap) {
        seam_.meshVertices = wrapped.size();
        seam_.texCoords = wrapped;
    }

    template <std::size_t K>
    std::array<std::uint32_t, K> corners(const std::array<std::uint32_t, K>& face) {
        glm::vec2 low(1.0f), high(0.0f);
        for (const std::uint32_t v : face) {
            low = glm::min(low, seam_.texCoords[v]);
            high = glm::max(high, seam_.texCoords[v]);
        }
        const bool acrossS = wrap_.s && high.x - low.x > 0.5f, acrossT = wrap_.t && high.y - low.y > 0.5f;
        std::array<std::uint32_t, K> out = face;
        if (!acrossS && !acrossT) return out;
        for (std::uint32_t& v : out) {
            const glm::vec2 st = seam_.texCoords[v];
            const unsigned shift = (acrossS && st.x < 0.5f ? 1u : 0u) | (acrossT && st.y < 0.5f ? 2u : 0u);
            if (shift != 0) v = repeat(v, shift);
        }
        return out;
    }

private:
    std::uint32_t repeat(std::uint32_t v, unsigned shift) {
        const std::uint64_t key = (std::uint64_t(v) << 2) | shift;
        const auto [it, fresh] = repeats_.try_emplace(key, std::uint32_t(seam_.texCoords.size()));
        if (fresh) {
            const glm::vec2 st = seam_.texCoords[v];
            seam_.texCoords.push_back({st.x + ((shift & 1u) ? 1.0f : 0.0f), st.y + ((shift & 2u) ? 1.0f : 0.0f)});
            seam_.repeatOf.push_back(v);
        }
        return it->second;
    }

    TextureSeam& seam_;
    TextureWrap wrap_;
    std::unordered_map<std::uint64_t, std::uint32_t> repeats_;
};

}  // namespace

TextureSeam splitTextureSeam(const SurfaceMesh& mesh, const std::vector<glm::vec2>& wrapped, TextureWrap wrap) {
    TextureSeam seam;
    SeamSplitter splitter(wrapped, wrap, seam);
    seam.quads.reserve(mesh.quads.size());
    for (const auto& q : mesh.quads) seam.quads.push_back(splitter.corners(q));
    seam.triangles.reserve(mesh.triangles.size());
    for (const auto& t : mesh.triangles) seam.triangles.push_back(splitter.corners(t));
    return seam;
}

std::vector<glm::vec2> gridTexCoords(const SurfaceGrid& grid) {
    std::vector<glm::vec2> st;
    st.reserve(grid.vertexCount());
    for (int a = 0; a < grid.ringCount(); ++a)
        for (int b = 0; b < grid.tubeCount(); ++b)
            st.emplace_back(wrap(double(a) / grid.ringCount()), wrap(double(b) / grid.tubeCount()));
    return st;
}

std::vector<glm::vec2> adaptiveTexCoords(const std::vector<AdaptiveVertex>& vertices, int rows, int cols) {
    std::vector<glm::vec2> st;
    st.reserve(vertices.size());
    for (const AdaptiveVertex& v : vertices) {
        const int r = v.patch / cols, c = v.patch % cols;
        st.emplace_back(wrap((r + v.u) / rows), wrap((c + v.v) / cols));
    }
    return st;
}

}  // namespace donut

#include "surface_mesh.h"

#include "cpu_evaluator.h"

#include <fmt/format.h>
#include <glm/geometric.hpp>

namespace donut {

namespace {

glm::dvec3 at(const SurfaceSamples& s, std::size_t i) { return glm::dvec3(s.positions[i]); }

// Signed volume of the (u, v)-wound grid quads, by the divergence theorem.
double gridVolume(const SurfaceSamples& s) {
    const SurfaceGrid& g = s.grid;
    double volume = 0.0;
    for (int a = 0; a < g.ringCount(); ++a)
        for (int b = 0; b < g.tubeCount(); ++b) {
            const glm::dvec3 p0 = at(s, g.globalIndex(a, b)), p1 = at(s, g.globalIndex(a + 1, b)),
                             p2 = at(s, g.globalIndex(a + 1, b + 1)), p3 = at(s, g.globalIndex(a, b + 1));
            volume += glm::dot(p0, glm::cross(p1, p2)) + glm::dot(p0, glm::cross(p2, p3));
        }
    return volume / 6.0;
}

}  // namespace

float outwardOrientation(const SurfaceSamples& samples) { return gridVolume(samples) >= 0.0 ? 1.0f : -1.0f; }

float netOrientation(const ControlNet& net) {
    CpuEvaluator cpu;
    cpu.evaluate(net, 3);
    return outwardOrientation(cpu.samples());
}

SurfaceMesh buildSurfaceMesh(const SurfaceSamples& s) {
    SurfaceMesh mesh;
    mesh.orientation = outwardOrientation(s);
    const std::size_t n = s.grid.vertexCount();
    mesh.positions.reserve(n);
    mesh.normals.reserve(n);
    mesh.tangentsU.reserve(n);
    mesh.tangentsV.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        const glm::vec3 tu(s.tangentsU[i]), tv(s.tangentsV[i]);
        mesh.positions.emplace_back(s.positions[i]);
        mesh.tangentsU.push_back(tu);
        mesh.tangentsV.push_back(tv);
        mesh.normals.push_back(mesh.orientation * glm::normalize(glm::cross(tu, tv)));
    }
    const SurfaceGrid& g = s.grid;
    mesh.quads.reserve(g.cellCount());
    for (int a = 0; a < g.ringCount(); ++a)
        for (int b = 0; b < g.tubeCount(); ++b) {
            std::array<std::uint32_t, 4> q = {
                std::uint32_t(g.globalIndex(a, b)), std::uint32_t(g.globalIndex(a + 1, b)),
                std::uint32_t(g.globalIndex(a + 1, b + 1)), std::uint32_t(g.globalIndex(a, b + 1))};
            if (mesh.orientation < 0) std::swap(q[1], q[3]);
            mesh.quads.push_back(q);
        }
    return mesh;
}

double enclosedVolume(const SurfaceMesh& mesh) {
    double volume = 0.0;
    for (const auto& q : mesh.quads) {
        const glm::dvec3 p0(mesh.positions[q[0]]), p1(mesh.positions[q[1]]), p2(mesh.positions[q[2]]),
            p3(mesh.positions[q[3]]);
        volume += glm::dot(p0, glm::cross(p1, p2)) + glm::dot(p0, glm::cross(p2, p3));
    }
    return volume / 6.0;
}

std::string formatObj(const SurfaceMesh& mesh) {
    fmt::memory_buffer out;
    fmt::format_to(std::back_inserter(out), "# donut: bi-cubic B-spline surface, {} vertices, {} quads\n",
                   mesh.positions.size(), mesh.quads.size());
    for (const auto& p : mesh.positions) fmt::format_to(std::back_inserter(out), "v {} {} {}\n", p.x, p.y, p.z);
    for (const auto& n : mesh.normals) fmt::format_to(std::back_inserter(out), "vn {} {} {}\n", n.x, n.y, n.z);
    for (const auto& q : mesh.quads)
        fmt::format_to(std::back_inserter(out), "f {0}//{0} {1}//{1} {2}//{2} {3}//{3}\n", q[0] + 1, q[1] + 1,
                       q[2] + 1, q[3] + 1);
    return fmt::to_string(out);
}

}  // namespace donut

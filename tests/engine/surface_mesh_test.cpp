#include "engine/control_net.h"
#include "engine/cpu_evaluator.h"
#include "engine/surface_mesh.h"

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>

#include <map>
#include <utility>

using namespace donut;

namespace {

SurfaceMesh meshOf(const ControlNet& net, int level) {
    CpuEvaluator cpu;
    cpu.evaluate(net, level);
    return buildSurfaceMesh(cpu.samples());
}

ControlNet mirroredDonut() {
    // Reversing the tube order flips t_u x t_v inward: the mesh must notice.
    const ControlNet d = ControlNet::defaultDonut();
    std::vector<glm::vec3> pts;
    for (int r = 0; r < 4; ++r)
        for (int c = 3; c >= 0; --c) pts.push_back(d.at(r, c));
    return ControlNet(4, 4, pts);
}

}  // namespace

TEST_CASE("mesh: closed, every edge used exactly twice in opposite directions", "[mesh]") {
    for (const ControlNet& net : {ControlNet::defaultDonut(), mirroredDonut()})
        for (int level : {2, 3, 9}) {
            const SurfaceMesh mesh = meshOf(net, level);
            std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
            for (const auto& q : mesh.quads)
                for (int k = 0; k < 4; ++k) ++directed[{q[std::size_t(k)], q[std::size_t((k + 1) % 4)]}];
            int boundary = 0, repeated = 0;
            for (const auto& [edge, count] : directed) {
                if (count != 1) ++repeated;
                if (!directed.count({edge.second, edge.first})) ++boundary;
            }
            CHECK(boundary == 0);
            CHECK(repeated == 0);
        }
}

TEST_CASE("mesh: normals are unit, outward and agree with the face winding", "[mesh]") {
    for (const ControlNet& net : {ControlNet::defaultDonut(), mirroredDonut()}) {
        const SurfaceMesh mesh = meshOf(net, 17);
        CHECK(enclosedVolume(mesh) > 0.0);
        for (const auto& q : mesh.quads) {
            const glm::vec3 p0 = mesh.positions[q[0]], p1 = mesh.positions[q[1]], p2 = mesh.positions[q[2]],
                            p3 = mesh.positions[q[3]];
            const glm::vec3 faceNormal = glm::normalize(glm::cross(p2 - p0, p3 - p1));
            for (auto i : q) {
                REQUIRE(glm::length(mesh.normals[i]) == Approx(1.0f).margin(1e-5));
                REQUIRE(glm::dot(faceNormal, mesh.normals[i]) > 0.9f);
            }
        }
    }
    CHECK(meshOf(ControlNet::defaultDonut(), 5).orientation == 1.0f);
    CHECK(meshOf(mirroredDonut(), 5).orientation == -1.0f);
}

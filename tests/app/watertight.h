#pragma once
// Watertight: every directed edge of the faces (each a list of vertex
// indices, wound as written) has its opposite, and none repeats.
#include <catch2/catch.hpp>

#include <cstddef>
#include <map>
#include <utility>

namespace donut::test {

template <class Faces>
void checkWatertight(const Faces& faces) {
    std::map<std::pair<std::size_t, std::size_t>, int> edges;
    for (const auto& f : faces)
        for (std::size_t i = 0; i < f.size(); ++i) ++edges[{std::size_t(f[i]), std::size_t(f[(i + 1) % f.size()])}];
    int boundary = 0, repeated = 0;
    for (const auto& [e, count] : edges) {
        boundary += edges.count({e.second, e.first}) == 0;
        repeated += count != 1;
    }
    CHECK(boundary == 0);
    CHECK(repeated == 0);
}

}  // namespace donut::test

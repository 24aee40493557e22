#pragma once
// The acceptance rule of docs/nets.md, written again from the doc's text for
// the fuzz targets (fuzz_net, fuzz_editor), apart from checkNet,
// checkDirection and checkNetShape: a net the program holds must obey it,
// whatever the parser or an edit did. Returns "" for a net that obeys it,
// else the first rule it breaks (for the fuzzer's message).
#include "engine/surface/control_net.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace donut::fuzz {

// Knots of a direction of `points` points: none (uniform), or one per span
// end (S + 1; S = n periodic, n - 3 clamped), finite within 1e12, not
// decreasing, a non-empty domain, a clamped end knot not repeated, no knot
// more than 3 times (periodic: the runs at both ends are one knot).
inline std::string directionBreach(const SplineDirection& d, int points) {
    const std::vector<double>& t = d.knots;
    if (t.empty()) return {};
    const bool periodic = d.closure == Closure::periodic;
    const std::size_t spans = std::size_t(periodic ? points : points - 3);
    if (t.size() != spans + 1) return "knot count is not spans + 1";
    for (std::size_t k = 0; k < t.size(); ++k) {
        if (!std::isfinite(t[k]) || std::abs(t[k]) > 1e12) return "a knot is not finite within 1e12";
        if (k > 0 && t[k] < t[k - 1]) return "a knot decreases";
    }
    if (!(t.back() > t.front())) return "the domain is empty";
    // Runs of equal knots: first, last and the longest one in between.
    std::vector<std::size_t> runs{1};
    for (std::size_t k = 1; k < t.size(); ++k) {
        if (t[k] == t[k - 1]) ++runs.back();
        else runs.push_back(1);
    }
    if (!periodic && (runs.front() > 1 || runs.back() > 1)) return "a clamped end knot repeats";
    for (std::size_t run : runs)
        if (run > 3) return "a knot repeats more than 3 times";
    // t_0 and t_S are the same knot a period apart: one run across the seam.
    if (periodic && runs.front() + runs.back() - 1 > 3) return "the seam's knot repeats more than 3 times";
    return {};
}

inline std::string netBreach(const ControlNet& net) {
    const int rows = net.rows(), cols = net.cols();
    if (rows < 4 || rows > 256 || cols < 4 || cols > 256) return "rows or cols outside 4..256";
    const std::vector<glm::vec3>& p = net.points();
    if (p.size() != std::size_t(rows) * std::size_t(cols)) return "not rows x cols points";
    double lo[3] = {p[0].x, p[0].y, p[0].z}, hi[3] = {lo[0], lo[1], lo[2]};
    for (const glm::vec3& q : p)
        for (int k = 0; k < 3; ++k) {
            const double x = double(q[k]);
            if (!std::isfinite(x) || std::abs(x) > 1e18) return "a coordinate is not finite within 1e18";
            lo[k] = std::min(lo[k], x);
            hi[k] = std::max(hi[k], x);
        }
    const double extent = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                                    (hi[2] - lo[2]) * (hi[2] - lo[2]));
    if (!(extent >= 1e-18)) return "the extent is below 1e-18";
    if (auto why = directionBreach(net.uDirection(), rows); !why.empty()) return "u: " + why;
    if (auto why = directionBreach(net.vDirection(), cols); !why.empty()) return "v: " + why;
    const std::vector<float>& w = net.weights();
    if (w.empty()) return {};
    if (w.size() != p.size()) return "not one weight per point";
    double least = w[0], most = w[0];
    bool allOne = true;
    for (float x : w) {
        if (!std::isfinite(x) || !(x > 0.0f)) return "a weight is not finite and > 0";
        least = std::min(least, double(x));
        most = std::max(most, double(x));
        allOne = allOne && x == 1.0f;
    }
    if (most > 1e4 * least) return "the weights spread beyond 1e4";
    if (allOne) return "a net with every weight 1 holds weights (it is the non-rational net)";
    return {};
}

// The patches are the spans of non-zero length (docs/nets.md): their count,
// from the knots (uniform: every span).
inline int nonEmptySpanCount(const SplineDirection& d, int points) {
    const int spans = d.closure == Closure::periodic ? points : points - 3;
    if (d.knots.empty()) return spans;
    int count = 0;
    for (std::size_t k = 1; k < d.knots.size(); ++k) count += d.knots[k] > d.knots[k - 1];
    return count;
}

}  // namespace donut::fuzz

#pragma once
// Typed values from a fuzzer's bytes, for the targets past the parsers
// (fuzz_surface, fuzz_editor): a reader that yields zeros past the end, and a
// control net built from bytes with every kind of coordinate the net rule
// has to judge (docs/nets.md): small and fractional values, values at and
// beyond +-1e18, tiny ones near 1e-18, raw float bits (NaN and infinity
// included), copies of earlier points, and collapsed rows and columns.
#include "engine/base/error.h"
#include "engine/surface/control_net.h"

#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <optional>
#include <vector>

namespace donut::fuzz {

class ByteReader {
public:
    ByteReader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

    bool empty() const { return at_ >= size_; }
    std::uint8_t byte() { return at_ < size_ ? data_[at_++] : 0; }
    // lo..hi inclusive.
    int range(int lo, int hi) { return lo + int(word() % std::uint32_t(hi - lo + 1)); }
    std::uint32_t word() {
        std::uint32_t w = 0;
        for (int k = 0; k < 4; ++k) w = (w << 8) | byte();
        return w;
    }
    float rawFloat() {
        const std::uint32_t w = word();
        float f;
        std::memcpy(&f, &w, sizeof f);
        return f;
    }

    // A coordinate of one of the kinds above; finite unless `anyBits`.
    float coordinate(bool anyBits = true) {
        const std::uint8_t kind = byte();
        const float unit = float(byte()) / 255.0f * 2.0f - 1.0f;  // -1..1
        switch (kind % 8) {
            case 0: return float(int(byte()) - 128);
            case 1: return unit * 8.0f;
            case 2: return unit * 1e18f;                     // within the bound, up to it
            case 3: return (kind & 0x80 ? -1.0f : 1.0f) * (1e18f * (1.0f + float(byte()) / 64.0f));  // at or past it
            case 4: return unit * 1e-18f;
            case 5: return unit * 1e-38f;                    // down to subnormal
            case 6: {
                const float f = rawFloat();
                return anyBits || std::isfinite(f) ? f : 0.0f;
            }
            default: return 0.0f;
        }
    }
    glm::vec3 point(bool anyBits = true) { return {coordinate(anyBits), coordinate(anyBits), coordinate(anyBits)}; }

private:
    const std::uint8_t* data_;
    std::size_t size_;
    std::size_t at_ = 0;
};

// rows and cols 4..maxSide each (mostly small; at most maxPoints together, so
// that one run stays well under a second), points as above; then up to three
// rows or columns collapsed to one point. Empty when the net rule refuses it
// (which must be by donut::Error).
inline std::optional<ControlNet> netFromBytes(ByteReader& in, int maxSide = ControlNet::maxSize, int maxPoints = 8192) {
    const std::uint8_t shape = in.byte();
    const int small = std::min(maxSide, 12);
    const int rows = shape & 0x80 ? in.range(4, maxSide) : 4 + int(shape & 0x07) % (small - 3);
    const int most = std::min(maxSide, std::max(ControlNet::minSize, maxPoints / rows));
    const int cols = shape & 0x40 ? in.range(4, most) : 4 + int((shape >> 3) & 0x07) % (std::min(small, most) - 3);
    std::vector<glm::vec3> points;
    points.reserve(std::size_t(rows) * std::size_t(cols));
    for (int i = 0; i < rows * cols; ++i) {
        const std::uint8_t how = in.byte();
        if (how % 4 == 0 && i > 0) points.push_back(points[std::size_t(in.range(0, i - 1))]);  // coincident
        else if (how % 4 == 1) points.emplace_back(float(i % cols), float(i / cols), float(how >> 2) / 16.0f);
        else points.push_back(in.point());
    }
    for (int collapses = in.byte() % 4; collapses > 0; --collapses) {
        const bool row = in.byte() % 2 == 0;
        const int line = in.range(0, (row ? rows : cols) - 1);
        const int count = row ? cols : rows;
        const auto at = [&](int k) -> glm::vec3& {
            return points[std::size_t(row ? line * cols + k : k * cols + line)];
        };
        const glm::vec3 onto = at(0);
        for (int k = 0; k < count; ++k) at(k) = onto;
    }
    try {
        return ControlNet(rows, cols, std::move(points));
    } catch (const Error&) {
        return std::nullopt;
    }
}

// A direction of `points` points from bytes: periodic or clamped; uniform,
// or knots from steps that are mostly positive, sometimes 0 (a repeated knot,
// up to runs the rule refuses), sometimes tiny, and now and then negative (a
// decreasing knot: refused).
inline SplineDirection directionFromBytes(ByteReader& in, int points) {
    SplineDirection d;
    const std::uint8_t how = in.byte();
    d.closure = how & 1 ? Closure::clamped : Closure::periodic;
    if ((how >> 1) % 4 == 0) return d;
    const int spans = d.closure == Closure::periodic ? points : points - 3;
    double t = how & 0x10 ? double(int(in.byte()) - 128) : 0.0;
    d.knots.push_back(t);
    for (int s = 0; s < spans; ++s) {
        const std::uint8_t step = in.byte();
        switch (step % 8) {
            case 0: case 1: break;                          // repeated
            case 2: t += 1e-9 * (1.0 + std::abs(t)); break; // barely apart
            case 3: t -= float(step >> 3) / 8.0f; break;    // decreasing: refused
            default: t += 0.25 + double(step >> 3) / 4.0; break;
        }
        d.knots.push_back(t);
    }
    return d;
}

// One weight per point from bytes, or none: log-uniform within a spread of
// 10^(byte / 50) (up to 10^5.1, past the rule's 1e4), a few heavy points, or
// now and then a raw float (0, negative, NaN: refused).
inline std::vector<float> weightsFromBytes(ByteReader& in, int count) {
    const std::uint8_t how = in.byte();
    if (how % 3 == 0) return {};
    const double spread = std::pow(10.0, double(in.byte()) / 50.0);
    std::vector<float> weights(std::size_t(count), 1.0f);
    for (float& w : weights) {
        const std::uint8_t b = in.byte();
        if (how % 3 == 1) w = float(std::pow(spread, -double(b) / 255.0));
        else if (b >= 250) w = in.rawFloat();
        else if (b >= 200) w = float(spread);
    }
    return weights;
}

// A net of any kind: netFromBytes's points with directions and weights from
// bytes; when the rule refuses those, the points alone (the seed's kind).
inline std::optional<ControlNet> nurbsNetFromBytes(ByteReader& in, int maxSide = ControlNet::maxSize,
                                                   int maxPoints = 8192) {
    std::optional<ControlNet> plain = netFromBytes(in, maxSide, maxPoints);
    if (!plain) return plain;
    SplineDirection u = directionFromBytes(in, plain->rows());
    SplineDirection v = directionFromBytes(in, plain->cols());
    std::vector<float> weights = weightsFromBytes(in, plain->pointCount());
    try {
        return ControlNet(plain->rows(), plain->cols(), plain->points(), std::move(u), std::move(v), std::move(weights));
    } catch (const Error&) {
        return plain;
    }
}

}  // namespace donut::fuzz

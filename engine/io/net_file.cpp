#include "engine/io/net_file.h"

#include "engine/base/error.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <limits>
#include <utility>

namespace donut {

namespace {

using Json = nlohmann::json;

[[noreturn]] void fail(const std::string& source, const std::string& where, const std::string& why) {
    throw Error(fmt::format("{}: {}: {}", source, where, why));
}

int readSize(const Json& doc, const char* key, const std::string& source) {
    if (!doc.contains(key)) fail(source, key, "missing (expected an integer 4..256)");
    const Json& value = doc[key];
    if (!value.is_number_integer())
        fail(source, key, fmt::format("expected an integer 4..256, got {}", value.type_name()));
    // Unsigned values above the signed range would wrap in get<long long>().
    const bool inRange = value.is_number_unsigned() ? value.get<unsigned long long>() <= ControlNet::maxSize
                                                    : value.get<long long>() <= ControlNet::maxSize;
    if (!inRange || value.get<long long>() < ControlNet::minSize)
        fail(source, key,
             fmt::format("{} is out of range ({}..{})", value.dump(), ControlNet::minSize, ControlNet::maxSize));
    return value.get<int>();
}

const char* closureName(Closure closure) { return closure == Closure::periodic ? "periodic" : "clamped"; }

// "\"spiral\"" for a string (its first 40 characters), else its type:
// "number", "array": what a value of the wrong kind was.
std::string describeValue(const Json& value) {
    if (!value.is_string()) return value.type_name();
    const std::string text = value.dump();
    return text.size() <= 40 ? text : text.substr(0, 36) + "...\"";
}

// The place in the file checkDirection's reason is about: "u.knots[3]" when it
// names a knot ("knots[3] = 1 is below ..."), else "u.knots" (their count, an
// empty domain), or "u" when the direction has no knots at all.
std::string directionPlace(const std::string& key, const SplineDirection& direction, const std::string& why) {
    if (direction.knots.empty()) return key;
    const std::size_t open = why.find("knots[");
    if (open != std::string::npos) {
        const std::size_t close = why.find(']', open);
        if (close != std::string::npos) return key + "." + why.substr(open, close - open + 1);
    }
    return key + ".knots";
}

// The optional "u" or "v": {"closure": ..., "knots": [...]}, checked against
// the rule of checkDirection for a direction of `points` points.
SplineDirection readDirection(const Json& doc, const std::string& key, int points, const std::string& source) {
    SplineDirection direction;
    if (!doc.contains(key)) return direction;
    const Json& value = doc[key];
    if (!value.is_object())
        fail(source, key,
             fmt::format("expected an object {{\"closure\": \"periodic\" | \"clamped\", \"knots\": [...]}}, got {}",
                         value.type_name()));
    if (value.contains("closure")) {
        const Json& closure = value["closure"];
        if (closure == "periodic")
            direction.closure = Closure::periodic;
        else if (closure == "clamped")
            direction.closure = Closure::clamped;
        else
            fail(source, key + ".closure",
                 fmt::format("expected \"periodic\" or \"clamped\", got {}", describeValue(closure)));
    }
    if (value.contains("knots")) {
        const Json& knots = value["knots"];
        if (!knots.is_array())
            fail(source, key + ".knots", fmt::format("expected an array of numbers, got {}", knots.type_name()));
        direction.knots.reserve(knots.size());
        for (std::size_t k = 0; k < knots.size(); ++k) {
            if (!knots[k].is_number())
                fail(source, fmt::format("{}.knots[{}]", key, k),
                     fmt::format("expected a number, got {}", describeValue(knots[k])));
            // Integers, unsigned included, come out as the nearest double;
            // JSON has no NaN or infinity, and 1e400 never parses.
            direction.knots.push_back(knots[k].get<double>());
        }
    }
    if (auto why = checkDirection(direction, points); !why.empty())
        fail(source, directionPlace(key, direction, why), why);
    return direction;
}

std::string describeWeight(std::size_t i, int cols) {
    return fmt::format("weights[{}] (row {}, col {})", i, i / std::size_t(cols), i % std::size_t(cols));
}

// The optional "weights": one per point, row-major. The file's numbers are
// checked against float's range here; the rest of the rule (finite, > 0, the
// spread) is checkNetShape's.
std::vector<float> readWeights(const Json& doc, int rows, int cols, const SplineDirection& u,
                               const SplineDirection& v, const std::string& source) {
    std::vector<float> weights;
    if (!doc.contains("weights")) return weights;
    const Json& list = doc["weights"];
    const std::size_t count = std::size_t(rows) * std::size_t(cols);
    if (!list.is_array())
        fail(source, "weights",
             fmt::format("expected an array of rows x cols = {} numbers, got {}", count, list.type_name()));
    if (list.size() != count)
        fail(source, "weights",
             fmt::format("expected one per point, rows x cols = {} x {} = {}, got {}", rows, cols, count, list.size()));
    weights.reserve(count);
    for (std::size_t i = 0; i < count; ++i) {
        const Json& w = list[i];
        if (!w.is_number())
            fail(source, describeWeight(i, cols), fmt::format("expected a number, got {}", describeValue(w)));
        const double value = w.get<double>();
        if (std::abs(value) > double(std::numeric_limits<float>::max()))
            fail(source, describeWeight(i, cols),
                 fmt::format("w = {:g} is beyond the largest float, {:g}", value, std::numeric_limits<float>::max()));
        const float weight = float(value);
        if (value > 0.0 && weight == 0.0f)
            fail(source, describeWeight(i, cols),
                 fmt::format("w = {:g} is below the smallest positive float, {:g}", value,
                             std::numeric_limits<float>::denorm_min()));
        weights.push_back(weight);
    }
    if (auto why = checkNetShape(rows, cols, u, v, weights); !why.empty()) {
        // "weights: point 5 (row 1, col 1): w = 0 is not positive ...": the
        // place is weights[5] (row 1, col 1); anything else is about them all.
        const std::string prefix = "weights: point ";
        std::size_t index = 0, digits = 0;
        if (why.compare(0, prefix.size(), prefix) == 0) {
            const std::size_t start = prefix.size();
            while (start + digits < why.size() && why[start + digits] >= '0' && why[start + digits] <= '9') ++digits;
            if (digits > 0) index = std::stoul(why.substr(start, digits));
            const std::size_t colon = why.find("): ", start);
            if (digits > 0 && index < count && colon != std::string::npos)
                fail(source, describeWeight(index, cols), why.substr(colon + 3));
        }
        fail(source, "weights", why.compare(0, 9, "weights: ") == 0 ? why.substr(9) : why);
    }
    return weights;
}

std::string formatDirection(const SplineDirection& direction) {
    std::string out = fmt::format("{{\"closure\": \"{}\"", closureName(direction.closure));
    if (!direction.knots.empty()) {
        out += ", \"knots\": [";
        // {} prints the shortest text that reads back as the same double.
        for (std::size_t k = 0; k < direction.knots.size(); ++k)
            out += fmt::format("{}{}", k > 0 ? ", " : "", direction.knots[k]);
        out += "]";
    }
    return out + "}";
}

// The seed's default: periodic with uniform knots, not written.
bool defaultDirection(const SplineDirection& direction) {
    return direction.closure == Closure::periodic && direction.knots.empty();
}

}  // namespace

ControlNet parseNet(std::string_view text, const std::string& source) {
    Json doc;
    try {
        doc = Json::parse(text.begin(), text.end());
    } catch (const Json::parse_error& e) {
        fail(source, fmt::format("byte {}", e.byte), "malformed JSON");
    } catch (const Json::out_of_range&) {
        // nlohmann throws this (not parse_error) for a number like 1e400 (found by fuzz_net).
        fail(source, "number", "too large to read (beyond the range of a double)");
    }
    if (!doc.is_object()) fail(source, "top level", fmt::format("expected an object, got {}", doc.type_name()));
    const int rows = readSize(doc, "rows", source);
    const int cols = readSize(doc, "cols", source);
    if (!doc.contains("points")) fail(source, "points", "missing");
    const Json& list = doc["points"];
    if (!list.is_array()) fail(source, "points", fmt::format("expected an array, got {}", list.type_name()));
    if (list.size() != std::size_t(rows) * std::size_t(cols))
        fail(source, "points",
             fmt::format("expected rows x cols = {} x {} = {} points, got {}", rows, cols, rows * cols, list.size()));
    std::vector<glm::vec3> points;
    points.reserve(list.size());
    for (std::size_t i = 0; i < list.size(); ++i) {
        const Json& p = list[i];
        const std::string where = fmt::format("points[{}]", i);
        if (!p.is_array() || p.size() != 3)
            fail(source, where, fmt::format("expected [x, y, z], got {}", p.is_array() ? fmt::format("{} numbers", p.size()) : std::string(p.type_name())));
        glm::vec3 point;
        for (std::size_t k = 0; k < 3; ++k) {
            if (!p[k].is_number())
                fail(source, fmt::format("{}[{}]", where, k), fmt::format("expected a number, got {}", p[k].type_name()));
            // JSON has no NaN or infinity; the bound also keeps the value within float.
            const double value = p[k].get<double>();
            if (auto why = checkCoordinate(value); !why.empty())
                fail(source, fmt::format("{} (row {}, col {})", where, i / std::size_t(cols), i % std::size_t(cols)),
                     fmt::format("{} = {:g} {}", "xyz"[k], value, why));
            point[int(k)] = float(value);
        }
        points.push_back(point);
    }
    if (auto why = checkNet(rows, cols, points); !why.empty()) fail(source, "points", why);
    SplineDirection u = readDirection(doc, "u", rows, source);
    SplineDirection v = readDirection(doc, "v", cols, source);
    std::vector<float> weights = readWeights(doc, rows, cols, u, v, source);
    try {
        return ControlNet(rows, cols, std::move(points), std::move(u), std::move(v), std::move(weights));
    } catch (const Error& e) {
        // Everything the constructor checks was checked above, with its place.
        fail(source, "net", e.what());
    }
}

namespace {
std::atomic<CadNetReader> cadNetReader{nullptr};
}  // namespace

void installCadNetReader(CadNetReader reader) { cadNetReader = reader; }

bool isCadNetPath(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext == ".step" || ext == ".stp" || ext == ".iges" || ext == ".igs";
}

std::string cadMissingMessage(const std::string& what) {
    return fmt::format("{}: STEP and IGES need OpenCASCADE, which this build of donut lacks (install "
                       "libocct-data-exchange-dev libocct-modeling-algorithms-dev, as scripts/setup does, and build "
                       "with DONUT_WITH_OCCT=ON)",
                       what);
}

ControlNet loadNet(const std::string& path) {
    if (!isCadNetPath(path)) return parseNet(readFile(path), path);
    const CadNetReader reader = cadNetReader;
    if (!reader) throw Error(cadMissingMessage(fmt::format("cannot read '{}'", path)));
    return reader(path);
}

std::string formatNet(const ControlNet& net) {
    // A ControlNet cannot hold such a net; this is the saves' last line of defence.
    if (auto why = checkNet(net.rows(), net.cols(), net.points()); !why.empty())
        throw Error("refusing to save the net: " + why);
    if (auto why = checkNetShape(net.rows(), net.cols(), net.uDirection(), net.vDirection(), net.weights());
        !why.empty())
        throw Error("refusing to save the net: " + why);
    std::string out = fmt::format("{{\n  \"rows\": {},\n  \"cols\": {},\n", net.rows(), net.cols());
    if (!defaultDirection(net.uDirection())) out += fmt::format("  \"u\": {},\n", formatDirection(net.uDirection()));
    if (!defaultDirection(net.vDirection())) out += fmt::format("  \"v\": {},\n", formatDirection(net.vDirection()));
    out += "  \"points\": [\n";
    for (int i = 0; i < net.pointCount(); ++i) {
        const auto& p = net.point(i);
        // {} prints the shortest text that reads back as the same float.
        out += fmt::format("    [{}, {}, {}]{}\n", p.x, p.y, p.z, i + 1 < net.pointCount() ? "," : "");
    }
    out += "  ]";
    if (net.rational()) {
        // One line per row of the net, like the points' order.
        out += ",\n  \"weights\": [\n";
        for (int r = 0; r < net.rows(); ++r) {
            out += "    ";
            for (int c = 0; c < net.cols(); ++c) {
                const int i = r * net.cols() + c;
                out += fmt::format("{}{}", net.weight(i), i + 1 < net.pointCount() ? (c + 1 < net.cols() ? ", " : ",") : "");
            }
            out += "\n";
        }
        out += "  ]";
    }
    out += "\n}\n";
    return out;
}

void saveNet(const std::string& path, const ControlNet& net, const AtomicWriteHooks& hooks) {
    // A net loaded from CAD keeps its file's name as the save path: JSON
    // there would read back as a broken STEP / IGES file.
    if (isCadNetPath(path))
        throw Error(fmt::format("cannot save '{}': nets are saved as JSON (a .json name); `donut export --out {}` "
                                "writes STEP and IGES",
                                path, std::filesystem::path(path).filename().string()));
    writeFileAtomically(path, formatNet(net), hooks);
}

}  // namespace donut

#pragma once
// A small reader of the glTF the exporter writes, for tests: the GLB
// container, the JSON, and accessors read back as float or uint32 arrays.
// Written from the glTF 2.0 specification, not from the writer.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace donut::test {

struct Gltf {
    nlohmann::json json;
    std::string bin;

    // Accessor `index`'s components, as floats (FLOAT) or integers (UNSIGNED_INT).
    template <class T>
    std::vector<T> accessor(int index) const {
        const auto& a = json["accessors"][index];
        const auto& view = json["bufferViews"][a["bufferView"].get<int>()];
        static const std::map<std::string, int> sizes = {{"SCALAR", 1}, {"VEC2", 2}, {"VEC3", 3}, {"VEC4", 4}};
        const std::size_t count = a["count"].get<std::size_t>() * std::size_t(sizes.at(a["type"].get<std::string>()));
        const std::size_t offset = view.value("byteOffset", std::size_t(0)) + a.value("byteOffset", std::size_t(0));
        REQUIRE(a["componentType"].get<int>() == (std::is_same_v<T, float> ? 5126 : 5125));
        REQUIRE(offset + count * sizeof(T) <= bin.size());
        REQUIRE(count * sizeof(T) <= view["byteLength"].get<std::size_t>());
        std::vector<T> out(count);
        std::memcpy(out.data(), bin.data() + offset, count * sizeof(T));
        return out;
    }
    int attribute(const std::string& name) const {
        return json["meshes"][0]["primitives"][0]["attributes"][name].get<int>();
    }
};

inline std::uint32_t u32At(const std::string& bytes, std::size_t at) {
    std::uint32_t v = 0;
    std::memcpy(&v, bytes.data() + at, 4);
    return v;
}

// GLB: 12-byte header ("glTF", 2, length), a JSON chunk, a BIN chunk.
inline Gltf parseGlb(const std::string& bytes) {
    REQUIRE(bytes.size() >= 28);
    REQUIRE(u32At(bytes, 0) == 0x46546C67u);
    REQUIRE(u32At(bytes, 4) == 2u);
    REQUIRE(u32At(bytes, 8) == bytes.size());
    const std::uint32_t jsonLength = u32At(bytes, 12);
    REQUIRE(u32At(bytes, 16) == 0x4E4F534Au);
    REQUIRE(jsonLength % 4 == 0);
    Gltf gltf;
    gltf.json = nlohmann::json::parse(bytes.substr(20, jsonLength));
    const std::size_t binAt = 20 + jsonLength;
    const std::uint32_t binLength = u32At(bytes, binAt);
    REQUIRE(u32At(bytes, binAt + 4) == 0x004E4942u);
    REQUIRE(binAt + 8 + binLength == bytes.size());
    gltf.bin = bytes.substr(binAt + 8, binLength);
    return gltf;
}

}  // namespace donut::test

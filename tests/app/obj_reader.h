#pragma once
// Reads back an exported .obj: positions, normals, and faces of any number
// of corners (the uniform export's quads, the adaptive one's triangles too),
// and the texture coordinates each corner names.
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace donut::test {

struct ObjFaces {
    std::vector<glm::dvec3> positions, normals;
    std::vector<glm::dvec2> texCoords;
    std::vector<std::vector<std::size_t>> faces;      // 0-based, 3 or 4 corners
    std::vector<std::vector<std::size_t>> faceTexCoords;  // each corner's vt, 0-based (empty where none)
};

inline ObjFaces readObjFaces(const std::filesystem::path& path) {
    ObjFaces mesh;
    std::ifstream in(path);
    for (std::string line; std::getline(in, line);) {
        std::istringstream s(line);
        std::string tag;
        s >> tag;
        if (tag == "v" || tag == "vn") {
            glm::dvec3 p;
            s >> p.x >> p.y >> p.z;
            (tag == "v" ? mesh.positions : mesh.normals).push_back(p);
        } else if (tag == "vt") {
            glm::dvec2 t;
            s >> t.x >> t.y;
            mesh.texCoords.push_back(t);
        } else if (tag == "f") {
            std::vector<std::size_t> face, texCoords;
            for (std::string token; s >> token;) {
                face.push_back(std::stoul(token.substr(0, token.find('/'))) - 1);
                const std::size_t slash = token.find('/');
                if (slash != std::string::npos && slash + 1 < token.size() && token[slash + 1] != '/')
                    texCoords.push_back(std::stoul(token.substr(slash + 1)) - 1);
            }
            mesh.faces.push_back(face);
            mesh.faceTexCoords.push_back(texCoords);
        }
    }
    return mesh;
}

}  // namespace donut::test

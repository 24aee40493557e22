#include "passes/surface_buffers.h"

#include "shaders/bindings.h"

#include <glm/vec4.hpp>

namespace donut {

void SurfaceBuffers::allocate(std::size_t vertexCount, const std::string& label) {
    const std::size_t bytes = vertexCount * sizeof(glm::vec4);
    positions_ = {};
    tangentsU_ = {};
    tangentsV_ = {};
    positions_ = gl::Buffer({label + " positions", bytes, nullptr, GL_DYNAMIC_COPY});
    tangentsU_ = gl::Buffer({label + " tangents u", bytes, nullptr, GL_DYNAMIC_COPY});
    tangentsV_ = gl::Buffer({label + " tangents v", bytes, nullptr, GL_DYNAMIC_COPY});
}

std::size_t SurfaceBuffers::vertexCount() const { return positions_.size() / sizeof(glm::vec4); }

void SurfaceBuffers::bindStorage() const {
    positions_.bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_POSITIONS);
    tangentsU_.bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_TANGENTS_U);
    tangentsV_.bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_TANGENTS_V);
}

void SurfaceBuffers::setCreaseSides(const CreaseSides& sides, const std::vector<glm::vec4>& tangents) {
    if (sides.empty()) {
        creaseFirsts_ = {};
        creaseTangents_ = {};
        return;
    }
    const auto upload = [](gl::Buffer& buffer, const char* label, const void* data, std::size_t bytes) {
        if (buffer && buffer.size() == bytes) buffer.update(0, bytes, data);
        else buffer = gl::Buffer({label, bytes, data, GL_DYNAMIC_DRAW});
    };
    upload(creaseFirsts_, "surface crease sides (first side vertex per patch row, column)", sides.firsts.data(),
           sides.firsts.size() * sizeof(int));
    upload(creaseTangents_, "surface crease sides (t_u, t_v)", tangents.data(), tangents.size() * sizeof(glm::vec4));
}

void SurfaceBuffers::bindCreaseSides() const {
    creaseFirsts_.bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_CREASE_FIRSTS);
    creaseTangents_.bindBase(GL_SHADER_STORAGE_BUFFER, BINDING_CREASE_TANGENTS);
}

void SurfaceBuffers::bindTransformFeedback() const {
    positions_.bindBase(GL_TRANSFORM_FEEDBACK_BUFFER, XFB_BUFFER_POSITIONS);
    tangentsU_.bindBase(GL_TRANSFORM_FEEDBACK_BUFFER, XFB_BUFFER_TANGENTS_U);
    tangentsV_.bindBase(GL_TRANSFORM_FEEDBACK_BUFFER, XFB_BUFFER_TANGENTS_V);
}

void SurfaceBuffers::readInto(SurfaceSamples& samples) const {
    samples.positions = positions_.read<glm::vec4>();
    samples.tangentsU = tangentsU_.read<glm::vec4>();
    samples.tangentsV = tangentsV_.read<glm::vec4>();
}

}  // namespace donut

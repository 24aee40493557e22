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

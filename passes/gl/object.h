#pragma once
// Move-only owners of GL object names. Every GL object in the project lives
// in one of these; a raw GLuint is only ever borrowed (id()).
#include "passes/gl/gl.h"

#include <functional>
#include <string_view>
#include <utility>

namespace donut::gl {

// Gives a GL object a label that debuggers and KHR_debug messages show.
void setLabel(GLenum identifier, GLuint name, std::string_view label);

template <class Traits>
class Object {
public:
    Object() = default;
    explicit Object(GLuint id) : id_(id) {}
    ~Object() { reset(); }
    Object(Object&& other) noexcept : id_(std::exchange(other.id_, 0)) {}
    Object& operator=(Object&& other) noexcept {
        if (this != &other) {
            reset();
            id_ = std::exchange(other.id_, 0);
        }
        return *this;
    }
    Object(const Object&) = delete;
    Object& operator=(const Object&) = delete;

    GLuint id() const { return id_; }
    explicit operator bool() const { return id_ != 0; }

private:
    void reset() {
        if (id_ != 0) Traits::destroy(id_);
        id_ = 0;
    }
    GLuint id_ = 0;
};

struct BufferTraits { static void destroy(GLuint id) { glDeleteBuffers(1, &id); } };
struct TextureTraits { static void destroy(GLuint id) { glDeleteTextures(1, &id); } };
struct VertexArrayTraits { static void destroy(GLuint id) { glDeleteVertexArrays(1, &id); } };
struct QueryTraits { static void destroy(GLuint id) { glDeleteQueries(1, &id); } };
struct FramebufferTraits { static void destroy(GLuint id) { glDeleteFramebuffers(1, &id); } };
struct RenderbufferTraits { static void destroy(GLuint id) { glDeleteRenderbuffers(1, &id); } };
struct ShaderTraits { static void destroy(GLuint id) { glDeleteShader(id); } };
struct ProgramTraits { static void destroy(GLuint id) { glDeleteProgram(id); } };

using VertexArrayName = Object<VertexArrayTraits>;
using QueryName = Object<QueryTraits>;
using FramebufferName = Object<FramebufferTraits>;
using RenderbufferName = Object<RenderbufferTraits>;
using ShaderName = Object<ShaderTraits>;
using ProgramName = Object<ProgramTraits>;

// A vertex array with no attributes, for passes that pull their vertices
// from storage buffers by gl_VertexID; labelled "LABEL (no attributes)".
VertexArrayName emptyVertexArray(std::string_view label);

// A framebuffer whose attachments `attach` makes while it is bound, checked
// complete (donut::Error naming it otherwise) and labelled; left unbound.
FramebufferName completeFramebuffer(std::string_view label, const std::function<void()>& attach);

}  // namespace donut::gl

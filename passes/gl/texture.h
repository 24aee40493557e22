#pragma once
// A 2D GL texture created from a descriptor.
#include "passes/gl/object.h"

#include <string>

namespace donut::gl {

struct Texture2DDesc {
    std::string label;
    int width = 0;
    int height = 0;
    GLenum internalFormat = GL_R32F;
    GLenum format = GL_RED;
    GLenum type = GL_FLOAT;
    const void* data = nullptr;  // rows bottom-to-top as GL reads them; none = uninitialised
    GLenum filter = GL_LINEAR;
    GLenum wrap = GL_REPEAT;
};

class Texture2D {
public:
    Texture2D() = default;
    explicit Texture2D(const Texture2DDesc& desc);

    GLuint id() const { return name_.id(); }
    int width() const { return width_; }
    int height() const { return height_; }
    explicit operator bool() const { return bool(name_); }
    void bind(GLuint unit) const;

private:
    Object<TextureTraits> name_;
    int width_ = 0;
    int height_ = 0;
};

}  // namespace donut::gl

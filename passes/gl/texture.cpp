#include "passes/gl/texture.h"

namespace donut::gl {

Texture2D::Texture2D(const Texture2DDesc& desc) : width_(desc.width), height_(desc.height) {
    GLuint id = 0;
    glGenTextures(1, &id);
    name_ = Object<TextureTraits>(id);
    glBindTexture(GL_TEXTURE_2D, id);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GLint(desc.internalFormat), desc.width, desc.height, 0, desc.format, desc.type,
                 desc.data);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GLint(desc.filter));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GLint(desc.filter));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GLint(desc.wrap));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GLint(desc.wrap));
    glBindTexture(GL_TEXTURE_2D, 0);
    setLabel(GL_TEXTURE, id, desc.label);
}

void Texture2D::bind(GLuint unit) const {
    glActiveTexture(GL_TEXTURE0 + unit);
    glBindTexture(GL_TEXTURE_2D, id());
}

}  // namespace donut::gl

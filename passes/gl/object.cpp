#include "passes/gl/object.h"

namespace donut::gl {

void setLabel(GLenum identifier, GLuint name, std::string_view label) {
    if (!label.empty()) glObjectLabel(identifier, name, GLsizei(label.size()), label.data());
}

}  // namespace donut::gl

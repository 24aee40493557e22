#pragma once
// A GL buffer with its size, created from a descriptor.
#include "passes/gl/object.h"

#include <cstddef>
#include <string>
#include <vector>

namespace donut::gl {

struct BufferDesc {
    std::string label;           // shown in KHR_debug messages; always set one
    std::size_t size = 0;        // bytes
    const void* data = nullptr;  // initial contents, or none
    GLenum usage = GL_STATIC_DRAW;
};

class Buffer {
public:
    Buffer() = default;
    explicit Buffer(const BufferDesc& desc);

    GLuint id() const { return name_.id(); }
    std::size_t size() const { return size_; }
    explicit operator bool() const { return bool(name_); }

    // Replaces [offset, offset + bytes) (must lie inside the buffer).
    void update(std::size_t offset, std::size_t bytes, const void* data) const;
    void bindBase(GLenum target, GLuint binding) const { glBindBufferBase(target, binding, id()); }

    // Reads the whole buffer back (waits for the GPU).
    template <class T>
    std::vector<T> read() const {
        std::vector<T> out(size_ / sizeof(T));
        readInto(out.data(), out.size() * sizeof(T));
        return out;
    }

private:
    void readInto(void* destination, std::size_t bytes) const;
    Object<BufferTraits> name_;
    std::size_t size_ = 0;
};

}  // namespace donut::gl

#pragma once
// The three per-vertex arrays of an evaluated surface on the GPU (position,
// t_u, t_v as vec4), as the compute pass writes them and the surface pass and
// the benchmarks read them. A net with a crease (an interior triple knot)
// also has its crease sides (engine/surface/crease_sides.h): the tangents of
// the patches before each crease line, which the surface pass's crease
// variant of surface.vert reads there.
#include "engine/surface/crease_sides.h"
#include "engine/surface/surface_samples.h"
#include "passes/gl/buffer.h"

#include <string>
#include <vector>

namespace donut {

class SurfaceBuffers {
public:
    // Room for `vertexCount` vertices. The old arrays are released first, so
    // the peak stays within the memory budget. Labels: "<label> positions", ...
    void allocate(std::size_t vertexCount, const std::string& label);
    std::size_t vertexCount() const;
    explicit operator bool() const { return bool(positions_); }

    // At BINDING_POSITIONS / _TANGENTS_U / _TANGENTS_V.
    void bindStorage() const;

    // The crease sides of the grid evaluated (`tangents`: creaseSideTangents);
    // empty sides release them. Read by the draw only, never by readInto.
    void setCreaseSides(const CreaseSides& sides, const std::vector<glm::vec4>& tangents);
    bool hasCreaseSides() const { return bool(creaseFirsts_); }
    // At BINDING_CREASE_FIRSTS / BINDING_CREASE_TANGENTS (hasCreaseSides() only).
    void bindCreaseSides() const;
    // At XFB_BUFFER_POSITIONS / _TANGENTS_U / _TANGENTS_V.
    void bindTransformFeedback() const;
    // The arrays as stored, in samples' three vectors (grid left as it is).
    void readInto(SurfaceSamples& samples) const;

    const gl::Buffer& positions() const { return positions_; }
    const gl::Buffer& tangentsU() const { return tangentsU_; }
    const gl::Buffer& tangentsV() const { return tangentsV_; }

private:
    gl::Buffer positions_, tangentsU_, tangentsV_;
    gl::Buffer creaseFirsts_, creaseTangents_;
};

}  // namespace donut

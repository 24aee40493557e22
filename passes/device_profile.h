#pragma once
// Choices that depend on the GL device, made here and nowhere else, each with
// its reason: what is cheap on a GPU can dominate a frame on a software
// rasteriser, and the other way round.
#include "passes/context/gl_context.h"

#include <string>

namespace donut {

struct DeviceProfile {
    bool softwareRasteriser = false;  // Mesa llvmpipe / softpipe / swrast
    // Multisampling of interactive frames (the editor window).
    int interactiveSamples = 4;
    // Multisampling of single pictures (`donut render`, screenshots' default).
    int pictureSamples = 4;
    // The draw's level of detail: drawn triangle edges of at most about this
    // many pixels (engine/draw_level.h).
    float drawEdgePixels = 2.0f;
    std::string reason;  // one line for the log and the HUD
};

DeviceProfile deviceProfile(const GlInfo& info);

}  // namespace donut

#include "passes/device_profile.h"

#include <algorithm>
#include <cctype>

namespace donut {

namespace {

bool contains(std::string haystack, const std::string& needle) {
    std::transform(haystack.begin(), haystack.end(), haystack.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return haystack.find(needle) != std::string::npos;
}

}  // namespace

DeviceProfile deviceProfile(const GlInfo& info) {
    DeviceProfile p;
    p.softwareRasteriser = contains(info.renderer, "llvmpipe") || contains(info.renderer, "softpipe") ||
                           contains(info.renderer, "swrast") || contains(info.renderer, "software");
    if (!p.softwareRasteriser) {
        // A GPU resolves 4x MSAA in fixed-function hardware and shades 2 x 2
        // quads: edges of about 2 px keep the quads mostly covered.
        p.reason = "GPU: 4x MSAA, drawn edges up to 2 px";
        return p;
    }
    // llvmpipe shades each triangle in whole 4 x 4 pixel blocks on the CPU,
    // so below ~12 px edges a frame pays for partly covered blocks rather than
    // pixels. Shading is per pixel from interpolated tangents, so what a
    // coarser grid changes is the silhouette: 12 px segments of the default
    // donut's outer rim (radius ~220 px at 1280 x 720) deviate from the exact
    // curve by 12^2 / (8 * 220) = 0.08 px. Multisampling multiplies rasterising and
    // depth work by the sample count and adds a resolve on the CPU: the
    // editor draws one sample, pictures keep 4.
    p.interactiveSamples = 1;
    p.pictureSamples = 4;
    p.drawEdgePixels = 12.0f;
    p.reason = "software rasteriser: 1 sample while editing (4 in pictures), drawn edges up to 12 px";
    return p;
}

}  // namespace donut

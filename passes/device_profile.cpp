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
        p.reason = "GPU: 4x MSAA, drawn net edges up to 2 px per segment";
        return p;
    }
    // llvmpipe shades each triangle in whole 4 x 4 pixel blocks on the CPU,
    // so below ~10 px edges a frame pays for partly covered blocks rather than
    // pixels. The edge is measured on the control net, which is longer than
    // the surface's own patch edges (about 0.6x on the default donut): real
    // edges stay near 6 px, where the silhouette of the default donut
    // deviates from the exact curve by under 0.1 px. Multisampling multiplies rasterising and
    // depth work by the sample count and adds a resolve on the CPU: the
    // editor draws one sample, pictures keep 4.
    p.interactiveSamples = 1;
    p.pictureSamples = 4;
    p.drawEdgePixels = 10.0f;
    p.reason = "software rasteriser: 1 sample while editing (4 in pictures), drawn net edges up to 10 px per segment";
    return p;
}

}  // namespace donut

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
    // so below ~8 px edges a frame pays for partly covered blocks rather than
    // pixels; at 8 px the silhouette of the default donut deviates by under
    // 0.05 px from the exact curve. Multisampling multiplies rasterising and
    // depth work by the sample count and adds a resolve on the CPU: the
    // editor draws one sample, pictures keep 4.
    p.interactiveSamples = 1;
    p.pictureSamples = 4;
    p.drawEdgePixels = 8.0f;
    p.reason = "software rasteriser: 1 sample while editing (4 in pictures), drawn edges up to 8 px";
    return p;
}

}  // namespace donut

#version 430 core
// Round points with a dark rim (OVERLAY_POINTS), flat lines; uHiddenPass
// draws what the surface hides (x-ray), dimmer. Lines and points are two
// programs: a discard anywhere in a program stops llvmpipe from rejecting
// hidden fragments before shading, and it runs every branch.
#include "bindings.h"

#ifdef OVERLAY_POINTS
flat in vec3 vColour;  // hidden-pass dimming included (overlay.vert)
#else
uniform int uHiddenPass;
uniform vec3 uLineColour;
#endif

out vec4 fragColour;

void main() {
#ifdef OVERLAY_POINTS
    vec2 offset = gl_PointCoord * 2.0 - 1.0;
    float r = dot(offset, offset);
    if (r > 1.0) discard;
    fragColour = vec4(r > 0.55 ? vColour * 0.25 : vColour, 1.0);  // rim: points read against the gold
#else
    fragColour = vec4(uHiddenPass != 0 ? uLineColour * 0.45 : uLineColour, 1.0);
#endif
}

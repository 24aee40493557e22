#version 430 core
// Round points with a dark rim (OVERLAY_POINTS), flat lines; uHiddenPass
// draws what the surface hides (x-ray), dimmer. Lines and points are two
// programs: a discard anywhere in a program stops llvmpipe from rejecting
// hidden fragments before shading, and it runs every branch.
#include "bindings.h"

#ifdef OVERLAY_POINTS
flat in int vRole;
flat in float vWeight;
#endif

uniform int uHiddenPass;
uniform vec3 uPointColour;
uniform vec3 uHoverColour;
uniform vec3 uSelectedColour;
uniform vec3 uLineColour;
uniform vec3 uSetColour;
uniform vec3 uSoftColour;

out vec4 fragColour;

void main() {
    vec3 colour = uLineColour;
#ifdef OVERLAY_POINTS
    {
        vec2 offset = gl_PointCoord * 2.0 - 1.0;
        float r = dot(offset, offset);
        if (r > 1.0) discard;
        colour = vRole == 2 ? uSelectedColour
               : vRole == 3 ? uSetColour
               : vRole == 1 ? uHoverColour
               : vWeight > 0.0 ? mix(uSoftColour * 0.45, uSoftColour, vWeight)  // any soft weight reads as such
                            : uPointColour;
        if (r > 0.55) colour *= 0.25;  // rim: points read against the gold
    }
#endif
    fragColour = vec4(uHiddenPass != 0 ? colour * 0.45 : colour, 1.0);
}

#version 430 core
// The control net overlay: points and net edges, pulled by gl_VertexID from
// the control point buffer (no vertex attributes). Lines use an element
// buffer of point index pairs, so gl_VertexID is the point there too.
#include "bindings.h"

layout(std430, binding = BINDING_OVERLAY_POINTS) readonly buffer OverlayPoints { vec4 overlayPoints[]; };  // w: weight
layout(std430, binding = BINDING_OVERLAY_MARKS) readonly buffer OverlayMarks { float overlayMarks[]; };

uniform mat4 uViewProjection;
uniform int uSelected;  // -1: none
uniform int uHovered;   // -1: none
uniform float uPointSize;
uniform int uHiddenPass;  // x-ray's pass over what the surface hides: dimmer
uniform vec3 uPointColour;
uniform vec3 uHoverColour;
uniform vec3 uSelectedColour;
uniform vec3 uSetColour;
uniform vec3 uSoftColour;

// Lines (OverlayPass's program without OVERLAY_POINTS) are plain: no
// outputs but the position (each output is set up per line on llvmpipe's
// one binning thread: 8 192 lines of a 64 x 64 net).
#ifdef OVERLAY_POINTS
// A point's colour is chosen here, once a point, not per pixel: llvmpipe
// loads each uniform float of a fragment shader lane by lane.
flat out vec3 vColour;
#endif

void main() {
    gl_Position = uViewProjection * vec4(overlayPoints[gl_VertexID].xyz, 1.0);
#ifdef OVERLAY_POINTS
    float mark = overlayMarks[gl_VertexID];
    // 0 plain (or soft), 1 hovered, 2 active, 3 in the selection
    int role = gl_VertexID == uSelected ? 2 : (gl_VertexID == uHovered ? 1 : (mark > 1.5 ? 3 : 0));
    float weight = mark > 1.5 ? 0.0 : mark;  // a soft edit's weight, 0 plain
    // Points grow when hovered or selected, and with their weight w (of a
    // rational net): 1 + 0.25 log2 w, from half size (w <= 1/4) to twice
    // (w >= 16), so heavy and light points tell apart; w = 1 is the plain size.
    float w = overlayPoints[gl_VertexID].w;
    float heavy = w == 1.0 ? 1.0 : clamp(1.0 + 0.25 * log2(w), 0.5, 2.0);  // exactly the plain size at 1
    gl_PointSize = heavy * uPointSize * (role == 2 ? 1.6 : (role == 1 || role == 3 ? 1.35 : 1.0 + 0.25 * weight));
    vec3 colour = role == 2 ? uSelectedColour
                : role == 3 ? uSetColour
                : role == 1 ? uHoverColour
                : weight > 0.0 ? mix(uSoftColour * 0.45, uSoftColour, weight)  // any soft weight reads as such
                               : uPointColour;
    vColour = uHiddenPass != 0 ? colour * 0.45 : colour;
#endif
}

#version 430 core
// The control net overlay: points and net edges, pulled by gl_VertexID from
// the control point buffer (no vertex attributes). Lines use an element
// buffer of point index pairs, so gl_VertexID is the point there too.
#include "bindings.h"

layout(std430, binding = BINDING_OVERLAY_POINTS) readonly buffer OverlayPoints { vec4 overlayPoints[]; };
layout(std430, binding = BINDING_OVERLAY_MARKS) readonly buffer OverlayMarks { float overlayMarks[]; };

uniform mat4 uViewProjection;
uniform int uSelected;  // -1: none
uniform int uHovered;   // -1: none
uniform float uPointSize;

// Lines (OverlayPass's program without OVERLAY_POINTS) are plain: no
// outputs but the position (each output is set up per line on llvmpipe's
// one binning thread: 8 192 lines of a 64 x 64 net).
#ifdef OVERLAY_POINTS
flat out int vRole;  // 0 plain (or soft), 1 hovered, 2 active, 3 in the selection
flat out float vWeight;  // a soft edit's weight, 0 plain
#endif

void main() {
    gl_Position = uViewProjection * vec4(overlayPoints[gl_VertexID].xyz, 1.0);
#ifdef OVERLAY_POINTS
    float mark = overlayMarks[gl_VertexID];
    vRole = gl_VertexID == uSelected ? 2 : (gl_VertexID == uHovered ? 1 : (mark > 1.5 ? 3 : 0));
    vWeight = mark > 1.5 ? 0.0 : mark;
    // Points grow when hovered or selected.
    gl_PointSize = uPointSize * (vRole == 2 ? 1.6 : (vRole == 1 || vRole == 3 ? 1.35 : 1.0 + 0.25 * vWeight));
#endif
}

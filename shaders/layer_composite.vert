#version 430 core
// A rectangle in window pixels (uRect = x0, y0, x1, y1, GL's y up) as a
// four-vertex strip, no attributes: the part of the cached layer to show.
uniform ivec4 uRect;
uniform ivec2 uSize;

void main() {
    vec2 corner = vec2(gl_VertexID & 1, gl_VertexID >> 1);
    vec2 pixel = mix(vec2(uRect.xy), vec2(uRect.zw), corner);
    gl_Position = vec4(pixel / vec2(uSize) * 2.0 - 1.0, 0.0, 1.0);
}

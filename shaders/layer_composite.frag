#version 430 core
// The cached layer's pixel under this one, premultiplied; the pass blends it
// with (ONE, ONE_MINUS_SRC_ALPHA).
#include "bindings.h"

layout(binding = TEXTURE_UNIT_LAYER) uniform sampler2D uLayer;

out vec4 fragColour;

void main() { fragColour = texelFetch(uLayer, ivec2(gl_FragCoord.xy), 0); }

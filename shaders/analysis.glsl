// Mirror of engine/scene/surface_analysis.h: the analysis modes' colour map
// and stripe rules, and their parameters (AnalysisBlock, uploaded by
// passes/surface_pass.cpp in the analysis modes only). Every vector is in eye
// space, unit.
layout(std140, binding = BINDING_ANALYSIS_BLOCK) uniform AnalysisBlock {
    vec4 uAnalysisRange;    // x: low, y: high of the colour map (colour-mapped modes)
    vec4 uAnalysisStripes;  // x: zebra stripes (even), y: dark share of a pair, z: isophote bands
    vec4 uZebraAxis;        // xyz: the stripes' axis
    vec4 uZebraReference;   // xyz: perpendicular to it, angle 0
    vec4 uIsophoteLight;    // xyz: toward the light
    vec4 uPullDirection;    // xyz: the draft's pull
};

const vec3 analysisSingularGrey = vec3(0.5);
const float analysisPi = 3.14159265358979;

// Hue from blue (t = 0) through green (1/2) to red (1), t clamped.
vec3 colourMapColour(float t) {
    float hue = (1.0 - clamp(t, 0.0, 1.0)) * (2.0 / 3.0);
    return clamp(abs(mod(hue * 6.0 + vec3(0.0, 4.0, 2.0), 6.0) - 3.0) - 1.0, 0.0, 1.0);
}
vec3 analysisColour(float value) {
    return colourMapColour((value - uAnalysisRange.x) / (uAnalysisRange.y - uAnalysisRange.x));
}

bool zebraLight(vec3 n, vec3 view) {
    vec3 r = view - 2.0 * dot(view, n) * n;
    float angle = atan(dot(r, cross(uZebraAxis.xyz, uZebraReference.xyz)), dot(r, uZebraReference.xyz));
    float phase = angle / (2.0 * analysisPi) * uAnalysisStripes.x * 0.5;
    return fract(phase) < 1.0 - uAnalysisStripes.y;
}

bool isophoteLight(vec3 n) {
    float value = clamp(dot(n, uIsophoteLight.xyz), -1.0, 1.0);
    float bands = uAnalysisStripes.z;
    float band = min(floor((value + 1.0) * 0.5 * bands), bands - 1.0);
    return mod(band, 2.0) < 0.5;
}

// curvature.h's draftAngleDegrees: 90 - the angle between n and the pull.
float draftDegrees(vec3 n) {
    vec3 d = uPullDirection.xyz;
    return degrees(atan(dot(n, d), length(cross(n, d))));
}

#version 430 core
// Flat colour (uMode 0: the no-crack test's silhouette) or the colour lit by
// the headlight (uMode 1: |N . (0, 0, 1)|, a preview of the shape).
in vec3 vEyeNormal;
uniform vec4 uColour;
uniform int uMode;
out vec4 fragColour;

void main() {
    float lit = 1.0;
    if (uMode == 1) {
        float len = length(vEyeNormal);
        lit = len > 0.0 ? 0.15 + 0.85 * abs(vEyeNormal.z) / len : 1.0;
    }
    fragColour = vec4(uColour.rgb * lit, 1.0);
}

// Mirror of engine/surface/curvature.h in float: K, H and k1 from the first
// and second derivatives, with its conventions (n = S_u x S_v, outward;
// k1 >= k2; convex is negative). The derivatives are first divided by the
// longer tangent's largest component s (a change of parameter u' = s u:
// first derivatives over s, second over s^2), which leaves K and H as they
// are and keeps every product within float's range at any scale.
// Singular where |S_u x S_v| <= analysisSingularSine max(|S_u|, |S_v|)^2 or a
// derivative is not finite: float's tangents of a collapsed row are rounding
// noise of about 1e-7 of the other's, so the CPU's 1e-12 becomes the normal
// rule's 1e-5 (robust_normal.glsl). Returns (K, H, k1, 0), or (0, 0, 0, 1)
// where singular: never NaN.
const float analysisSingularSine = 1e-5;

bool finiteVector(vec3 v) { return !any(isnan(v)) && !any(isinf(v)); }
float largestComponent(vec3 v) { return max(max(abs(v.x), abs(v.y)), abs(v.z)); }

vec4 surfaceCurvature(vec3 su, vec3 sv, vec3 suu, vec3 suv, vec3 svv) {
    const vec4 singular = vec4(0.0, 0.0, 0.0, 1.0);
    if (!(finiteVector(su) && finiteVector(sv) && finiteVector(suu) && finiteVector(suv) && finiteVector(svv)))
        return singular;
    float scale = max(largestComponent(su), largestComponent(sv));
    if (!(scale > 0.0)) return singular;
    su /= scale;
    sv /= scale;
    float scale2 = scale * scale;
    suu /= scale2;
    suv /= scale2;
    svv /= scale2;
    float e = dot(su, su), f = dot(su, sv), g = dot(sv, sv);
    vec3 c = cross(su, sv);
    float area2 = dot(c, c);  // EG - F^2 by Lagrange's identity
    float longest2 = max(e, g);
    if (!(area2 > analysisSingularSine * analysisSingularSine * longest2 * longest2)) return singular;
    vec3 n = c / sqrt(area2);
    float l = dot(suu, n), m = dot(suv, n), nn = dot(svv, n);
    float gaussian = (l * nn - m * m) / area2;
    float mean = (e * nn - 2.0 * f * m + g * l) / (2.0 * area2);
    float k1 = mean + sqrt(max(0.0, mean * mean - gaussian));
    if (!(abs(gaussian) < 3.0e38 && abs(mean) < 3.0e38 && abs(k1) < 3.0e38)) return singular;
    return vec4(gaussian, mean, k1, 0.0);
}

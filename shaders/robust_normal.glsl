// Mirror of engine/robust_normal.h: the normal rule at any scale. Each factor
// of t_u x t_v is made a unit vector (divided by its largest |component|
// first) before the cross product, so nothing overflows or underflows; where
// the product vanishes, `fallback` (the limit of the neighbouring surface),
// then a vector perpendicular to the longer tangent, then +z. Never NaN, never
// zero.
const float minNormalSine = 1e-5;
const float smallestNormalFloat = 1.17549435e-38;

float largestMagnitude(vec3 v) { return max(max(abs(v.x), abs(v.y)), abs(v.z)); }

// The unit vector along v; zero when v is zero, subnormal or not finite.
vec3 unitOrZero(vec3 v) {
    if (any(isnan(v)) || any(isinf(v))) return vec3(0.0);
    float scale = largestMagnitude(v);
    if (!(scale >= smallestNormalFloat)) return vec3(0.0);
    vec3 w = v / scale;
    return w / sqrt(dot(w, w));
}

// The unit vector along a x b, or zero where it vanishes.
vec3 crossDirection(vec3 a, vec3 b) {
    vec3 c = cross(unitOrZero(a), unitOrZero(b));
    float sine2 = dot(c, c);
    return sine2 > minNormalSine * minNormalSine ? c / sqrt(sine2) : vec3(0.0);
}

vec3 robustNormal(vec3 tangentU, vec3 tangentV, vec3 fallback) {
    vec3 normal = crossDirection(tangentU, tangentV);
    if (normal != vec3(0.0)) return normal;
    vec3 limit = unitOrZero(fallback);
    if (limit != vec3(0.0)) return limit;
    vec3 t = unitOrZero(largestMagnitude(tangentU) >= largestMagnitude(tangentV) ? tangentU : tangentV);
    if (t == vec3(0.0)) return vec3(0.0, 0.0, 1.0);
    vec3 a = abs(t);
    vec3 axis = a.x <= a.y && a.x <= a.z ? vec3(1, 0, 0) : a.y <= a.z ? vec3(0, 1, 0) : vec3(0, 0, 1);
    return unitOrZero(cross(t, axis));
}

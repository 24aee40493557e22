// Mirror of engine/scene/shading.h (Phong, one directional light) and of the
// finite-difference rule in engine/scene/bump_image.h / bump_gradient.h; all in eye space.
#include "robust_normal.glsl"
// The light's and the material's products (engine/scene/shading.h's PhongTerms).
struct PhongTerms { vec3 direction; vec3 ambient; vec3 diffuse; vec3 specular; float shininess; };

vec3 phong(PhongTerms terms, vec3 normal, vec3 toEye) {
    vec3 L = terms.direction;
    float NdotL = dot(normal, L);
    vec3 R = reflect(-L, normal);
    float RdotV = max(dot(R, toEye), 0.0);
    float specular = NdotL > 0.0 ? pow(RdotV, terms.shininess) : 0.0;
    return terms.ambient + terms.diffuse * max(NdotL, 0.0) + terms.specular * specular;
}

// Mirror of engine/scene/shading.cpp's bumpedNormal: formula (4) of the seed on the
// unnormalised N = t_u x t_v, normalised with robust_normal.glsl's rule.
// `regular` is the unit normal where t_u x t_v has a direction, zero at a
// singular point; `normal` (unbumped) is kept there, for a zero slope and
// where formula (4) gives no direction.
vec3 bumpedNormal(vec3 N, vec3 regular, vec3 normal, vec3 unitU, vec3 unitV, float dTdu, float dTdv) {
    vec3 bumped = unitOrZero(N + dTdu * cross(regular, unitV) - dTdv * cross(regular, unitU));
    bool unbumped = (dTdu == 0.0 && dTdv == 0.0) || regular == vec3(0.0) || bumped == vec3(0.0);
    return unbumped ? normal : bumped;
}

// (dT/du, dT/dv): the central differences of formula (4), one texel either
// side in s and t, sampled from the slope texture made once when the bump
// image loads (engine/scene/bump_gradient.h: one fetch instead of four, the same
// values), by the chain rule ds/du = 1/rows, dt/dv = 1/cols (for knots of
// their own, the patch's share of the domain: `density` is its inverse), times
// the strength.
vec2 bumpGradient(sampler2D slopes, vec2 st, vec2 density, float strength) {
    return strength * texture(slopes, st).rg / density;
}

// The surface pass's state, one std140 block uploaded once per draw (mirror
// of SurfaceBlock in passes/surface_pass.cpp; vec4s only, so the layout is
// the same in both languages without padding rules).
layout(std140, binding = BINDING_SURFACE_BLOCK) uniform SurfaceBlock {
    mat4 uView;
    mat4 uProjection;
    vec4 uLightDirection;   // eye space, xyz
    // The light's and the material's products (engine/scene/shading.h's
    // PhongTerms): llvmpipe loads each uniform float of a fragment shader
    // lane by lane, so fewer of them pay.
    vec4 uAmbientTerm;
    vec4 uDiffuseTerm;
    vec4 uSpecularTerm;     // w: shininess
    vec4 uFlatColour;       // the wireframe
    vec4 uShape;            // x: +1 when t_u x t_v points out of the donut, else -1; y: bump strength (0: none);
                            // z: 1 for an open surface, lit on the side that faces the eye
    ivec4 uDraw;            // x: drawn level (vertices per drawn patch edge, engine/scene/draw_level.h); y: patches an instance;
                            // z: 1 when texture coordinates follow knots of their own (surface.vert's domainFractions)
};

PhongTerms blockPhongTerms() {
    return PhongTerms(uLightDirection.xyz, uAmbientTerm.xyz, uDiffuseTerm.xyz, uSpecularTerm.xyz, uSpecularTerm.w);
}

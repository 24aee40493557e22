// The adaptive kernels' parameters (AdaptivePass writes them once per
// evaluation): a uniform block, not plain uniforms, because they steer the
// kernels' loops, and zink inlines plain uniforms into the compiled kernel
// (docs/hardening.md, the state rule).
layout(std140, binding = BINDING_ADAPTIVE_PARAMS) uniform AdaptiveParams {
    ivec2 uGrid;              // patch rows, cols
    int uMaxLevel;            // adaptive_levels.comp: the level cap
    int uFlip;                // adaptive_index.comp: 1 swaps each triangle's last two corners (t_u x t_v points inward)
    mat4 uView;               // adaptive_levels.comp: rigid
    float uTolerancePerDepth; // pixels * 2 / (P[1][1] * viewport height)
    float uNearPlane;
    float uCornerCosine;      // engine/adaptive/adaptive_screen.h's cornerCosine
    int uPatchLanes;          // adaptive_packing.glsl: invocations per patch
    ivec2 uOpen;              // ADAPTIVE_GENERAL_NET: (u, v) open, closing blocks after the patches (adaptive_layout.glsl)
};

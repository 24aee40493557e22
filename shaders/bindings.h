/* The one list of binding points and shared constants, read by C++ (as a
   header) and by every shader (the loader inlines it where a shader says
   #include "bindings.h"). Only #define lines, valid in both languages. */
#ifndef DONUT_SHADER_BINDINGS_H
#define DONUT_SHADER_BINDINGS_H

/* Shader storage buffers */
#define BINDING_CONTROL_POINTS 0
#define BINDING_CONNECTIVITY 1
#define BINDING_POSITIONS 2
#define BINDING_TANGENTS_U 3
#define BINDING_TANGENTS_V 4
#define BINDING_OVERLAY_POINTS 5 /* overlay.vert: the control points */
#define BINDING_OVERLAY_MARKS 16 /* overlay.vert: per point, 2 in the selection, 0 < w <= 1 a soft weight, 0 plain */
#define BINDING_CREASE_FIRSTS 25   /* surface.vert (SURFACE_CREASE_SIDES): per patch row, then column, its first crease side vertex or -1 (engine/surface/crease_sides.h) */
#define BINDING_CREASE_TANGENTS 26 /* surface.vert (SURFACE_CREASE_SIDES): per crease side vertex (t_u, 0), (t_v, 0) of the patch before the crease */
#define BINDING_SURFACE_DOMAIN 24 /* surface.vert: where each patch lies in the knot domain (texture coordinates) */
#define BINDING_ADAPTIVE_LEVELS 6   /* adaptive_*.comp: per patch (interiorU, edgeU, edgeV, interiorV) */
#define BINDING_ADAPTIVE_OFFSETS 7  /* per patch (first vertex, first triangle, vertices, triangles) */
#define BINDING_ADAPTIVE_INDICES 8  /* adaptive_index.comp: the triangles' vertex indices */
#define BINDING_ADAPTIVE_COMMAND 9  /* adaptive_scan.comp: the draw's DrawElementsIndirectCommand */
#define BINDING_ADAPTIVE_CURVATURE 10 /* adaptive_curvature.comp: per patch, the largest Muu + 2 Muv + Mvv of a sub-square, then each term's largest */
#define BINDING_ADAPTIVE_STATS 11     /* adaptive_scan.comp: (vertices, triangles, lowest level, highest level) */
#define BINDING_ADAPTIVE_CHANGED 13 /* 1 when the levels (or the net) changed: else scan, evaluate and index keep what they wrote */
#define BINDING_ADAPTIVE_CELLS 14    /* adaptive_curvature.comp: per sub-square centre, ball and neighbours' bound */
#define BINDING_ADAPTIVE_REQUESTS 15 /* adaptive_levels.comp: each patch's levels (n_u, n_v), before the edges' */
#define BINDING_ADAPTIVE_NURBS 17 /* adaptive_evaluate.comp (ADAPTIVE_GENERAL_NET): each patch row's and column's span basis, point rows or columns, knot domain */
#define BINDING_ADAPTIVE_TRIANGLE_PATCHES 12 /* adaptive_index.comp: each triangle's patch (surface.frag's patch view) */
#define BINDING_ADAPTIVE_OPEN 21 /* adaptive_surface.vert: (u, v) 1 where the mesh is open that way (its texture coordinate does not wrap) */
#define BINDING_ADAPTIVE_PATCH_DENSITY 22 /* surface.frag (ADAPTIVE_KNOT_SHARES): per patch, 1 / its knot-domain share in u, v */
#define BINDING_ANALYSIS_POINTS 18 /* analysis_evaluate.comp: the net's homogeneous points, rows padded with 3 wrapped */
#define BINDING_ANALYSIS_BASES 19  /* analysis_evaluate.comp: each patch row's then column's span basis (Bezier form) and span */
#define BINDING_ANALYSIS_REGIONS 23 /* analysis_evaluate.comp: per workgroup row, the grid rectangle (first ring row, rows, first tube column, columns) it evaluates */
#define BINDING_SURFACE_CURVATURE 20 /* analysis_evaluate.comp writes, surface.vert reads: per vertex (K, H, k1, 1 where singular) */

/* Uniform blocks */
#define BINDING_CONTROL_POINT_BAND 0 /* evaluate.comp, evaluate_nurbs.comp, the benchmarks' vertex-shader evaluator */
#define BINDING_SURFACE_BLOCK 1      /* surface.vert / .frag: the surface pass's state (surface_block.glsl) */
#define BINDING_EVALUATE_DISPATCH 2  /* evaluate.comp: one dispatch's grid and band */
#define BINDING_EVALUATE_RUNS 4      /* evaluate.comp: one dispatch's runs of patches */
#define BINDING_ADAPTIVE_PARAMS 3    /* adaptive_*.comp: adaptive_params.glsl */
#define BINDING_NURBS_BASES 5        /* evaluate_nurbs.comp: each patch row's and column's span basis */
#define BINDING_ANALYSIS_DISPATCH 6   /* analysis_evaluate.comp: the grid and the padded rows' stride */
#define BINDING_ANALYSIS_BLOCK 7      /* surface.frag's analysis modes: analysis.glsl's parameters */

/* Transform feedback buffers (the benchmarks' vertex-shader evaluator) */
#define XFB_BUFFER_POSITIONS 0
#define XFB_BUFFER_TANGENTS_U 1
#define XFB_BUFFER_TANGENTS_V 2

/* Texture units */
#define TEXTURE_UNIT_BUMP 0 /* the bump slopes, engine/scene/bump_gradient.h */
#define TEXTURE_UNIT_LAYER 1 /* layer_composite.frag: a cached layer (the editor panel) */

/* Workgroup size of the one-invocation-per-vertex kernels (evaluate.comp
   sets its own, EVALUATE_ROW_GROUP_SIZE, from the pass) */
#define EVALUATE_GROUP_SIZE 64
/* The adaptive prefix sum runs in one workgroup of this size (the pass sets
   the device's, passes/device_tuning.h's AdaptiveTuning::scanGroupSize) */
#ifndef ADAPTIVE_SCAN_GROUP_SIZE
#define ADAPTIVE_SCAN_GROUP_SIZE 1024
#endif
/* adaptive_curvature.comp: one invocation per sub-square of a patch,
   engine/adaptive/adaptive_levels.h's localCells^2 */
#define ADAPTIVE_CURVATURE_CELLS 8
#define ADAPTIVE_CURVATURE_GROUP_SIZE 64 /* its square: a literal, as layout() needs in GLSL 4.30 */

#endif

/* The surface's shading modes, one row each: the one table C++ and GLSL
   share, as bindings.h is. The number is surface.frag's SURFACE_MODE (one
   program per mode and per mesh, passes/surface_pass.cpp); C++ also takes,
   from the same row, the enumerator of SurfaceShading (engine/scene/scene_style.h),
   the name `render --shading` takes, the panel's label, and whether a person
   chooses it (the flat colour is the wireframe's own). Adding a mode: its row
   here and its branch in surface.frag. The analysis modes (docs/analysis.md)
   come last, from MODE_FIRST_ANALYSIS on: they read the analysis pass's
   per-vertex curvature (passes/analysis_pass.h) and analysis.glsl's block. */
#ifndef DONUT_SHADING_MODES_H
#define DONUT_SHADING_MODES_H

#define MODE_SHADED 0      /* Phong with the bump: the seed's gold */
#define MODE_NORMALS 1     /* the (bumped) unit normal as a colour */
#define MODE_PATCH_ID 2    /* a checker of patch colours, lit by the normal */
#define MODE_FLAT_COLOUR 3 /* one colour: the wireframe over the fill */
#define MODE_ZEBRA 4          /* reflection stripes of the view vector (Rhino's Zebra) */
#define MODE_ISOPHOTES 5      /* bands of n.l for a light direction */
#define MODE_GAUSSIAN 6       /* K over a colour range */
#define MODE_MEAN 7           /* H */
#define MODE_MIN_CURVATURE 8  /* k2 = 2H - k1 */
#define MODE_MAX_CURVATURE 9  /* k1 */
#define MODE_DRAFT 10         /* draft angle to a pull direction, degrees */
#define SURFACE_MODE_COUNT 11
#define MODE_FIRST_ANALYSIS MODE_ZEBRA

#ifdef __cplusplus
/* ROW(number, enumerator, --shading name, panel label, chosen by a person) */
#define DONUT_SURFACE_MODES(ROW)                           \
    ROW(MODE_SHADED, shaded, "phong", "Phong", true)       \
    ROW(MODE_NORMALS, normals, "normals", "normals", true) \
    ROW(MODE_PATCH_ID, patchId, "patches", "patch id", true) \
    ROW(MODE_FLAT_COLOUR, flatColour, "flat", "flat colour", false) \
    ROW(MODE_ZEBRA, zebra, "zebra", "zebra", true)                  \
    ROW(MODE_ISOPHOTES, isophotes, "isophotes", "isophotes", true)  \
    ROW(MODE_GAUSSIAN, gaussian, "gaussian", "Gaussian curvature", true) \
    ROW(MODE_MEAN, mean, "mean", "mean curvature", true)            \
    ROW(MODE_MIN_CURVATURE, minCurvature, "min_curvature", "min curvature", true) \
    ROW(MODE_MAX_CURVATURE, maxCurvature, "max_curvature", "max curvature", true) \
    ROW(MODE_DRAFT, draft, "draft", "draft angle", true)
#endif

#endif

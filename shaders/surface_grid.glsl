// Mirror of engine/surface/surface_grid.h: the grid of unique vertices.
// uGrid = (rows, cols, level N) of the evaluated surface and uGridOpen =
// (openRing, openTube), 1 for a clamped (open) direction: plain uniforms,
// unless the including shader declares them in a uniform block of its own and
// defines SURFACE_GRID_IN_BLOCK first (evaluate.comp: docs/hardening.md's
// state rule, kernel parameters that steer loops come from blocks). A block
// that carries no open flags (the seed's kernel, closed grids only) leaves
// SURFACE_GRID_OPEN_IN_BLOCK undefined and gets closed ones.
#ifndef SURFACE_GRID_IN_BLOCK
uniform ivec3 uGrid;
uniform ivec2 uGridOpen;
#elif !defined(SURFACE_GRID_OPEN_IN_BLOCK)
const ivec2 uGridOpen = ivec2(0);
#endif

int gridSpan() { return uGrid.z - 1; }
// An open direction has one more vertex row (column) than cells: its last
// ends the last patch, and nothing wraps onto the first.
int gridRingCount() { return uGrid.x * gridSpan() + uGridOpen.x; }
int gridTubeCount() { return uGrid.y * gridSpan() + uGridOpen.y; }

// Global vertex (ring, tube), wrapped in a closed direction (an open one's
// indices are within 0 .. count-1 already).
int gridGlobalIndex(int ring, int tube) {
    int a = ring % gridRingCount();
    int b = tube % gridTubeCount();
    return a * gridTubeCount() + b;
}

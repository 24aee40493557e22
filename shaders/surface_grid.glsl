// Mirror of engine/surface_grid.h: the periodic grid of unique vertices.
// uGrid = (rows, cols, level N) of the evaluated surface.
uniform ivec3 uGrid;

int gridSpan() { return uGrid.z - 1; }
int gridRingCount() { return uGrid.x * gridSpan(); }
int gridTubeCount() { return uGrid.y * gridSpan(); }

// Global vertex (ring, tube), wrapped periodically.
int gridGlobalIndex(int ring, int tube) {
    int a = ring % gridRingCount();
    int b = tube % gridTubeCount();
    return a * gridTubeCount() + b;
}

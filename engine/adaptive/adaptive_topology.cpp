#include "engine/adaptive/adaptive_topology.h"

#include <cstdint>
#include <tuple>
#include <utility>

namespace donut {

namespace {

std::uint32_t interiorCount(int nu, int nv) {
    return nu > 2 && nv > 2 ? std::uint32_t(nu - 2) * std::uint32_t(nv - 2) : 0u;
}

// Where patch p's own blocks start in the packed layout.
struct PatchBlocks {
    std::uint32_t corner = 0, edgeU = 0, edgeV = 0, interior = 0;
};

PatchBlocks blocksOf(const AdaptiveLevels& levels, const std::vector<std::uint32_t>& offsets, int p) {
    PatchBlocks b;
    b.corner = offsets[std::size_t(p)];
    b.edgeU = b.corner + 1;
    b.edgeV = b.edgeU + std::uint32_t(levels.edgeU[std::size_t(p)] - 2);
    b.interior = b.edgeV + std::uint32_t(levels.edgeV[std::size_t(p)] - 2);
    return b;
}

// The corners of the patches are nodes (r, c), r = 0 .. rows, c = 0 .. cols;
// a closed direction's last node is its first. Node (r, c) is patch (r, c)'s
// corner (0, 0) where that patch exists; an open direction's far nodes, and
// the edges between them, are the closing blocks after the patches': one per
// col for u = 1 of the last row, one per row for v = 1 of the last col, then
// the far corner when both are open (adaptive_topology.h).
std::size_t closingUBlock(const AdaptiveLevels& levels, int c) {
    return std::size_t(levels.patchCount()) + std::size_t(c);
}
std::size_t closingVBlock(const AdaptiveLevels& levels, int r) {
    return std::size_t(levels.patchCount()) + std::size_t(levels.openU ? levels.cols : 0) + std::size_t(r);
}
std::size_t farCornerBlock(const AdaptiveLevels& levels) { return closingVBlock(levels, levels.rows); }

// A node's row and col within range: wrapped where closed, as they are where open.
std::pair<int, int> node(const AdaptiveLevels& levels, int r, int c) {
    if (!levels.openU) r = (r % levels.rows + levels.rows) % levels.rows;
    if (!levels.openV) c = (c % levels.cols + levels.cols) % levels.cols;
    return {r, c};
}

std::uint32_t nodeCorner(const AdaptiveLevels& levels, const std::vector<std::uint32_t>& offsets, int r, int c) {
    std::tie(r, c) = node(levels, r, c);
    if (r < levels.rows && c < levels.cols) return offsets[std::size_t(levels.patchIndex(r, c))];
    if (r == levels.rows && c == levels.cols) return offsets[farCornerBlock(levels)];
    return offsets[r == levels.rows ? closingUBlock(levels, c) : closingVBlock(levels, r)];
}

// The first inner vertex of the edge from node (r, c) along v (to (r, c + 1)) or along u (to (r + 1, c)).
std::uint32_t edgeInner(const AdaptiveLevels& levels, const std::vector<std::uint32_t>& offsets, bool alongV, int r,
                        int c) {
    std::tie(r, c) = node(levels, r, c);
    if (alongV && r == levels.rows) return offsets[closingUBlock(levels, c)] + 1;
    if (!alongV && c == levels.cols) return offsets[closingVBlock(levels, r)] + 1;
    const PatchBlocks b = blocksOf(levels, offsets, levels.patchIndex(r, c));
    return alongV ? b.edgeU : b.edgeV;
}

// One patch's vertex indices and parameters, read through its four sides.
class PatchView {
public:
    PatchView(const AdaptiveLevels& levels, const std::vector<std::uint32_t>& offsets, int patch)
        : levels_(levels), offsets_(offsets), patch_(patch), row_(patch / levels.cols), col_(patch % levels.cols),
          nu_(levels.interiorU[std::size_t(patch)]), nv_(levels.interiorV[std::size_t(patch)]) {}

    int interiorU() const { return nu_; }
    int interiorV() const { return nv_; }
    int side(int s) const { return levels_.sideLevel(patch_, s); }

    // Vertex k (0 .. m - 1) of side s, running with increasing u or v.
    std::uint32_t sideVertex(int s, int k) const {
        const int m = side(s);
        // The side starts at a node: sides 1 and 3 at the next patch's (or a closing block's).
        const int ownerRow = s == 1 ? row_ + 1 : row_, ownerCol = s == 3 ? col_ + 1 : col_;
        const bool alongV = s <= 1;
        if (k == 0) return nodeCorner(levels_, offsets_, ownerRow, ownerCol);
        if (k == m - 1)
            return alongV ? nodeCorner(levels_, offsets_, ownerRow, ownerCol + 1)
                          : nodeCorner(levels_, offsets_, ownerRow + 1, ownerCol);
        return edgeInner(levels_, offsets_, alongV, ownerRow, ownerCol) + std::uint32_t(k - 1);
    }
    std::uint32_t interiorVertex(int i, int j) const {
        return blocksOf(levels_, offsets_, patch_).interior + std::uint32_t(i - 1) * std::uint32_t(nv_ - 2) +
               std::uint32_t(j - 1);
    }

private:
    const AdaptiveLevels& levels_;
    const std::vector<std::uint32_t>& offsets_;
    int patch_, row_, col_, nu_, nv_;
};

double fraction(int k, int span) { return double(k) / double(span); }

// Point t along side s (at u or v = 0 / 1), and `depth` into the patch from it.
glm::dvec2 onSide(int s, double t, double depth) {
    switch (s) {
        case 0: return {depth, t};
        case 1: return {1.0 - depth, t};
        case 2: return {t, depth};
        default: return {t, 1.0 - depth};
    }
}

// Walks two polylines' segments in the order of their midpoints: A's
// k = 0 .. aSpan - 1 (midpoint (k + 1/2) / aSpan) and B's j = bFirst ..
// bLast - 1 ((j + 1/2) / bSpan), compared in integers; at a tie the segment
// nearer the middle goes second, so a mirrored patch gets the mirrored
// strip. step(true, k, j) takes A's segment k, step(false, k, j) B's j.
template <class Step>
void mergeSegments(std::int64_t aSpan, int bFirst, int bLast, std::int64_t bSpan, const Step& step) {
    int k = 0, j = bFirst;
    while (k < aSpan || j < bLast) {
        bool advanceA = j == bLast;
        if (k < aSpan && j < bLast) {
            const std::int64_t midA = (2 * k + 1) * bSpan, midB = (2 * j + 1) * aSpan;
            advanceA = midA < midB || (midA == midB && 2 * k + 1 <= aSpan);
        }
        step(advanceA, k, j);
        if (advanceA) ++k;
        else ++j;
    }
}

// The strip between side s's edge vertices A_0 .. A_{m-1} and the first
// interior row B_1 .. B_{n-2} (n the interior level along the side), merging
// their segments in the order of their midpoints (k + 1/2) / (m - 1) and
// (j + 1/2) / (n - 1). The row lies one interior cell (of the level across
// the side) in from it.
void stripFaces(const PatchView& view, int patch, int s, const std::function<void(const AdaptiveFace&)>& emit) {
    const int nu = view.interiorU(), nv = view.interiorV();
    const int m = view.side(s), n = s <= 1 ? nv : nu;
    const double h = fraction(1, (s <= 1 ? nu : nv) - 1);
    const auto bIndex = [&](int j) {
        switch (s) {
            case 0: return view.interiorVertex(1, j);
            case 1: return view.interiorVertex(nu - 2, j);
            case 2: return view.interiorVertex(j, 1);
            default: return view.interiorVertex(j, nv - 2);
        }
    };
    // Sides u = 0 and v = 1 run clockwise in (u, v) when read this way.
    const bool reverse = s == 0 || s == 3;
    const auto triangle = [&](std::uint32_t i0, glm::dvec2 p0, std::uint32_t i1, glm::dvec2 p1, std::uint32_t i2,
                              glm::dvec2 p2) {
        AdaptiveFace f;
        f.patch = patch;
        f.corners = 3;
        if (reverse) std::swap(i1, i2), std::swap(p1, p2);
        f.index = {i0, i1, i2, 0};
        f.uv = {p0, p1, p2, glm::dvec2(0.0)};
        emit(f);
    };
    // The row's segments j = 1 .. n - 3, between its vertices B_1 .. B_{n-2}.
    mergeSegments(m - 1, 1, n - 2, n - 1, [&](bool advanceA, int k, int j) {
        const glm::dvec2 a = onSide(s, fraction(k, m - 1), 0.0), b = onSide(s, fraction(j, n - 1), h);
        if (advanceA)
            triangle(view.sideVertex(s, k), a, view.sideVertex(s, k + 1), onSide(s, fraction(k + 1, m - 1), 0.0),
                     bIndex(j), b);
        else
            triangle(view.sideVertex(s, k), a, bIndex(j + 1), onSide(s, fraction(j + 1, n - 1), h), bIndex(j), b);
    });
}

// A patch one cell deep across (interior 2 that way: it requested 2): the
// strip between its two other sides, A = side sA (0 or 2) and B = side
// sA + 1, merged as stripFaces merges (both polylines whole, corners
// included). Each face spans one segment of one side and a point of the
// other within half a segment of it, so no more than the wider segment.
// The ends, the sides across (C at the first segments, D at the last),
// replace the first and last faces' edge A_0 B_0 and A_last B_last by fans
// from the face's third vertex: one triangle where an end is 2, its
// segments' worth where a neighbour made it finer. A fan spans one segment
// of A or B along the band and the whole (one requested) cell across it.
void bandFaces(const PatchView& view, int patch, int sA, const std::function<void(const AdaptiveFace&)>& emit) {
    const int mA = view.side(sA), mB = view.side(sA + 1);
    const int sC = sA == 2 ? 0 : 2, mC = view.side(sC), mD = view.side(sC + 1);
    const bool reverse = sA == 0;  // A = u = 0 and B = u = 1 run clockwise in (u, v) when read this way
    struct Corner {
        std::uint32_t index;
        glm::dvec2 uv;
    };
    const auto triangle = [&](Corner p0, Corner p1, Corner p2) {
        if (reverse) std::swap(p1, p2);
        emit({patch, 3, {p0.index, p1.index, p2.index, 0}, {p0.uv, p1.uv, p2.uv, glm::dvec2(0.0)}});
    };
    const auto on = [&](int s, int k, int m) { return Corner{view.sideVertex(s, k), onSide(s, fraction(k, m - 1), 0.0)}; };
    const auto a = [&](int k) { return on(sA, k, mA); };
    const auto b = [&](int j) { return on(sA + 1, j, mB); };
    // C runs from A_0 to B_0 and D from A_last to B_last (sides run with increasing u or v).
    const auto c = [&](int k) { return on(sC, k, mC); };
    const auto d = [&](int k) { return on(sC + 1, k, mD); };
    mergeSegments(mA - 1, 0, mB - 1, mB - 1, [&](bool advanceA, int k, int j) {
        // This step's face: (A_k, A_k+1, B_j) or (A_k, B_j+1, B_j).
        const Corner apex = advanceA ? a(k + 1) : b(j + 1);
        if (k == 0 && j == 0) {  // its edge A_0 B_0 is the end C
            for (int i = 0; i + 1 < mC; ++i) triangle(c(i), apex, c(i + 1));
        } else if (advanceA && k == mA - 2 && j == mB - 1) {  // (A_k, A_last, B_last): edge A_last B_last is D
            for (int i = 0; i + 1 < mD; ++i) triangle(a(k), d(i), d(i + 1));
        } else if (!advanceA && k == mA - 1 && j == mB - 2) {  // (A_last, B_last, B_j)
            for (int i = 0; i + 1 < mD; ++i) triangle(d(i), d(i + 1), b(j));
        } else {
            triangle(a(k), apex, b(j));
        }
    });
}

}  // namespace

std::vector<std::uint32_t> adaptiveVertexOffsets(const AdaptiveLevels& levels) {
    std::vector<std::uint32_t> offsets(std::size_t(levels.patchCount()) + 1, 0u);
    for (int p = 0; p < levels.patchCount(); ++p) {
        const std::size_t i = std::size_t(p);
        offsets[i + 1] = offsets[i] + 1u + std::uint32_t(levels.edgeU[i] - 2) + std::uint32_t(levels.edgeV[i] - 2) +
                         interiorCount(levels.interiorU[i], levels.interiorV[i]);
    }
    // The closing blocks of open directions: a node and its edge's inner vertices each, then the far corner.
    const auto block = [&](std::uint32_t count) { offsets.push_back(offsets.back() + count); };
    if (levels.openU)
        for (const int m : levels.closingU) block(std::uint32_t(m - 1));
    if (levels.openV)
        for (const int m : levels.closingV) block(std::uint32_t(m - 1));
    if (levels.openU && levels.openV) block(1u);
    return offsets;
}

std::vector<AdaptiveVertex> adaptiveVertices(const AdaptiveLevels& levels, const std::vector<std::uint32_t>& offsets) {
    std::vector<AdaptiveVertex> vertices(offsets.back());
    for (int p = 0; p < levels.patchCount(); ++p) {
        const PatchBlocks b = blocksOf(levels, offsets, p);
        vertices[b.corner] = {p, 0.0, 0.0};
        const int mu = levels.edgeU[std::size_t(p)], mv = levels.edgeV[std::size_t(p)];
        const int nu = levels.interiorU[std::size_t(p)], nv = levels.interiorV[std::size_t(p)];
        for (int k = 1; k < mu - 1; ++k) vertices[b.edgeU + std::uint32_t(k - 1)] = {p, 0.0, fraction(k, mu - 1)};
        for (int k = 1; k < mv - 1; ++k) vertices[b.edgeV + std::uint32_t(k - 1)] = {p, fraction(k, mv - 1), 0.0};
        for (int i = 1; i < nu - 1; ++i)
            for (int j = 1; j < nv - 1; ++j)
                vertices[b.interior + std::uint32_t(i - 1) * std::uint32_t(nv - 2) + std::uint32_t(j - 1)] = {
                    p, fraction(i, nu - 1), fraction(j, nv - 1)};
    }
    // The closing blocks, evaluated by the last patch at local parameter 1.
    if (levels.openU)
        for (int c = 0; c < levels.cols; ++c) {
            const std::uint32_t at = offsets[closingUBlock(levels, c)];
            const int p = levels.patchIndex(levels.rows - 1, c), m = levels.closingU[std::size_t(c)];
            for (int k = 0; k < m - 1; ++k) vertices[at + std::uint32_t(k)] = {p, 1.0, fraction(k, m - 1)};
        }
    if (levels.openV)
        for (int r = 0; r < levels.rows; ++r) {
            const std::uint32_t at = offsets[closingVBlock(levels, r)];
            const int p = levels.patchIndex(r, levels.cols - 1), m = levels.closingV[std::size_t(r)];
            for (int k = 0; k < m - 1; ++k) vertices[at + std::uint32_t(k)] = {p, fraction(k, m - 1), 1.0};
        }
    if (levels.openU && levels.openV)
        vertices[offsets[farCornerBlock(levels)]] = {levels.patchCount() - 1, 1.0, 1.0};
    return vertices;
}

void forEachPatchFace(const AdaptiveLevels& levels, const std::vector<std::uint32_t>& offsets, int patch,
                      const std::function<void(const AdaptiveFace&)>& face) {
    const PatchView view(levels, offsets, patch);
    const int nu = view.interiorU(), nv = view.interiorV();
    const bool quad = view.side(0) == 2 && view.side(1) == 2 && view.side(2) == 2 && view.side(3) == 2;
    if (nu == 2 && nv == 2 && quad) {  // all sides 2: one quad of the four corners
        face({patch, 4, {view.sideVertex(0, 0), view.sideVertex(1, 0), view.sideVertex(1, 1), view.sideVertex(0, 1)},
              {glm::dvec2(0, 0), glm::dvec2(1, 0), glm::dvec2(1, 1), glm::dvec2(0, 1)}});
        return;
    }
    if (nu == 2 || nv == 2) return bandFaces(view, patch, nv == 2 ? 2 : 0, face);
    for (int i = 1; i + 1 < nu - 1; ++i)
        for (int j = 1; j + 1 < nv - 1; ++j) {
            const double u0 = fraction(i, nu - 1), u1 = fraction(i + 1, nu - 1);
            const double v0 = fraction(j, nv - 1), v1 = fraction(j + 1, nv - 1);
            face({patch,
                  4,
                  {view.interiorVertex(i, j), view.interiorVertex(i + 1, j), view.interiorVertex(i + 1, j + 1),
                   view.interiorVertex(i, j + 1)},
                  {glm::dvec2(u0, v0), glm::dvec2(u1, v0), glm::dvec2(u1, v1), glm::dvec2(u0, v1)}});
        }
    for (int s = 0; s < 4; ++s) stripFaces(view, patch, s, face);
}

std::size_t adaptiveTriangleCount(const AdaptiveLevels& levels) {
    std::size_t count = 0;
    for (int p = 0; p < levels.patchCount(); ++p) {
        const int nu = levels.interiorU[std::size_t(p)], nv = levels.interiorV[std::size_t(p)];
        if (nu == 2 || nv == 2) {  // a band between the sides along the other direction, fans at its ends (one quad: 2)
            const int sA = nv == 2 ? 2 : 0, sC = nv == 2 ? 0 : 2;
            count += std::size_t(levels.sideLevel(p, sA) - 1) + std::size_t(levels.sideLevel(p, sA + 1) - 1) +
                     std::size_t(levels.sideLevel(p, sC) - 2) + std::size_t(levels.sideLevel(p, sC + 1) - 2);
            continue;
        }
        count += 2 * std::size_t(nu - 3) * std::size_t(nv - 3);
        for (int s = 0; s < 4; ++s)
            count += std::size_t(levels.sideLevel(p, s) - 1) + std::size_t(levels.alongSide(p, s) - 3);
    }
    return count;
}

}  // namespace donut

// The editor core (editor/core: Editor, EditHistory) from bytes: a starting
// net (the donut, a pinched tube, a collapsed ring row, or one from
// fuzz_bytes.h, a preset, a random NURBS net, a net of any kind from bytes),
// then up to 200 editing actions: pick, grab, drag (axis locks, depth, fine),
// cancel, nudges, typed coordinates (extremes included), symmetric editing on
// and off, undo, redo, reset, level up and down, camera turns and reframing;
// and the NURBS ones (issue 36): held and typed weights, insert knot u / v,
// refine all, New (a preset, or a name that is none) and load (a net of any
// kind, or bytes that may not be a net). After every action the net is one
// the rule accepts (checkNet, checkNetShape, and net_rule.h written apart
// from them) and the history within its limits. Each of the one-step actions
// (typed weights, knots, refine, New, load) that is refused changes nothing,
// net or history; one that is done is one undo step, and (when a byte says so)
// undo then gives the net before it bit for bit, knots and weights included,
// and redo the net after it. At the end, undoing everything gives the starting
// net bit for bit, and redoing everything then undoing the steps that were
// undone at the end gives the final net.
#include "fuzz/fuzz_bytes.h"
#include "fuzz/fuzz_common.h"
#include "fuzz/net_rule.h"

#include "editor/core/editor.h"
#include "engine/io/net_file.h"
#include "engine/surface/net_presets.h"
#include "testing/sample_nets.h"

#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <system_error>

namespace {

using namespace donut;
using namespace donut::editor;

const Logger& quiet() {
    static const Logger log([](LogLevel, std::string_view) {}, LogLevel::error);
    return log;
}

template <class T>
bool sameBits(const std::vector<T>& a, const std::vector<T>& b) {
    // memcmp may not be given the null data() of an empty vector.
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

// Bit for bit: points, closures, knots and weights.
bool sameBits(const ControlNet& a, const ControlNet& b) {
    return a.rows() == b.rows() && a.cols() == b.cols() && sameBits(a.points(), b.points()) &&
           a.uDirection().closure == b.uDirection().closure && sameBits(a.uDirection().knots, b.uDirection().knots) &&
           a.vDirection().closure == b.vDirection().closure && sameBits(a.vDirection().knots, b.vDirection().knots) &&
           sameBits(a.weights(), b.weights());
}

std::string presetName(fuzz::ByteReader& in) {
    const auto& presets = netPresets();
    const int k = in.range(0, int(presets.size()));
    return k < int(presets.size()) ? std::string(presets[std::size_t(k)].name) : "no-such-preset";
}

ControlNet startingNet(fuzz::ByteReader& in) {
    switch (in.byte() % 8) {
        case 0: return pinchedTorus(8, 6);
        case 1: return collapseRingRow(ControlNet::defaultDonut(), 0);
        case 2:
            if (auto net = fuzz::netFromBytes(in, 12)) return *net;
            break;
        case 4:
            if (auto net = presetNet(presetName(in))) return *net;
            break;
        case 5: {
            const std::uint8_t kind = in.byte();
            return randomNurbsNet({kind & 1 ? Closure::clamped : Closure::periodic,
                                   kind & 2 ? Closure::clamped : Closure::periodic, (kind & 4) == 0, (kind & 8) != 0},
                                  in.word());
        }
        case 6:
            if (auto net = fuzz::nurbsNetFromBytes(in, 12)) return *net;
            break;
        default: break;
    }
    return ControlNet::defaultDonut();
}

// A pointer position in normalised device coordinates: mostly on screen,
// sometimes far off it.
glm::vec2 screen(fuzz::ByteReader& in) {
    const float x = float(in.byte()) / 127.5f - 1.0f, y = float(in.byte()) / 127.5f - 1.0f;
    const std::uint8_t far = in.byte();
    return far >= 240 ? glm::vec2(x, y) * float(far - 239) * 1e6f : glm::vec2(x, y) * 1.2f;
}

// Refinement multiplies the net, and each refinement or knot insertion
// samples the surface over every patch (the refinement difference, 25
// evaluations a patch), as does the occluder of every pick after a change
// (level^2 a patch, by the general evaluator for nets not of the seed's
// kind): nets of up to 1024 points of the seed's kind or 256 of others, and
// at most 1024 patches sampled per input, so that one input stays well under
// a second.
int refinePatchBudget = 0;
bool mayRefine(const Editor& e) {
    const int most = e.net().uniformPeriodic() ? 1024 : 256;
    if (e.net().pointCount() > most || e.net().patchCount() > refinePatchBudget) return false;
    refinePatchBudget -= e.net().patchCount();
    return true;
}

// A pick on a net that changed since the last one rebuilds the occluder
// (pick_cache.h: about 100k surface points, by the general evaluator for nets
// not of the seed's kind, a tenth of a second each under the sanitizers): at
// most 3 of those per input. The bytes are read either way.
int occluderBudget = 0;
std::uint64_t occluderRevision = 0;
bool mayPick(const Editor& e) {
    if (e.net().uniformPeriodic() || e.document().netRevision() == occluderRevision) return true;
    if (occluderBudget == 0) return false;
    --occluderBudget;
    occluderRevision = e.document().netRevision();
    return true;
}

// A typed factor or weight: ordinary ones, the rule's edges and values that
// are no weight at all.
double typedValue(fuzz::ByteReader& in) {
    switch (in.byte() % 8) {
        case 0: return 0.0;
        case 1: return -1.0;
        case 2: return std::numeric_limits<double>::quiet_NaN();
        case 3: return std::numeric_limits<double>::infinity();
        case 4: return 1e4 * (1.0 + double(in.byte()) / 255.0);
        case 5: return 1.0;
        default: return std::exp(double(int(in.byte()) - 128) / 16.0);
    }
}

// A file to load: a net of any kind saved (the file format's every field),
// a preset saved, or the bytes as they are (mostly refused).
std::string fileToLoad(fuzz::ByteReader& in) {
    switch (in.byte() % 3) {
        case 0:
            if (auto net = fuzz::nurbsNetFromBytes(in, 12)) return formatNet(*net);
            return "{}";
        case 1: return formatNet(netPresets()[std::size_t(in.range(0, int(netPresets().size()) - 1))].build());
        default: {
            std::string text(in.range(0, 64), ' ');
            for (char& c : text) c = char(in.byte());
            return text;
        }
    }
}

// One file per process, removed at exit.
struct LoadFile {
    std::string path;
    ~LoadFile() {
        std::error_code ignored;
        std::filesystem::remove(path, ignored);
    }
};
const std::string& loadPath() {
    static const LoadFile file{
        (std::filesystem::temp_directory_path() / ("donut_fuzz_editor_" + std::to_string(getpid()) + ".json")).string()};
    return file.path;
}

// Loads `text` from a file: what was there before is kept on a refusal, the
// file's net (as parseNet reads it) taken on success.
bool loadText(Editor& e, const std::string& text) {
    std::ofstream(loadPath(), std::ios::binary | std::ios::trunc) << text;
    std::optional<ControlNet> expected;
    try {
        expected = parseNet(text, "expected");
    } catch (const Error&) {
    }
    const bool loaded = e.load(loadPath());
    fuzz::require(loaded == expected.has_value(), "load takes exactly the files parseNet reads");
    fuzz::require(!loaded || e.net() == *expected, "load gives the file's net");
    fuzz::require(!loaded || e.document().savePath() == loadPath(), "a load saves where it came from");
    return loaded;
}

// A one-step action: ends what is in progress first (as the action itself
// does), then judges the step. Refused: nothing changed. Done: one undo step
// (none when the net is the same), and when `undoIt`, undo gives the net
// before bit for bit and redo the net after it.
template <class Action>
void oneStep(Editor& e, bool undoIt, Action action) {
    e.gestures().finish();
    e.selector().cancelBox();
    const EditHistory& h = e.document().history();
    const ControlNet before = e.net();
    const std::string pathBefore = e.document().savePath();
    const std::size_t undos = h.undoCount(), redos = h.redoCount();
    const bool done = action();
    const ControlNet after = e.net();
    if (!done || sameBits(after, before)) {
        fuzz::require(sameBits(after, before), "a refusal changes nothing");
        // A typed weight that rounds to the same float is done, as one undo step
        // that changes nothing; anything else unchanged leaves the history alone.
        fuzz::require((h.undoCount() == undos && h.redoCount() == redos) || (done && h.undoCount() == undos + 1),
                      "an action that changed nothing adds no step");
        fuzz::require(e.document().savePath() == pathBefore || done, "a refusal keeps the save path");
        return;
    }
    fuzz::require(h.undoCount() == undos + 1 && h.redoCount() == 0, "a done action is one undo step");
    if (!undoIt) return;
    e.undo();
    fuzz::require(sameBits(e.net(), before), "undo gives the net before the step bit for bit");
    fuzz::require(e.document().savePath() == pathBefore, "undo gives the save path before the step");
    e.redo();
    fuzz::require(sameBits(e.net(), after), "redo gives the net after the step bit for bit");
}

// The NURBS actions (issue 36): weights, knots, refine all, New, load.
void actOnNurbs(Editor& e, fuzz::ByteReader& in) {
    const std::uint8_t what = in.byte();
    const bool undoIt = what & 0x80;
    const RefineDirection direction = what & 0x40 ? RefineDirection::rows : RefineDirection::cols;
    switch (what % 8) {
        case 0: e.gestures().holdWeight(in.coordinate(false) / 64.0f); break;  // held: one step at endNudge
        case 1: {
            const double factor = typedValue(in);
            oneStep(e, undoIt, [&] { return e.gestures().scaleWeights(factor); });
            break;
        }
        case 2: {
            const int point = in.range(-1, e.net().pointCount());
            const double weight = typedValue(in);
            oneStep(e, undoIt, [&] { return e.gestures().setPointWeight(point, weight); });
            break;
        }
        case 3:
        case 4: {
            std::optional<glm::vec2> pointer;
            if (in.byte() % 2) pointer = screen(in);
            if (!mayPick(e)) pointer.reset();  // then at the active point
            if (mayRefine(e)) oneStep(e, undoIt, [&] { return e.insertKnot(direction, pointer); });
            break;
        }
        case 5:
            if (mayRefine(e)) oneStep(e, undoIt, [&] { return e.refine(direction); });
            break;
        case 6: {
            const std::string name = presetName(in);
            oneStep(e, undoIt, [&] { return e.newNet(name); });
            break;
        }
        default: {
            const std::string text = fileToLoad(in);
            oneStep(e, undoIt, [&] { return loadText(e, text); });
            break;
        }
    }
}

// The selection, transforms, soft edits and refinement (issue 21).
void actOnSelection(Editor& e, fuzz::ByteReader& in) {
    switch (in.byte() % 10) {
        case 0: {
            const glm::vec2 at = screen(in);
            if (mayPick(e)) e.selector().toggleAt(at);
            break;
        }
        case 1: e.selector().change(SelectionCommand(in.range(0, 6))); break;
        case 2: {
            const glm::vec2 from = screen(in), to = screen(in);
            const bool add = in.byte() % 2 == 0;
            if (!mayPick(e)) break;
            e.selector().beginBox(from);
            e.selector().boxTo(to);
            e.selector().finishBox(add);
            break;
        }
        case 3: e.gestures().holdTransform(TransformKind(in.range(0, 3)), in.coordinate(false)); break;
        case 4: e.gestures().transformSelection(TransformKind(in.range(0, 3)), in.point(false), in.coordinate(false)); break;
        case 5: e.gestures().cyclePivot(); break;
        case 6: e.gestures().toggleProportional(); break;
        case 7: e.gestures().changeProportionalRadius(in.coordinate(false)); break;
        case 8: e.gestures().cycleFalloff(); break;
        default:
            if (mayRefine(e)) e.refine(in.byte() % 2 ? RefineDirection::rows : RefineDirection::cols);
            break;
    }
}

void act(Editor& e, fuzz::ByteReader& in) {
    switch (in.byte() % 26) {
        case 24:
        case 25: actOnNurbs(e, in); break;
        case 22:
        case 23: actOnSelection(e, in); break;
        case 0: {
            const glm::vec2 at = screen(in);
            if (mayPick(e)) e.selector().pickAt(at);
            break;
        }
        case 1: {
            const glm::vec2 at = screen(in);
            if (mayPick(e)) e.gestures().beginGrab(at);
            break;
        }
        case 2:
        case 3: e.gestures().dragTo(screen(in), in.byte() % 2 == 0); break;
        case 4: e.gestures().dragDepth(in.coordinate(false), in.byte() % 2 == 0); break;
        case 5: e.gestures().finishGrab(); break;
        case 6: e.gestures().cancelGrab(); break;
        case 7:
        case 8: e.gestures().nudge(in.point(false), in.byte() % 2 == 0); break;
        case 9: e.gestures().endNudge(); break;
        case 10: e.gestures().setPointPosition(in.range(0, e.net().pointCount() - 1), in.point(false)); break;
        case 11: e.gestures().toggleAxisLock(AxisLock(in.range(1, 3))); break;
        case 12: e.gestures().setSymmetric(in.byte() % 2 == 0); break;
        case 13:
        case 14: e.undo(); break;
        case 15: e.redo(); break;
        case 16: e.resetNet(); break;
        case 17: e.levels().up(); break;
        case 18: e.levels().down(); break;
        case 19: e.view().camera().setYaw(in.coordinate(false)); e.view().camera().setPitch(in.coordinate(false)); break;
        case 20: e.view().frame(); break;
        default: e.selector().select(in.range(-1, e.net().pointCount())); break;
    }
}

void checkState(const Editor& e) {
    const ControlNet& net = e.net();
    fuzz::require(checkNet(net.rows(), net.cols(), net.points()).empty() &&
                      checkNetShape(net.rows(), net.cols(), net.uDirection(), net.vDirection(), net.weights()).empty(),
                  "the net is one the rule accepts");
    const std::string breach = fuzz::netBreach(net);
    if (!breach.empty()) std::fprintf(stderr, "the editor's net breaks the rule: %s\n", breach.c_str());
    fuzz::require(breach.empty(), "the net obeys the rule as docs/nets.md states it");
    const EditHistory& h = e.document().history();
    fuzz::require(h.undoCount() <= h.maxSteps() && h.redoCount() <= h.maxSteps(), "history steps bounded");
    fuzz::require(h.bytes() <= h.maxBytes(), "history bytes bounded");
    fuzz::require(e.levels().level() >= minTessellationLevel && e.levels().level() <= e.levels().maxLevel(), "level in range");
    fuzz::require(std::isfinite(e.view().camera().distance()) && std::isfinite(e.view().camera().eye().x), "camera finite");
    const Selection& s = e.selection();
    fuzz::require(s.rows() == net.rows() && s.cols() == net.cols(), "the selection fits the net");
    fuzz::require(!s.active() || s.contains(*s.active()), "the active point is selected");
    fuzz::require(std::isfinite(e.gestures().proportional().radius) && e.gestures().proportional().radius > 0.0, "radius finite");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    fuzz::ByteReader in(data, size);
    refinePatchBudget = 1024;
    occluderBudget = 3;
    occluderRevision = 0;
    EditorSettings settings;
    settings.viewport = {640, 480};
    settings.level = 9;
    settings.maxLevel = 17;
    Editor editor(startingNet(in), settings, quiet());
    const ControlNet start = editor.net();
    for (int actions = 0; actions < 200 && !in.empty(); ++actions) {
        act(editor, in);
        checkState(editor);
    }
    editor.gestures().finishGrab();
    editor.gestures().endNudge();
    // The end may sit below the tip of the history (undone steps not redone).
    const ControlNet end = editor.net();
    const std::size_t belowTip = editor.document().history().redoCount();
    // 200 actions make at most 200 steps; refine and insert knot stop growing
    // a net past 1024 points (mayRefine), so a step holds at most 2 048, and
    // 200 of them take 5 MB, within the 64 MiB: none dropped.
    fuzz::require(editor.document().history().droppedSteps() == 0, "no step dropped");
    while (editor.document().history().canUndo()) editor.undo();
    fuzz::require(sameBits(editor.net(), start), "undo all gives the starting net bit for bit");
    while (editor.document().history().canRedo()) editor.redo();
    for (std::size_t k = 0; k < belowTip; ++k) editor.undo();
    fuzz::require(sameBits(editor.net(), end), "redo all, then undo the steps that were undone, gives the end bit for bit");
    checkState(editor);
    return 0;
}

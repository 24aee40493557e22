#include "editor/core/editor.h"

#include "editor/core/surface_probe.h"
#include "engine/base/error.h"
#include "engine/io/net_file.h"
#include "engine/surface/knot_insertion.h"
#include "engine/surface/net_presets.h"

#include <fmt/format.h>

#include <algorithm>

namespace donut::editor {

namespace {

DisplaySettings initialDisplay(const EditorSettings& settings) {
    DisplaySettings display = DisplaySettings::fromConfig(settings.config);
    display.surface.exact = settings.exactDraw;
    return display;
}

}  // namespace

Editor::Editor(ControlNet net, EditorSettings settings, const Logger& log)
    : config_(settings.config), status_(log), document_(std::move(net), settings.savePath),
      view_(document_, settings.config.camera, settings.viewport), display_(initialDisplay(settings)),
      levels_(settings.level, settings.maxLevel, status_),
      selector_(document_, view_, display_, status_, settings.pickRadiusPixels, [this] { finishEdits(); }),
      gestures_(document_, selector_, view_, status_, settings.fineFactor, [this] { finishEdits(); }) {}

void Editor::finishEdits() {
    gestures_.finish();
    selector_.cancelBox();
}

void Editor::netReplaced() {
    selector_.netReplaced();
    gestures_.netReplaced();
}

void Editor::resetLightAndMaterial() {
    const DisplaySettings defaults = DisplaySettings::fromConfig(config_);
    display_.surface.light = defaults.surface.light;
    display_.surface.material = defaults.surface.material;
    display_.surface.bump = defaults.surface.bump;
    display_.surface.bumpStrength = defaults.surface.bumpStrength;
}

void Editor::undo() {
    finishEdits();
    const std::string label = document_.undo();
    if (label.empty()) return status_.say(LogLevel::info, "nothing to undo");
    netReplaced();
    status_.say(LogLevel::info, "undid " + label);
}

void Editor::redo() {
    finishEdits();
    const std::string label = document_.redo();
    if (label.empty()) return status_.say(LogLevel::info, "nothing to redo");
    netReplaced();
    status_.say(LogLevel::info, "redid " + label);
}

void Editor::replaceNet(ControlNet net, const std::string& label, std::optional<std::string> savePathBefore) {
    finishEdits();
    if (document_.replace(std::move(net), label, std::move(savePathBefore))) netReplaced();
}

void Editor::resetNet() {
    replaceNet(ControlNet::defaultDonut(), "reset");
    status_.say(LogLevel::info, "reset to the default donut");
}

bool Editor::newNet(const std::string& preset) {
    std::optional<ControlNet> net = presetNet(preset);
    if (!net) {
        status_.say(LogLevel::warning, fmt::format("new: no preset named {} (presets: {})", preset, presetNames()));
        return false;
    }
    const int rows = net->rows(), cols = net->cols();
    replaceNet(std::move(*net), "new " + preset);
    status_.say(LogLevel::info, fmt::format("new {} ({} x {} points)", preset, rows, cols));
    return true;
}

bool Editor::save() { return saveAs(document_.savePath()); }

bool Editor::saveAs(const std::string& path) {
    finishEdits();
    try {
        document_.saveAs(path);
    } catch (const Error& e) {
        status_.say(LogLevel::error, fmt::format("{}; the net is still here, unsaved", e.what()));
        return false;
    }
    status_.say(LogLevel::info, fmt::format("saved {}", path));
    return true;
}

bool Editor::load(const std::string& path) {
    finishEdits();
    try {
        ControlNet loaded = loadNet(path);
        // Undone, the load gives back where the net was saved too (the file just loaded is not the old net's).
        replaceNet(std::move(loaded), "load " + path, document_.savePath());
    } catch (const Error& e) {
        status_.say(LogLevel::error, fmt::format("{}; keeping the current net", e.what()));
        return false;
    }
    document_.markSaved(path);
    status_.say(LogLevel::info, fmt::format("loaded {} ({} x {} points)", path, net().rows(), net().cols()));
    return true;
}

void Editor::takeRefined(TrackedNet refined, RefineDirection direction, const std::string& label) {
    const double difference = refinementDifference(net(), refined.net, direction) / std::max(net().extent(), 1e-30);
    Selection kept = trackedSelection(selection(), direction, refined);
    replaceNet(std::move(refined.net), label);
    selector_.replace(std::move(kept));
    refineDifference_ = difference;
}

bool Editor::refine(RefineDirection direction) {
    finishEdits();
    if (auto why = refinementRefusal(net(), direction); !why.empty()) {
        status_.say(LogLevel::warning, "refine refused: " + why);
        return false;
    }
    const int before = direction == RefineDirection::rows ? net().rows() : net().cols();
    TrackedNet fine = refineNetTracked(net(), direction);
    const int after = direction == RefineDirection::rows ? fine.net.rows() : fine.net.cols();
    takeRefined(std::move(fine), direction, fmt::format("refine {}", toString(direction)));
    status_.say(LogLevel::info, fmt::format("refined {}: {} -> {}; the surface moved at most {:.2g} of its extent (sampled)",
                                            toString(direction), before, after, *refineDifference_));
    return true;
}

bool Editor::insertKnot(RefineDirection direction, std::optional<glm::vec2> pointer) {
    finishEdits();
    const bool rows = direction == RefineDirection::rows;
    const char* name = rows ? "u" : "v";
    double parameter = 0.0;
    std::string where;
    if (const auto hit = pointer ? selector_.surfaceUnder(*pointer) : std::nullopt) {
        parameter = globalParameter(net(), direction, rows ? hit->patch.row : hit->patch.col, rows ? hit->u : hit->v);
        where = "under the pointer";
    } else if (const auto active = selection().active()) {
        const int k = rows ? *active / net().cols() : *active % net().cols();
        const int patch = patchAtParameter(net(), direction, grevilleParameter(net(), direction, k)).first;
        parameter = globalParameter(net(), direction, patch, 0.5);
        where = fmt::format("mid-span of point {}", *active);
    } else {
        status_.say(LogLevel::info, fmt::format("insert knot in {}: point at the surface or pick a point first", name));
        return false;
    }
    if (auto why = knotInsertionRefusal(net(), direction, parameter); !why.empty()) {
        status_.say(LogLevel::warning, fmt::format("insert knot in {} refused: {}", name, why));
        return false;
    }
    const int before = rows ? net().rows() : net().cols();
    takeRefined(insertKnotTracked(net(), direction, parameter), direction,
                fmt::format("insert knot {} = {:g}", name, parameter));
    status_.say(LogLevel::info, fmt::format("inserted knot {} = {:g} ({}): {} -> {} {}; the surface moved at most {:.2g} "
                                            "of its extent (sampled)",
                                            name, parameter, where, before, before + 1, toString(direction),
                                            *refineDifference_));
    return true;
}

}  // namespace donut::editor

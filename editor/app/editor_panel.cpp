#include "editor/app/editor_panel.h"

#include "editor/core/analysis_view.h"
#include "editor/input/editor_actions.h"
#include "render/analysis_legend.h"
#include "engine/surface/net_presets.h"
#include "input/legend.h"

#include <fmt/format.h>
#include <glm/gtc/type_ptr.hpp>
#include <imgui.h>

#include <algorithm>
#include <cstring>
#include <vector>

namespace donut::editor {

namespace {

// The shading modes a person chooses, from shaders/shading_modes.h's table.
void shadingCombo(SurfaceShading& shading) {
    static const std::vector<SurfaceShadingMode> chosen = [] {
        std::vector<SurfaceShadingMode> modes;
        for (const SurfaceShadingMode& m : surfaceShadingModes)
            if (m.chosen) modes.push_back(m);
        return modes;
    }();
    int current = 0;
    for (std::size_t i = 0; i < chosen.size(); ++i)
        if (chosen[i].mode == shading) current = int(i);
    const auto label = [](void*, int i, const char** text) {
        *text = chosen[std::size_t(i)].label;
        return true;
    };
    if (ImGui::Combo("shading", &current, label, nullptr, int(chosen.size())))
        shading = chosen[std::size_t(current)].mode;
}

// The legend's rectangles as ImGui's, framebuffer pixels scaled to its units.
class ImGuiLegendCanvas final : public LegendCanvas {
public:
    ImGuiLegendCanvas(ImDrawList& list, float unit) : list_(list), unit_(unit) {}
    void fill(int x, int y, int w, int h, glm::vec3 c, float opacity) override {
        const ImU32 colour = ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, opacity));
        list_.AddRectFilled(ImVec2(float(x) * unit_, float(y) * unit_), ImVec2(float(x + w) * unit_, float(y + h) * unit_), colour);
    }

private:
    ImDrawList& list_;
    float unit_;
};

void copyInto(std::array<char, 1024>& buffer, const std::string& text) {
    const std::size_t n = std::min(text.size(), buffer.size() - 1);
    std::memcpy(buffer.data(), text.data(), n);
    buffer[n] = '\0';
}

// The keys bound to save, as the legend names them ("Ctrl+S"); "Save" when none is.
std::string saveKeys(const input::InputSystem& input) {
    for (const auto& entry : input::bindingLegend(input))
        if (entry.action == actionName(actions::kSave) && !entry.inputs.empty()) return entry.inputs.front();
    return "Save";
}

}  // namespace

void sameLineIfFits(float width) {
    const ImGuiStyle& style = ImGui::GetStyle();
    const float right = ImGui::GetItemRectMax().x + style.ItemSpacing.x + width;
    // ImGui clips a window's items half its padding past the content region.
    const float visible = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x + 0.5f * style.WindowPadding.x;
    if (right <= visible) ImGui::SameLine();
}

float widthBeforeLabel(float preferred, const char* label) {
    const float room = ImGui::GetContentRegionAvail().x - ImGui::CalcTextSize(label, nullptr, true).x -
                       ImGui::GetStyle().ItemInnerSpacing.x;
    return std::max(std::min(preferred, room), 1.0f);
}

float buttonWidth(const char* label) {
    return ImGui::CalcTextSize(label, nullptr, true).x + 2.0f * ImGui::GetStyle().FramePadding.x;
}

EditorPanel::EditorPanel(const Editor& editor, std::optional<ControlNet> restorable) : restorable_(std::move(restorable)) {
    copyInto(savePath_, fieldSavePath_ = editor.document().savePath());
    copyInto(loadPath_, editor.document().savePath());
}

void EditorPanel::ShownPoint::follow(const Editor& editor, int followed, bool hold) {
    const bool moving = editor.gestures().grabbing() || editor.gestures().nudging();
    const double now = ImGui::GetTime();
    if (hold || (point == followed && moving && now - at < 0.25)) return;
    position = editor.net().point(followed);
    weight = editor.net().weight(followed);
    point = followed;
    at = now;
}

void EditorPanel::draw(Editor& editor, const input::InputSystem& input, const HudNumbers& stats, const Autosave& autosave,
                       const Logger& log, const WindowLayout& layout, float pixelsPerUnit) {
    const float unit = pixelsPerUnit > 0.0f ? 1.0f / pixelsPerUnit : 1.0f;  // ImGui works in window units
    drawHud(editor, stats, layout.view, unit, log);
    drawLegendOverView(editor, stats, layout.view, unit);
    const PixelBox& dock = layout.panel;
    if (dock.empty()) return;
    ImGui::SetNextWindowPos(ImVec2(float(dock.x) * unit, float(dock.y) * unit), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(float(dock.width) * unit, float(dock.height) * unit), ImGuiCond_Always);
    ImGui::SetNextWindowBgAlpha(1.0f);  // nothing of the view lies under it
    const ImGuiWindowFlags docked = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                    ImGuiWindowFlags_NoBringToFrontOnFocus;
    if (ImGui::Begin("donut editor", nullptr, docked)) {
        // Widgets fill the docked width and leave their labels room ("strength").
        ImGui::PushItemWidth(-6.0f * ImGui::GetFontSize());
        drawRestoreOffer(editor, autosave, log);
        drawDisplay(editor);
        drawAnalysis(editor, stats);
        drawSelection(editor);
        drawEditing(editor);
        drawFile(editor, input);
        drawLighting(editor);
        drawLegend(input);
        ImGui::PopItemWidth();
    }
    ImGui::End();
}

void EditorPanel::drawHud(const Editor& editor, const HudNumbers& stats, const PixelBox& view, float unit,
                          const Logger& log) const {
    const ImGuiViewport* viewport = ImGui::GetMainViewport();
    if (const auto box = editor.selector().boxRect()) {
        // The view's pixels to ImGui's window coordinates.
        const glm::vec2 origin(float(view.x), float(view.y));
        const glm::vec2 a0 = (box->a + origin) * unit, b0 = (box->b + origin) * unit;
        const ImVec2 a(a0.x, a0.y), b(b0.x, b0.y);
        ImGui::GetForegroundDrawList()->AddRect(ImVec2(std::min(a.x, b.x), std::min(a.y, b.y)),
                                                ImVec2(std::max(a.x, b.x), std::max(a.y, b.y)), IM_COL32(255, 200, 60, 255));
    }
    const HudBox place = placeHud(view, 1.0f / unit);
    if (!place.shown()) return;
    ImGui::SetNextWindowPos(ImVec2(viewport->WorkPos.x + place.right, viewport->WorkPos.y + place.top), ImGuiCond_Always,
                            ImVec2(1.0f, 0.0f));
    ImGui::SetNextWindowBgAlpha(0.45f);
    ImGui::SetNextWindowSizeConstraints(ImVec2(0.0f, 0.0f), ImVec2(place.maxWidth, place.maxHeight));
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                                   ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoMove;
    if (ImGui::Begin("hud", nullptr, flags)) {
        // Every line wraps within the box (a small window's HUD grows down, not over the panel).
        ImGui::PushTextWrapPos(place.maxWidth - ImGui::GetStyle().WindowPadding.x);
        std::string level = stats.drawLevel.evaluated == editor.levels().level() ? describeDrawLevel(stats.drawLevel)
                                                                       : fmt::format("N = {}", editor.levels().level());
        if (stats.previewLevel > 0) level = fmt::format("N = {}, evaluated at {} while editing", editor.levels().level(), stats.previewLevel);
        ImGui::TextUnformatted(stats.adaptive.empty() ? level.c_str() : stats.adaptive.c_str());
        ImGui::Text("%zu vertices, %zu triangles drawn", stats.vertices, stats.triangles);
        if (!stats.idle)
            ImGui::Text("frame %.1f ms (%.0f fps, median)", stats.frameMilliseconds, stats.framesPerSecond);
        else if (stats.frameMilliseconds > 0.0)
            ImGui::Text("view idle (frames took %.1f ms, median)", stats.frameMilliseconds);
        else
            ImGui::TextUnformatted("view idle: redrawn on change");
        ImGui::Text("evaluation %.2f ms%s", stats.evaluationMilliseconds,
                    stats.evaluationIncludesCompile ? " (first: includes the compile)" : "");
        drawHudShading(editor, stats, log);
        const auto selected = editor.selection().active();
        if (selected) {
            hudPoint_.follow(editor, *selected);
            const glm::vec3 p = hudPoint_.position;
            // The weight once it can differ from 1: a rational net, or one being weighted.
            if (editor.net().rational() || editor.gestures().weighting())
                ImGui::Text("point %d (%.3f, %.3f, %.3f) weight %.4g", *selected, p.x, p.y, p.z, hudPoint_.weight);
            else
                ImGui::Text("point %d (%.3f, %.3f, %.3f)", *selected, p.x, p.y, p.z);
        } else {
            ImGui::TextUnformatted("no point selected");
        }
        ImGui::Text("%d selected, pivot %s", editor.selection().count(), toString(editor.gestures().pivot()));
        if (const ProportionalSettings& soft = editor.gestures().proportional(); soft.on)
            ImGui::Text("proportional: %s, radius %.3g, %s", toString(soft.falloff), soft.radius, toString(soft.distance));
        if (const auto difference = editor.lastRefinementDifference())
            ImGui::Text("last refinement: surface moved %.2g of its extent (sampled)", *difference);
        ImGui::Text("axis %s%s%s", toString(editor.gestures().axisLock()), editor.gestures().symmetric() ? "   symmetric" : "",
                    editor.document().unsavedChanges() ? "   unsaved" : "");
        // The same rule the input backend routes keys by (KeyboardRouter).
        ImGui::TextUnformatted(ImGui::GetIO().WantTextInput ? "keyboard: panel field (Enter or Esc gives it back)"
                                                            : "keyboard: editor");
        if (!editor.status().empty()) ImGui::TextUnformatted(editor.status().c_str());
        ImGui::PopTextWrapPos();
    }
    ImGui::End();
}

void EditorPanel::drawHudShading(const Editor& editor, const HudNumbers& stats, const Logger& log) const {
    const SceneStyle& style = editor.display().surface;
    std::string line = analysisMode(style.shading) ? analysisLine(style.shading, style.analysis, stats.analysisRange)
                                                   : fmt::format("shading: {}", surfaceShadingModes[std::size_t(style.shading)].label);
    if (analysisMode(style.shading) && editor.display().adaptive) line += " (adaptive: drawn in Phong)";
    ImGui::TextUnformatted(line.c_str());
    if (loggedShading_ != style.shading) {  // once a mode: what the HUD says of it (tests read it)
        log.info("HUD: " + line);
        loggedShading_ = style.shading;
    }
    if (!analysisMode(style.shading)) return;
    if (!stats.probe) {
        ImGui::TextUnformatted("probe: point at the surface, or select a point");
        return;
    }
    for (const std::string& text : probeLines(*stats.probe)) ImGui::TextUnformatted(text.c_str());
    if (!stats.probe->curvature.singular) ImGui::TextUnformatted("directions: k1 magenta, k2 white");
}

void EditorPanel::drawLegendOverView(const Editor& editor, const HudNumbers& stats, const PixelBox& view, float unit) const {
    const SceneStyle& style = editor.display().surface;
    if (!colourMapMode(style.shading) || !stats.analysisRange || editor.display().adaptive || view.width < 64 ||
        view.height < 64)
        return;
    // At the view's left: the HUD holds its top right.
    const LegendBox right = legendBox(view.width, view.height);
    const int margin = 6 * right.scale;
    const LegendBox box = movedLegendBox(right, view.x + margin - right.x, view.y);
    ImGui::SetNextWindowPos(ImVec2(float(box.x) * unit, float(box.y) * unit), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(float(box.width) * unit, float(box.height) * unit), ImGuiCond_Always);
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoBackground |
                                   ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoMove |
                                   ImGuiWindowFlags_NoSavedSettings;
    if (ImGui::Begin("analysis legend", nullptr, flags)) {
        ImDrawList& list = *ImGui::GetWindowDrawList();
        list.PushClipRectFullScreen();
        ImGuiLegendCanvas canvas(list, unit);
        paintAnalysisLegend(canvas, box, style.shading, *stats.analysisRange);
        list.PopClipRect();
    }
    ImGui::End();
}

void EditorPanel::drawAnalysis(Editor& editor, const HudNumbers& stats) {
    SceneStyle& style = editor.display().surface;
    if (!analysisMode(style.shading) || !ImGui::CollapsingHeader("Analysis", ImGuiTreeNodeFlags_DefaultOpen)) return;
    AnalysisStyle& a = style.analysis;
    ImGui::TextWrapped("%s", analysisLine(style.shading, a, stats.analysisRange).c_str());
    switch (style.shading) {
    case SurfaceShading::zebra: {
        ImGui::SliderInt("stripes", &a.zebraStripes, 2, 512, "%d", ImGuiSliderFlags_AlwaysClamp | ImGuiSliderFlags_Logarithmic);
        a.zebraStripes += a.zebraStripes % 2;  // light and dark alternate around the view
        int direction = int(a.zebraDirection);
        ImGui::RadioButton("vertical", &direction, int(ZebraDirection::vertical));
        ImGui::SameLine();
        ImGui::RadioButton("horizontal", &direction, int(ZebraDirection::horizontal));
        a.zebraDirection = ZebraDirection(direction);
        float width = float(a.zebraWidth);
        if (ImGui::SliderFloat("dark share", &width, 0.05f, 0.95f, "%.2f", ImGuiSliderFlags_AlwaysClamp)) a.zebraWidth = width;
        break;
    }
    case SurfaceShading::isophotes:
    {
        ImGui::SliderInt("bands", &a.isophoteBands, 2, 512, "%d", ImGuiSliderFlags_AlwaysClamp | ImGuiSliderFlags_Logarithmic);
        glm::vec2 angles = lightAngles(a.isophoteLight);  // the light in eye space, as yaw and pitch
        const bool yaw = ImGui::SliderFloat("light yaw", &angles.x, -180.0f, 180.0f, "%.0f deg", ImGuiSliderFlags_AlwaysClamp);
        const bool pitch = ImGui::SliderFloat("light pitch", &angles.y, -90.0f, 90.0f, "%.0f deg", ImGuiSliderFlags_AlwaysClamp);
        if (yaw || pitch) a.isophoteLight = lightFromAngles(angles.x, angles.y);
        break;
    }
    case SurfaceShading::draft: {
        static constexpr const char* axes[] = {"+x", "+y", "+z", "-x", "-y", "-z"};
        ImGui::TextUnformatted("pull");
        for (int k = 0; k < 6; ++k) {
            glm::vec3 axis(0.0f);
            axis[k % 3] = k < 3 ? 1.0f : -1.0f;
            sameLineIfFits(buttonWidth(axes[k]) + ImGui::GetFrameHeight());
            if (ImGui::RadioButton(axes[k], a.pullDirection == axis)) a.pullDirection = axis;
        }
        break;
    }
    default: break;
    }
    if (colourMapMode(style.shading)) drawAnalysisRange(a, stats);
}

void EditorPanel::drawAnalysisRange(AnalysisStyle& a, const HudNumbers& stats) {
    bool automatic = !a.range;
    if (ImGui::Checkbox("automatic range", &automatic)) {
        rangeProblem_.clear();
        if (automatic) a.range.reset();
        else a.range = rangeAsFieldsShow(stats.analysisRange.value_or(AnalysisRange{}));  // typed from what is shown
    }
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("From the surface: symmetric about 0, the 99th percentile of |value| (draft: -90 .. 90)");
    if (!a.range) return;
    // The fields follow the style unless one is being typed in or was refused.
    if (!ImGui::IsAnyItemActive() && rangeProblem_.empty()) typedRange_ = *a.range;
    const ImGuiInputTextFlags enter = ImGuiInputTextFlags_EnterReturnsTrue;
    ImGui::SetNextItemWidth(widthBeforeLabel(110.0f, "low"));
    bool entered = ImGui::InputDouble("low", &typedRange_.low, 0.0, 0.0, rangeFieldFormat, enter);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(widthBeforeLabel(110.0f, "high"));
    entered = ImGui::InputDouble("high", &typedRange_.high, 0.0, 0.0, rangeFieldFormat, enter) || entered;
    if (entered) rangeProblem_ = setTypedRange(a, typedRange_.low, typedRange_.high);
    if (ImGui::Button("symmetric")) {
        const AnalysisRange symmetric = symmetricRange(*a.range);
        rangeProblem_ = setTypedRange(a, symmetric.low, symmetric.high);
    }
    if (!rangeProblem_.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.35f, 1.0f));
        ImGui::TextWrapped("%s", rangeProblem_.c_str());
        ImGui::PopStyleColor();
    }
}

void EditorPanel::drawRestoreOffer(Editor& editor, const Autosave& autosave, const Logger& log) {
    if (!restorable_) return;
    ImGui::TextWrapped("An autosaved net from an earlier session (%s) differs from this one.", autosave.path().c_str());
    if (ImGui::Button("Restore it")) {
        editor.replaceNet(std::move(*restorable_), "restore autosave");
        restorable_.reset();
    }
    ImGui::SameLine();
    if (ImGui::Button("Discard it")) {
        autosave.discard(log);
        restorable_.reset();
    }
    ImGui::Separator();
}

void EditorPanel::drawDisplay(Editor& editor) {
    if (!ImGui::CollapsingHeader("Surface", ImGuiTreeNodeFlags_DefaultOpen)) return;
    int level = editor.levels().level();
    if (ImGui::SliderInt("N", &level, minTessellationLevel, editor.levels().maxLevel(), "%d", ImGuiSliderFlags_AlwaysClamp))
        editor.levels().setLevel(level);
    DisplaySettings& d = editor.display();
    int style = int(surfaceStyle(d.surface));
    ImGui::RadioButton("shaded", &style, int(SurfaceStyle::shaded));
    ImGui::SameLine();
    ImGui::RadioButton("both", &style, int(SurfaceStyle::shadedWire));
    ImGui::SameLine();
    ImGui::RadioButton("wire", &style, int(SurfaceStyle::wire));
    setSurfaceStyle(d.surface, SurfaceStyle(style));
    shadingCombo(d.surface.shading);
    ImGui::Checkbox("bump", &d.surface.bump);
    ImGui::SameLine();
    ImGui::SliderFloat("strength", &d.surface.bumpStrength, 0.0f, 1.0f);
    ImGui::Checkbox("control net", &d.controlNet);
    ImGui::SameLine();
    ImGui::Checkbox("x-ray", &d.xray);
    ImGui::Checkbox("draw every vertex", &d.surface.exact);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("Off: triangles finer than the screen shows are merged (the evaluated N is kept for export)");
    ImGui::Checkbox("adaptive", &d.adaptive);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("Per-patch levels chosen on the GPU within this many pixels of the surface, crack-free");
    if (d.adaptive) {
        ImGui::SameLine();
        ImGui::SetNextItemWidth(widthBeforeLabel(120.0f, "px"));
        ImGui::SliderFloat("px", &d.adaptivePixels, 0.1f, 8.0f, "%.2f",
                           ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp);  // typed values too
    }
    if (ImGui::Button("Frame the donut")) editor.view().frame();
}

void EditorPanel::drawSelection(Editor& editor) {
    if (!ImGui::CollapsingHeader("Control point", ImGuiTreeNodeFlags_DefaultOpen)) return;
    if (ImGui::Button("< previous")) editor.selector().selectPrevious();
    ImGui::SameLine();
    if (ImGui::Button("next >")) editor.selector().selectNext();
    const auto selected = editor.selection().active();
    if (selected) {
        // Follows the point unless the user is typing in the field.
        typed_.follow(editor, *selected, typed_.point == selected && ImGui::IsAnyItemActive());
        ImGui::Text("point %d (row %d, col %d)", *selected, *selected / editor.net().cols(), *selected % editor.net().cols());
        if (ImGui::InputFloat3("position", glm::value_ptr(typed_.position), "%.3f", ImGuiInputTextFlags_EnterReturnsTrue))
            editor.gestures().setPointPosition(*selected, typed_.position);
        if (ImGui::InputFloat("weight", &typed_.weight, 0.0f, 0.0f, "%.4g", ImGuiInputTextFlags_EnterReturnsTrue))
            editor.gestures().setPointWeight(*selected, double(typed_.weight));
    } else {
        ImGui::TextUnformatted("click a point, or Tab");
    }
    int lock = int(editor.gestures().axisLock());
    const int before = lock;
    ImGui::RadioButton("free", &lock, int(AxisLock::none));
    ImGui::SameLine();
    ImGui::RadioButton("X", &lock, int(AxisLock::x));
    ImGui::SameLine();
    ImGui::RadioButton("Y", &lock, int(AxisLock::y));
    ImGui::SameLine();
    ImGui::RadioButton("Z", &lock, int(AxisLock::z));
    if (lock != before) editor.gestures().toggleAxisLock(lock == int(AxisLock::none) ? editor.gestures().axisLock() : AxisLock(lock));
    bool symmetric = editor.gestures().symmetric();
    if (ImGui::Checkbox("symmetric editing", &symmetric)) editor.gestures().setSymmetric(symmetric);
}

void EditorPanel::drawFile(Editor& editor, const input::InputSystem& input) {
    if (!ImGui::CollapsingHeader("Edit and file", ImGuiTreeNodeFlags_DefaultOpen)) return;
    ImGui::BeginDisabled(!editor.document().history().canUndo());
    if (ImGui::Button("Undo")) editor.undo();
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(!editor.document().history().canRedo());
    if (ImGui::Button("Redo")) editor.redo();
    ImGui::EndDisabled();
    ImGui::SameLine();
    if (ImGui::Button("Reset net")) editor.resetNet();
    // "New": a preset by name (engine/surface/net_presets.h), one undo step.
    const auto& presets = netPresets();
    preset_ = std::clamp(preset_, 0, int(presets.size()) - 1);
    ImGui::SetNextItemWidth(widthBeforeLabel(140.0f, "New"));
    if (ImGui::BeginCombo("##preset", std::string(presets[std::size_t(preset_)].name).c_str())) {
        for (int k = 0; k < int(presets.size()); ++k) {
            const std::string name(presets[std::size_t(k)].name);
            if (ImGui::Selectable(name.c_str(), k == preset_)) preset_ = k;
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", std::string(presets[std::size_t(k)].summary).c_str());
        }
        ImGui::EndCombo();
    }
    ImGui::SameLine();
    if (ImGui::Button("New")) editor.newNet(std::string(presets[std::size_t(preset_)].name));
    // The save path changed (a load, its undo or redo, a save elsewhere): the field shows it.
    if (editor.document().savePath() != fieldSavePath_) copyInto(savePath_, fieldSavePath_ = editor.document().savePath());
    // Enter in a field does what its button does (and gives the keyboard back).
    const bool saveEntered = ImGui::InputText("##save", savePath_.data(), savePath_.size(), ImGuiInputTextFlags_EnterReturnsTrue);
    ImGui::SameLine();
    if (ImGui::Button("Save") || saveEntered) editor.saveAs(savePath_.data());
    // Typed and not saved there (or refused): the save key still saves where the net was last saved or loaded.
    if (editor.document().savePath() != savePath_.data()) {
        ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
        ImGui::TextWrapped("%s saves to %s", saveKeys(input).c_str(), editor.document().savePath().c_str());
        ImGui::PopStyleColor();
    }
    const bool loadEntered = ImGui::InputText("##load", loadPath_.data(), loadPath_.size(), ImGuiInputTextFlags_EnterReturnsTrue);
    ImGui::SameLine();
    if (ImGui::Button("Load") || loadEntered) editor.load(loadPath_.data());
    if (ImGui::Button("Screenshot")) editor.requestScreenshot();
}

void EditorPanel::drawLighting(Editor& editor) {
    if (!ImGui::CollapsingHeader("Light and material")) return;
    DisplaySettings& d = editor.display();
    if (ImGui::DragFloat3("light direction (eye)", glm::value_ptr(d.surface.light.direction), 0.01f, -1.0f, 1.0f) &&
        glm::length(d.surface.light.direction) > 1e-4f)
        d.surface.light.direction = glm::normalize(d.surface.light.direction);
    ImGui::ColorEdit3("light ambient", glm::value_ptr(d.surface.light.ambient), ImGuiColorEditFlags_Float);
    ImGui::ColorEdit3("light diffuse", glm::value_ptr(d.surface.light.diffuse), ImGuiColorEditFlags_Float);
    ImGui::ColorEdit3("light specular", glm::value_ptr(d.surface.light.specular), ImGuiColorEditFlags_Float);
    ImGui::ColorEdit3("ambient", glm::value_ptr(d.surface.material.ambient), ImGuiColorEditFlags_Float);
    ImGui::ColorEdit3("diffuse", glm::value_ptr(d.surface.material.diffuse), ImGuiColorEditFlags_Float);
    ImGui::ColorEdit3("specular", glm::value_ptr(d.surface.material.specular), ImGuiColorEditFlags_Float);
    ImGui::SliderFloat("shininess", &d.surface.material.shininess, 1.0f, 256.0f);
    if (ImGui::Button("Reset light and material")) editor.resetLightAndMaterial();
}

void EditorPanel::drawLegend(const input::InputSystem& input) const {
    if (!ImGui::CollapsingHeader("Controls")) return;
    if (!ImGui::BeginTable("legend", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp)) return;
    for (const auto& entry : input::bindingLegend(input)) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextWrapped("%s", entry.description.c_str());
        ImGui::TableNextColumn();
        std::string inputs;
        for (const auto& name : entry.inputs) inputs += (inputs.empty() ? "" : ", ") + name;
        ImGui::TextWrapped("%s", inputs.c_str());
    }
    ImGui::EndTable();
}

}  // namespace donut::editor

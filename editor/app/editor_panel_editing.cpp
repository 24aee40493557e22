// The panel's "Selection and transforms" section: it only calls Editor commands.
#include "editor/app/editor_panel.h"

#include <glm/gtc/type_ptr.hpp>
#include <imgui.h>

#include <utility>

namespace donut::editor {

namespace {

void selectionButtons(Editor& editor) {
    static const std::pair<const char*, SelectionCommand> buttons[] = {
        {"all", SelectionCommand::all},       {"none", SelectionCommand::none}, {"invert", SelectionCommand::invert},
        {"more", SelectionCommand::more},     {"less", SelectionCommand::less}, {"row", SelectionCommand::row},
        {"column", SelectionCommand::column}};
    bool first = true;
    for (const auto& [label, command] : buttons) {
        if (!std::exchange(first, false)) sameLineIfFits(buttonWidth(label));
        if (ImGui::SmallButton(label)) editor.selector().change(command);
    }
}

void proportionalControls(Editor& editor) {
    ProportionalSettings soft = editor.gestures().proportional();
    bool changed = ImGui::Checkbox("proportional", &soft.on);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(widthBeforeLabel(120.0f, "radius"));
    float radius = float(soft.radius);
    if (ImGui::SliderFloat("radius", &radius, 0.05f, 50.0f, "%.3g", ImGuiSliderFlags_Logarithmic)) {
        soft.radius = double(radius);
        changed = true;
    }
    int falloff = int(soft.falloff);
    changed |= ImGui::Combo("falloff", &falloff, "smooth\0sphere\0root\0sharp\0linear\0constant\0");
    soft.falloff = Falloff(falloff);
    int distance = int(soft.distance);
    changed |= ImGui::Combo("distance", &distance, "in space\0along the net\0");
    soft.distance = ProportionalDistance(distance);
    if (changed) editor.gestures().setProportional(soft);
}

}  // namespace

void EditorPanel::drawEditing(Editor& editor) {
    if (!ImGui::CollapsingHeader("Selection and transforms", ImGuiTreeNodeFlags_DefaultOpen)) return;
    ImGui::Text("%d of %d points selected", editor.selection().count(), editor.net().pointCount());
    selectionButtons(editor);
    ImGui::Text("pivot: %s", toString(editor.gestures().pivot()));
    sameLineIfFits(buttonWidth("next pivot"));
    if (ImGui::SmallButton("next pivot")) editor.gestures().cyclePivot();

    Typed& t = typedTransform_;
    ImGui::InputFloat3("##move", glm::value_ptr(t.move), "%.3f");
    sameLineIfFits(buttonWidth("Move by"));
    if (ImGui::Button("Move by")) editor.gestures().transformSelection(TransformKind::move, t.move, 0.0);
    ImGui::SetNextItemWidth(80.0f);
    ImGui::InputFloat("##degrees", &t.degrees, 0.0f, 0.0f, "%.2f");
    sameLineIfFits(70.0f);
    ImGui::SetNextItemWidth(70.0f);
    ImGui::Combo("##axis", &t.axis, "view\0X\0Y\0Z\0");
    sameLineIfFits(buttonWidth("Rotate (degrees)"));
    if (ImGui::Button("Rotate (degrees)")) {
        const glm::vec3 axis = t.axis == 0 ? glm::vec3(0.0f) : axisVector(AxisLock(t.axis));
        editor.gestures().transformSelection(TransformKind::rotate, axis, double(t.degrees));
    }
    ImGui::SetNextItemWidth(80.0f);
    ImGui::InputFloat("##factor", &t.factor, 0.0f, 0.0f, "%.3f");
    sameLineIfFits(buttonWidth("Scale by"));
    if (ImGui::Button("Scale by")) editor.gestures().transformSelection(TransformKind::scale, glm::vec3(0.0f), double(t.factor));
    sameLineIfFits(80.0f);
    ImGui::SetNextItemWidth(80.0f);
    ImGui::InputFloat("##push", &t.push, 0.0f, 0.0f, "%.3f");
    sameLineIfFits(buttonWidth("Push by"));
    if (ImGui::Button("Push by")) editor.gestures().transformSelection(TransformKind::push, glm::vec3(0.0f), double(t.push));

    sameLineIfFits(80.0f);
    ImGui::SetNextItemWidth(80.0f);
    ImGui::InputFloat("##weight", &t.weightFactor, 0.0f, 0.0f, "%.3f");
    sameLineIfFits(buttonWidth("Weight by"));
    if (ImGui::Button("Weight by")) editor.gestures().scaleWeights(double(t.weightFactor));

    proportionalControls(editor);
    if (ImGui::Button("Refine rows")) editor.refine(RefineDirection::rows);
    sameLineIfFits(buttonWidth("Refine columns"));
    if (ImGui::Button("Refine columns")) editor.refine(RefineDirection::cols);
    sameLineIfFits(ImGui::CalcTextSize("256 x 256").x);
    ImGui::Text("%d x %d", editor.net().rows(), editor.net().cols());
    // One knot at the active point's span (the keys take the pointer's parameter first).
    if (ImGui::Button("Insert knot u")) editor.insertKnot(RefineDirection::rows, std::nullopt);
    sameLineIfFits(buttonWidth("Insert knot v"));
    if (ImGui::Button("Insert knot v")) editor.insertKnot(RefineDirection::cols, std::nullopt);
}

}  // namespace donut::editor

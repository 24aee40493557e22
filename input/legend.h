#pragma once
// The binding legend: action -> the inputs that drive it, for the UI panel
// and `donut --bindings`.
#include "input/action.h"
#include "input/bindings.h"

#include <string>
#include <vector>

namespace donut::input {

class InputSystem;

struct LegendEntry {
    std::string context;
    std::string action;
    std::string description;
    std::vector<std::string> inputs;  // "Ctrl+Z", "Up/Down/Left/Right", "Tab (repeat)"
};

struct LegendDevices {
    bool keyboardMouse = true;
    bool gamepad = true;
};

std::string describeBinding(const Binding& binding);

// Contexts in the order given (empty: all, highest priority first); only
// bindings of the listed device kinds.
std::vector<LegendEntry> bindingLegend(const BindingSet& set, const ActionCatalog& catalog,
                                       const std::vector<std::string>& contexts, LegendDevices devices);
// The system's enabled contexts; keyboard/mouse, and gamepads when one is connected.
std::vector<LegendEntry> bindingLegend(const InputSystem& system);

std::string formatLegend(const std::vector<LegendEntry>& entries);

}  // namespace donut::input

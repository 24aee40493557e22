#include "input/legend.h"

#include "input/input_system.h"

#include <fmt/format.h>

#include <algorithm>

namespace donut::input {

std::string describeBinding(const Binding& b) {
    std::string text;
    for (const auto& c : b.chord) text += c.displayName() + "+";
    if (b.path) {
        text += b.path->displayName();
    } else {
        std::string parts;
        for (const auto& p : b.composite->parts) {
            if (!parts.empty()) parts += '/';
            parts += p.displayName();
        }
        text += parts;
    }
    using T = TriggerSpec::Type;
    switch (b.trigger.type) {
        case T::down:
        case T::pressed: break;
        case T::released: text += " (release)"; break;
        case T::hold: text += fmt::format(" (hold {} s)", b.trigger.duration); break;
        case T::tap: text += " (tap)"; break;
        case T::repeat: text += " (repeat)"; break;
    }
    return text;
}

std::vector<LegendEntry> bindingLegend(const BindingSet& set, const ActionCatalog& catalog,
                                       const std::vector<std::string>& contexts, LegendDevices devices) {
    std::vector<const Context*> chosen;
    if (contexts.empty()) {
        for (const auto& c : set.contexts) chosen.push_back(&c);
        std::stable_sort(chosen.begin(), chosen.end(), [](const Context* a, const Context* b) { return a->priority > b->priority; });
    } else {
        for (const auto& name : contexts)
            if (const Context* c = set.context(name)) chosen.push_back(c);
    }
    std::vector<LegendEntry> entries;
    for (const Context* c : chosen) {
        // Actions in catalog order, so the legend reads the same every time.
        for (const auto& def : catalog) {
            LegendEntry entry{c->name, def.name, def.description, {}};
            for (const auto& b : c->bindings) {
                if (b.action != def.name) continue;
                const bool gamepad = b.inputs().front().device() == DeviceKind::gamepad;
                if (gamepad ? !devices.gamepad : !devices.keyboardMouse) continue;
                entry.inputs.push_back(describeBinding(b));
            }
            if (!entry.inputs.empty()) entries.push_back(std::move(entry));
        }
    }
    return entries;
}

std::vector<LegendEntry> bindingLegend(const InputSystem& system) {
    const LegendDevices devices{system.snapshot().mouse.present, !system.snapshot().gamepads.empty()};
    return bindingLegend(system.bindings(), system.catalog(), system.enabledContexts(), devices);
}

std::string formatLegend(const std::vector<LegendEntry>& entries) {
    std::string out;
    std::string context;
    for (const auto& e : entries) {
        if (e.context != context) {
            out += fmt::format("{}{}:\n", out.empty() ? "" : "\n", e.context);
            context = e.context;
        }
        std::string inputs;
        for (const auto& i : e.inputs) inputs += (inputs.empty() ? "" : ", ") + i;
        out += fmt::format("  {:<20} {:<50} {}\n", e.action, inputs, e.description);
    }
    return out;
}

}  // namespace donut::input

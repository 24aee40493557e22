#include "input/action.h"

namespace donut::input {

const ActionDef* findAction(const ActionCatalog& catalog, std::string_view name) {
    for (const auto& def : catalog)
        if (def.name == name) return &def;
    return nullptr;
}

std::optional<ActionId> findActionId(const ActionCatalog& catalog, std::string_view name) {
    for (std::size_t i = 0; i < catalog.size(); ++i)
        if (catalog[i].name == name) return ActionId{int(i)};
    return std::nullopt;
}

std::string_view toString(ActionType type) {
    switch (type) {
        case ActionType::button: return "button";
        case ActionType::axis: return "axis";
        case ActionType::vector2: return "vector2";
        case ActionType::pose: return "pose";
    }
    return "?";
}

std::string_view toString(Phase phase) {
    switch (phase) {
        case Phase::idle: return "idle";
        case Phase::started: return "started";
        case Phase::ongoing: return "ongoing";
        case Phase::completed: return "completed";
        case Phase::canceled: return "canceled";
    }
    return "?";
}

}  // namespace donut::input

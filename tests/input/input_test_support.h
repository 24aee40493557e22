#pragma once
// Shared helpers for the input tests: a small action catalog, bindings from
// inline JSON, and a driver that steps an InputSystem with explicit times.
#include "input/bindings_file.h"
#include "input/input_system.h"

#include <string>

namespace donut::input::test {

inline const ActionCatalog& testActions() {
    static const ActionCatalog catalog{
        {"jump", ActionType::button, "jump"},   {"fire", ActionType::button, "fire"},
        {"step", ActionType::button, "step"},   {"steer", ActionType::axis, "steer"},
        {"look", ActionType::vector2, "look"},  {"aim", ActionType::pose, "aim"},
        {"grab", ActionType::button, "grab"},   {"undo", ActionType::button, "undo"},
        {"lock_z", ActionType::button, "lock z"},
    };
    return catalog;
}

// The ids of testActions(): their places in it.
namespace act {
inline constexpr ActionId jump{0}, fire{1}, step{2}, steer{3}, look{4}, aim{5}, grab{6}, undo{7}, lock_z{8};
}  // namespace act

// One context "main" holding `bindings` (the JSON object of action -> list).
inline std::string oneContext(const std::string& bindings) {
    return R"({"contexts": [{"name": "main", "priority": 0, "bindings": )" + bindings + "}]}";
}

inline BindingSet bindingsFrom(const std::string& json) { return parseBindings(json, "test.json", testActions()); }

inline Key key(const char* name) { return *keyFromName(name); }

// Steps a system at a fixed 10 ms unless told otherwise; `snap` is edited
// between steps.
struct Driver {
    explicit Driver(const std::string& json) : system(testActions(), bindingsFrom(json)) {}
    InputSystem system;
    InputSnapshot snap;
    double time = 0.0;
    const ActionState& at(double t, ActionId action) {
        time = t;
        system.update(snap, t);
        return system.state(action);
    }
    void step(double t) {
        time = t;
        system.update(snap, t);
    }
};

}  // namespace donut::input::test

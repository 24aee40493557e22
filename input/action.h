#pragma once
// Semantic actions: what the editor reads instead of device state. Each action
// has a type, a value of that type and a phase, updated once per frame.
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace donut::input {

enum class ActionType { button, axis, vector2, pose };

// started: the first update an input drives the action; ongoing: it still does;
// completed: it stopped after the action fired at least once; canceled: it
// stopped without firing (hold released early, tap held too long) or its
// device disconnected. idle: nothing drives it.
enum class Phase { idle, started, ongoing, completed, canceled };

// A pointer into the scene: the mouse cursor, a gamepad's crosshair or
// (later) a VR controller's aim. `screen` is in normalised device coordinates
// (-1..1, y up); the ray comes from the projection the editor installs, so
// picking never needs to know which device pointed.
struct Pose {
    glm::vec2 screen{0.0f};
    glm::vec3 origin{0.0f};
    glm::vec3 direction{0.0f, 0.0f, -1.0f};
    bool operator==(const Pose&) const = default;
};

struct ActionState {
    ActionType type = ActionType::button;
    bool down = false;         // button: the bound input is actuated (after chords and consumption)
    float axis = 0.0f;         // axis value; for vector2 the length
    glm::vec2 vector{0.0f};    // vector2 value; axis actions put their value in x
    Pose pose;                 // pose value
    bool posePresent = false;  // a pointing device is there
    Phase phase = Phase::idle;
    bool triggered = false;    // the action fired this update (pressed, hold reached, repeat step, ...)
    bool changed = false;      // the value differs from the previous update (OpenXR's changedSinceLastSync)
};

struct ActionDef {
    std::string name;
    ActionType type;
    std::string description;
};

// The actions a program declares. An action's id is its place here.
using ActionCatalog = std::vector<ActionDef>;

// What a program reads an action by (InputSystem::state(id), O(1)): its place
// in the catalog the InputSystem was built from. Names are for files and
// set-up: look one up once (InputSystem::action, findActionId), or declare
// the catalog and its ids together (editor/input/editor_actions.h).
struct ActionId {
    int index = -1;
    bool operator==(const ActionId&) const = default;
};

const ActionDef* findAction(const ActionCatalog& catalog, std::string_view name);
std::optional<ActionId> findActionId(const ActionCatalog& catalog, std::string_view name);

std::string_view toString(ActionType type);
std::string_view toString(Phase phase);

}  // namespace donut::input

#pragma once
// Bindings as data: which inputs drive which actions, grouped in contexts.
// Parsed and validated from config/bindings.json (see docs/input.md).
#include "input/input_path.h"
#include "input/modifiers.h"
#include "input/triggers.h"

#include <optional>
#include <string>
#include <vector>

namespace donut::input {

// Several inputs read as one value. axis: positive - negative; vector2:
// (right - left, up - down), shortened to length 1 so diagonals are not faster.
struct Composite {
    enum class Kind { axis, vector2 } kind = Kind::axis;
    std::vector<InputPath> parts;  // axis: negative, positive; vector2: up, down, left, right
};

struct Binding {
    std::string action;
    std::optional<InputPath> path;        // a single input ...
    std::optional<Composite> composite;   // ... or a composite of several
    std::vector<InputPath> chord;         // all of these must be held too
    std::vector<Modifier> modifiers;
    TriggerSpec trigger;
    std::optional<float> threshold;       // actuation; required when an analog input feeds a button action
    std::optional<float> releaseThreshold;  // hysteresis: stays actuated down to this value
    int index = 0;                        // position among the action's bindings in its context (1-based), for messages

    std::vector<InputPath> inputs() const;  // the path or the composite's parts
    ValueKind sourceKind() const;
    std::string describe() const;           // "/keyboard/key/w" or "composite(/keyboard/key/up, ...)"
};

struct Context {
    std::string name;
    int priority = 0;    // higher sees inputs first
    bool enabled = true;  // at start; the editor switches contexts at run time
    bool consume = true;  // inputs this context uses are hidden from lower-priority contexts
    std::vector<Binding> bindings;
};

struct BindingSet {
    std::string source;  // file name, or "built-in defaults"
    std::vector<Context> contexts;

    const Context* context(std::string_view name) const;
};

}  // namespace donut::input

#include "input/bindings.h"

#include <fmt/format.h>

namespace donut::input {

std::vector<InputPath> Binding::inputs() const {
    if (path) return {*path};
    if (composite) return composite->parts;
    return {};
}

ValueKind Binding::sourceKind() const {
    if (path) return path->kind();
    if (composite) return composite->kind == Composite::Kind::axis ? ValueKind::axis : ValueKind::vector2;
    return ValueKind::button;
}

std::string Binding::describe() const {
    if (path) return path->text;
    std::string parts;
    for (const auto& p : inputs()) parts += (parts.empty() ? "" : ", ") + p.text;
    return fmt::format("composite({})", parts);
}

const Context* BindingSet::context(std::string_view name) const {
    for (const auto& c : contexts)
        if (c.name == name) return &c;
    return nullptr;
}

}  // namespace donut::input

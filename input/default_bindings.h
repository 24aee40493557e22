#pragma once
// The built-in bindings: config/bindings.json as it was at build time, so the
// editor works without the file and the two never disagree.
#include "input/bindings.h"

#include <string_view>

namespace donut::input {

std::string_view defaultBindingsJson();
BindingSet defaultBindings();  // parsed against editorActions()

}  // namespace donut::input

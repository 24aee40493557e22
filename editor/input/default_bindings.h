#pragma once
// The editor's built-in bindings: config/bindings.json as it was at build
// time, so the editor works without the file and the two never disagree.
#include "input/bindings.h"

#include <string_view>

namespace donut::editor {

std::string_view defaultBindingsJson();
input::BindingSet defaultBindings();  // parsed against editorActions(), once; source "built-in defaults"

}  // namespace donut::editor

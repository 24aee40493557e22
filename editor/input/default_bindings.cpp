#include "editor/input/default_bindings.h"

#include "editor/input/default_bindings_json.h"  // generated from config/bindings.json
#include "editor/input/editor_actions.h"
#include "input/bindings_file.h"

namespace donut::editor {

std::string_view defaultBindingsJson() { return kDefaultBindingsJson; }

input::BindingSet defaultBindings() {
    static const input::BindingSet set = input::parseBindings(kDefaultBindingsJson, "built-in defaults", editorActions());
    return set;
}

}  // namespace donut::editor

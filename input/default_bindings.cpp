#include "input/default_bindings.h"

#include "input/bindings_file.h"
#include "input/default_bindings_json.h"  // generated from config/bindings.json
#include "input/editor_actions.h"

namespace donut::input {

std::string_view defaultBindingsJson() { return kDefaultBindingsJson; }

BindingSet defaultBindings() {
    static const BindingSet set = parseBindings(kDefaultBindingsJson, "built-in defaults", editorActions());
    return set;
}

}  // namespace donut::input

#include "editor/input/editor_actions.h"

#include <string>

namespace donut::editor {

const input::ActionCatalog& editorActions() {
    static const input::ActionCatalog catalog = [] {
        input::ActionCatalog rows;
        for (const EditorActionRow& row : kEditorActionRows)
            rows.push_back({std::string(row.name), row.type, std::string(row.description)});
        return rows;
    }();
    return catalog;
}

std::string_view actionName(input::ActionId id) { return kEditorActionRows.at(std::size_t(id.index)).name; }

}  // namespace donut::editor

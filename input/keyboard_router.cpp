#include "input/keyboard_router.h"

#include <algorithm>

namespace donut::input {

KeyboardRouter::Route KeyboardRouter::route(int key, Action action) {
    const bool editorHas = editorDown_.count(key) > 0, panelHas = panelDown_.count(key) > 0;
    switch (action) {
        case Action::press:
            if (editorHas) return Route::dropped;  // down already: a repeat in disguise
            if (panelHas) {
                // Pressed again before the panel saw its release: one long press to the panel.
                std::erase(heldBack_, key);
                return Route::panel;
            }
            if (owner_ == Owner::editor) {
                editorDown_.insert(key);
                return Route::editor;
            }
            panelDown_.insert(key);
            unseen_.insert(key);
            return Route::panel;
        case Action::repeat: return panelHas ? Route::panel : Route::dropped;
        case Action::release:
            if (editorHas) {
                editorDown_.erase(key);
                return Route::editor;
            }
            if (!panelHas) return Route::dropped;
            if (unseen_.count(key)) {
                if (std::find(heldBack_.begin(), heldBack_.end(), key) == heldBack_.end()) heldBack_.push_back(key);
                return Route::heldBack;
            }
            panelDown_.erase(key);
            return Route::panel;
    }
    return Route::dropped;
}

std::vector<int> KeyboardRouter::handOver(Owner next) {
    if (next == owner_) return {};
    std::set<int>& held = owner_ == Owner::editor ? editorDown_ : panelDown_;
    std::vector<int> released(held.begin(), held.end());
    held.clear();
    if (owner_ == Owner::panel) {
        unseen_.clear();
        heldBack_.clear();
    }
    owner_ = next;
    return released;
}

std::vector<int> KeyboardRouter::panelFrameStarted() {
    std::vector<int> released;
    released.swap(heldBack_);
    for (int key : released) panelDown_.erase(key);
    unseen_.clear();
    return released;
}

const char* toString(KeyboardRouter::Owner owner) { return owner == KeyboardRouter::Owner::editor ? "editor" : "panel"; }

}  // namespace donut::input

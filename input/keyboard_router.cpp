#include "input/keyboard_router.h"

#include <algorithm>

namespace donut::input {

KeyboardRouter::Route KeyboardRouter::route(int key, Action action) { return {toEditor(key, action), toPanel(key, action)}; }

bool KeyboardRouter::toEditor(int key, Action action) {
    const bool down = editorDown_.count(key) > 0;
    switch (action) {
        case Action::press:
            if (down || owner_ != Owner::editor) return false;  // a press while down is a repeat in disguise
            editorDown_.insert(key);
            return true;
        case Action::repeat: return false;
        case Action::release: return editorDown_.erase(key) > 0;
    }
    return false;
}

KeyboardRouter::ToPanel KeyboardRouter::toPanel(int key, Action action) {
    const bool down = panelDown_.count(key) > 0;
    switch (action) {
        case Action::press:
            if (down) {
                // Pressed again before the panel saw the release: one long press there.
                std::erase(heldBack_, key);
                return ToPanel::now;
            }
            if (owner_ != Owner::panel && !shared_.count(key)) return ToPanel::no;
            panelDown_.insert(key);
            unseen_.insert(key);
            return ToPanel::now;
        case Action::repeat: return down ? ToPanel::now : ToPanel::no;
        case Action::release:
            if (!down) return ToPanel::no;
            // Any press or click the panel has not seen yet: it must see it
            // with this key still down (Ctrl seen, then A, then Ctrl up: Ctrl+A).
            if (!unseen_.empty() || clickUnseen_) {
                if (std::find(heldBack_.begin(), heldBack_.end(), key) == heldBack_.end()) heldBack_.push_back(key);
                return ToPanel::heldBack;
            }
            panelDown_.erase(key);
            return ToPanel::now;
    }
    return ToPanel::no;
}

std::vector<int> KeyboardRouter::handOver(Owner next) {
    if (next == owner_) return {};
    std::vector<int> released;
    if (owner_ == Owner::editor) {
        released.assign(editorDown_.begin(), editorDown_.end());
        editorDown_.clear();
    } else {
        for (int key : panelDown_)
            if (!shared_.count(key)) released.push_back(key);
        for (int key : released) {
            panelDown_.erase(key);
            unseen_.erase(key);
            std::erase(heldBack_, key);
        }
    }
    owner_ = next;
    return released;
}

std::vector<int> KeyboardRouter::panelFrameDone() {
    std::vector<int> released;
    released.swap(heldBack_);
    for (int key : released) panelDown_.erase(key);
    unseen_.clear();
    clickUnseen_ = false;
    return released;
}

const char* toString(KeyboardRouter::Owner owner) { return owner == KeyboardRouter::Owner::editor ? "editor" : "panel"; }

}  // namespace donut::input

#pragma once
// Who has the keyboard: the editor's bindings, or the panel while the user
// edits one of its text fields. Pure (key codes are opaque integers, GLFW's
// in the app), so the rules are tested without a window:
//
// - a key goes to the side that had the keyboard when it went down, and its
//   release follows it there;
// - handing the keyboard over releases, on the old side, every key that side
//   still holds; such keys reach neither side until they go down again, so
//   nobody keeps a key stuck down;
// - OS auto-repeat reaches the panel (held Backspace in a field) but never
//   the editor: its repeats are its own bindings' business;
// - the panel (Dear ImGui 1.86) reads key state once per frame, so a key
//   pressed and released before the panel's next frame would never be seen
//   down: that release is held back until panelFrameStarted().
#include <set>
#include <vector>

namespace donut::input {

class KeyboardRouter {
public:
    enum class Owner { editor, panel };
    enum class Action { press, repeat, release };
    enum class Route {
        editor,      // the editor's input
        panel,       // the panel, now
        heldBack,    // a release the panel gets from panelFrameStarted()
        dropped      // nobody (a repeat for the editor, a key released by a hand-over)
    };

    Owner owner() const { return owner_; }
    Route route(int key, Action action);
    // Returns the keys the old owner still holds: release them on its side.
    std::vector<int> handOver(Owner next);
    // Call once the panel's frame has read the key state: returns the
    // held-back releases, to give to the panel now.
    std::vector<int> panelFrameStarted();

private:
    Owner owner_ = Owner::editor;
    std::set<int> editorDown_, panelDown_;
    std::set<int> unseen_;     // panel keys pressed since its last frame
    std::vector<int> heldBack_;
};

const char* toString(KeyboardRouter::Owner owner);  // "editor", "panel"

}  // namespace donut::input

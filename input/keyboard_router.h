#pragma once
// Who has the keyboard: the editor's bindings, or the panel while the user
// edits one of its text fields. Pure (key codes are opaque integers, GLFW's
// in the app), so the rules are tested without a window:
//
// - a key goes to the side that had the keyboard when it went down, and its
//   release follows it there;
// - modifier keys (the `shared` set) reach the panel whoever has the
//   keyboard, since a click needs them (ctrl+click on a slider types a value,
//   shift+click extends a selection); the editor gets them by the rule above;
// - handing the keyboard over releases, on the old side, every key that side
//   still holds (a shared key stays down on the panel, where it belongs);
//   such keys reach the new side only after they go down again, so nobody
//   keeps a key stuck down;
// - OS auto-repeat reaches the panel (held Backspace in a field) but never
//   the editor: its repeats are its own bindings' business;
// - the panel (Dear ImGui 1.86) reads key state once per frame, so a key
//   pressed and released before the panel's next frame would never be seen
//   down, a Ctrl let go right after a click would be up when the frame
//   handles the click, and a Ctrl let go right after A (ctrl+a, the frame
//   having seen Ctrl alone) would be up when the frame sees A: a release
//   while the panel has not yet seen some press or click is held back until
//   panelFrameDone().
#include <set>
#include <vector>

namespace donut::input {

class KeyboardRouter {
public:
    enum class Owner { editor, panel };
    enum class Action { press, repeat, release };
    enum class ToPanel { no, now, heldBack };  // heldBack: panelFrameDone() returns it
    struct Route {
        bool editor = false;
        ToPanel panel = ToPanel::no;
        bool operator==(const Route&) const = default;
    };

    explicit KeyboardRouter(std::set<int> shared = {}) : shared_(std::move(shared)) {}

    Owner owner() const { return owner_; }
    Route route(int key, Action action);
    // Returns the keys the old owner still holds: release them on its side.
    std::vector<int> handOver(Owner next);
    // The panel got a mouse-button press (it needs the modifiers as they are now).
    void panelClicked() { clickUnseen_ = true; }
    // Call once a panel frame is over (it has seen every key down so far):
    // returns the held-back releases, to give to the panel now.
    std::vector<int> panelFrameDone();

private:
    bool toEditor(int key, Action action);
    ToPanel toPanel(int key, Action action);

    std::set<int> shared_;
    Owner owner_ = Owner::editor;
    std::set<int> editorDown_, panelDown_;
    std::set<int> unseen_;     // panel keys pressed since its last frame
    bool clickUnseen_ = false; // a click since its last frame
    std::vector<int> heldBack_;
};

const char* toString(KeyboardRouter::Owner owner);  // "editor", "panel"

}  // namespace donut::input

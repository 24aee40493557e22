#pragma once
// Dear ImGui for as long as the scope lives: the context created and each
// backend initialised in order; the backends shut down in the reverse order
// and the context destroyed however the scope is left: a return, an
// exception from the frame loop, or one from a later backend's
// initialisation (those initialised are shut down, the context destroyed).
#include <cstddef>
#include <functional>
#include <vector>

struct GLFWwindow;
struct ImGuiContext;

namespace donut::input {
class GlfwInputBackend;
}

namespace donut::editor {

class ImGuiScope {
public:
    struct Backend {
        std::function<void()> init;
        std::function<void()> shutdown;
    };

    explicit ImGuiScope(std::vector<Backend> backends);
    ~ImGuiScope();
    ImGuiScope(const ImGuiScope&) = delete;
    ImGuiScope& operator=(const ImGuiScope&) = delete;

private:
    void shutDown();

    std::vector<Backend> backends_;
    std::size_t initialised_ = 0;
    ImGuiContext* context_ = nullptr;
};

// The editor window's: GLFW's backend without its callbacks, OpenGL 3's,
// then the panel's callbacks handed to `devices`, which forwards them by its
// keyboard-ownership rules (taken back first at the end).
std::vector<ImGuiScope::Backend> windowImGuiBackends(GLFWwindow* window, input::GlfwInputBackend& devices);

}  // namespace donut::editor

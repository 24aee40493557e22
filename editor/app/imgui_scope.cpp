#include "editor/app/imgui_scope.h"

#include "input/glfw/glfw_backend.h"

#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

namespace donut::editor {

namespace {

// ImGui is initialised without its callbacks: the input backend forwards
// them, by its keyboard-ownership rules.
input::PanelCallbacks imguiCallbacks() {
    return {ImGui_ImplGlfw_KeyCallback,         ImGui_ImplGlfw_CharCallback,
            ImGui_ImplGlfw_MouseButtonCallback, ImGui_ImplGlfw_ScrollCallback,
            ImGui_ImplGlfw_CursorEnterCallback, ImGui_ImplGlfw_WindowFocusCallback,
            [] { return ImGui::GetIO().WantTextInput; }};
}

}  // namespace

ImGuiScope::ImGuiScope(std::vector<Backend> backends) : backends_(std::move(backends)) {
    IMGUI_CHECKVERSION();
    context_ = ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini left in the working directory
    ImGui::StyleColorsDark();
    try {
        for (; initialised_ < backends_.size(); ++initialised_) backends_[initialised_].init();
    } catch (...) {
        shutDown();
        throw;
    }
}

ImGuiScope::~ImGuiScope() { shutDown(); }

void ImGuiScope::shutDown() {
    while (initialised_ > 0) backends_[--initialised_].shutdown();
    ImGui::DestroyContext(context_);
    context_ = nullptr;
}

std::vector<ImGuiScope::Backend> windowImGuiBackends(GLFWwindow* window, input::GlfwInputBackend& devices) {
    return {
        {[window] { ImGui_ImplGlfw_InitForOpenGL(window, false); }, [] { ImGui_ImplGlfw_Shutdown(); }},
        {[] { ImGui_ImplOpenGL3_Init("#version 430 core"); }, [] { ImGui_ImplOpenGL3_Shutdown(); }},
        {[&devices] { devices.setPanel(imguiCallbacks()); }, [&devices] { devices.setPanel({}); }},
    };
}

}  // namespace donut::editor

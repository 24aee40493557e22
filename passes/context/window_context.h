#pragma once
// A GLFW window with an OpenGL 4.3 core context (the interactive editor).
#include "passes/context/gl_context.h"

struct GLFWwindow;

namespace donut {

class WindowContext final : public GlContext {
public:
    // Throws donut::Error when GLFW cannot start (no display) or the context
    // is below 4.3.
    WindowContext(const ContextDesc& desc, const Logger& log);
    ~WindowContext() override;
    WindowContext(const WindowContext&) = delete;
    WindowContext& operator=(const WindowContext&) = delete;

    void makeCurrent() override;
    GLFWwindow* window() const { return window_; }
    void swapBuffers();
    bool shouldClose() const;
    // Pixels; 0 x 0 while minimised.
    void framebufferSize(int& width, int& height) const;

private:
    GLFWwindow* window_ = nullptr;
};

}  // namespace donut

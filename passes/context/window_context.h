#pragma once
// A GLFW window with an OpenGL 4.3 core context (the interactive editor).
#include "passes/context/gl_context.h"
#include "passes/pixel_rect.h"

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
    // Whether presentRegion works here: an X11 window with a GLX context
    // whose driver offers GLX_MESA_copy_sub_buffer (Mesa's llvmpipe does,
    // its zink does not). Elsewhere only swapBuffers.
    bool canPresentRegion() const { return copySubBuffer_ != nullptr; }
    // Sends `rect` of the back buffer to the window; the window keeps the
    // rest of what it shows, and the back buffer stays as it is (no swap).
    void presentRegion(const PixelRect& rect);
    bool shouldClose() const;
    // Pixels; 0 x 0 while minimised.
    void framebufferSize(int& width, int& height) const;

private:
    void findRegionPresent();

    GLFWwindow* window_ = nullptr;
    // GLX through GLFW's native handles, looked up at run time: a GLFW built
    // for Wayland has no X11 functions, and nothing here links GLX itself.
    using CopySubBuffer = void (*)(void* display, unsigned long drawable, int x, int y, int width, int height);
    CopySubBuffer copySubBuffer_ = nullptr;
    void* display_ = nullptr;        // the X11 Display
    unsigned long drawable_ = 0;     // the window's GLXWindow
};

}  // namespace donut

// The window front end: the session in a GLFW window with the ImGui panel
// docked at its left and the HUD over the view. Each iteration waits or
// polls for events (FrameLoop: render on demand), lays the window out,
// takes one input step and, when FrameLoop says so, draws the scene into the
// view, the panel and the HUD, and presents the frame whole or its view
// alone (render/window_present.h). ImGui lives in an ImGuiScope: shut down
// however the loop ends.
#include "editor/app/editor_panel.h"
#include "editor/app/editor_renderer.h"
#include "editor/app/frame_loop.h"
#include "editor/app/frame_timer.h"
#include "editor/app/imgui_scope.h"
#include "editor/app/session.h"
#include "editor/app/ui_layer.h"
#include "editor/core/window_layout.h"
#include "render/hud_pace.h"

#include "engine/base/error.h"
#include "input/glfw/glfw_backend.h"
#include "passes/context/window_context.h"
#include "passes/device_tuning.h"
#include "passes/offscreen_target.h"

#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <fmt/format.h>
#include <imgui.h>

#include <optional>

namespace donut::editor {

namespace {

// The window's frame (its back buffer) as an Image, top row first: copied
// into an OffscreenTarget and read back by it; opaque, as the window shows it.
Image readWindow(int width, int height) {
    GLint viewport[4] = {};
    glGetIntegerv(GL_VIEWPORT, viewport);
    const GLboolean scissor = glIsEnabled(GL_SCISSOR_TEST);
    glDisable(GL_SCISSOR_TEST);  // a blit is scissored, a read is not
    const OffscreenTarget copy({"window read-back", width, height, 1});
    copy.bind();
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    Image image = copy.read();
    if (scissor) glEnable(GL_SCISSOR_TEST);
    glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
    for (std::size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;
    return image;
}

ContextDesc windowDesc(const Session& session, const Viewport& size) {
    ContextDesc desc;
    desc.debug = session.desc().glDebug;
    desc.width = size.width;
    desc.height = size.height;
    desc.title = "donut editor";
    return desc;
}

class WindowFrontEnd {
public:
    explicit WindowFrontEnd(Session& session);
    int run();

private:
    bool iterate();  // false once the input has ended
    void waitForEvents();
    void drawFrame();
    // This frame's layout (the panel docked at the left when shown) and the
    // pointer measured in its view, in the window's coordinates (GLFW's, not
    // the framebuffer's pixels on a HiDPI screen).
    void relayout();
    // The HUD's numbers: 4 times a second while input moves the picture, at
    // once otherwise (render/hud_pace.h).
    void refreshHud(bool pictureMoving);
    bool drawWithPanel(bool pictureMoving, bool copyPanel);
    Image lastFrame();
    int end();

    Session& session_;
    const SessionDesc& desc_;
    const Logger& log_;
    Editor& editor_;
    SessionInput& input_;
    WindowContext window_;
    const DrawTuning device_ = drawTuning();
    const int samples_;
    input::GlfwInputBackend devices_;
    EditorRenderer renderer_;
    std::optional<ImGuiScope> imgui_;
    EditorPanel panel_;
    UiLayer ui_;
    // What a frame sends to the screen: its view alone while the panel on
    // screen is unchanged, where the device and the window allow it.
    FrameLoop loop_;
    FrameTimer timer_;
    HudNumbers hud_;
    HudPace hudPace_;
    int width_ = 0, height_ = 0;
    WindowLayout layout_;
    float pixelsPerUnit_ = 1.0f;  // framebuffer pixels per ImGui unit
    std::optional<OffscreenTarget> multisampled_;  // when the draw tuning multisamples (passes/device_tuning.h)
};

WindowFrontEnd::WindowFrontEnd(Session& session)
    : session_(session), desc_(session.desc()), log_(session.log()), editor_(session.editor()), input_(session.input()),
      window_(windowDesc(session, editor_.view().viewport()), log_),
      samples_(desc_.samples > 0 ? desc_.samples : device_.interactiveSamples), devices_(window_.window(), log_),
      renderer_({desc_.shaderDir, desc_.bump, desc_.settings.config.background, device_.drawEdgePixels,
                 device_.editTriangleBudget}),
      imgui_(std::in_place, windowImGuiBackends(window_.window(), devices_)),
      panel_(editor_, session.takeRestorable()), ui_(desc_.shaderDir),
      loop_(device_.presentViewOnly && window_.canPresentRegion()) {
    if (!desc_.gamepadMappingsPath.empty()) devices_.loadGamepadMappings(desc_.gamepadMappingsPath);
    input_.setUiWantsMouse([] { return ImGui::GetIO().WantCaptureMouse; });
    log_.info(fmt::format("editor window on {} ({}; {} sample{} per pixel)", window_.info().renderer, device_.reason,
                          samples_, samples_ == 1 ? "" : "s"));
    if (device_.presentViewOnly)
        log_.info(window_.canPresentRegion()
                      ? "frames present their view alone while the panel on screen is unchanged (GLX_MESA_copy_sub_buffer)"
                      : "this window cannot present a region (no GLX_MESA_copy_sub_buffer): every frame is presented whole");
    // A window uncovered or resized needs its picture again, all of it.
    glfwSetWindowUserPointer(window_.window(), &loop_);
    glfwSetWindowRefreshCallback(window_.window(),
                                 [](GLFWwindow* w) { static_cast<FrameLoop*>(glfwGetWindowUserPointer(w))->invalidate(); });
}

int WindowFrontEnd::run() {
    if (!input_.hasReplay()) input_.startLive(glfwGetTime());
    timer_.start();
    while (!window_.shouldClose() && !session_.stopRequested())
        if (!iterate()) break;
    session_.logStop();
    return end();
}

bool WindowFrontEnd::iterate() {
    waitForEvents();
    relayout();
    loop_.framebufferSized(width_, height_);
    const bool panelShown = editor_.display().panel;
    if (!session_.step(!desc_.exitAfterReplay || !input_.hasReplay() ? &devices_ : nullptr, glfwGetTime())) return false;
    if (editor_.display().panel != panelShown) {  // shown or hidden by this step: the view's new shape now
        relayout();
        loop_.invalidate();
    }
    // A held nudge or camera key changes the picture with no event
    // (X sends no repeats for it under Xvfb): draw while time moves it.
    if (input_.replaying() || input_.system().continuous() || input_.takeInputArrived()) loop_.noteActivity();
    renderer_.prepare(editor_);
    if (width_ != 0 && height_ != 0 && loop_.shouldDraw()) drawFrame();
    return true;
}

void WindowFrontEnd::waitForEvents() {
    window_.framebufferSize(width_, height_);
    // Minimised: nothing to draw; wait for events instead of spinning.
    const bool minimised = width_ == 0 || height_ == 0;
    const bool busy = !minimised && (input_.replaying() || input_.system().continuous());
    const std::optional<double> wait =
        loop_.waitSeconds(busy, !input_.system().snapshot().gamepads.empty(), input_.nextDeadline(), glfwGetTime());
    if (!wait) {
        glfwPollEvents();
        return;
    }
    glfwWaitEventsTimeout(*wait);
    loop_.slept();
}

void WindowFrontEnd::drawFrame() {
    // The last frame before sleeping says so: its numbers stay on screen.
    const bool replaying = input_.replaying(), timedInput = input_.system().continuous();
    hud_.idle = !replaying && !timedInput && loop_.lastBeforeIdle();
    const bool changedOutsideView = drawWithPanel(inputMovesPicture(replaying, timedInput, input_.system().snapshot().mouse),
                                                  loop_.needsPanel(editor_.screenshotRequested()));
    const std::optional<Image> screenshot = session_.readScreenshotIfAsked([this] { return readWindow(width_, height_); });
    const bool whole = loop_.presentsWhole(changedOutsideView);
    if (whole)
        window_.swapBuffers();
    else
        window_.presentRegion(glWindowRect(layout_.view, height_));
    const bool afterIdle = loop_.presented(whole);
    session_.writeScreenshotIfRead(screenshot);
    timer_.presented(shownFrame(editor_, renderer_.lastDraw().drawn, afterIdle, !whole));
}

void WindowFrontEnd::relayout() {
    window_.framebufferSize(width_, height_);
    int windowWidth = 0, windowHeight = 0;
    glfwGetWindowSize(window_.window(), &windowWidth, &windowHeight);
    pixelsPerUnit_ = windowWidth > 0 && width_ > 0 ? float(width_) / float(windowWidth) : 1.0f;
    layout_ = layoutWindow(width_, height_, pixelsPerUnit_, editor_.display().panel);
    const PixelBox& view = layout_.view;
    devices_.setPointerArea(glm::vec2(float(view.x), float(view.y)) / pixelsPerUnit_,
                            glm::vec2(float(view.width), float(view.height)) / pixelsPerUnit_);
    if (!view.empty()) editor_.view().setViewport({view.width, view.height});
}

void WindowFrontEnd::refreshHud(bool pictureMoving) {
    const HudPace::Refresh refresh = hudPace_.next(glfwGetTime(), pictureMoving, hud_.idle);
    if (refresh.frameTime) {
        hud_.frameMilliseconds = timer_.stats().medianMilliseconds();
        hud_.framesPerSecond = timer_.stats().framesPerSecond();
    }
    // Every frame: it names the mode just drawn (and changes only with the net or the mode).
    hud_.analysisRange = renderer_.analysisRange();
    if (!refresh.pictureNumbers) return;
    hud_.evaluationMilliseconds = renderer_.evaluationMilliseconds();
    hud_.evaluationIncludesCompile = renderer_.evaluationIncludesCompile();
    hud_.vertices = renderer_.vertexCount();
    hud_.triangles = renderer_.triangleCount();
    hud_.drawLevel = renderer_.lastDraw();
    hud_.adaptive = renderer_.adaptiveDescription();
    hud_.previewLevel = renderer_.previewLevel();
    hud_.probe = renderer_.probe();
}

// The scene into the view (multisampled offscreen and resolved, or straight
// into the window), then the panel beside it and the HUD over it, into the
// window; the HUD's numbers are this frame's draw. The panel is copied in
// when `copyPanel` or when it changed. Returns whether the UI changed the
// window outside the view.
bool WindowFrontEnd::drawWithPanel(bool pictureMoving, bool copyPanel) {
    const PixelBox& view = layout_.view;
    const int viewBottom = glWindowRect(view, height_).y0;  // GL's rows go up
    if (samples_ > 1) {
        if (!multisampled_ || multisampled_->width() != view.width || multisampled_->height() != view.height)
            multisampled_.emplace(OffscreenTargetDesc{"editor frame", view.width, view.height, samples_});
        multisampled_->bind();
        renderer_.draw(editor_);
        multisampled_->blitTo(0, view.x, viewBottom);
    } else {
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        glViewport(view.x, viewBottom, view.width, view.height);
        renderer_.draw(editor_);
    }
    refreshHud(pictureMoving);
    glViewport(0, 0, width_, height_);
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    panel_.draw(editor_, input_.system(), hud_, session_.autosave(), log_, layout_, pixelsPerUnit_);
    ImGui::Render();
    devices_.panelFrameDone();
    return ui_.draw(ImGui::GetDrawData(), width_, height_, layout_.panel, layout_.view, copyPanel);
}

// The final picture is drawn once more, panel included.
Image WindowFrontEnd::lastFrame() {
    relayout();
    if (width_ == 0 || height_ == 0) throw Error("the window is minimised: no screenshot");
    renderer_.prepare(editor_);
    // Twice: auto-sized ImGui windows settle one frame late.
    for (int pass = 0; pass < 2; ++pass) drawWithPanel(false, true);
    return readWindow(width_, height_);
}

int WindowFrontEnd::end() {
    int code = 0;
    try {
        code = session_.finish([this] { return lastFrame(); }, timer_.stats(), panel_.offerPending());
    } catch (const Error& e) {
        log_.error(e.what());
        code = 1;
    }
    imgui_.reset();  // shut down before the report: its GL objects are gone by then
    if (const std::string problems = describeDebugProblems(window_); !problems.empty()) {
        log_.error(problems);
        return 1;
    }
    return code;
}

}  // namespace

int runWindow(Session& session) {
    WindowFrontEnd frontEnd(session);
    return frontEnd.run();
}

}  // namespace donut::editor

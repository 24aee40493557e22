#include "editor/app/editor_session.h"

#include "editor/app/editor_panel.h"
#include "editor/app/editor_renderer.h"
#include "editor/app/ui_layer.h"
#include "editor/core/autosave.h"
#include "editor/core/editor_input.h"
#include "editor/core/frame_stats.h"
#include "render/hud_pace.h"
#include "render/ui_mouse_mask.h"
#include "editor/core/window_layout.h"
#include "render/window_present.h"

#include "engine/error.h"
#include "engine/image.h"
#include "editor/input/editor_actions.h"
#include "input/glfw/glfw_backend.h"
#include "input/input_system.h"
#include "input/input_timeline.h"
#include "input/trace.h"
#include "passes/context/gl_context.h"
#include "passes/context/window_context.h"
#include "passes/device_tuning.h"
#include "passes/offscreen_target.h"

#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <fmt/format.h>
#include <imgui.h>

#include <chrono>
#include <csignal>
#include <functional>
#include <fstream>
#include <memory>
#include <algorithm>
#include <optional>
#include <utility>

namespace donut::editor {

namespace {

// The default framebuffer (or the bound one) as an Image, top row first.
Image readFramebuffer(int width, int height) {
    Image image{width, height, std::vector<std::uint8_t>(std::size_t(width) * std::size_t(height) * 4)};
    std::vector<std::uint8_t> rows(image.rgba.size());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
    const std::size_t stride = std::size_t(width) * 4;
    for (int y = 0; y < height; ++y)
        std::copy_n(rows.data() + std::size_t(height - 1 - y) * stride, stride, image.rgba.data() + std::size_t(y) * stride);
    for (std::size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;
    return image;
}

class ScreenshotNamer {
public:
    std::string next() { return fmt::format("donut-screenshot-{:03d}.png", ++count_); }

private:
    int count_ = 0;
};

bool writeScreenshot(const std::string& path, const Image& image, const Logger& log) {
    try {
        writePng(path, image);
        log.info(fmt::format("wrote {} ({} x {})", path, image.width, image.height));
        return true;
    } catch (const Error& e) {
        log.error(e.what());
        return false;
    }
}

// This frame's layout (the panel docked at the left when shown) and the
// pointer measured in its view, in the window's coordinates (GLFW's, not the
// framebuffer's pixels on a HiDPI screen).
WindowLayout dockPanel(GLFWwindow* window, int width, int height, bool panelShown, input::GlfwInputBackend& devices,
                       float& pixelsPerUnit) {
    int windowWidth = 0, windowHeight = 0;
    glfwGetWindowSize(window, &windowWidth, &windowHeight);
    pixelsPerUnit = windowWidth > 0 && width > 0 ? float(width) / float(windowWidth) : 1.0f;
    const WindowLayout layout = layoutWindow(width, height, pixelsPerUnit, panelShown);
    const PixelBox& view = layout.view;
    devices.setPointerArea(glm::vec2(float(view.x), float(view.y)) / pixelsPerUnit,
                           glm::vec2(float(view.width), float(view.height)) / pixelsPerUnit);
    return layout;
}

// ImGui is initialised without its callbacks: the input backend forwards
// them, by its keyboard-ownership rules.
input::PanelCallbacks imguiCallbacks() {
    return {ImGui_ImplGlfw_KeyCallback,         ImGui_ImplGlfw_CharCallback,
            ImGui_ImplGlfw_MouseButtonCallback, ImGui_ImplGlfw_ScrollCallback,
            ImGui_ImplGlfw_CursorEnterCallback, ImGui_ImplGlfw_WindowFocusCallback,
            [] { return ImGui::GetIO().WantTextInput; }};
}

struct Replay {
    input::TracePlayer player;
    bool done = false;
};

// SIGINT / SIGTERM ask the loop to end after the frame in progress.
volatile std::sig_atomic_t stopRequested = 0;
extern "C" void requestStop(int) { stopRequested = 1; }

class StopSignals {
public:
    StopSignals() {
        stopRequested = 0;
        struct sigaction action {};
        action.sa_handler = requestStop;
        sigemptyset(&action.sa_mask);
        sigaction(SIGINT, &action, &previousInt_);
        sigaction(SIGTERM, &action, &previousTerm_);
    }
    ~StopSignals() {
        sigaction(SIGINT, &previousInt_, nullptr);
        sigaction(SIGTERM, &previousTerm_, nullptr);
    }
    StopSignals(const StopSignals&) = delete;
    StopSignals& operator=(const StopSignals&) = delete;
    bool requested() const { return stopRequested != 0; }

private:
    struct sigaction previousInt_ {};
    struct sigaction previousTerm_ {};
};

// Render on demand: a window with nothing happening sleeps in
// glfwWaitEventsTimeout instead of drawing. Input wakes it; what time alone
// moves (a held nudge or camera key, a stick: InputSystem::continuous), a
// replay and the frames ImGui needs to settle after a change keep it drawing;
// a held key's next repeat or hold (InputSystem::nextDeadline) ends the sleep.
class FramePacer {
public:
    // Frames drawn after the last change: ImGui lays out hover and auto-sized
    // windows a frame late.
    static constexpr int settleFrames = 3;
    // The longest sleep: signals and gamepad state are looked at this often.
    static constexpr double idleWaitSeconds = 0.25;
    static constexpr double gamepadPollSeconds = 1.0 / 60.0;

    void noteActivity() { quietFrames_ = 0; }
    bool shouldDraw() const { return quietFrames_ < settleFrames; }
    // The frame about to be drawn is the last before the window sleeps,
    // unless something (input, a replay, time) keeps it drawing.
    bool lastBeforeIdle() const { return quietFrames_ == settleFrames - 1; }
    void drew() { ++quietFrames_; }
    // Waits for events (at most until `deadline`, a glfwGetTime moment)
    // unless busy; true when it slept.
    bool waitOrPoll(bool busy, bool gamepadsConnected, std::optional<double> deadline) {
        if (busy || shouldDraw()) {
            glfwPollEvents();
            return false;
        }
        double wait = gamepadsConnected ? gamepadPollSeconds : idleWaitSeconds;
        if (deadline) wait = std::clamp(*deadline - glfwGetTime(), 0.0, wait);
        glfwWaitEventsTimeout(wait);
        return true;
    }

private:
    int quietFrames_ = 0;
};

// Interval between presented frames, with the levels in force.
class FrameTimer {
public:
    void presented(const Editor& editor, int drawnLevel, bool afterIdle, bool viewOnly = false) {
        const auto now = std::chrono::steady_clock::now();
        stats_.add({std::chrono::duration<double, std::milli>(now - previous_).count(), editor.levels().level(), drawnLevel,
                    afterIdle, editor.document().netRevision(), viewOnly, editor.display().adaptive});
        previous_ = now;
    }
    void start() { previous_ = std::chrono::steady_clock::now(); }
    const FrameStats& stats() const { return stats_; }

private:
    FrameStats stats_;
    std::chrono::steady_clock::time_point previous_ = std::chrono::steady_clock::now();
};

class Session {
public:
    Session(const SessionDesc& desc, const Logger& log)
        : desc_(desc), log_(log), editor_(desc.net, desc.settings, log),
          input_(editorActions(), desc.bindings), timeline_(input_), autosave_(desc.autosavePath) {
        log.info(fmt::format("bindings: {}", desc.bindings.source));
        driver_.attach(input_, editor_);
        // Every update (one per event, deadline and frame) drives the editor.
        timeline_.setListener([this](const input::InputSnapshot& seen, double time) {
            if (recorder_) {
                recorder_->record(time, seen);
                record_.flush();  // a crash keeps the trace up to the last event
            }
            driver_.apply(input_, editor_);
        });
        if (!desc.replayPath.empty()) {
            replay_.emplace(Replay{input::TracePlayer::load(desc.replayPath)});
            replay_->player.setStep(desc.replayStep);
        }
        if (!desc.recordPath.empty()) {
            record_.open(desc.recordPath);
            if (!record_) throw Error(fmt::format("--record {}: cannot open the file for writing", desc.recordPath));
            recorder_.emplace(record_);
        }
        // A replay never asks: it restores only when told to.
        auto restorable = autosave_.restorable(editor_.net(), log);
        if (restorable && (desc.restoreAutosave)) {
            editor_.replaceNet(std::move(*restorable), "restore autosave");
            restorable.reset();
            log.info(fmt::format("restored the autosave {}", autosave_.path()));
        } else if (restorable && replay_) {
            restorable.reset();
        } else if (restorable) {
            log.info(fmt::format("an autosave ({}) differs from the opened net: the panel offers it", autosave_.path()));
        }
        restorable_ = std::move(restorable);
        autosave_.skip(editor_.document().editRevision());
    }

    int run() { return desc_.headless ? runHeadless() : runWindow(); }

private:
    // One step from the trace (its lines in order, each at its own time) or
    // from the devices (their events since the last step, in order), then an
    // update at the step's time; false once a replay that should exit has
    // ended. `live`: the window's devices (none headless).
    bool step(input::GlfwInputBackend* live, double liveTime) {
        if (replay_ && !replay_->done) {
            if (replay_->player.finished()) {
                replay_->done = true;
                log_.info(fmt::format("replay of {} finished", desc_.replayPath));
                if (desc_.exitAfterReplay || !live) return false;
                liveStart_ = liveTime - replay_->player.time();
            } else {
                if (live) live->discardPending();  // the replay drives the editor, not the user
                timeline_.setFilter({});
                replay_->player.deliverStep(timeline_);
            }
        }
        if (!replay_ || replay_->done) {
            if (!live) return false;
            // At start the loop draws after every step (FramePacer's settle
            // frames): by the third, two frames are on screen and the panel's
            // widgets have their places. Tools that drive the window
            // (tests/editor/xdotool_keys.sh) wait for this.
            if (++liveSteps_ == 3) log_.info("window ready for input");
            const double time = liveTime - liveStart_;
            // Clicks and the wheel the panel takes must not also edit the net
            // (UiMouseMask). The keyboard needs no mask: GlfwInputBackend gives
            // it to the panel only while a text field is being edited.
            timeline_.setFilter([this](input::InputSnapshot& s) { uiMouse_.apply(s.mouse, ImGui::GetIO().WantCaptureMouse); });
            inputArrived_ = live->deliver(timeline_, time, -liveStart_) || inputArrived_;
            timeline_.advance(time);
        }
        autosave_.update(editor_.net(), editor_.document().editRevision(), log_);
        return true;
    }

    bool replaying() const { return replay_ && !replay_->done; }

    // The frame just drawn, when a screenshot was asked for: read before the
    // frame is presented (a swap leaves the back buffer undefined), written
    // after, so that its log line says the frame is on screen.
    std::optional<Image> readScreenshotIfAsked(const std::function<Image()>& read) {
        if (!editor_.takeScreenshotRequest()) return std::nullopt;
        return read();
    }
    void writeScreenshotIfRead(const std::optional<Image>& image) {
        if (image) writeScreenshot(desc_.finalScreenshotPath.empty() ? namer_.next() : desc_.finalScreenshotPath, *image, log_);
    }

    // `offerOpen`: the panel still offers an earlier autosave; keep that file.
    int finish(const std::function<Image()>& lastFrame, const FrameStats& frames, bool offerOpen = false) {
        int code = 0;
        // A drag or a held nudge in progress (a signal came) is kept as an edit.
        editor_.gestures().finishGrab();
        editor_.gestures().endNudge();
        autosave_.update(editor_.net(), editor_.document().editRevision(), log_);
        if (record_.is_open()) record_.flush();
        if (!desc_.finalSavePath.empty() && !editor_.saveAs(desc_.finalSavePath)) code = 1;
        // A clean exit with everything saved needs no restore next time;
        // unsaved edits stay in the autosave to be offered.
        if (!editor_.document().unsavedChanges() && !offerOpen) autosave_.discard(log_);
        if (!desc_.finalScreenshotPath.empty() && !writeScreenshot(desc_.finalScreenshotPath, lastFrame(), log_))
            code = 1;
        if (!desc_.frameStatsPath.empty()) {
            try {
                frames.write(desc_.frameStatsPath);
                log_.info(fmt::format("wrote {} ({} frames, median {:.1f} ms)", desc_.frameStatsPath, frames.frames().size(),
                                      frames.medianMilliseconds()));
            } catch (const Error& e) {
                log_.error(e.what());
                code = 1;
            }
        }
        return code;
    }

    void logStop() const {
        if (signals_.requested()) log_.info("stop requested by a signal: finishing the session");
    }

    int runHeadless() {
        ContextDesc contextDesc;
        contextDesc.debug = desc_.glDebug;
        const auto context = createHeadlessContext(contextDesc, log_);
        const DrawTuning device = drawTuning();
        const Viewport vp = editor_.view().viewport();
        OffscreenTarget target({"editor", vp.width, vp.height, desc_.samples > 0 ? desc_.samples : device.interactiveSamples});
        EditorRenderer renderer(
            {desc_.shaderDir, desc_.bump, desc_.settings.config.background, device.drawEdgePixels, device.editTriangleBudget});
        FrameTimer timer;
        const auto draw = [&] {
            target.bind();
            renderer.draw(editor_);
        };
        const auto frame = [&] {
            draw();
            return target.read();
        };
        log_.info(fmt::format("headless editor on {} ({} x {}, no panel; {})", context->info().renderer, vp.width, vp.height,
                              device.reason));
        // Without frame statistics drawing is only needed for a picture: the
        // replay's state is the point. With them, every step is a frame.
        const bool everyFrame = !desc_.frameStatsPath.empty();
        timer.start();
        while (!signals_.requested() && step(nullptr, 0.0)) {
            renderer.prepare(editor_);
            if (everyFrame) {
                draw();
                glFinish();
                timer.presented(editor_, renderer.lastDraw().drawn, false);
            }
            writeScreenshotIfRead(readScreenshotIfAsked(frame));
        }
        logStop();
        renderer.prepare(editor_);
        const int code = finish(frame, timer.stats());
        if (const std::string problems = describeDebugProblems(*context); !problems.empty()) {
            log_.error(problems);
            return 1;
        }
        return code;
    }

    int runWindow() {
        ContextDesc contextDesc;
        contextDesc.debug = desc_.glDebug;
        contextDesc.width = editor_.view().viewport().width;
        contextDesc.height = editor_.view().viewport().height;
        contextDesc.title = "donut editor";
        WindowContext window(contextDesc, log_);
        const DrawTuning device = drawTuning();
        const int samples = desc_.samples > 0 ? desc_.samples : device.interactiveSamples;
        input::GlfwInputBackend devices(window.window(), log_);
        if (!desc_.gamepadMappingsPath.empty()) devices.loadGamepadMappings(desc_.gamepadMappingsPath);
        EditorRenderer renderer(
            {desc_.shaderDir, desc_.bump, desc_.settings.config.background, device.drawEdgePixels, device.editTriangleBudget});

        IMGUI_CHECKVERSION();
        ImGui::CreateContext();
        ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini left in the working directory
        ImGui::StyleColorsDark();
        ImGui_ImplGlfw_InitForOpenGL(window.window(), false);  // `devices` forwards the callbacks
        devices.setPanel(imguiCallbacks());
        ImGui_ImplOpenGL3_Init("#version 430 core");
        EditorPanel panel(editor_, std::exchange(restorable_, std::nullopt));
        UiLayer ui(desc_.shaderDir);
        log_.info(fmt::format("editor window on {} ({}; {} sample{} per pixel)", window.info().renderer, device.reason,
                              samples, samples == 1 ? "" : "s"));

        FramePacer pacer;
        // What a frame sends to the screen: its view alone while the panel on
        // screen is unchanged, where the device and the window allow it.
        WindowPresent present(device.presentViewOnly && window.canPresentRegion());
        if (device.presentViewOnly)
            log_.info(window.canPresentRegion()
                          ? "frames present their view alone while the panel on screen is unchanged (GLX_MESA_copy_sub_buffer)"
                          : "this window cannot present a region (no GLX_MESA_copy_sub_buffer): every frame is presented whole");
        // A window uncovered or resized needs its picture again, all of it.
        struct WindowEvents {
            FramePacer& pacer;
            WindowPresent& present;
        } windowEvents{pacer, present};
        glfwSetWindowUserPointer(window.window(), &windowEvents);
        glfwSetWindowRefreshCallback(window.window(), [](GLFWwindow* w) {
            auto& events = *static_cast<WindowEvents*>(glfwGetWindowUserPointer(w));
            events.pacer.noteActivity();
            events.present.invalidate();
        });
        const bool liveAfterReplay = !desc_.exitAfterReplay;
        FrameTimer timer;
        HudNumbers hud;
        HudPace hudPace;
        int width = 0, height = 0;
        WindowLayout layout;
        float pixelsPerUnit = 1.0f;  // framebuffer pixels per ImGui unit
        const auto relayout = [&] {
            window.framebufferSize(width, height);
            layout = dockPanel(window.window(), width, height, editor_.display().panel, devices, pixelsPerUnit);
            if (!layout.view.empty()) editor_.view().setViewport({layout.view.width, layout.view.height});
        };
        std::optional<OffscreenTarget> multisampled;  // when the draw tuning multisamples (passes/device_tuning.h)
        const auto readBack = [&] { return readFramebuffer(width, height); };
        // The HUD's numbers: 4 times a second while input moves the picture,
        // at once otherwise (render/hud_pace.h).
        const auto refreshHud = [&](bool pictureMoving) {
            const HudPace::Refresh refresh = hudPace.next(glfwGetTime(), pictureMoving, hud.idle);
            if (refresh.frameTime) {
                hud.frameMilliseconds = timer.stats().medianMilliseconds();
                hud.framesPerSecond = timer.stats().framesPerSecond();
            }
            if (!refresh.pictureNumbers) return;
            hud.evaluationMilliseconds = renderer.evaluationMilliseconds();
            hud.evaluationIncludesCompile = renderer.evaluationIncludesCompile();
            hud.vertices = renderer.vertexCount();
            hud.triangles = renderer.triangleCount();
            hud.drawLevel = renderer.lastDraw();
            hud.adaptive = renderer.adaptiveDescription();
            hud.previewLevel = renderer.previewLevel();
        };
        // The scene into the view (multisampled offscreen and resolved, or
        // straight into the window), then the panel beside it and the HUD
        // over it, into the window; the HUD's numbers are this frame's draw.
        // The panel is copied in when `copyPanel` or when it changed. Returns
        // whether the UI changed the window outside the view.
        const auto drawWithPanel = [&](bool pictureMoving, bool copyPanel) {
            const PixelBox& view = layout.view;
            const int viewBottom = glWindowRect(view, height).y0;  // GL's rows go up
            if (samples > 1) {
                if (!multisampled || multisampled->width() != view.width || multisampled->height() != view.height)
                    multisampled.emplace(OffscreenTargetDesc{"editor frame", view.width, view.height, samples});
                multisampled->bind();
                renderer.draw(editor_);
                multisampled->blitTo(0, view.x, viewBottom);
            } else {
                glBindFramebuffer(GL_FRAMEBUFFER, 0);
                glViewport(view.x, viewBottom, view.width, view.height);
                renderer.draw(editor_);
            }
            refreshHud(pictureMoving);
            glViewport(0, 0, width, height);
            ImGui_ImplOpenGL3_NewFrame();
            ImGui_ImplGlfw_NewFrame();
            ImGui::NewFrame();
            panel.draw(editor_, input_, hud, autosave_, log_, layout, pixelsPerUnit);
            ImGui::Render();
            devices.panelFrameDone();
            return ui.draw(ImGui::GetDrawData(), width, height, layout.panel, layout.view, copyPanel);
        };
        if (!replay_) liveStart_ = glfwGetTime();
        bool slept = false;
        int lastWidth = 0, lastHeight = 0;
        timer.start();
        while (!window.shouldClose() && !signals_.requested()) {
            window.framebufferSize(width, height);
            const bool minimised = width == 0 || height == 0;
            // Minimised: nothing to draw; wait for events instead of spinning.
            const bool busy = !minimised && (replaying() || input_.continuous());
            // The input's clock is glfwGetTime() - liveStart_ (step).
            std::optional<double> deadline = input_.nextDeadline();
            if (deadline) *deadline += liveStart_;
            slept = pacer.waitOrPoll(busy, !input_.snapshot().gamepads.empty(), deadline) || slept;
            relayout();
            if (width != lastWidth || height != lastHeight) {
                pacer.noteActivity();
                present.invalidate();
            }
            lastWidth = width;
            lastHeight = height;
            const bool panelShown = editor_.display().panel;
            if (!step(liveAfterReplay || !replay_ ? &devices : nullptr, glfwGetTime()))
                break;
            if (editor_.display().panel != panelShown) {  // shown or hidden by this step: the view's new shape now
                relayout();
                pacer.noteActivity();
                present.invalidate();
            }
            // A held nudge or camera key changes the picture with no event
            // (X sends no repeats for it under Xvfb): draw while time moves it.
            if (replaying() || input_.continuous() || std::exchange(inputArrived_, false)) pacer.noteActivity();
            renderer.prepare(editor_);
            if (width == 0 || height == 0 || !pacer.shouldDraw()) continue;

            // The last frame before sleeping says so: its numbers stay on screen.
            hud.idle = !replaying() && !input_.continuous() && pacer.lastBeforeIdle();
            const bool changedOutsideView = drawWithPanel(
                inputMovesPicture(replaying(), input_.continuous(), input_.snapshot().mouse),
                present.needsPanel(editor_.screenshotRequested()));
            const std::optional<Image> screenshot = readScreenshotIfAsked(readBack);
            const bool whole = present.presentsWhole(changedOutsideView);
            if (whole)
                window.swapBuffers();
            else
                window.presentRegion(glWindowRect(layout.view, height));
            present.presented(whole);
            writeScreenshotIfRead(screenshot);
            pacer.drew();
            timer.presented(editor_, renderer.lastDraw().drawn, slept, !whole);
            slept = false;
        }
        logStop();
        // The final picture is drawn once more, panel included.
        const auto lastFrame = [&] {
            relayout();
            if (width == 0 || height == 0) throw Error("the window is minimised: no screenshot");
            renderer.prepare(editor_);
            // Twice: auto-sized ImGui windows settle one frame late.
            for (int pass = 0; pass < 2; ++pass) drawWithPanel(false, true);
            return readFramebuffer(width, height);
        };
        int code = 0;
        try {
            code = finish(lastFrame, timer.stats(), panel.offerPending());
        } catch (const Error& e) {
            log_.error(e.what());
            code = 1;
        }
        devices.setPanel({});
        ImGui_ImplOpenGL3_Shutdown();
        ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext();
        if (const std::string problems = describeDebugProblems(window); !problems.empty()) {
            log_.error(problems);
            return 1;
        }
        return code;
    }

    const SessionDesc& desc_;
    const Logger& log_;
    Editor editor_;
    input::InputSystem input_;
    input::InputTimeline timeline_;
    EditorInput driver_;
    Autosave autosave_;
    std::optional<ControlNet> restorable_;
    std::optional<Replay> replay_;
    std::ofstream record_;
    std::optional<input::TraceRecorder> recorder_;
    double liveStart_ = 0.0;
    int liveSteps_ = 0;
    UiMouseMask uiMouse_;
    bool inputArrived_ = false;  // the devices delivered something since the last frame: draw
    ScreenshotNamer namer_;
    StopSignals signals_;
};

}  // namespace

int runSession(const SessionDesc& desc, const Logger& log) {
    Session session(desc, log);
    return session.run();
}

}  // namespace donut::editor

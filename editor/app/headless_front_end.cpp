// The headless front end: the session through EGL into an offscreen target,
// no window and no ImGui (the surface and the overlay only). Without frame
// statistics drawing is only needed for a picture (the replay's state is the
// point); with them, every step is a frame, drawn and finished.
#include "editor/app/editor_renderer.h"
#include "editor/app/frame_timer.h"
#include "editor/app/session.h"

#include "passes/context/gl_context.h"
#include "passes/device_tuning.h"
#include "passes/offscreen_target.h"

#include <fmt/format.h>

namespace donut::editor {

int runHeadless(Session& session) {
    const SessionDesc& desc = session.desc();
    const Logger& log = session.log();
    Editor& editor = session.editor();
    ContextDesc contextDesc;
    contextDesc.debug = desc.glDebug;
    const auto context = createHeadlessContext(contextDesc, log);
    const DrawTuning device = drawTuning();
    const Viewport vp = editor.view().viewport();
    OffscreenTarget target({"editor", vp.width, vp.height, desc.samples > 0 ? desc.samples : device.interactiveSamples});
    EditorRenderer renderer(
        {desc.shaderDir, desc.bump, desc.settings.config.background, device.drawEdgePixels, device.editTriangleBudget});
    FrameTimer timer;
    const auto draw = [&] {
        target.bind();
        renderer.draw(editor);
    };
    const auto frame = [&] {
        draw();
        return target.read();
    };
    log.info(fmt::format("headless editor on {} ({} x {}, no panel; {})", context->info().renderer, vp.width, vp.height,
                         device.reason));
    const bool everyFrame = !desc.frameStatsPath.empty();
    timer.start();
    while (!session.stopRequested() && session.step(nullptr, 0.0)) {
        renderer.prepare(editor);
        if (everyFrame) {
            draw();
            glFinish();
            timer.presented(shownFrame(editor, renderer.lastDraw().drawn, false, false));
        }
        session.writeScreenshotIfRead(session.readScreenshotIfAsked(frame));
    }
    session.logStop();
    renderer.prepare(editor);
    const int code = session.finish(frame, timer.stats());
    if (const std::string problems = describeDebugProblems(*context); !problems.empty()) {
        log.error(problems);
        return 1;
    }
    return code;
}

}  // namespace donut::editor

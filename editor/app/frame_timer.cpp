#include "editor/app/frame_timer.h"

namespace donut::editor {

FrameRecord shownFrame(const Editor& editor, int drawnLevel, bool afterIdle, bool viewOnly) {
    FrameRecord frame;
    frame.level = editor.levels().level();
    frame.drawnLevel = drawnLevel;
    frame.afterIdle = afterIdle;
    frame.netRevision = editor.document().netRevision();
    frame.viewOnly = viewOnly;
    frame.adaptive = editor.display().adaptive;
    return frame;
}

void FrameTimer::presented(FrameRecord frame, Clock::time_point now) {
    frame.milliseconds = std::chrono::duration<double, std::milli>(now - previous_).count();
    stats_.add(frame);
    previous_ = now;
}

}  // namespace donut::editor

#pragma once
// Which part of the window a frame sends to the screen. On a software
// rasteriser under X a frame copies the docked panel's pixels into the
// window (llvmpipe's blitter, about 0.8 ms at 1280 x 720) and the swap sends
// every pixel to the X server; where the device tuning says so
// (DrawTuning::presentViewOnly) and the window can present a region
// (WindowContext::presentRegion), a frame whose panel the screen already
// shows as it is now copies nothing into the panel's part and presents its
// view alone. Whatever may have changed the window outside its view makes
// the next frames whole: one after the UI layer changed there, two after a
// resize, an uncovered window or a new layout. A frame read back (a
// screenshot) has the panel copied into it, since it is read from the frame,
// not from the screen, but is still presented as any other. No GL, no GLFW.
namespace donut {

class WindowPresent {
public:
    explicit WindowPresent(bool viewOnlyPossible) : possible_(viewOnlyPossible) {}

    // The screen's copy of the window may be stale: uncovered, resized, laid
    // out anew. Two whole frames follow: llvmpipe's GLX takes a window's new
    // size at the first draw after a swap, so the first frame after a resize
    // may still be drawn at the size before it (its panel cut and shifted).
    void invalidate() { wholeFramesToCome_ = wholeFramesAfterInvalidate; }
    // Before a frame is drawn: whether the panel must be copied into it even
    // if it did not change (the UI layer copies it when it changed).
    bool needsPanel(bool readBack) const { return !possible_ || wholeFramesToCome_ > 0 || readBack; }
    // After it was drawn: `changedOutsideView`, the UI layer changed pixels
    // outside the view (and so copied the panel). Whole, or the view alone.
    bool presentsWhole(bool changedOutsideView) const {
        return !possible_ || wholeFramesToCome_ > 0 || changedOutsideView;
    }
    // After it was presented.
    void presented(bool whole) {
        if (whole && wholeFramesToCome_ > 0) --wholeFramesToCome_;
    }

    static constexpr int wholeFramesAfterInvalidate = 2;

private:
    bool possible_ = false;
    // Whole frames still to present before the screen shows the panel as
    // the UI layer holds it; the window's first frames count as a resize.
    int wholeFramesToCome_ = wholeFramesAfterInvalidate;
};

}  // namespace donut

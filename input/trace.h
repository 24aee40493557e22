#pragma once
// Input traces: one JSON object per line, each the full state of one device
// at a time (seconds), written when that device changed:
//   {"t": 0.5, "device": "keyboard", "keys": ["left_shift", "tab"]}
//   {"t": 0.5, "device": "mouse", "position": [400, 300], "buttons": ["left"], "scroll": [0, 1], "window": [800, 600]}
//   {"t": 1.0, "device": "gamepad", "id": 0, "event": "connect", "name": "Xbox Controller"}
//   {"t": 1.0, "device": "gamepad", "id": 0, "buttons": ["a"], "left_stick": [0, 0.5], "right_stick": [0, 0], "triggers": [0, 1]}
//   {"t": 2.0, "device": "gamepad", "id": 0, "event": "disconnect"}
// Empty lines and lines starting with '#' are skipped. Omitted fields read
// as released / zero, except a mouse line's position and window, which stay.
#include "input/snapshot.h"

#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

namespace donut::input {

class TraceRecorder {
public:
    explicit TraceRecorder(std::ostream& out) : out_(out) {}
    // `time` since the start of the recording, never decreasing.
    void record(double time, const InputSnapshot& snapshot);

private:
    std::ostream& out_;
    InputSnapshot last_;
    bool first_ = true;
};

// One parsed trace line; what the player applies in order.
struct TraceEvent {
    enum class Kind { keyboard, mouse, gamepad, connect, disconnect } kind = Kind::keyboard;
    double time = 0.0;
    int line = 0;
    KeyboardState keyboard;
    MouseState mouse;
    bool hasPosition = false, hasWindow = false;
    GamepadState gamepad;  // id and name for connect / disconnect
};

class InputTimeline;

// Replays a trace with a fixed time step: step k is the snapshot at k * step
// after every line with t <= k * step is applied. Deterministic: the same
// trace and step give the same snapshots on every machine.
class TracePlayer {
public:
    // Throws donut::Error "NAME:LINE: reason" for a malformed line.
    static TracePlayer parse(std::string_view text, const std::string& name);
    static TracePlayer load(const std::string& path);

    void setStep(double seconds);  // default 1/60 s
    double step() const { return step_; }
    double time() const { return double(stepIndex_) * step_; }  // of the next snapshot
    double duration() const { return events_.empty() ? 0.0 : events_.back().time; }
    bool finished() const { return next_ >= events_.size(); }  // every line has been applied
    InputSnapshot next();  // the snapshot at time(); then advances one step
    // The same step through a timeline: every line inside it in order, each
    // at its own time (a tap shorter than the step fires), then an update at
    // time(); then advances one step.
    void deliverStep(InputTimeline& timeline);

private:
    void applyLine(const TraceEvent& e);  // to state_; its scroll replaces state_'s

    std::vector<TraceEvent> events_;
    std::size_t next_ = 0;
    long stepIndex_ = 0;
    double step_ = 1.0 / 60.0;
    InputSnapshot state_;
};

// Formatting and parsing of single lines (trace_format.cpp).
std::string traceKeyboardLine(double time, const KeyboardState& keyboard);
std::string traceMouseLine(double time, const MouseState& mouse);
std::string traceGamepadLine(double time, const GamepadState& gamepad);
std::string traceConnectLine(double time, const GamepadState& gamepad);
std::string traceDisconnectLine(double time, int id);
// Throws donut::Error with the reason (no line number).
TraceEvent parseTraceLine(std::string_view line);

}  // namespace donut::input

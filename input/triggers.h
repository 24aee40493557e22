#pragma once
// When a binding fires. A trigger sees one boolean per update (is the input
// actuated, after thresholds and hysteresis) and the explicit time.
#include <optional>
#include <string_view>

namespace donut::input {

struct TriggerSpec {
    enum class Type { down, pressed, released, hold, tap, repeat } type = Type::down;
    double duration = 0.5;  // hold: how long before it fires; tap: the longest press that counts
    double delay = 0.4;     // repeat: from the press to the second firing
    double interval = 0.1;  // repeat: between later firings
};

std::string_view toString(TriggerSpec::Type type);

struct TriggerResult {
    bool active = false;  // the binding is driving its action (the action is started/ongoing)
    bool fired = false;   // the action fires this update
};

// down:     active and firing on every update while actuated.
// pressed:  fires on the first actuated update.
// released: active while actuated, fires on the update it is released.
// hold:     fires once when actuated for `duration`; released earlier, the
//           action ends canceled.
// tap:      fires on release if released within `duration`; held longer, it
//           stops being active (canceled) and does not fire.
// repeat:   fires on the press, after `delay` (0: no extra firing at the
//           press), then every `interval`; when an
//           update is late it fires once and keeps the interval's rhythm
//           (InputTimeline never lets it be late: it updates at deadline()).
class TriggerState {
public:
    TriggerResult update(const TriggerSpec& spec, bool actuated, double time);
    void reset() { *this = TriggerState{}; }
    // The next moment at which time alone makes this trigger fire (a repeat
    // or a hold still held); none when only an input change can.
    std::optional<double> deadline(const TriggerSpec& spec) const;

private:
    bool wasActuated_ = false;
    double since_ = 0.0;
    double nextRepeat_ = 0.0;
    double holdAt_ = 0.0;  // stored, so an update at exactly this time fires whatever the rounding
    bool holdFired_ = false;
    bool tapExpired_ = false;
};

// Turns an analog magnitude into actuated / not with two thresholds, so a
// value jittering around one threshold does not flicker.
struct Hysteresis {
    float press = 0.5f;
    float release = 0.5f;
    bool next(bool wasActuated, float magnitude) const {
        return wasActuated ? magnitude >= release && magnitude > 0.0f : magnitude >= press && magnitude > 0.0f;
    }
};

}  // namespace donut::input

#include "input/triggers.h"

#include <cmath>

namespace donut::input {

std::string_view toString(TriggerSpec::Type type) {
    switch (type) {
        case TriggerSpec::Type::down: return "down";
        case TriggerSpec::Type::pressed: return "pressed";
        case TriggerSpec::Type::released: return "released";
        case TriggerSpec::Type::hold: return "hold";
        case TriggerSpec::Type::tap: return "tap";
        case TriggerSpec::Type::repeat: return "repeat";
    }
    return "?";
}

TriggerResult TriggerState::update(const TriggerSpec& spec, bool actuated, double time) {
    const bool pressedNow = actuated && !wasActuated_;
    const bool releasedNow = !actuated && wasActuated_;
    if (pressedNow) {
        since_ = time;
        holdFired_ = false;
        tapExpired_ = false;
        // A zero delay means the press itself: the next firing is an interval on.
        nextRepeat_ = time + (spec.delay > 0.0 ? spec.delay : spec.interval);
        holdAt_ = time + spec.duration;
    }
    TriggerResult r;
    using T = TriggerSpec::Type;
    switch (spec.type) {
        case T::down: r = {actuated, actuated}; break;
        case T::pressed: r = {actuated, pressedNow}; break;
        case T::released: r = {actuated, releasedNow}; break;
        case T::hold:
            r.active = actuated;
            if (actuated && !holdFired_ && time >= holdAt_) r.fired = holdFired_ = true;
            break;
        case T::tap:
            if (actuated && time - since_ > spec.duration) tapExpired_ = true;
            r.active = actuated && !tapExpired_;
            r.fired = releasedNow && !tapExpired_ && time - since_ <= spec.duration;
            break;
        case T::repeat:
            r.active = actuated;
            if (pressedNow) {
                r.fired = true;
            } else if (actuated && time >= nextRepeat_) {
                r.fired = true;
                const double behind = std::floor((time - nextRepeat_) / spec.interval) + 1.0;
                nextRepeat_ += behind * spec.interval;
            }
            break;
    }
    wasActuated_ = actuated;
    return r;
}

std::optional<double> TriggerState::deadline(const TriggerSpec& spec) const {
    if (!wasActuated_) return std::nullopt;
    if (spec.type == TriggerSpec::Type::repeat) return nextRepeat_;
    if (spec.type == TriggerSpec::Type::hold && !holdFired_) return holdAt_;
    // A tap's expiry only ends it (canceled), it never fires: not a deadline.
    return std::nullopt;
}

}  // namespace donut::input

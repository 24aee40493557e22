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
        nextRepeat_ = time + spec.delay;
    }
    TriggerResult r;
    using T = TriggerSpec::Type;
    switch (spec.type) {
        case T::down: r = {actuated, actuated}; break;
        case T::pressed: r = {actuated, pressedNow}; break;
        case T::released: r = {actuated, releasedNow}; break;
        case T::hold:
            r.active = actuated;
            if (actuated && !holdFired_ && time - since_ >= spec.duration) r.fired = holdFired_ = true;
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

}  // namespace donut::input

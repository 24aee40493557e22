#include "input/triggers.h"

#include <catch2/catch.hpp>

#include <vector>

using namespace donut::input;

namespace {

using T = TriggerSpec::Type;

// Feeds (time, actuated) pairs and returns the times it fired.
std::vector<double> firings(const TriggerSpec& spec, const std::vector<std::pair<double, bool>>& inputs) {
    TriggerState state;
    std::vector<double> times;
    for (auto [t, on] : inputs)
        if (state.update(spec, on, t).fired) times.push_back(t);
    return times;
}

std::vector<std::pair<double, bool>> heldFrom(double from, double to, double step, double releaseAt = -1) {
    std::vector<std::pair<double, bool>> v;
    for (int i = 0; from + i * step <= to + 1e-12; ++i) {
        const double t = from + i * step;
        v.push_back({t, releaseAt < 0 || t < releaseAt});
    }
    return v;
}

}  // namespace

TEST_CASE("triggers: down fires on every actuated update pressed once released on release", "[input][triggers]") {
    const std::vector<std::pair<double, bool>> input{{0.0, false}, {0.1, true}, {0.2, true}, {0.3, false}, {0.4, false}};
    CHECK(firings({T::down}, input) == std::vector<double>{0.1, 0.2});
    CHECK(firings({T::pressed}, input) == std::vector<double>{0.1});
    CHECK(firings({T::released}, input) == std::vector<double>{0.3});
    TriggerState released;
    CHECK(released.update({T::released}, true, 0.0).active);
    const auto end = released.update({T::released}, false, 0.1);
    CHECK((end.fired && !end.active));
}

TEST_CASE("triggers: hold fires once at the duration - released early it never fires", "[input][triggers]") {
    TriggerSpec hold{T::hold, 0.5};
    CHECK(firings(hold, heldFrom(0.0, 1.0, 0.1)) == std::vector<double>{0.5});
    CHECK(firings(hold, heldFrom(0.0, 1.0, 0.1, 0.45)).empty());
    // Exactly at the duration counts.
    CHECK(firings(hold, {{1.0, true}, {1.5, true}}) == std::vector<double>{1.5});
    // A second press starts a fresh hold.
    CHECK(firings(hold, {{0.0, true}, {0.6, true}, {0.7, false}, {1.0, true}, {1.4, true}, {1.5, true}}) ==
          std::vector<double>{0.6, 1.5});
    TriggerState state;
    CHECK(state.update(hold, true, 0.0).active);
    CHECK_FALSE(state.update(hold, false, 0.2).active);
}

TEST_CASE("triggers: tap fires on a quick release not on a long press", "[input][triggers]") {
    TriggerSpec tap{T::tap, 0.25};
    CHECK(firings(tap, {{0.0, true}, {0.1, true}, {0.2, false}}) == std::vector<double>{0.2});
    CHECK(firings(tap, {{0.0, true}, {0.25, false}}) == std::vector<double>{0.25});  // exactly the limit
    CHECK(firings(tap, {{0.0, true}, {0.3, true}, {0.4, false}}).empty());
    CHECK(firings(tap, {{0.0, true}, {0.3, false}}).empty());  // released late in one step
    TriggerState state;
    CHECK(state.update(tap, true, 0.0).active);
    CHECK_FALSE(state.update(tap, true, 0.3).active);  // held too long: no longer active although held
}

TEST_CASE("triggers: repeat fires on press after the delay then every interval", "[input][triggers]") {
    // Binary-exact times, so the boundaries are hit exactly.
    TriggerSpec repeat{T::repeat, 0.0, 0.5, 0.125};
    CHECK(firings(repeat, heldFrom(0.0, 0.9375, 0.0625)) == std::vector<double>{0.0, 0.5, 0.625, 0.75, 0.875});
    // Released before the delay: only the press.
    CHECK(firings(repeat, heldFrom(0.0, 0.75, 0.0625, 0.4375)) == std::vector<double>{0.0});
    // Released and pressed again: the delay starts over.
    CHECK(firings(repeat, {{0.0, true}, {0.25, false}, {0.5, true}, {0.75, true}, {1.0, true}}) ==
          std::vector<double>{0.0, 0.5, 1.0});
    // A late update (a frame hitch) fires once and keeps the rhythm: 0.5 .. 0.875
    // were missed, the next due is 1.0.
    CHECK(firings(repeat, {{0.0, true}, {0.9, true}, {0.95, true}, {1.0, true}}) == std::vector<double>{0.0, 0.9, 1.0});
}

TEST_CASE("triggers: hysteresis keeps a jittering analog value from flickering", "[input][triggers]") {
    const Hysteresis h{0.5f, 0.3f};
    bool on = false;
    on = h.next(on, 0.45f);
    CHECK_FALSE(on);
    on = h.next(on, 0.5f);  // exactly the press threshold
    CHECK(on);
    on = h.next(on, 0.35f);  // below press, above release: stays on
    CHECK(on);
    on = h.next(on, 0.3f);  // exactly the release threshold: still on
    CHECK(on);
    on = h.next(on, 0.29f);
    CHECK_FALSE(on);
    on = h.next(on, 0.4f);  // must reach press again
    CHECK_FALSE(on);
    CHECK_FALSE(Hysteresis{0.0f, 0.0f}.next(false, 0.0f));  // zero is never actuated
}

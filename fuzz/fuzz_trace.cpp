// TracePlayer::parse (JSON-lines replay traces) on arbitrary bytes: either a
// player or donut::Error; a player then replays a bounded number of steps.
#include "fuzz_common.h"

#include "input/trace.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace donut;
    try {
        input::TracePlayer player = input::TracePlayer::parse(fuzz::asText(data, size), "fuzz.jsonl");
        // A trace's times may be huge; replay a bounded prefix only.
        for (int step = 0; step < 256 && !player.finished(); ++step) (void)player.next();
    } catch (const Error&) {
    }
    return 0;
}

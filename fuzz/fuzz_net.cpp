// parseNet on arbitrary bytes: either a valid net or donut::Error. A net that
// parses obeys the acceptance rule of docs/nets.md (net_rule.h, written apart
// from the parser's checks: knots, weights, coordinates, extent), has one
// patch per non-empty span, and saves and reads back as exactly the same net;
// the save writes "u", "v" and "weights" only where they are not the default.
#include "fuzz/fuzz_common.h"
#include "fuzz/net_rule.h"

#include "engine/io/net_file.h"

#include <optional>
#include <string>

namespace {

using namespace donut;

bool defaultDirection(const SplineDirection& d) { return d.closure == Closure::periodic && d.knots.empty(); }

void checkParsed(const ControlNet& net) {
    const std::string breach = fuzz::netBreach(net);
    if (!breach.empty()) std::fprintf(stderr, "parsed net breaks the rule: %s\n", breach.c_str());
    fuzz::require(breach.empty(), "the parsed net obeys the acceptance rule");
    fuzz::require(net.patchRows() == fuzz::nonEmptySpanCount(net.uDirection(), net.rows()) &&
                      net.patchCols() == fuzz::nonEmptySpanCount(net.vDirection(), net.cols()),
                  "one patch per non-empty span");
    const std::string saved = formatNet(net);
    fuzz::require((saved.find("\"u\":") != std::string::npos) == !defaultDirection(net.uDirection()),
                  "\"u\" written exactly when not the default");
    fuzz::require((saved.find("\"v\":") != std::string::npos) == !defaultDirection(net.vDirection()),
                  "\"v\" written exactly when not the default");
    fuzz::require((saved.find("\"weights\":") != std::string::npos) == net.rational(),
                  "\"weights\" written exactly when rational");
    fuzz::require(parseNet(saved, "round trip") == net, "save/load round trip");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::optional<ControlNet> net;
    try {
        net = parseNet(fuzz::asText(data, size), "fuzz.json");
    } catch (const Error&) {
        return 0;  // a clear rejection: fine
    }
    checkParsed(*net);
    return 0;
}

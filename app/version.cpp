#include "app/version.h"

#include "donut_version.h"

namespace donut {

std::string packageVersion() { return DONUT_PACKAGE_VERSION; }

std::string versionString() {
    const std::string describe = DONUT_GIT_DESCRIBE;
    return describe.empty() ? packageVersion() : packageVersion() + " (" + describe + ")";
}

}  // namespace donut

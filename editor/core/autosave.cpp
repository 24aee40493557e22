#include "editor/core/autosave.h"

#include "engine/base/error.h"
#include "engine/io/net_file.h"

#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace donut::editor {

std::string defaultAutosavePath() {
    if (const char* state = std::getenv("XDG_STATE_HOME"); state != nullptr && *state != '\0')
        return std::string(state) + "/donut/autosave.json";
    if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0')
        return std::string(home) + "/.local/state/donut/autosave.json";
    return {};
}

void Autosave::update(const ControlNet& net, std::uint64_t revision, const Logger& log) {
    if (path_.empty() || revision == written_ || revision == failed_) return;
    try {
        const std::filesystem::path parent = std::filesystem::path(path_).parent_path();
        std::error_code ignored;
        if (!parent.empty()) std::filesystem::create_directories(parent, ignored);
        saveNet(path_, net);
        written_ = revision;
    } catch (const Error& e) {
        failed_ = revision;
        log.warning(fmt::format("autosave failed: {}", e.what()));
    }
}

std::optional<ControlNet> Autosave::restorable(const ControlNet& opened, const Logger& log) const {
    std::error_code error;
    if (path_.empty() || !std::filesystem::exists(path_, error)) return std::nullopt;
    try {
        ControlNet saved = loadNet(path_);
        if (saved == opened) return std::nullopt;
        return saved;
    } catch (const Error& e) {
        log.warning(fmt::format("ignoring the autosave: {}", e.what()));
        return std::nullopt;
    }
}

void Autosave::discard(const Logger& log) const {
    std::error_code error;
    if (!path_.empty() && std::filesystem::remove(path_, error))
        log.info(fmt::format("autosave {} discarded", path_));
}

}  // namespace donut::editor

#include "editor/core/level_policy.h"

#include <fmt/format.h>

#include <algorithm>

namespace donut::editor {

LevelPolicy::LevelPolicy(int level, int maxLevel, StatusLine& status)
    : status_(status), level_(level), chosen_(level), max_(maxLevel) {
    setMaxLevel(maxLevel);
    setLevel(level);
}

void LevelPolicy::setMaxLevel(int level) {
    max_ = std::max(level, minTessellationLevel);
    // A finer net lowers N; once the net allows it again (an undo of the
    // refinement), N goes back to what was chosen.
    const int next = std::min(chosen_, max_);
    if (next < level_)
        status_.say(LogLevel::warning, fmt::format("N lowered to {}, the maximum for this net", next));
    else if (next > level_ && next == chosen_)
        status_.say(LogLevel::info, fmt::format("N back to {}, as chosen (this net allows it again)", next));
    else if (next > level_)
        status_.say(LogLevel::info, fmt::format("N raised to {}, the maximum for this net ({} chosen)", next, chosen_));
    level_ = next;
}

bool LevelPolicy::setLevel(int level) {
    const int clamped = std::clamp(level, minTessellationLevel, max_);
    if (clamped != level)
        status_.say(LogLevel::info, fmt::format("N = {} is out of range; N stays within {} .. {}", level,
                                                minTessellationLevel, max_));
    if (clamped != level_) status_.say(LogLevel::info, fmt::format("tessellation level N = {}", clamped));
    level_ = chosen_ = clamped;
    return clamped == level;
}

void LevelPolicy::refused(int kept, const std::string& reason) {
    status_.say(LogLevel::warning, fmt::format("N = {} refused: {}; keeping N = {}", level_, reason, kept));
    level_ = chosen_ = kept;
}

}  // namespace donut::editor

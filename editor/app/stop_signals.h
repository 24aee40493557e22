#pragma once
// SIGINT and SIGTERM, while a StopSignals lives, ask the editor's loop to end
// after the frame in progress instead of killing the process: the handler
// only sets a flag, requested() reads it. A new StopSignals starts with no
// request; its end puts back the handlers that were there before it.
#include <csignal>

namespace donut::editor {

class StopSignals {
public:
    StopSignals();
    ~StopSignals();
    StopSignals(const StopSignals&) = delete;
    StopSignals& operator=(const StopSignals&) = delete;

    bool requested() const;

private:
    struct sigaction previousInt_ {};
    struct sigaction previousTerm_ {};
};

}  // namespace donut::editor

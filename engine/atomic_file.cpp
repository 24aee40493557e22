#include "atomic_file.h"

#include "error.h"

#include <fmt/format.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace donut {

namespace {

std::string systemReason() { return std::strerror(errno); }

class TemporaryFile {
public:
    explicit TemporaryFile(const std::string& target) : path_(target + ".tmp-XXXXXX") {
        fd_ = ::mkstemp(path_.data());
        if (fd_ < 0) throw Error(fmt::format("cannot write '{}': {}", target, systemReason()));
    }
    ~TemporaryFile() {
        if (fd_ >= 0) ::close(fd_);
        if (!committed_) ::unlink(path_.c_str());
    }
    TemporaryFile(const TemporaryFile&) = delete;
    TemporaryFile& operator=(const TemporaryFile&) = delete;

    int fd() const { return fd_; }
    const std::string& path() const { return path_; }
    void closeFile() {
        const int fd = fd_;
        fd_ = -1;
        if (::close(fd) != 0) throw Error(fmt::format("cannot write '{}': {}", path_, systemReason()));
    }
    void markCommitted() { committed_ = true; }

private:
    std::string path_;
    int fd_ = -1;
    bool committed_ = false;
};

}  // namespace

void writeFileAtomically(const std::string& path, std::string_view bytes, const AtomicWriteHooks& hooks) {
    streamFileAtomically(path, [bytes](const ByteSink& write) { write(bytes); }, hooks);
}

void streamFileAtomically(const std::string& path, const std::function<void(const ByteSink&)>& produce,
                          const AtomicWriteHooks& hooks) {
    TemporaryFile temp(path);
    if (hooks.afterCreate) hooks.afterCreate(temp.fd(), temp.path());
    produce([&](std::string_view bytes) {
        const char* data = bytes.data();
        std::size_t left = bytes.size();
        while (left > 0) {
            const ssize_t written = ::write(temp.fd(), data, left);
            if (written < 0) {
                if (errno == EINTR) continue;
                throw Error(fmt::format("cannot write '{}': {}", path, systemReason()));
            }
            data += written;
            left -= std::size_t(written);
        }
    });
    if (::fsync(temp.fd()) != 0) throw Error(fmt::format("cannot write '{}': {}", path, systemReason()));
    // mkstemp creates 0600; a saved file should have the usual permissions.
    const mode_t mask = ::umask(0);
    ::umask(mask);
    ::fchmod(temp.fd(), 0666 & ~mask);
    temp.closeFile();
    if (hooks.beforeRename) hooks.beforeRename(temp.path());
    if (::rename(temp.path().c_str(), path.c_str()) != 0)
        throw Error(fmt::format("cannot write '{}': {}", path, systemReason()));
    temp.markCommitted();
}

std::string readFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(fmt::format("cannot read '{}': {}", path, systemReason()));
    std::ostringstream content;
    content << in.rdbuf();
    if (in.bad()) throw Error(fmt::format("cannot read '{}': read error", path));
    return content.str();
}

}  // namespace donut

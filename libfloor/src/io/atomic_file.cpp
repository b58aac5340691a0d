// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/io/atomic_file.hpp>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace libfloor {
namespace {

void setError(std::string* error, const std::string& what, const std::string& path, int errorNumber) {
    if (error) *error = what + " '" + path + "': " + std::strerror(errorNumber);
}

// Unique within the process (counter) and among processes (pid), so concurrent saves of the
// same target never share a temporary file.
std::string temporaryPathFor(const std::string& path) {
    static std::atomic<unsigned long> counter{0};
    return path + ".tmp-" + std::to_string(static_cast<long>(::getpid())) + '-' +
           std::to_string(counter.fetch_add(1));
}

// After the rename the directory entry must reach the disk too, or a crash may bring back the
// old file. Best effort: some file systems do not support syncing a directory.
void syncDirectoryOf(const std::string& path) {
    const std::size_t slash = path.find_last_of('/');
    const std::string directory = slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
    const int fd = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return;
    ::fsync(fd);
    ::close(fd);
}

bool writeAll(int fd, std::string_view bytes) {
    const char* data = bytes.data();
    std::size_t left = bytes.size();
    while (left > 0) {
        const ssize_t written = ::write(fd, data, left);
        if (written < 0) {
            if (errno == EINTR) continue;
            return false;
        }
        data += written;
        left -= static_cast<std::size_t>(written);
    }
    return true;
}

}  // namespace

bool writeFileAtomically(const std::string& path, std::string_view bytes, std::string* error) {
    const std::string temporary = temporaryPathFor(path);
    // O_EXCL: never write through a stale file or symlink of the same name.
    const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd < 0) {
        setError(error, "cannot create a temporary file beside", path, errno);
        return false;
    }
    // Replacing a file keeps its permissions.
    struct stat existing {};
    if (::stat(path.c_str(), &existing) == 0 && S_ISREG(existing.st_mode)) ::fchmod(fd, existing.st_mode & 07777);
    if (!writeAll(fd, bytes) || ::fsync(fd) != 0) {
        const int saved = errno;
        ::close(fd);
        ::unlink(temporary.c_str());
        setError(error, "cannot write", path, saved);
        return false;
    }
    if (::close(fd) != 0) {
        const int saved = errno;
        ::unlink(temporary.c_str());
        setError(error, "cannot write", path, saved);
        return false;
    }
    if (std::rename(temporary.c_str(), path.c_str()) != 0) {
        const int saved = errno;
        ::unlink(temporary.c_str());
        setError(error, "cannot replace", path, saved);
        return false;
    }
    syncDirectoryOf(path);
    return true;
}

std::optional<std::string> readFile(const std::string& path, std::string* error) {
    std::FILE* file = std::fopen(path.c_str(), "rb");
    if (!file) {
        setError(error, "cannot open", path, errno);
        return std::nullopt;
    }
    std::string content;
    char buffer[1 << 16];
    for (;;) {
        const std::size_t got = std::fread(buffer, 1, sizeof buffer, file);
        content.append(buffer, got);
        if (got < sizeof buffer) break;
    }
    const bool failed = std::ferror(file) != 0;
    const int saved = errno;
    std::fclose(file);
    if (failed) {
        setError(error, "cannot read", path, saved);
        return std::nullopt;
    }
    return content;
}

}  // namespace libfloor

// SPDX-License-Identifier: Apache-2.0
#include "tool_output.hpp"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace libfloor::rt::tool {

namespace {

// Unique within the process (counter) and among processes (pid), so two saves of one target
// never share a temporary file.
std::string temporaryPathFor(const std::string& path) {
    static std::atomic<unsigned long> counter{0};
    return path + ".tmp-" + std::to_string(static_cast<long>(::getpid())) + '-' + std::to_string(counter.fetch_add(1));
}

std::string reason(int errorNumber) { return std::strerror(errorNumber); }

bool writeAll(int fd, std::string_view bytes) {
    while (!bytes.empty()) {
        const ssize_t written = ::write(fd, bytes.data(), bytes.size());
        if (written < 0) {
            if (errno == EINTR) continue;
            return false;
        }
        bytes.remove_prefix(static_cast<std::size_t>(written));
    }
    return true;
}

// After the rename the directory entry must reach the disk too, or a crash may bring back the
// old file. Best effort: not every file system can sync a directory.
void syncDirectoryOf(const std::string& path) {
    const std::size_t slash = path.find_last_of('/');
    const std::string directory = slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
    const int fd = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return;
    ::fsync(fd);
    ::close(fd);
}

}  // namespace

bool saveAtomically(const std::string& path, std::string_view text, std::string& error) {
    const std::string temporary = temporaryPathFor(path);
    // O_EXCL: never write through a stale file or a symlink of that name.
    const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd < 0) {
        error = "cannot write " + path + ": cannot create " + temporary + ": " + reason(errno);
        return false;
    }
    // A replaced file keeps its permissions.
    struct stat existing {};
    if (::stat(path.c_str(), &existing) == 0 && S_ISREG(existing.st_mode)) ::fchmod(fd, existing.st_mode & 07777);
    if (!writeAll(fd, text) || ::fsync(fd) != 0) {
        const int saved = errno;
        ::close(fd);
        ::unlink(temporary.c_str());
        error = "cannot write " + path + ": " + reason(saved);
        return false;
    }
    if (::close(fd) != 0) {
        const int saved = errno;
        ::unlink(temporary.c_str());
        error = "cannot write " + path + ": " + reason(saved);
        return false;
    }
    if (std::rename(temporary.c_str(), path.c_str()) != 0) {
        const int saved = errno;
        ::unlink(temporary.c_str());
        error = "cannot replace " + path + ": " + reason(saved);
        return false;
    }
    syncDirectoryOf(path);
    return true;
}

std::string jsonString(std::string_view s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') {
            out += '\\';
            out += c;
        } else if (static_cast<unsigned char>(c) < 0x20) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
            out += buf;
        } else {
            out += c;
        }
    }
    return out + "\"";
}

ExitCode openBundle(const char* me, const std::string& path, BundleFile& file, MapBundle& bundle) {
    if (const Status s = file.open(path); s != Status::Ok) {
        std::fprintf(stderr, "%s: %s: cannot read the bundle (%s)\n", me, path.c_str(), std::string(toString(s)).c_str());
        return exitCodeOf(s);
    }
    if (const Status s = bundle.open(file.bytes()); s != Status::Ok) {
        std::fprintf(stderr, "%s: %s: %s: %s\n", me, path.c_str(), std::string(toString(s)).c_str(), bundle.detail().c_str());
        return exitCodeOf(s);
    }
    return ExitCode::Ok;
}

const std::vector<std::string>& disableChoices() {
    static const std::vector<std::string> choices{"compass", "activity", "barometer", "wifi", "ble", "gps", "recovery",
                                                  "rotation-vector", "wifi-start", "rssi-offset", "floor-evidence"};
    return choices;
}

void applyDisable(const std::vector<std::string>& disabled, LocalizerConfig& config) {
    for (const std::string& d : disabled) {
        if (d == "compass") config.useCompass = false;
        if (d == "activity") config.useActivity = false;
        if (d == "barometer") config.useBarometer = false;
        if (d == "wifi") config.useWifi = false;
        if (d == "ble") config.useBle = false;
        if (d == "gps") config.useGps = false;
        if (d == "recovery") config.recover = false;
        if (d == "rotation-vector") config.useRotationVector = false;
        if (d == "wifi-start") config.wifiInitialization = false;
        if (d == "rssi-offset") config.estimateRssiOffset = false;
        if (d == "floor-evidence") config.useFloorEvidence = false;
    }
}

}  // namespace libfloor::rt::tool

// SPDX-License-Identifier: Apache-2.0
// floor-localize's output files (runtime/tools/floor_localize/tool_output.hpp): written
// atomically with unique temporary names, never through a stale file, permissions kept, no
// leftovers on success or failure; a write that fails midway keeps the old file, and readers
// never see a mix of two writers' output.
#include "tool_output.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

namespace libfloor::rt::tool {
namespace {

namespace fs = std::filesystem;

class ScratchDirectory {
public:
    ScratchDirectory() {
        m_path = fs::temp_directory_path() / ("floor-localize-output-" + std::to_string(::getpid()) + "-" +
                                              ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(m_path);
        fs::create_directories(m_path);
    }
    ~ScratchDirectory() {
        std::error_code ignored;
        fs::remove_all(m_path, ignored);
    }
    std::string file(const std::string& name) const { return (m_path / name).string(); }
    std::vector<std::string> names() const {
        std::vector<std::string> found;
        for (const auto& entry : fs::directory_iterator(m_path)) found.push_back(entry.path().filename().string());
        std::sort(found.begin(), found.end());
        return found;
    }

private:
    fs::path m_path;
};

std::string contents(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

TEST(FloorLocalizeOutput, WritesTheWholeTextAndLeavesNoTemporaryFile) {
    ScratchDirectory dir;
    std::string error;
    const std::string text(100000, 'x');
    ASSERT_TRUE(saveAtomically(dir.file("track.csv"), text, error)) << error;
    EXPECT_EQ(contents(dir.file("track.csv")), text);
    EXPECT_EQ(dir.names(), std::vector<std::string>{"track.csv"});
}

TEST(FloorLocalizeOutput, ReplacesAFileAndKeepsItsPermissions) {
    ScratchDirectory dir;
    const std::string path = dir.file("plot.svg");
    std::ofstream(path) << "old";
    ASSERT_EQ(::chmod(path.c_str(), 0600), 0);
    std::string error;
    ASSERT_TRUE(saveAtomically(path, "new", error)) << error;
    EXPECT_EQ(contents(path), "new");
    struct stat info {};
    ASSERT_EQ(::stat(path.c_str(), &info), 0);
    EXPECT_EQ(info.st_mode & 0777, 0600u);
}

// The old implementation wrote through "<path>.partial": a stale symlink of that name sent the
// output into whatever it pointed at.
TEST(FloorLocalizeOutput, NeverWritesThroughAStaleFileBesideTheTarget) {
    ScratchDirectory dir;
    const std::string victim = dir.file("victim.txt");
    std::ofstream(victim) << "keep me";
    ASSERT_EQ(::symlink(victim.c_str(), dir.file("out.json.partial").c_str()), 0);
    std::string error;
    ASSERT_TRUE(saveAtomically(dir.file("out.json"), "{}", error)) << error;
    EXPECT_EQ(contents(victim), "keep me");
    EXPECT_EQ(contents(dir.file("out.json")), "{}");
}

TEST(FloorLocalizeOutput, AFailedWriteNamesThePathAndLeavesNothing) {
    ScratchDirectory dir;
    const std::string path = dir.file("missing-folder/track.csv");
    std::string error;
    EXPECT_FALSE(saveAtomically(path, "text", error));
    EXPECT_NE(error.find(path), std::string::npos) << error;
    EXPECT_NE(error.find("No such file or directory"), std::string::npos) << error;
    EXPECT_TRUE(dir.names().empty());
}

TEST(FloorLocalizeOutput, ConcurrentSavesOfOneTargetEachLandWhole) {
    ScratchDirectory dir;
    const std::string path = dir.file("shared.txt");
    constexpr int kWriters = 8;
    std::vector<std::thread> writers;
    std::vector<int> ok(kWriters, 0);
    for (int w = 0; w < kWriters; ++w) {
        writers.emplace_back([&, w] {
            std::string error;
            for (int round = 0; round < 20; ++round)
                ok[w] += saveAtomically(path, std::string(50000, static_cast<char>('a' + w)), error) ? 1 : 0;
        });
    }
    for (std::thread& t : writers) t.join();
    for (int w = 0; w < kWriters; ++w) EXPECT_EQ(ok[w], 20);
    const std::string result = contents(path);
    ASSERT_EQ(result.size(), 50000u);
    EXPECT_EQ(result, std::string(50000, result.front()));
    EXPECT_EQ(dir.names(), std::vector<std::string>{"shared.txt"});
}

TEST(FloorLocalizeOutput, AnOutputPathThatIsAFolderIsRefusedAndTheFolderKept) {
    ScratchDirectory dir;
    const std::string path = dir.file("plots");
    fs::create_directories(path);
    std::ofstream(dir.file("plots/old.svg")) << "old";
    std::string error;
    EXPECT_FALSE(saveAtomically(path, "text", error));
    EXPECT_EQ(error, "cannot replace " + path + ": Is a directory");
    EXPECT_TRUE(fs::is_directory(path));
    EXPECT_EQ(contents(dir.file("plots/old.svg")), "old");
    EXPECT_EQ(dir.names(), std::vector<std::string>{"plots"});
}

// A write that fails halfway (here: the file size limit, RLIMIT_FSIZE, set to 64 KiB in a child
// process so the write of 1 MB stops with EFBIG) keeps the old file whole and names the reason.
TEST(FloorLocalizeOutput, AWriteThatFailsMidwayKeepsTheOldFile) {
    ScratchDirectory dir;
    const std::string path = dir.file("track.csv");
    const std::string old(10000, 'o');
    std::ofstream(path) << old;
    const std::string errorFile = dir.file("error.txt");
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        std::signal(SIGXFSZ, SIG_IGN);
        const rlimit limit{64 * 1024, 64 * 1024};
        ::setrlimit(RLIMIT_FSIZE, &limit);
        std::string error;
        const bool saved = saveAtomically(path, std::string(1'000'000, 'n'), error);
        std::ofstream(errorFile) << error;
        std::_Exit(saved ? 0 : 1);
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 1) << "the save should have failed";
    EXPECT_EQ(contents(errorFile), "cannot write " + path + ": File too large");
    EXPECT_EQ(contents(path), old);
    EXPECT_EQ(dir.names(), (std::vector<std::string>{"error.txt", "track.csv"}));
}

// Two processes save one target over and over, each its own letter, while this process reads it:
// every read finds one writer's whole text, never a mix, a short file or no file.
TEST(FloorLocalizeOutput, ConcurrentProcessesNeverLeaveAMixedFile) {
    ScratchDirectory dir;
    const std::string path = dir.file("shared.json");
    constexpr std::size_t kSize = 200000;
    std::string error;
    ASSERT_TRUE(saveAtomically(path, std::string(kSize, 'a'), error)) << error;
    std::vector<pid_t> children;
    for (char letter : {'b', 'c'}) {
        const pid_t child = ::fork();
        ASSERT_GE(child, 0);
        if (child == 0) {
            std::string childError;
            bool ok = true;
            for (int round = 0; round < 40; ++round) ok = saveAtomically(path, std::string(kSize, letter), childError) && ok;
            std::_Exit(ok ? 0 : 1);
        }
        children.push_back(child);
    }
    int reads = 0;
    int mixed = 0;
    std::string seen;
    for (;;) {
        const std::string text = contents(path);
        ++reads;
        if (text.size() != kSize || text != std::string(kSize, text.front())) ++mixed;
        else if (seen.find(text.front()) == std::string::npos) seen += text.front();
        int status = 0;
        bool running = false;
        for (pid_t& child : children) {
            if (child == 0) continue;
            if (::waitpid(child, &status, WNOHANG) == 0) {
                running = true;
                continue;
            }
            EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "a writer failed";
            child = 0;
        }
        if (!running) break;
    }
    EXPECT_EQ(mixed, 0) << "of " << reads << " reads";
    EXPECT_GT(reads, 1);
    const std::string last = contents(path);
    EXPECT_TRUE(last == std::string(kSize, 'b') || last == std::string(kSize, 'c'));
    EXPECT_EQ(dir.names(), std::vector<std::string>{"shared.json"});
}

}  // namespace
}  // namespace libfloor::rt::tool

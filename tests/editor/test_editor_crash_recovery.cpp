// SPDX-License-Identifier: GPL-3.0-or-later
// The real floor-editor process (offscreen), killed with SIGKILL while it is being edited: the
// next start recovers every edit except at most the last 20 s (docs/editor.md, "Editing, undo
// and files"). The edits come from an edit script (--script) at one every 500 ms, so the editor
// never sees a pause and only the autosave's latest-write bound (15 s) can save them.

#include <libfloor/io/floorplan_json.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <spawn.h>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

extern char** environ;

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

constexpr int kEdits = 60;          // one every 500 ms: 30 s of editing, more than the kill needs
constexpr int kKillAfterEdit = 46;  // about 22.5 s after the first edit, in the middle of editing
constexpr double kBoundSeconds = 20.0;

std::string slurp(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

// A child floor-editor with its stdout on a pipe.
class Editor {
public:
    explicit Editor(const std::vector<std::string>& args) {
        int fds[2];
        if (::pipe(fds) != 0) return;
        posix_spawn_file_actions_t actions;
        posix_spawn_file_actions_init(&actions);
        posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
        posix_spawn_file_actions_addclose(&actions, fds[0]);
        std::vector<std::string> all{FLOOR_EDITOR};
        all.insert(all.end(), args.begin(), args.end());
        std::vector<char*> argv;
        for (std::string& a : all) argv.push_back(a.data());
        argv.push_back(nullptr);
        if (posix_spawn(&m_pid, FLOOR_EDITOR, &actions, nullptr, argv.data(), environ) != 0) m_pid = -1;
        posix_spawn_file_actions_destroy(&actions);
        ::close(fds[1]);
        m_out = ::fdopen(fds[0], "r");
    }
    ~Editor() {
        if (m_pid > 0) {
            ::kill(m_pid, SIGKILL);
            ::waitpid(m_pid, nullptr, 0);
        }
        if (m_out) std::fclose(m_out);
    }
    bool started() const { return m_pid > 0 && m_out; }
    // The next "script line <n>: done" on stdout; -1 at the end of the output.
    int nextLineDone() {
        char buffer[256];
        while (std::fgets(buffer, sizeof buffer, m_out)) {
            int line = 0;
            if (std::sscanf(buffer, "script line %d: done", &line) == 1) return line;
        }
        return -1;
    }
    void killHard() {
        ::kill(m_pid, SIGKILL);
        ::waitpid(m_pid, &m_status, 0);
        m_pid = -1;
    }
    // Exit code, or -1 when it did not exit normally.
    int wait() {
        ::waitpid(m_pid, &m_status, 0);
        m_pid = -1;
        return WIFEXITED(m_status) ? WEXITSTATUS(m_status) : -1;
    }
    int status() const { return m_status; }

private:
    pid_t m_pid = -1;
    FILE* m_out = nullptr;
    int m_status = 0;
};

TEST(EditorCrashRecovery, KilledMidEditTheNextStartRecoversAllButTheLast20Seconds) {
    const fs::path dir = fs::path(FLOOR_BINARY_DIR) / "tests/editor/scratch/crash-recovery";
    fs::remove_all(dir);
    fs::create_directories(dir / "runtime");
    fs::permissions(dir / "runtime", fs::perms::owner_all);
    ::setenv("QT_QPA_PLATFORM", "offscreen", 1);
    ::setenv("XDG_RUNTIME_DIR", (dir / "runtime").c_str(), 1);
    const fs::path plan = dir / "plan.floorplan.json";
    fs::copy_file(fs::path(FLOOR_SOURCE_DIR) / "samples/office/office.floorplan.json", plan);
    const std::string original = slurp(plan);
    const fs::path recovery = dir / "recovery";

    // Edit i is script line 2i - 1; a wait follows it.
    {
        std::ofstream script(dir / "edits.txt");
        for (int i = 1; i <= kEdits; ++i)
            script << "add poi F0 name=edit-" << i << " category=desk position=" << 1 + (i % 20) << ',' << 1 + i / 20
                   << "\nwait 500\n";
    }
    std::map<int, Clock::time_point> editDone;
    Clock::time_point killed;
    {
        Editor editor({plan.string(), "--recovery-dir", recovery.string(), "--script", (dir / "edits.txt").string()});
        ASSERT_TRUE(editor.started());
        for (int line; (line = editor.nextLineDone()) >= 0;) {
            if (line % 2 == 1) editDone[(line + 1) / 2] = Clock::now();
            if (editDone.count(kKillAfterEdit)) break;
        }
        ASSERT_EQ(editDone.size(), std::size_t(kKillAfterEdit)) << "the editor stopped early";
        killed = Clock::now();
        editor.killHard();
        ASSERT_TRUE(WIFSIGNALED(editor.status()) && WTERMSIG(editor.status()) == SIGKILL);
    }
    EXPECT_EQ(slurp(plan), original) << "nothing was saved into the document";

    // The next start: the recovery file is newer than the document, --recover restores it; the
    // script saves the result elsewhere (which also removes the recovery file) and quits.
    const fs::path saved = dir / "recovered.floorplan.json";
    std::ofstream(dir / "save.txt") << "save " << saved.string() << "\nquit\n";
    {
        Editor editor({plan.string(), "--recovery-dir", recovery.string(), "--recover", "--script",
                       (dir / "save.txt").string()});
        ASSERT_TRUE(editor.started());
        while (editor.nextLineDone() >= 0) {
        }
        ASSERT_EQ(editor.wait(), 0);
    }
    const libfloor::LoadResult loaded = libfloor::loadFloorplan(saved.string());
    ASSERT_TRUE(loaded.building);
    std::vector<int> recovered;
    for (const auto& floor : loaded.building->floors)
        for (const auto& poi : floor.pois)
            if (poi.name.rfind("edit-", 0) == 0) recovered.push_back(std::stoi(poi.name.substr(5)));
    std::sort(recovered.begin(), recovered.end());
    // The recovered edits are the first ones, none missing between them.
    for (std::size_t i = 0; i < recovered.size(); ++i) ASSERT_EQ(recovered[i], int(i) + 1);
    const int count = int(recovered.size());
    // Every edit older than 20 s at the kill is there; the first one missing is younger.
    for (const auto& [edit, when] : editDone) {
        const double age = std::chrono::duration<double>(killed - when).count();
        if (age > kBoundSeconds) EXPECT_LE(edit, count) << "edit " << edit << ", " << age << " s before the kill, is lost";
    }
    const double lost = count < kKillAfterEdit
                            ? std::chrono::duration<double>(killed - editDone[count + 1]).count()
                            : 0.0;
    std::printf("edits made %d, recovered %d; lost the last %.1f s of editing (bound %.0f s)\n", kKillAfterEdit, count,
                lost, kBoundSeconds);
    EXPECT_GT(count, 0);
    EXPECT_LE(lost, kBoundSeconds);
    EXPECT_TRUE(fs::is_empty(recovery)) << "the save and the clean close remove the recovery file";
}

}  // namespace

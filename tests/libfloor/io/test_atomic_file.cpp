// SPDX-License-Identifier: GPL-3.0-or-later
#include "full_building.hpp"

#include <libfloor/io/atomic_file.hpp>
#include <libfloor/io/floorplan_json.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <unistd.h>

namespace libfloor {
namespace {

namespace fs = std::filesystem;

class AtomicFile : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        m_dir = fs::path(FLOOR_BINARY_DIR) / "test-io-tmp" /
                (std::string(info->name()) + "-" + std::to_string(static_cast<long>(::getpid())));
        fs::remove_all(m_dir);
        fs::create_directories(m_dir);
    }
    void TearDown() override { fs::remove_all(m_dir); }

    std::size_t entries(const fs::path& dir) const {
        return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
    }

    fs::path m_dir;
};

TEST_F(AtomicFile, WritesAndReplaces) {
    const std::string path = (m_dir / "a.txt").string();
    std::string error;
    ASSERT_TRUE(writeFileAtomically(path, "first", &error)) << error;
    EXPECT_EQ(readFile(path), "first");
    ASSERT_TRUE(writeFileAtomically(path, std::string("second\0with nul", 15), &error)) << error;
    EXPECT_EQ(readFile(path), std::string("second\0with nul", 15));
    ASSERT_TRUE(writeFileAtomically(path, "", &error)) << error;
    EXPECT_EQ(readFile(path), "");
    EXPECT_EQ(entries(m_dir), 1u);  // no temporary files left behind
}

TEST_F(AtomicFile, MissingDirectoryFailsCleanly) {
    const std::string path = (m_dir / "no-such-dir" / "a.txt").string();
    std::string error;
    EXPECT_FALSE(writeFileAtomically(path, "x", &error));
    EXPECT_NE(error.find(path), std::string::npos) << error;
    EXPECT_NE(error.find("No such file or directory"), std::string::npos) << error;
    EXPECT_EQ(entries(m_dir), 0u);
}

TEST_F(AtomicFile, FailedReplaceKeepsTheOldFile) {
    // The target is a non-empty directory: rename fails after the temp file was written.
    const fs::path target = m_dir / "target";
    fs::create_directories(target / "inside");
    std::string error;
    EXPECT_FALSE(writeFileAtomically(target.string(), "new", &error));
    EXPECT_NE(error.find(target.string()), std::string::npos) << error;
    EXPECT_TRUE(fs::is_directory(target / "inside"));
    EXPECT_EQ(entries(m_dir), 1u);  // the temporary file was removed
}

TEST_F(AtomicFile, ReadFileReportsMissingFile) {
    std::string error;
    const std::string path = (m_dir / "missing.txt").string();
    EXPECT_FALSE(readFile(path, &error).has_value());
    EXPECT_NE(error.find(path), std::string::npos) << error;
}

TEST_F(AtomicFile, SaveAndLoadFloorplan) {
    const std::string path = (m_dir / "b.floorplan.json").string();
    const Building building = test::makeFullBuilding();
    std::string error;
    ASSERT_TRUE(saveFloorplan(building, path, &error)) << error;
    EXPECT_EQ(readFile(path), serializeFloorplan(building));
    const LoadResult loaded = loadFloorplan(path);
    EXPECT_EQ(loaded.building, building);

    // Saving into a directory that does not exist: an error, the old file untouched.
    EXPECT_FALSE(saveFloorplan(building, (m_dir / "nope" / "b.floorplan.json").string(), &error));
    EXPECT_NE(error.find("nope"), std::string::npos);
    EXPECT_EQ(entries(m_dir), 1u);
    EXPECT_EQ(readFile(path), serializeFloorplan(building));
}

}  // namespace
}  // namespace libfloor

namespace libfloor {
namespace {

TEST(AtomicFilePermissions, ReplacingKeepsTheFileMode) {
    const fs::path dir = fs::path(FLOOR_BINARY_DIR) / "test-io-tmp" / ("mode-" + std::to_string(static_cast<long>(::getpid())));
    fs::create_directories(dir);
    const std::string path = (dir / "m.txt").string();
    ASSERT_TRUE(writeFileAtomically(path, "one"));
    fs::permissions(path, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
    ASSERT_TRUE(writeFileAtomically(path, "two"));
    EXPECT_EQ(fs::status(path).permissions() & fs::perms::all,
              fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
    EXPECT_EQ(readFile(path), "two");
    fs::remove_all(dir);
}

}  // namespace
}  // namespace libfloor

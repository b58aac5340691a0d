// SPDX-License-Identifier: GPL-3.0-or-later
// A DXF drawing as lines (libfloor/import/dxf_lines.hpp), the editor's DXF background: every
// entity on every layer, in metres by $INSUNITS, door blocks placed by their INSERTs.
#include <libfloor/import/dxf_lines.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace libfloor {
namespace {

const std::string kData = FLOOR_SOURCE_DIR "/tests/data/dxf";

bool near(Vec2 a, Vec2 b) { return std::abs(a.x - b.x) < 1e-9 && std::abs(a.y - b.y) < 1e-9; }

bool hasLine(const DxfLineDrawing& d, const std::vector<Vec2>& expected) {
    return std::any_of(d.polylines.begin(), d.polylines.end(), [&](const std::vector<Vec2>& line) {
        return line.size() == expected.size() && std::equal(line.begin(), line.end(), expected.begin(), near);
    });
}

std::vector<std::string> codes(const std::vector<Diagnostic>& diagnostics) {
    std::vector<std::string> found;
    for (const Diagnostic& d : diagnostics) found.push_back(d.code);
    return found;
}

TEST(DxfLines, OfficeInMillimetresComesOutInMetresWithTheDoorBlocksPlaced) {
    const DxfLinesResult read = readDxfLines(kData + "/office-r2000.dxf");
    ASSERT_TRUE(read.drawing);
    EXPECT_TRUE(read.diagnostics.empty()) << codes(read.diagnostics).front();
    const DxfLineDrawing& d = *read.drawing;
    EXPECT_EQ(d.units, "mm");
    EXPECT_TRUE(near(d.min, {0, 0})) << d.min.x << ", " << d.min.y;
    EXPECT_TRUE(near(d.max, {10, 6.05})) << d.max.x << ", " << d.max.y;  // the window outline stands 50 mm out
    // The closed 10 m x 6 m outline, ending on its first corner; the LINE at x = 6 m.
    EXPECT_TRUE(hasLine(d, {{0, 0}, {10, 0}, {10, 6}, {0, 6}, {0, 0}}));
    EXPECT_TRUE(hasLine(d, {{6, 0}, {6, 6}}));
    // Block DOOR900's leaf (0,0)-(0,900) inserted at (2000, 0), and at (6000, 1000) turned 90°.
    EXPECT_TRUE(hasLine(d, {{2, 0}, {2, 0.9}}));
    EXPECT_TRUE(hasLine(d, {{6, 1}, {5.1, 1}}));
}

// Blocks inside blocks, each placed by its INSERT's point, scale and rotation; a block inserted
// inside itself and a block the drawing lacks are left out with a warning each.
TEST(DxfLines, NestedBlocksArePlacedThroughEveryInsert) {
    const DxfLinesResult read = readDxfLines(kData + "/nested-blocks.dxf");
    ASSERT_TRUE(read.drawing);
    const DxfLineDrawing& d = *read.drawing;
    EXPECT_EQ(d.units, "m");
    // LEAF (0,0)-(1,0) in PAIR at (0,0), PAIR at (10,0) x2 turned 90°: (10,0)-(10,2).
    EXPECT_TRUE(hasLine(d, {{10, 0}, {10, 2}}));
    // LEAF turned 90° at (0,1) in PAIR is (0,1)-(0,2); x2 and turned 90° about (10,0): (8,0)-(6,0).
    EXPECT_TRUE(hasLine(d, {{8, 0}, {6, 0}}));
    // LOOP's own line, once.
    EXPECT_TRUE(hasLine(d, {{0, 0}, {0, 3}}));
    EXPECT_EQ(d.polylines.size(), 3u);
    EXPECT_EQ(codes(read.diagnostics), (std::vector<std::string>{"dxf-nested-insert", "dxf-missing-block"}));
    EXPECT_NE(read.diagnostics.front().message.find("inside itself"), std::string::npos) << read.diagnostics.front().message;
    EXPECT_NE(read.diagnostics.back().message.find("'MISSING'"), std::string::npos);
}

TEST(DxfLines, ADrawingWithoutUnitsIsTakenAsMetresWithAWarning) {
    const DxfLinesResult read = readDxfLines(kData + "/no-units.dxf");
    ASSERT_TRUE(read.drawing);
    EXPECT_EQ(read.drawing->units, "");
    ASSERT_EQ(codes(read.diagnostics), std::vector<std::string>{"dxf-units"});
    EXPECT_EQ(read.diagnostics.front().severity, Severity::Warning);
    EXPECT_NE(read.diagnostics.front().message.find("taken as metres"), std::string::npos);
}

TEST(DxfLines, AMissingFileIsAnError) {
    const DxfLinesResult read = readDxfLines(kData + "/no-such-plan.dxf");
    EXPECT_FALSE(read.drawing);
    ASSERT_EQ(codes(read.diagnostics), std::vector<std::string>{"io"});
    EXPECT_EQ(read.diagnostics.front().severity, Severity::Error);
}

}  // namespace
}  // namespace libfloor

// SPDX-License-Identifier: GPL-3.0-or-later
// Golden cases: tests/editor/cases/<case>/{input.floorplan.json, edit.txt, expected.floorplan.json}.
// The script runs through the document and command layer (no widgets); the result must equal
// the expected file byte for byte, undoing every step must give the input back byte for byte,
// and redoing every step the expected file again. FLOOR_UPDATE_GOLDEN=1 rewrites the input in
// canonical form and the expected file from the current result (review the diff!).

#include "core/document.hpp"
#include "core/edit_script.hpp"

#include <libfloor/io/atomic_file.hpp>
#include <libfloor/io/floorplan_json.hpp>

#include <gtest/gtest.h>

#include <QString>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace libfloor;
using namespace libfloor::editor;

namespace {

const fs::path kCases = fs::path(FLOOR_SOURCE_DIR) / "tests/editor/cases";

std::vector<std::string> caseNames() {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(kCases))
        if (entry.is_directory()) names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

std::string read(const fs::path& path) {
    std::string error;
    auto text = readFile(path.string(), &error);
    EXPECT_TRUE(text) << error;
    return text.value_or("");
}

bool updating() { return std::getenv("FLOOR_UPDATE_GOLDEN") != nullptr; }

class EditCase : public testing::TestWithParam<std::string> {};

TEST_P(EditCase, MatchesExpectedAndUndoesToInput) {
    const fs::path dir = kCases / GetParam();
    std::string input = read(dir / "input.floorplan.json");
    LoadResult loaded = parseFloorplan(input);
    ASSERT_TRUE(loaded.building) << "input of case " << GetParam() << " does not load";
    if (updating()) {
        input = serializeFloorplan(*loaded.building);
        ASSERT_TRUE(writeFileAtomically((dir / "input.floorplan.json").string(), input));
    }
    ASSERT_EQ(serializeFloorplan(*loaded.building), input)
        << "input.floorplan.json is not in canonical form; run with FLOOR_UPDATE_GOLDEN=1";

    Document document(std::move(*loaded.building));
    EditScript script(document);
    const QString error = script.run(QString::fromStdString(read(dir / "edit.txt")));
    ASSERT_TRUE(error.isEmpty()) << error.toStdString();
    const std::string result = serializeFloorplan(document.building());
    if (updating()) ASSERT_TRUE(writeFileAtomically((dir / "expected.floorplan.json").string(), result));
    EXPECT_EQ(result, read(dir / "expected.floorplan.json"));
    EXPECT_TRUE(document.isDirty());

    QUndoStack* stack = document.undoStack();
    while (stack->canUndo()) stack->undo();
    EXPECT_EQ(serializeFloorplan(document.building()), input) << "undoing every step must restore the input";
    EXPECT_FALSE(document.isDirty());
    while (stack->canRedo()) stack->redo();
    EXPECT_EQ(serializeFloorplan(document.building()), result) << "redoing every step must give the result again";
}

INSTANTIATE_TEST_SUITE_P(Cases, EditCase, testing::ValuesIn(caseNames()),
                         [](const testing::TestParamInfo<std::string>& info) {
                             std::string name = info.param;
                             for (char& c : name)
                                 if (c == '-') c = '_';
                             return name;
                         });

}  // namespace

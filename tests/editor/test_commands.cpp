// SPDX-License-Identifier: GPL-3.0-or-later
// The command layer beyond the golden cases: merging, dirty state, saving, error messages.

#include "core/clipboard_json.hpp"
#include "core/document.hpp"
#include "core/document_edits.hpp"
#include "core/edit_script.hpp"
#include "core/element_store.hpp"

#include <libfloor/io/atomic_file.hpp>
#include <libfloor/io/floorplan_json.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

namespace fs = std::filesystem;
using namespace libfloor;
using namespace libfloor::editor;

namespace {

Building twoFloors() {
    const fs::path input = fs::path(FLOOR_SOURCE_DIR) / "tests/editor/cases/set-properties/input.floorplan.json";
    LoadResult loaded = loadFloorplan(input.string());
    EXPECT_TRUE(loaded.building);
    return loaded.building.value_or(Building{});
}

fs::path scratchDir(const std::string& name) {
    const fs::path dir = fs::path(FLOOR_BINARY_DIR) / "tests/editor/scratch" / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

TEST(Commands, DragIsOneUndoStepAndTwoDragsAreTwo) {
    Document document(twoFloors());
    EditScript script(document);
    ASSERT_EQ(script.run("drag F0-room-1 1 0 8\ndrag F0-room-1 0 1 5").toStdString(), "");
    EXPECT_EQ(document.undoStack()->count(), 2);
    const auto room = std::get<Room>(findElement(document.building(), "F0-room-1")->value);
    EXPECT_DOUBLE_EQ(room.points[0].x, 1.0);
    EXPECT_DOUBLE_EQ(room.points[0].y, 1.0);
    document.undoStack()->undo();
    const auto afterUndo = std::get<Room>(findElement(document.building(), "F0-room-1")->value);
    EXPECT_DOUBLE_EQ(afterUndo.points[0].x, 1.0);
    EXPECT_DOUBLE_EQ(afterUndo.points[0].y, 0.0);
}

TEST(Commands, MergeableMovesOfOtherElementsStaySeparate) {
    Document document(twoFloors());
    ASSERT_TRUE(moveElements(document, {"F0-wall-1"}, {1, 0}).isEmpty());
    ASSERT_TRUE(moveElements(document, {"F0-wall-2"}, {1, 0}, true).isEmpty());
    EXPECT_EQ(document.undoStack()->count(), 2);
}

TEST(Commands, SaveIsAtomicAndMakesTheDocumentClean) {
    const fs::path dir = scratchDir("save");
    Document document(twoFloors());
    ASSERT_TRUE(setProperty(document, {"F0-wall-1"}, "thickness", "0.4").isEmpty());
    EXPECT_TRUE(document.isDirty());
    QString error;
    const QString path = QString::fromStdString((dir / "saved.floorplan.json").string());
    ASSERT_TRUE(document.save(path, &error)) << error.toStdString();
    EXPECT_FALSE(document.isDirty());
    EXPECT_EQ(document.filePath(), path);
    EXPECT_EQ(readFile(path.toStdString()).value_or(""), serializeFloorplan(document.building()));

    // Undo after a save makes it dirty again; redo returns to the saved state.
    document.undoStack()->undo();
    EXPECT_TRUE(document.isDirty());
    document.undoStack()->redo();
    EXPECT_FALSE(document.isDirty());

    // A save that cannot be written reports the path and leaves the document dirty.
    ASSERT_TRUE(setProperty(document, {"F0-wall-1"}, "thickness", "0.5").isEmpty());
    const QString bad = QString::fromStdString((dir / "missing-folder" / "x.floorplan.json").string());
    EXPECT_FALSE(document.save(bad, &error));
    EXPECT_TRUE(error.contains("missing-folder")) << error.toStdString();
    EXPECT_TRUE(document.isDirty());
    EXPECT_EQ(document.filePath(), path);
}

TEST(Commands, OpenReportsWhyAFileCannotBeRead) {
    const fs::path dir = scratchDir("open");
    ASSERT_TRUE(writeFileAtomically((dir / "broken.floorplan.json").string(), "{ \"formatVersion\": 1, "));
    std::vector<Diagnostic> diagnostics;
    EXPECT_EQ(Document::open(QString::fromStdString((dir / "broken.floorplan.json").string()), &diagnostics), nullptr);
    ASSERT_FALSE(diagnostics.empty());
    EXPECT_EQ(diagnostics.front().code, "json-syntax");
}

TEST(Commands, BadPropertyTextNamesElementAndKeyAndChangesNothing) {
    Document document(twoFloors());
    const QString error = setProperty(document, {"F0-wall-1"}, "thickness", "thick");
    EXPECT_EQ(error.toStdString(), "wall 'F0-wall-1': thickness: 'thick' is not a number");
    EXPECT_EQ(setProperty(document, {"F0-wall-1"}, "thickness", "-1").toStdString(),
              "wall 'F0-wall-1': thickness: must be greater than 0");
    EXPECT_EQ(setProperty(document, {"F0-wall-1"}, "material", "cardboard").toStdString(),
              "wall 'F0-wall-1': material: 'cardboard' is not one of concrete, brick, drywall, wood, glass, "
              "metallized-glass, metal, unknown");
    EXPECT_EQ(setProperty(document, {"F0-wall-1"}, "id", "F0-wall-2").toStdString(),
              "The id 'F0-wall-2' is already used; choose another one.");
    EXPECT_EQ(document.undoStack()->count(), 0);
    EXPECT_FALSE(document.isDirty());
}

TEST(Commands, PasteGivesFreshIdsOnTheTargetFloor) {
    Document document(twoFloors());
    const std::string copied = copyElements(document.building(), "F0", {"F0-wall-1", "F0-room-1", "ap-1"});
    std::vector<std::string> ids;
    ASSERT_TRUE(pasteElements(document, copied, "F1", {0, 0}, &ids).isEmpty());
    EXPECT_EQ(ids, (std::vector<std::string>{"F1-wall-1", "F1-room-1", "ap-2"}));
    const auto wall = std::get<Wall>(findElement(document.building(), "F1-wall-1")->value);
    ASSERT_EQ(wall.doors.size(), 1u);
    EXPECT_EQ(wall.doors[0].id, "F1-door-1");
    EXPECT_EQ(std::get<AccessPoint>(findElement(document.building(), "ap-2")->value).floor, "F1");
    EXPECT_EQ(copiedFromFloor(copied), "F0");
    EXPECT_EQ(copiedFromFloor("not json"), "");
    // Pasting the same again onto F0 does not reuse any id.
    ASSERT_TRUE(pasteElements(document, copied, "F0", {1, 1}, &ids).isEmpty());
    EXPECT_EQ(ids, (std::vector<std::string>{"F0-wall-5", "F0-room-2", "ap-3"}));
    EXPECT_EQ(document.undoStack()->count(), 2);
}

TEST(Commands, PasteRefusesTextThatIsNotCopiedElements) {
    Document document(twoFloors());
    EXPECT_TRUE(pasteElements(document, "hello", "F0", {0, 0}).startsWith("The clipboard does not hold floorplan elements"));
    EXPECT_EQ(pasteElements(document, copyElements(document.building(), "F0", {}), "F0", {0, 0}).toStdString(),
              "The clipboard holds no elements to paste.");
    EXPECT_EQ(pasteElements(document, "{}", "F9", {0, 0}).toStdString(), "There is no floor 'F9' to paste onto.");
    EXPECT_EQ(document.undoStack()->count(), 0);
}

TEST(Commands, ScriptErrorsNameTheLine) {
    Document document(twoFloors());
    EditScript script(document);
    EXPECT_EQ(script.run("# fine\nmove F0-wall-1 1 0\nfrobnicate").toStdString(), "line 3: unknown command 'frobnicate'");
    EXPECT_EQ(script.run("move F0-wall-9 1 0").toStdString(), "line 1: There is no element 'F0-wall-9'.");
    EXPECT_EQ(script.run("add wall F7 start=0,0 end=1,0").toStdString(),
              "line 1: There is no floor 'F7' to add the wall to.");
    EXPECT_EQ(script.run("add wall F0 start=0,0,1").toStdString(),
              "line 1: start: expected 2 numbers separated by commas, got '0,0,1'");
    EXPECT_EQ(script.run("undo 5").toStdString(), "line 1: nothing to undo");
}

TEST(Commands, DiagnosticsFollowTheEdits) {
    Document document(twoFloors());
    auto namesWall = [&] {
        for (const Diagnostic& d : document.diagnostics())
            if (d.elementId == "F0-wall-5") return d.pointer;
        return std::string{};
    };
    EXPECT_EQ(namesWall(), "");
    EditScript script(document);
    ASSERT_EQ(script.run("add wall F0 id=F0-wall-5 start=3,3 end=3,3").toStdString(), "");
    EXPECT_EQ(namesWall(), "/floors/0/walls/4");
    document.undoStack()->undo();
    EXPECT_EQ(namesWall(), "");
}

TEST(Commands, CalibrationNeedsAnUnlockedBackground) {
    Document document(twoFloors());
    EXPECT_EQ(calibrateFloorBackground(document, "F0", {0, 0}, {1, 0}, 2).toStdString(),
              "Floor 'F0' has no background to calibrate.");
    FloorBackground background;
    background.path = "plan.png";
    background.width = 10;
    background.height = 8;
    ASSERT_TRUE(setFloorBackground(document, "F0", background).isEmpty());  // locked by default
    EXPECT_EQ(calibrateFloorBackground(document, "F0", {0, 0}, {1, 0}, 2).toStdString(),
              "The background of floor 'F0' is locked; unlock it (background.locked) to calibrate it.");
    ASSERT_TRUE(setFloorProperty(document, "F0", "background.locked", "false").isEmpty());
    EXPECT_EQ(calibrateFloorBackground(document, "F0", {1, 1}, {1, 1}, 2).toStdString(),
              "Calibration of floor 'F0': the two calibration points coincide; click two points some distance apart");
    ASSERT_TRUE(calibrateFloorBackground(document, "F0", {0, 0}, {1, 0}, 2).isEmpty());
    EXPECT_DOUBLE_EQ(findFloor(document.building(), "F0")->background->width, 20.0);
    EXPECT_EQ(document.undoStack()->count(), 3);
}

TEST(Commands, PlacingABackgroundByGeoreferenceNeedsAPlacedBuildingAndSouthWestNorthEastCorners) {
    Building building = twoFloors();
    building.georeference = {};
    Document document(building);
    FloorBackground background;
    background.path = "site.png";
    background.width = 10;
    background.height = 8;
    background.locked = false;
    ASSERT_TRUE(setFloorBackground(document, "F0", background).isEmpty());
    const GeoPosition southWest{48.2626, 11.6680};
    const GeoPosition northEast{48.2629, 11.6686};
    EXPECT_EQ(placeFloorBackgroundByGeoreference(document, "F0", southWest, northEast).toStdString(),
              "Placing the background of floor 'F0': the building is not georeferenced; set its georeference origin "
              "first (building properties, with nothing selected) or calibrate the background by two points");
    ASSERT_TRUE(setBuildingProperty(document, "georeference.origin.latitude", "48.2627").isEmpty());
    ASSERT_TRUE(setBuildingProperty(document, "georeference.origin.longitude", "11.6683").isEmpty());
    EXPECT_EQ(placeFloorBackgroundByGeoreference(document, "F0", northEast, southWest).toStdString(),
              "Placing the background of floor 'F0': the north-east corner (48.2626, 11.668) must lie north and east "
              "of the south-west corner (48.2629, 11.6686)");
    EXPECT_EQ(placeFloorBackgroundByGeoreference(document, "F0", {95, 11.6}, northEast).toStdString(),
              "Placing the background of floor 'F0': corners must be latitude, longitude in degrees (|latitude| <= 90, "
              "|longitude| <= 180), not 95, 11.6 and 48.2629, 11.6686");
    const int steps = document.undoStack()->count();
    ASSERT_TRUE(placeFloorBackgroundByGeoreference(document, "F0", southWest, northEast).isEmpty());
    EXPECT_EQ(document.undoStack()->count(), steps + 1);
    const FloorBackground& placed = *findFloor(document.building(), "F0")->background;
    // 0.0003° of longitude at 48.26° N is 22.27 m, 0.0003° of latitude 33.36 m (WGS-84).
    EXPECT_NEAR(placed.width, 44.55, 0.01);
    EXPECT_NEAR(placed.height, 33.36, 0.01);
    EXPECT_NEAR(placed.rotationDeg, 0.0, 1e-12);
    // The south-west corner is 0.0001° south and 0.0003° west of the origin.
    EXPECT_NEAR(placed.position.x, -22.27, 0.01);
    EXPECT_NEAR(placed.position.y, -11.12, 0.01);
    document.undoStack()->undo();
    EXPECT_EQ(*findFloor(document.building(), "F0")->background, background);
}

TEST(Commands, BackgroundDragIsRefusedWhileLockedAndIsOneUndoStep) {
    Document document(twoFloors());
    FloorBackground background;
    background.path = "plan.png";
    background.width = 10;
    background.height = 8;
    ASSERT_TRUE(setFloorBackground(document, "F0", background).isEmpty());
    EXPECT_EQ(moveFloorBackground(document, "F0", {1, 0}).toStdString(),
              "The background of floor 'F0' is locked; unlock it (background.locked) to move it.");
    EXPECT_EQ(rotateFloorBackground(document, "F0", 90, {5, 4}).toStdString(),
              "The background of floor 'F0' is locked; unlock it (background.locked) to move it.");
    ASSERT_TRUE(setFloorProperty(document, "F0", "background.locked", "false").isEmpty());
    ASSERT_EQ(document.undoStack()->count(), 2);
    ASSERT_TRUE(moveFloorBackground(document, "F0", {1, 0}, false).isEmpty());
    ASSERT_TRUE(moveFloorBackground(document, "F0", {1, 2}, true).isEmpty());
    EXPECT_EQ(document.undoStack()->count(), 3);
    EXPECT_EQ(findFloor(document.building(), "F0")->background->position, (Vec2{2, 2}));
    // A quarter turn about the image centre (7, 6) takes the corner (2, 2) to (11, 1).
    ASSERT_TRUE(rotateFloorBackground(document, "F0", 45, {7, 6}, false).isEmpty());
    ASSERT_TRUE(rotateFloorBackground(document, "F0", 45, {7, 6}, true).isEmpty());
    EXPECT_EQ(document.undoStack()->count(), 4);
    const FloorBackground& turned = *findFloor(document.building(), "F0")->background;
    EXPECT_NEAR(turned.position.x, 11.0, 1e-9);
    EXPECT_NEAR(turned.position.y, 1.0, 1e-9);
    EXPECT_DOUBLE_EQ(turned.rotationDeg, 90.0);
    document.undoStack()->undo();
    document.undoStack()->undo();
    EXPECT_EQ(findFloor(document.building(), "F0")->background->position, (Vec2{0, 0}));
    EXPECT_EQ(moveFloorBackground(document, "F1", {1, 0}).toStdString(), "Floor 'F1' has no background to move.");
}

TEST(Commands, BuildingPropertiesChangeThroughUndoableCommands) {
    Document document(twoFloors());
    EXPECT_EQ(setBuildingProperty(document, "georeference.origin.longitude", "200").toStdString(),
              "building: georeference.origin.longitude: must be between -180 and 180");
    EXPECT_EQ(setBuildingProperty(document, "floors", "1").toStdString(), "building: a building has no property 'floors'");
    EXPECT_EQ(document.undoStack()->count(), 0);
    ASSERT_TRUE(setBuildingProperty(document, "georeference.origin.latitude", "47.5").isEmpty());
    ASSERT_TRUE(setBuildingProperty(document, "northAngle", "15").isEmpty());
    ASSERT_TRUE(document.building().georeference.origin);
    EXPECT_EQ(document.building().georeference.origin->latitude, 47.5);
    EXPECT_EQ(document.building().northAngleDeg, 15.0);
    EXPECT_EQ(document.undoStack()->count(), 2);
    document.undoStack()->undo();
    document.undoStack()->undo();
    EXPECT_FALSE(document.building().georeference.origin);
}

TEST(Commands, RemovingAFloorAndUndoingRestoresItsElements) {
    Document document(twoFloors());
    const std::string before = serializeFloorplan(document.building());
    ASSERT_TRUE(removeFloor(document, "F0").isEmpty());
    EXPECT_FALSE(findElement(document.building(), "F0-wall-1"));
    document.undoStack()->undo();
    EXPECT_EQ(serializeFloorplan(document.building()), before);
    EXPECT_EQ(removeFloor(document, "F5").toStdString(), "There is no floor 'F5'.");
}

Building surveyedBuilding() {
    const fs::path input = fs::path(FLOOR_SOURCE_DIR) / "tests/editor/cases/rename-floor/input.floorplan.json";
    LoadResult loaded = loadFloorplan(input.string());
    EXPECT_TRUE(loaded.building);
    return loaded.building.value_or(Building{});
}

TEST(Commands, FloorRenamesAreRefusedForBadIdsAndChangeNothing) {
    Document document(surveyedBuilding());
    const std::string before = serializeFloorplan(document.building());
    EXPECT_EQ(renameFloor(document, "F1", "").toStdString(), "Floor 'F1' cannot be renamed to '': an id must not be empty.");
    EXPECT_EQ(renameFloor(document, "F1", "  ").toStdString(), "Floor 'F1' cannot be renamed to '  ': an id must not be empty.");
    EXPECT_EQ(renameFloor(document, "F1", "F0").toStdString(),
              "Floor 'F1' cannot be renamed to 'F0': the id is already used; choose another one.");
    EXPECT_EQ(renameFloor(document, "F1", "walk-1").toStdString(),
              "Floor 'F1' cannot be renamed to 'walk-1': the id is already used; choose another one.");
    EXPECT_EQ(renameFloor(document, "F1", "L\t1").toStdString(),
              "Floor 'F1' cannot be renamed to 'L\t1': an id must not hold control characters (tabs, line breaks).");
    EXPECT_EQ(renameFloor(document, "F1", "L\xff").toStdString().substr(0, 29), "Floor 'F1' cannot be renamed ");
    EXPECT_TRUE(renameFloor(document, "F1", "L\xff").endsWith(QStringLiteral("the id is not valid UTF-8.")));
    EXPECT_EQ(renameFloor(document, "F9", "L9").toStdString(), "There is no floor 'F9'.");
    EXPECT_TRUE(renameFloor(document, "F1", "F1").isEmpty()) << "the same id is no change";
    // Through the floor properties (the floors panel's "id" row) the same rules apply.
    EXPECT_EQ(setFloorProperty(document, "F1", "id", "F0").toStdString(),
              "Floor 'F1' cannot be renamed to 'F0': the id is already used; choose another one.");
    EXPECT_EQ(document.undoStack()->count(), 0);
    EXPECT_EQ(serializeFloorplan(document.building()), before);
}

TEST(Commands, FloorRenameRefusesToMergeTwoPerFloorOffsets) {
    Building building = surveyedBuilding();
    // A stale offset for a floor that does not exist yet: renaming F1 to it would merge two values.
    building.accessPoints[0].models[2].perFloorOffset["L1"] = -3.0;
    Document document(std::move(building));
    EXPECT_EQ(renameFloor(document, "F1", "L1").toStdString(),
              "Floor 'F1' cannot be renamed to 'L1': model 3 ('ldc-per-floor') of access point 'ap-1' already has a "
              "per-floor offset for 'L1'; remove one of the two offsets first.");
    EXPECT_EQ(document.undoStack()->count(), 0);
}

TEST(Commands, FloorRenameUndoRestoresDanglingReferencesExactly) {
    Building building = surveyedBuilding();
    // A reference that already names the new id (no such floor yet) must not be renamed back on undo.
    building.beacons[0].floor = "L1";
    Document document(std::move(building));
    const std::string before = serializeFloorplan(document.building());
    ASSERT_TRUE(renameFloor(document, "F1", "L1").isEmpty());
    EXPECT_EQ(document.undoStack()->count(), 1);
    EXPECT_TRUE(findFloor(document.building(), "L1"));
    EXPECT_EQ(document.building().stairs[0].upperFloor, "L1");
    EXPECT_EQ(document.building().walks[1].floor, "L1");
    EXPECT_TRUE(findElement(document.building(), "F1-wall-1")) << "element ids keep their names";
    document.undoStack()->undo();
    EXPECT_EQ(serializeFloorplan(document.building()), before);
    EXPECT_EQ(document.building().beacons[0].floor, "L1");
}

TEST(Commands, WalksAreElementsThatMoveCopyAndDeleteWithTheirScans) {
    Document document(surveyedBuilding());
    const ReferenceWalk original = document.building().walks[0];
    const auto placed = findElement(document.building(), "walk-1");
    ASSERT_TRUE(placed);
    EXPECT_EQ(kindOf(placed->value), ElementKind::Walk);
    EXPECT_EQ(floorOfElement(document.building(), placed->value), "F0");
    const auto onF0 = elementsOnFloor(document.building(), "F0");
    EXPECT_NE(std::find(onF0.begin(), onF0.end(), "walk-1"), onF0.end());

    ASSERT_TRUE(moveElements(document, {"walk-1"}, {1, -0.5}).isEmpty());
    const ReferenceWalk& moved = document.building().walks[0];
    ASSERT_EQ(moved.waypoints.size(), original.waypoints.size());
    for (std::size_t i = 0; i < moved.waypoints.size(); ++i) {
        EXPECT_EQ(moved.waypoints[i].timeMs, original.waypoints[i].timeMs);
        EXPECT_EQ(moved.waypoints[i].position, (original.waypoints[i].position + Vec2{1, -0.5}));
    }
    EXPECT_EQ(moved.scans, original.scans);

    std::vector<std::string> pasted;
    const std::string copied = copyElements(document.building(), "F0", {"walk-1"});
    ASSERT_TRUE(pasteElements(document, copied, "F1", {0, 0}, &pasted).isEmpty());
    ASSERT_EQ(pasted, (std::vector<std::string>{"walk-3"}));
    const ReferenceWalk& copy = document.building().walks.back();
    EXPECT_EQ(copy.floor, "F1");
    EXPECT_EQ(copy.scans, original.scans);

    ASSERT_TRUE(removeElements(document, {"walk-1"}).isEmpty());
    EXPECT_FALSE(findElement(document.building(), "walk-1"));
    document.undoStack()->undo();
    EXPECT_EQ(document.building().walks[0].id, "walk-1");
    EXPECT_EQ(document.building().walks[0].scans, original.scans);
}

}  // namespace

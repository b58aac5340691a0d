// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/io/floorplan_json.hpp>

#include <gtest/gtest.h>

#include <algorithm>

namespace libfloor {
namespace {

std::string describe(const std::vector<Diagnostic>& diagnostics) {
    std::string out;
    for (const Diagnostic& d : diagnostics) out += formatDiagnostic(d, "<text>") + '\n';
    return out;
}

const Diagnostic* findAt(const LoadResult& result, const std::string& pointer) {
    const auto it = std::find_if(result.diagnostics.begin(), result.diagnostics.end(),
                                 [&](const Diagnostic& d) { return d.pointer == pointer; });
    return it == result.diagnostics.end() ? nullptr : &*it;
}

// A document with one wall whose JSON text is `wall`.
std::string withWall(const std::string& wall) {
    return R"({"formatVersion": 1, "id": "b", "floors": [{"id": "f0", "walls": [)" + wall + "]}]}";
}

TEST(FloorplanErrors, SyntaxErrorHasLineAndColumn) {
    const LoadResult result = parseFloorplan("{\n  \"formatVersion\": 1,\n  \"id\": x\n}\n");
    EXPECT_FALSE(result.building);
    ASSERT_EQ(result.diagnostics.size(), 1u) << describe(result.diagnostics);
    const Diagnostic& d = result.diagnostics[0];
    EXPECT_EQ(d.code, "json-syntax");
    EXPECT_EQ(d.severity, Severity::Error);
    EXPECT_EQ(d.line, 3);
    EXPECT_EQ(d.column, 9);
    EXPECT_NE(d.message.find("invalid literal"), std::string::npos) << d.message;
}

TEST(FloorplanErrors, SyntaxColumnCountsCharactersNotBytes) {
    // "é" is two bytes but one column; the "}" after the stray comma sits in column 14.
    const LoadResult result = parseFloorplan("{\"name\": \"é\",}");
    ASSERT_EQ(result.diagnostics.size(), 1u) << describe(result.diagnostics);
    EXPECT_EQ(result.diagnostics[0].line, 1);
    EXPECT_EQ(result.diagnostics[0].column, 14);
}

TEST(FloorplanErrors, EmptyAndTruncatedInput) {
    for (const char* text : {"", "   ", "{", "{\"formatVersion\": 1, \"id\": \"b\"", "[", "nul"}) {
        const LoadResult result = parseFloorplan(text);
        EXPECT_FALSE(result.building) << text;
        ASSERT_EQ(result.diagnostics.size(), 1u) << text;
        EXPECT_EQ(result.diagnostics[0].code, "json-syntax") << text;
        EXPECT_GE(result.diagnostics[0].line, 1) << text;
    }
}

TEST(FloorplanErrors, UnknownKeyGetsHint) {
    const LoadResult result = parseFloorplan(withWall(R"({"id": "w3", "start": [0, 0], "end": [1, 0], "tickness": 0.3})"));
    EXPECT_FALSE(result.building);
    ASSERT_EQ(result.diagnostics.size(), 1u) << describe(result.diagnostics);
    const Diagnostic& d = result.diagnostics[0];
    EXPECT_EQ(d.code, "schema");
    EXPECT_EQ(d.elementId, "w3");
    EXPECT_EQ(d.pointer, "/floors/0/walls/0/tickness");
    EXPECT_NE(d.message.find("tickness"), std::string::npos);
    EXPECT_EQ(d.hint, "did you mean 'thickness'?");
}

TEST(FloorplanErrors, UnknownKeyFarFromAnyListsAllowedKeys) {
    const LoadResult result = parseFloorplan(R"({"formatVersion": 1, "id": "b", "colour/scheme": "red"})");
    ASSERT_EQ(result.diagnostics.size(), 1u) << describe(result.diagnostics);
    EXPECT_EQ(result.diagnostics[0].pointer, "/colour~1scheme");
    EXPECT_NE(result.diagnostics[0].hint.find("'northAngleDeg'"), std::string::npos) << result.diagnostics[0].hint;
}

TEST(FloorplanErrors, BadEnumNameListsAllowedNames) {
    const LoadResult result = parseFloorplan(withWall(R"({"id": "w1", "start": [0, 0], "end": [1, 0], "material": "brik"})"));
    EXPECT_FALSE(result.building);
    ASSERT_EQ(result.diagnostics.size(), 1u) << describe(result.diagnostics);
    const Diagnostic& d = result.diagnostics[0];
    EXPECT_EQ(d.pointer, "/floors/0/walls/0/material");
    EXPECT_EQ(d.elementId, "w1");
    EXPECT_NE(d.hint.find("did you mean 'brick'?"), std::string::npos) << d.hint;
    EXPECT_NE(d.hint.find("'metallized-glass'"), std::string::npos) << d.hint;
}

TEST(FloorplanErrors, WrongTypesAreAllReported) {
    const LoadResult result = parseFloorplan(
        withWall(R"({"id": "w1", "start": [0, "zero"], "end": [1, 0, 2], "thickness": "thick", "doors": {}})"));
    EXPECT_FALSE(result.building);
    EXPECT_EQ(result.diagnostics.size(), 4u) << describe(result.diagnostics);
    for (const char* pointer : {"/floors/0/walls/0/start/1", "/floors/0/walls/0/end", "/floors/0/walls/0/thickness",
                                "/floors/0/walls/0/doors"}) {
        const Diagnostic* d = findAt(result, pointer);
        ASSERT_NE(d, nullptr) << pointer << '\n' << describe(result.diagnostics);
        EXPECT_EQ(d->code, "schema");
        EXPECT_EQ(d->elementId, "w1");
    }
    EXPECT_NE(findAt(result, "/floors/0/walls/0/thickness")->message.find("expected a number, found a string"),
              std::string::npos);
}

TEST(FloorplanErrors, MissingIdNamesTheEnclosingElement) {
    const LoadResult result = parseFloorplan(withWall(R"({"start": [0, 0], "end": [1, 0]})"));
    EXPECT_FALSE(result.building);
    ASSERT_EQ(result.diagnostics.size(), 1u) << describe(result.diagnostics);
    const Diagnostic& d = result.diagnostics[0];
    EXPECT_EQ(d.pointer, "/floors/0/walls/0");
    EXPECT_EQ(d.elementId, "f0");
    EXPECT_NE(d.message.find("\"id\""), std::string::npos) << d.message;
}

TEST(FloorplanErrors, EmptyIdAndMissingGeometry) {
    const LoadResult result = parseFloorplan(withWall(R"({"id": "", "start": [0, 0]})"));
    EXPECT_EQ(result.diagnostics.size(), 2u) << describe(result.diagnostics);
    EXPECT_NE(findAt(result, "/floors/0/walls/0/id"), nullptr);
    EXPECT_NE(findAt(result, "/floors/0/walls/0"), nullptr);  // no "end"
}

TEST(FloorplanErrors, PolygonNeedsThreePoints) {
    const LoadResult result = parseFloorplan(
        R"({"formatVersion": 1, "id": "b", "floors": [{"id": "f0", "rooms": [{"id": "r1", "points": [[0, 0], [1, 0]]}]}]})");
    EXPECT_FALSE(result.building);
    ASSERT_EQ(result.diagnostics.size(), 1u) << describe(result.diagnostics);
    EXPECT_EQ(result.diagnostics[0].pointer, "/floors/0/rooms/0/points");
    EXPECT_EQ(result.diagnostics[0].elementId, "r1");
}

TEST(FloorplanErrors, NewerVersionIsRefused) {
    const LoadResult result = parseFloorplan(R"({"formatVersion": 2, "id": "b", "somethingNew": true})");
    EXPECT_FALSE(result.building);
    ASSERT_EQ(result.diagnostics.size(), 1u) << describe(result.diagnostics);
    const Diagnostic& d = result.diagnostics[0];
    EXPECT_EQ(d.code, "unsupported-version");
    EXPECT_EQ(d.pointer, "/formatVersion");
    EXPECT_NE(d.message.find("version 2"), std::string::npos) << d.message;
    EXPECT_NE(d.message.find("reads version 1"), std::string::npos) << d.message;
    EXPECT_NE(d.hint.find("upgrade"), std::string::npos) << d.hint;
}

TEST(FloorplanErrors, MissingOrBadVersion) {
    for (const char* text : {R"({"id": "b"})", R"({"formatVersion": "1", "id": "b"})",
                             R"({"formatVersion": 1.5, "id": "b"})", R"({"formatVersion": 0, "id": "b"})",
                             R"({"formatVersion": -3, "id": "b"})", R"({"formatVersion": 99999999999999999999, "id": "b"})",
                             R"([1, 2])", R"("text")"}) {
        const LoadResult result = parseFloorplan(text);
        EXPECT_FALSE(result.building) << text;
        ASSERT_EQ(result.diagnostics.size(), 1u) << text << '\n' << describe(result.diagnostics);
        EXPECT_EQ(result.diagnostics[0].severity, Severity::Error);
    }
}

TEST(FloorplanErrors, HugeNumberIsNotFinite) {
    const LoadResult result = parseFloorplan(withWall(R"({"id": "w7", "start": [0, 1e999], "end": [1, 0]})"));
    EXPECT_FALSE(result.building);
    ASSERT_EQ(result.diagnostics.size(), 1u) << describe(result.diagnostics);
    const Diagnostic& d = result.diagnostics[0];
    EXPECT_EQ(d.code, "schema");
    EXPECT_EQ(d.pointer, "/floors/0/walls/0/start/1");
    EXPECT_EQ(d.elementId, "w7");
    EXPECT_NE(d.message.find("finite"), std::string::npos) << d.message;
}

TEST(FloorplanErrors, IntegerOutOfRange) {
    const LoadResult result = parseFloorplan(
        R"({"formatVersion": 1, "id": "b", "beacons": [{"id": "bc", "floor": "f", "position": [0, 0, 0],
            "major": 70000, "minor": 3000000000}]})");
    EXPECT_FALSE(result.building);
    EXPECT_EQ(result.diagnostics.size(), 2u) << describe(result.diagnostics);
    EXPECT_NE(findAt(result, "/beacons/0/major"), nullptr) << describe(result.diagnostics);
    EXPECT_NE(findAt(result, "/beacons/0/minor"), nullptr) << describe(result.diagnostics);
}

TEST(FloorplanErrors, InvalidUtf8IsADiagnostic) {
    const LoadResult result = parseFloorplan("{\"formatVersion\": 1, \"id\": \"b\", \"name\": \"caf\xC3\"}");
    EXPECT_FALSE(result.building);
    ASSERT_EQ(result.diagnostics.size(), 1u) << describe(result.diagnostics);
    EXPECT_EQ(result.diagnostics[0].code, "json-syntax");
    EXPECT_EQ(result.diagnostics[0].line, 1);
    EXPECT_NE(result.diagnostics[0].message.find("UTF-8"), std::string::npos) << result.diagnostics[0].message;
}

TEST(FloorplanErrors, DuplicateKeyIsAnError) {
    const LoadResult result = parseFloorplan(R"({"formatVersion": 1, "id": "b", "name": "one", "name": "two"})");
    EXPECT_FALSE(result.building);
    ASSERT_EQ(result.diagnostics.size(), 1u) << describe(result.diagnostics);
    EXPECT_EQ(result.diagnostics[0].pointer, "/name");
}

TEST(FloorplanErrors, DeepNestingIsRefusedWithoutCrash) {
    const std::string deep = std::string(200000, '[') + std::string(200000, ']');
    const LoadResult result = parseFloorplan(deep);
    EXPECT_FALSE(result.building);
    ASSERT_EQ(result.diagnostics.size(), 1u);
    EXPECT_EQ(result.diagnostics[0].code, "json-syntax");
    // Deep but unknown: the reader reports the key and does not descend.
    const std::string nested = R"({"formatVersion": 1, "id": "b", "x": )" + std::string(100, '[') + std::string(100, ']') + "}";
    const LoadResult unknown = parseFloorplan(nested);
    ASSERT_EQ(unknown.diagnostics.size(), 1u) << describe(unknown.diagnostics);
    EXPECT_EQ(unknown.diagnostics[0].pointer, "/x");
}

TEST(FloorplanErrors, WrongTypesEverywhereNeverThrow) {
    // Every value of a valid document replaced in turn by values of every other type.
    const std::vector<std::string> replacements{"null", "true", "0", "-1.5", "\"s\"", "[]", "{}", "[[0,0]]", "1e308"};
    const std::string base =
        R"({"formatVersion": 1, "id": "b", "georeference": {"origin": {"latitude": 1, "longitude": 2}},
            "floors": [{"id": "f", "walls": [{"id": "w", "start": [0, 0], "end": [1, 0], "doors": [{"id": "d", "offset": 0}]}],
                        "background": {"path": "p.png"}}],
            "accessPoints": [{"id": "a", "models": [{"model": "ld", "wallAttenuation": {"brick": 3}}]}],
            "walks": [{"id": "wk", "floor": "f", "scans": [{"timeMs": 1, "readings": [{"bssid": "x", "rssi": -50}]}]}]})";
    ASSERT_TRUE(parseFloorplan(base).building.has_value()) << describe(parseFloorplan(base).diagnostics);
    std::size_t documents = 0;
    for (std::size_t i = 0; i < base.size(); ++i) {
        // Replace each scalar token: a number, a string or a literal starting at i.
        const char c = base[i];
        const bool startsValue = (c == '"' && i > 0 && (base[i - 1] == ' ' || base[i - 1] == '[' || base[i - 1] == ',')) ||
                                 ((c >= '0' && c <= '9') && i > 0 && !(base[i - 1] >= '0' && base[i - 1] <= '9'));
        if (!startsValue) continue;
        std::size_t end = i + 1;
        if (c == '"') {
            end = base.find('"', i + 1) + 1;
        } else {
            while (end < base.size() && ((base[end] >= '0' && base[end] <= '9') || base[end] == '.')) ++end;
        }
        for (const std::string& replacement : replacements) {
            const std::string text = base.substr(0, i) + replacement + base.substr(end);
            LoadResult result;
            EXPECT_NO_THROW(result = parseFloorplan(text)) << text;
            // Either it reads, or it says why; never a Building together with an error.
            EXPECT_TRUE(result.building.has_value() != hasErrors(result.diagnostics)) << text;
            ++documents;
        }
    }
    EXPECT_GT(documents, 100u);
}

TEST(FloorplanErrors, ArbitraryBytesNeverThrow) {
    // A seeded byte-mutation of a valid document (deterministic).
    const std::string base = serializeFloorplan([] {
        Building b;
        b.id = "b";
        Floor f;
        f.id = "f";
        f.rooms.push_back(Room{.id = "r", .name = "n", .category = "c", .points = {{0, 0}, {1, 0}, {0, 1}}});
        b.floors.push_back(f);
        return b;
    }());
    std::uint32_t state = 12345;
    auto next = [&state] { return state = state * 1664525u + 1013904223u; };
    for (int round = 0; round < 3000; ++round) {
        std::string text = base;
        const int edits = 1 + static_cast<int>(next() % 4);
        for (int e = 0; e < edits; ++e) text[next() % text.size()] = static_cast<char>(next() >> 24);
        LoadResult result;
        EXPECT_NO_THROW(result = parseFloorplan(text));
        EXPECT_TRUE(result.building.has_value() != hasErrors(result.diagnostics));
    }
}

TEST(FloorplanErrors, UnreadableFileIsAnIoError) {
    const LoadResult result = loadFloorplan("/nonexistent-dir/x.floorplan.json");
    EXPECT_FALSE(result.building);
    ASSERT_EQ(result.diagnostics.size(), 1u);
    EXPECT_EQ(result.diagnostics[0].code, "io");
    EXPECT_NE(result.diagnostics[0].message.find("/nonexistent-dir/x.floorplan.json"), std::string::npos);
}

}  // namespace
}  // namespace libfloor

namespace libfloor {
namespace {

TEST(FloorplanErrorsLimits, HugeNumberOfErrorsIsCappedAndCounted) {
    std::string text = R"({"formatVersion": 1, "id": "b")";
    for (int i = 0; i < 5000; ++i) text += ",\"unknown" + std::to_string(i) + "\": 1";
    text += "}";
    const LoadResult result = parseFloorplan(text);
    EXPECT_FALSE(result.building);
    ASSERT_EQ(result.diagnostics.size(), 1001u);
    EXPECT_EQ(result.diagnostics.back().message, "4000 more errors are not listed");
}

}  // namespace
}  // namespace libfloor

// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/migrations.hpp"

#include <cmath>
#include <limits>

namespace libfloor {
namespace {

Diagnostic versionError(std::string code, std::string message, std::string hint) {
    Diagnostic d;
    d.code = std::move(code);
    d.pointer = "/formatVersion";
    d.message = std::move(message);
    d.hint = std::move(hint);
    return d;
}

const MigrationStep* findStep(const MigrationTable& table, long long fromVersion) {
    for (const MigrationStep& step : table)
        if (step.fromVersion == fromVersion) return &step;
    return nullptr;
}

}  // namespace

const MigrationTable& shippedMigrations() {
    static const MigrationTable table{};
    return table;
}

std::vector<Diagnostic> migrateDocument(JsonDocument& document, const MigrationTable& table, int targetVersion) {
    const std::string current = std::to_string(targetVersion);
    if (!document.is_object()) {
        Diagnostic d = versionError("schema", "the document must be a JSON object",
                                    "a floorplan file starts with '{' and has \"formatVersion\": " + current);
        d.pointer = "";
        return {d};
    }
    if (!document.contains("formatVersion")) {
        Diagnostic d = versionError("schema", "the document has no \"formatVersion\"",
                                    "add \"formatVersion\": " + current + " as the first key");
        d.pointer = "";
        return {d};
    }
    JsonDocument& found = document["formatVersion"];
    // JSON Schema's "integer" is a mathematical integer, so 1.0 reads as 1.
    if (found.is_number_float() && found.get<double>() == std::floor(found.get<double>()) &&
        std::abs(found.get<double>()) < 1e15)
        found = static_cast<long long>(found.get<double>());
    if (!found.is_number_integer()) {
        return {versionError("schema", "\"formatVersion\" must be an integer, not " + std::string(found.type_name()),
                             "write \"formatVersion\": " + current)};
    }
    // number_unsigned beyond int64 reads as a huge negative get<long long>; treat it as newer.
    long long version = found.is_number_unsigned() &&
                                found.get<unsigned long long>() >
                                    static_cast<unsigned long long>(std::numeric_limits<long long>::max())
                            ? std::numeric_limits<long long>::max()
                            : found.get<long long>();
    if (version > targetVersion) {
        return {versionError("unsupported-version",
                             "the file has format version " + std::to_string(version) + " but this build reads version " +
                                 current + " (and older)",
                             "upgrade to a newer release of the map tools to open this file")};
    }
    while (version < targetVersion) {
        const MigrationStep* step = findStep(table, version);
        if (!step) {
            return {versionError("unsupported-version",
                                 "format version " + std::to_string(version) +
                                     " is not known to this build, which reads format version " + current +
                                     " and upgrades only the older versions it has migrations for",
                                 "check the file's \"formatVersion\"; the first version of the format is 1")};
        }
        try {
            step->apply(document);
            document.at("formatVersion") = version + 1;
        } catch (const std::exception& error) {
            return {versionError("migration-failed",
                                 "upgrading from format version " + std::to_string(version) + " (" + step->description +
                                     ") failed: " + error.what(),
                                 "the file does not have the shape version " + std::to_string(version) + " had")};
        }
        ++version;
    }
    return {};
}

}  // namespace libfloor

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Upgrading documents of older format versions, one version at a time, before they are read.
// Version 1 is the first version, so the shipped table is empty; the runner takes the table as
// a parameter so that tests can exercise it with steps of their own.

#include "io/json_document.hpp"

#include <libfloor/diagnostics.hpp>

#include <functional>
#include <string>
#include <vector>

namespace libfloor {

struct MigrationStep {
    int fromVersion = 0;  // upgrades a document of this version to fromVersion + 1
    std::string description;
    // Rewrites the document in place (without touching "formatVersion", the runner sets it).
    // May throw on documents of unexpected shape; the runner turns that into a diagnostic.
    std::function<void(JsonDocument& document)> apply;
};

using MigrationTable = std::vector<MigrationStep>;

// The steps this build knows about.
const MigrationTable& shippedMigrations();

// Reads "formatVersion" and applies the steps from it up to `targetVersion`. Returns
// diagnostics: a missing or non-integer version, a version newer than the target
// ("unsupported-version"), an old version without a migration path, a step that failed.
std::vector<Diagnostic> migrateDocument(JsonDocument& document, const MigrationTable& table, int targetVersion);

}  // namespace libfloor

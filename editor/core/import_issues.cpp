// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/import_issues.hpp"

#include "core/element_store.hpp"

#include <QDir>
#include <QFileInfo>
#include <QStringList>

namespace libfloor::editor {
namespace {

// Every text between two successive quotes: an apostrophe ("building's") shifts the pairs, so
// both alignments are tried.
std::vector<std::string> quotedTexts(const std::string& message) {
    std::vector<std::size_t> quotes;
    for (std::size_t i = 0; i < message.size(); ++i)
        if (message[i] == '\'') quotes.push_back(i);
    std::vector<std::string> texts;
    for (std::size_t k = 0; k + 1 < quotes.size(); ++k)
        if (quotes[k + 1] > quotes[k] + 1) texts.push_back(message.substr(quotes[k] + 1, quotes[k + 1] - quotes[k] - 1));
    return texts;
}

std::string linkedElement(const Diagnostic& diagnostic, const Building& building) {
    if (!diagnostic.elementId.empty() && findElement(building, diagnostic.elementId)) return diagnostic.elementId;
    const std::vector<std::string> quoted = quotedTexts(diagnostic.message);
    for (const std::string& id : quoted)
        if (findElement(building, id)) return id;
    if (!diagnostic.elementId.empty() && findFloor(building, diagnostic.elementId)) return diagnostic.elementId;
    for (const std::string& id : quoted)
        if (findFloor(building, id)) return id;
    return {};
}

QString sourceOf(const Diagnostic& diagnostic, const QString& importedName) {
    QStringList parts{importedName};
    if (!diagnostic.elementId.empty()) parts << QString::fromStdString(diagnostic.elementId);
    if (!diagnostic.pointer.empty()) parts << QString::fromStdString(diagnostic.pointer);
    if (diagnostic.line > 0) parts << QStringLiteral("line %1").arg(diagnostic.line);
    return parts.join(QStringLiteral(" · "));
}

}  // namespace

std::vector<ImportIssue> importIssues(const std::vector<Diagnostic>& diagnostics, const Building& building,
                                      const QString& importedPath) {
    const QString name = QFileInfo(QDir::cleanPath(importedPath)).fileName();  // a folder given with its last slash
    std::vector<ImportIssue> issues;
    issues.reserve(diagnostics.size());
    for (const Diagnostic& d : diagnostics) issues.push_back({d, linkedElement(d, building), sourceOf(d, name)});
    return issues;
}

}  // namespace libfloor::editor

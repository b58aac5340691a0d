// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/edit_script.hpp"

#include "core/document_edits.hpp"
#include "core/clipboard_json.hpp"
#include "core/element_properties.hpp"
#include "core/element_store.hpp"

#include <QProcess>
#include <QStringList>

namespace libfloor::editor {
namespace {

std::vector<std::string> idList(const QString& word) {
    std::vector<std::string> ids;
    for (const QString& id : word.split(',', Qt::SkipEmptyParts)) ids.push_back(id.toStdString());
    return ids;
}

bool toNumber(const QString& word, double& value) {
    bool ok = false;
    value = word.toDouble(&ok);
    return ok;
}

// Splits "key=value" words; returns "" or what is wrong.
QString keyValues(const QStringList& words, int first, std::vector<std::pair<std::string, std::string>>& pairs) {
    for (qsizetype i = first; i < words.size(); ++i) {
        const qsizetype eq = words[i].indexOf('=');
        if (eq <= 0) return QStringLiteral("expected key=value, got '%1'").arg(words[i]);
        pairs.emplace_back(words[i].left(eq).toStdString(), words[i].mid(eq + 1).toStdString());
    }
    return {};
}

QString usage(const char* text) { return QStringLiteral("usage: %1").arg(QLatin1String(text)); }

}  // namespace

QString EditScript::run(const QString& script) {
    const QStringList lines = script.split('\n');
    for (int i = 0; i < lines.size(); ++i) {
        const QString error = runLine(lines[i]);
        if (!error.isEmpty()) return QStringLiteral("line %1: %2").arg(i + 1).arg(error);
    }
    return {};
}

QString EditScript::runLine(const QString& line) {
    QString text = line.trimmed();
    if (text.isEmpty() || text.startsWith('#')) return {};
    const QStringList words = QProcess::splitCommand(text);
    if (words.isEmpty()) return {};
    const QString& verb = words.front();
    Document& doc = m_document;
    double a = 0, b = 0, c = 0, d = 0, e = 0;

    if (verb == "add") {
        if (words.size() < 3) return usage("add <kind> <floor|wall|-> key=value...");
        const auto kind = elementKindFromString(words[1].toStdString());
        if (!kind) return QStringLiteral("unknown element kind '%1'").arg(words[1]);
        ElementValue value = defaultElement(*kind);
        std::vector<std::pair<std::string, std::string>> pairs;
        if (QString error = keyValues(words, 3, pairs); !error.isEmpty()) return error;
        setId(value, "new");  // a placeholder so that properties other than id can be set first
        bool idGiven = false;
        for (const auto& [key, val] : pairs) {
            idGiven = idGiven || key == "id";
            if (std::string error = setElementProperty(value, key, val); !error.empty())
                return QString::fromStdString(error);
        }
        if (!idGiven) setId(value, {});
        return addElement(doc, std::move(value), words[2] == "-" ? std::string{} : words[2].toStdString());
    }
    if (verb == "set") {
        if (words.size() < 3) return usage("set <ids> key=value...");
        std::vector<std::pair<std::string, std::string>> pairs;
        if (QString error = keyValues(words, 2, pairs); !error.isEmpty()) return error;
        std::vector<std::string> ids = idList(words[1]);
        for (const auto& [key, val] : pairs) {
            if (QString error = setProperty(doc, ids, key, val); !error.isEmpty()) return error;
            if (key == "id") ids = {val};
        }
        return {};
    }
    if (verb == "move") {
        if (words.size() != 4 || !toNumber(words[2], a) || !toNumber(words[3], b)) return usage("move <ids> <dx> <dy>");
        return moveElements(doc, idList(words[1]), {a, b});
    }
    if (verb == "drag") {
        if (words.size() != 5 || !toNumber(words[2], a) || !toNumber(words[3], b) || !toNumber(words[4], c) || c < 1)
            return usage("drag <ids> <dx> <dy> <steps>");
        const int steps = static_cast<int>(c);
        for (int i = 0; i < steps; ++i)
            if (QString error = moveElements(doc, idList(words[1]), {a / steps, b / steps}, i > 0); !error.isEmpty())
                return error;
        return {};
    }
    if (verb == "rotate") {
        if (words.size() == 3 && toNumber(words[2], a)) return rotateElements(doc, idList(words[1]), a);
        if (words.size() == 5 && toNumber(words[2], a) && toNumber(words[3], b) && toNumber(words[4], c))
            return rotateElements(doc, idList(words[1]), a, Vec2{b, c});
        return usage("rotate <ids> <degrees> [<cx> <cy>]");
    }
    if (verb == "delete") {
        if (words.size() != 2) return usage("delete <ids>");
        return removeElements(doc, idList(words[1]));
    }
    if (verb == "copy") {
        if (words.size() != 3) return usage("copy <floor> <ids>");
        m_clipboard = copyElements(doc.building(), words[1].toStdString(), idList(words[2]));
        return {};
    }
    if (verb == "paste") {
        if (words.size() != 4 || !toNumber(words[2], a) || !toNumber(words[3], b)) return usage("paste <floor> <dx> <dy>");
        if (m_clipboard.empty()) return QStringLiteral("nothing was copied");
        return pasteElements(doc, m_clipboard, words[1].toStdString(), {a, b});
    }
    if (verb == "add-floor") {
        std::vector<std::pair<std::string, std::string>> pairs;
        if (QString error = keyValues(words, 1, pairs); !error.isEmpty()) return error;
        Floor floor;
        FloorProperties properties = propertiesOf(floor);
        for (const auto& [key, val] : pairs) {
            if (key == "id") {
                floor.id = val;
                continue;
            }
            if (std::string error = setFloorProperty(properties, key, val); !error.empty())
                return QString::fromStdString(error);
        }
        applyProperties(floor, properties);
        return addFloor(doc, std::move(floor));
    }
    if (verb == "remove-floor") {
        if (words.size() != 2) return usage("remove-floor <floor>");
        return removeFloor(doc, words[1].toStdString());
    }
    if (verb == "move-floor") {
        if (words.size() != 3 || !toNumber(words[2], a) || a < 0) return usage("move-floor <floor> <index>");
        return moveFloor(doc, words[1].toStdString(), static_cast<std::size_t>(a));
    }
    if (verb == "floor") {
        if (words.size() < 3) return usage("floor <floor> key=value...");
        std::vector<std::pair<std::string, std::string>> pairs;
        if (QString error = keyValues(words, 2, pairs); !error.isEmpty()) return error;
        std::string floorId = words[1].toStdString();
        for (const auto& [key, val] : pairs) {
            if (QString error = setFloorProperty(doc, floorId, key, val); !error.isEmpty()) return error;
            if (key == "id") floorId = val;
        }
        return {};
    }
    if (verb == "background") {
        if (words.size() != 7 || !toNumber(words[3], a) || !toNumber(words[4], b) || !toNumber(words[5], c) ||
            !toNumber(words[6], d) || c <= 0 || d <= 0)
            return usage("background <floor> <path> <x> <y> <width> <height>");
        FloorBackground background;
        background.path = words[2].toStdString();
        background.position = {a, b};
        background.width = c;
        background.height = d;
        return setFloorBackground(doc, words[1].toStdString(), background);
    }
    if (verb == "calibrate") {
        if (words.size() != 7 || !toNumber(words[2], a) || !toNumber(words[3], b) || !toNumber(words[4], c) ||
            !toNumber(words[5], d) || !toNumber(words[6], e))
            return usage("calibrate <floor> <x1> <y1> <x2> <y2> <distance>");
        return calibrateFloorBackground(doc, words[1].toStdString(), {a, b}, {c, d}, e);
    }
    if (verb == "georeference-background") {
        if (words.size() != 6 || !toNumber(words[2], a) || !toNumber(words[3], b) || !toNumber(words[4], c) ||
            !toNumber(words[5], d))
            return usage("georeference-background <floor> <south-west lat> <lon> <north-east lat> <lon>");
        return placeFloorBackgroundByGeoreference(doc, words[1].toStdString(), {a, b}, {c, d});
    }
    if (verb == "undo" || verb == "redo") {
        double count = 1;
        if (words.size() > 2 || (words.size() == 2 && (!toNumber(words[1], count) || count < 1)))
            return usage("undo [<n>] | redo [<n>]");
        QUndoStack* stack = doc.undoStack();
        for (int i = 0; i < static_cast<int>(count); ++i) {
            if (verb == "undo" ? !stack->canUndo() : !stack->canRedo())
                return QStringLiteral("nothing to %1").arg(verb);
            verb == "undo" ? stack->undo() : stack->redo();
        }
        return {};
    }
    return QStringLiteral("unknown command '%1'").arg(verb);
}

}  // namespace libfloor::editor

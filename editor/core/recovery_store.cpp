// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/recovery_store.hpp"

#include <libfloor/io/atomic_file.hpp>
#include <libfloor/io/floorplan_json.hpp>

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QStandardPaths>

namespace libfloor::editor {
namespace {

constexpr const char* kBuildingSuffix = ".floorplan.json";
constexpr const char* kOriginSuffix = ".origin";

// One recovery file per document, named by a hash of its absolute path.
QString keyFor(const QString& documentPath) {
    if (documentPath.isEmpty()) return QStringLiteral("untitled");
    const QByteArray absolute = QFileInfo(documentPath).absoluteFilePath().toUtf8();
    return QString::fromLatin1(QCryptographicHash::hash(absolute, QCryptographicHash::Sha1).toHex().left(16));
}

}  // namespace

RecoveryStore::RecoveryStore(QString directory) : m_directory(std::move(directory)) {}

QString RecoveryStore::defaultDirectory() {
    return QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation) + QStringLiteral("/recovery");
}

QString RecoveryStore::recoveryFileFor(const QString& documentPath) const {
    return m_directory + '/' + keyFor(documentPath) + QLatin1String(kBuildingSuffix);
}

bool RecoveryStore::write(const Building& building, const QString& documentPath, QString* error) const {
    if (!QDir().mkpath(m_directory)) {
        if (error) *error = QStringLiteral("Cannot create the recovery folder %1.").arg(m_directory);
        return false;
    }
    const QString base = m_directory + '/' + keyFor(documentPath);
    std::string message;
    const QString origin = documentPath.isEmpty() ? QString() : QFileInfo(documentPath).absoluteFilePath();
    if (!writeFileAtomically((base + QLatin1String(kOriginSuffix)).toStdString(), origin.toStdString(), &message) ||
        !writeFileAtomically((base + QLatin1String(kBuildingSuffix)).toStdString(), serializeFloorplan(building),
                             &message)) {
        if (error) *error = QString::fromStdString(message);
        return false;
    }
    return true;
}

void RecoveryStore::discard(const QString& documentPath) const {
    const QString base = m_directory + '/' + keyFor(documentPath);
    QFile::remove(base + QLatin1String(kBuildingSuffix));
    QFile::remove(base + QLatin1String(kOriginSuffix));
}

std::vector<RecoveryEntry> RecoveryStore::entries() const {
    std::vector<RecoveryEntry> found;
    const QDir dir(m_directory);
    const QStringList files =
        dir.entryList({QStringLiteral("*") + QLatin1String(kBuildingSuffix)}, QDir::Files, QDir::Name);
    for (const QString& name : files) {
        const QString base = dir.filePath(name.left(name.size() - int(qstrlen(kBuildingSuffix))));
        QString origin;
        QFile originFile(base + QLatin1String(kOriginSuffix));
        if (originFile.open(QIODevice::ReadOnly)) origin = QString::fromUtf8(originFile.readAll());
        found.push_back({dir.filePath(name), origin});
    }
    return found;
}

}  // namespace libfloor::editor

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// File > Import <format>: the file or folder and the importer's options, the same ones (names,
// defaults, ranges) as the mapcompiler subcommand of that importer. Each option's widget is
// named after the subcommand's option ("--floor-height"), so scripts and tests can find it.

#include "core/building_import.hpp"

#include <QDialog>

#include <cstdint>
#include <map>

class QLineEdit;
class QFormLayout;
class QDoubleSpinBox;
class QSpinBox;
class QComboBox;
class QCheckBox;

namespace libfloor::editor {

class ImportDialog : public QDialog {
    Q_OBJECT
public:
    explicit ImportDialog(ImportFormat format, QWidget* parent = nullptr);

    void setPath(const QString& path);
    // The path and the options as set in the dialog.
    ImportRequest request() const;

private:
    void browse();
    void addName(const char* defaultText);
    QDoubleSpinBox* addLength(const char* option, const char* label, double value, double minimum, double maximum,
                              const char* help);
    QComboBox* addMaterial(const char* option, const char* label, WallMaterial value, const char* help);
    QSpinBox* addMilliseconds(const char* option, const char* label, std::int64_t value, const char* help);
    QCheckBox* addFlag(const char* option, const char* label, bool value, const char* help);
    QLineEdit* addText(const char* option, const char* label, const char* placeholder, const char* help);
    QLineEdit* addFile(const char* option, const char* label, const char* filter, const char* help);
    void addCrs();

    double length(const char* option) const;
    std::int64_t milliseconds(const char* option) const;
    WallMaterial material(const char* option) const;
    bool flag(const char* option) const;
    std::string text(const char* option) const;

    ImportFormat m_format;
    QLineEdit* m_path = nullptr;
    QFormLayout* m_form = nullptr;
    QComboBox* m_crs = nullptr;
    QSpinBox* m_epsg = nullptr;
    std::map<std::string, QWidget*> m_options;  // by the subcommand's option name
};

}  // namespace libfloor::editor

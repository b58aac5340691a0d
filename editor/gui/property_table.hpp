// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// A two-column table of editable properties (name, value) built from the core's property
// descriptions; it reports edits as text and changes nothing itself.

#include "core/element_properties.hpp"

#include <QTableWidget>

#include <optional>
#include <string>
#include <vector>

namespace libfloor::editor {

struct PropertyRow {
    PropertyInfo info;
    std::optional<std::string> value;  // nullopt: the selected elements differ ("mixed")
};

class PropertyTable : public QTableWidget {
    Q_OBJECT
public:
    explicit PropertyTable(QWidget* parent = nullptr);

    // `floorIds` fill the choices of floor references.
    void setRows(const std::vector<PropertyRow>& rows, const std::vector<std::string>& floorIds);

signals:
    void edited(const std::string& key, const std::string& text);

private:
    bool m_filling = false;
};

}  // namespace libfloor::editor

// SPDX-License-Identifier: GPL-3.0-or-later
// A DXF drawing's entities as polylines in metres, blocks expanded (libfloor/import/dxf_lines.hpp).
#include <libfloor/import/dxf_lines.hpp>

#include "dxf_source.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace libfloor {
namespace {

constexpr int kMaxBlockDepth = 16;

// x' = a·x + b·y + e, y' = c·x + d·y + f
struct Affine {
    double a = 1, b = 0, c = 0, d = 1, e = 0, f = 0;
    Vec2 operator()(Vec2 p) const { return {a * p.x + b * p.y + e, c * p.x + d * p.y + f}; }
    Affine then(const Affine& outer) const {
        return {outer.a * a + outer.b * c, outer.a * b + outer.b * d, outer.c * a + outer.d * c,
                outer.c * b + outer.d * d, outer.a * e + outer.b * f + outer.e, outer.c * e + outer.d * f + outer.f};
    }
};

// Block coordinates → the coordinates of the INSERT's space: minus the base point, scaled,
// rotated, moved to the insertion point.
Affine insertTransform(const dxf::Entity& insert, Vec2 base) {
    const double angle = insert.rotationDeg * std::numbers::pi / 180.0;
    const double cs = std::cos(angle);
    const double sn = std::sin(angle);
    const double sx = insert.scale.x;
    const double sy = insert.scale.y;
    Affine t{cs * sx, -sn * sy, sn * sx, cs * sy, 0, 0};
    const Vec2 shifted = t(base);
    t.e = insert.insertion.x - shifted.x;
    t.f = insert.insertion.y - shifted.y;
    return t;
}

class LineCollector {
public:
    LineCollector(const std::string& path, const dxf::Drawing& drawing, double unit, geojson::ImportLog& log)
        : m_path(path), m_drawing(drawing), m_log(log) {
        m_toMetres.a = m_toMetres.d = unit;
    }

    void add(const std::vector<dxf::Entity>& entities, const Affine& toMetres, std::vector<std::string>& blocks) {
        for (const dxf::Entity& e : entities) {
            if (e.type == "INSERT") {
                insert(e, toMetres, blocks);
                continue;
            }
            if (e.points.size() < 2) continue;
            std::vector<Vec2> line;
            line.reserve(e.points.size() + 1);
            for (const Vec2 p : e.points) line.push_back(toMetres(p));
            if (e.closed && !(line.front() == line.back())) line.push_back(line.front());
            // dxflib passes on what the file says, infinities included: such an entity is not drawn.
            const bool finite = std::all_of(line.begin(), line.end(), [](Vec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); });
            if (!finite) continue;
            for (const Vec2 p : line) {
                m_result.min = {std::min(m_result.min.x, p.x), std::min(m_result.min.y, p.y)};
                m_result.max = {std::max(m_result.max.x, p.x), std::max(m_result.max.y, p.y)};
            }
            m_result.polylines.push_back(std::move(line));
        }
    }

    const Affine& toMetres() const { return m_toMetres; }
    DxfLineDrawing take() { return std::move(m_result); }

private:
    void insert(const dxf::Entity& e, const Affine& toMetres, std::vector<std::string>& blocks) {
        const auto block = m_drawing.blocks.find(e.block);
        if (block == m_drawing.blocks.end()) {
            warn("dxf-missing-block", e, "inserts block '" + e.block + "', which the drawing does not define; it is left out");
            return;
        }
        if (std::find(blocks.begin(), blocks.end(), e.block) != blocks.end() || int(blocks.size()) >= kMaxBlockDepth) {
            warn("dxf-nested-insert", e,
                 "inserts block '" + e.block + "' " +
                     (int(blocks.size()) >= kMaxBlockDepth ? "more than 16 blocks deep" : "inside itself") + "; that insert is left out");
            return;
        }
        blocks.push_back(e.block);
        add(block->second.entities, insertTransform(e, block->second.base).then(toMetres), blocks);
        blocks.pop_back();
    }

    void warn(const std::string& code, const dxf::Entity& e, const std::string& message) {
        m_log.file(Severity::Warning, code, m_path, {}, dxf::describe(e) + ": " + message);
    }

    const std::string& m_path;
    const dxf::Drawing& m_drawing;
    geojson::ImportLog& m_log;
    Affine m_toMetres;
    DxfLineDrawing m_result{{},
                            {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()},
                            {-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()},
                            {}};
};

}  // namespace

DxfLinesResult readDxfLines(const std::string& path) {
    DxfLinesResult result;
    geojson::ImportLog log(result.diagnostics);
    const std::optional<dxf::Drawing> drawing = dxf::readDrawing(path, log);
    if (!drawing) return result;
    std::optional<double> unit = drawing->insUnits ? dxf::metresPerUnit(*drawing->insUnits) : std::nullopt;
    if (!unit) {
        log.file(Severity::Warning, "dxf-units", path, "$INSUNITS",
                 (drawing->insUnits ? "$INSUNITS is " + std::to_string(*drawing->insUnits) + ", which is no unit this reader knows"
                                    : std::string("the header gives no $INSUNITS (or 0, unitless)")) +
                     ", so drawing units are taken as metres",
                 "calibrate the background with two points of known distance");
        unit = 1.0;
    }
    LineCollector collector(path, *drawing, *unit, log);
    std::vector<std::string> blocks;
    collector.add(drawing->entities, collector.toMetres(), blocks);
    DxfLineDrawing lines = collector.take();
    if (lines.polylines.empty()) {
        log.file(Severity::Error, "dxf-empty", path, {},
                 "the model space has no LINE, ARC, CIRCLE, LWPOLYLINE, POLYLINE or INSERT of a block with them");
        return result;
    }
    lines.units = drawing->insUnits ? dxf::unitName(*drawing->insUnits) : std::string();
    result.drawing = std::move(lines);
    return result;
}

}  // namespace libfloor

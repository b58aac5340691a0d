// SPDX-License-Identifier: GPL-3.0-or-later
#include "dxf_source.hpp"

#include <dxflib/dl_creationadapter.h>
#include <dxflib/dl_dxf.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <set>

namespace libfloor::dxf {

namespace {

std::string trimmed(const std::string& text) {
    const auto first = text.find_first_not_of(" \t\r\n");
    if (first == std::string::npos) return {};
    const auto last = text.find_last_not_of(" \t\r\n");
    return text.substr(first, last - first + 1);
}

// Where each entity of the BLOCKS and ENTITIES sections starts, and its handle, by entity type
// in file order. dxflib calls back once per LINE, ARC, ... in file order, so the n-th callback
// for a type is the n-th record of that type.
struct Record {
    std::string type;  // as written: LWPOLYLINE or POLYLINE
    std::size_t line = 0;
    std::string handle;
    std::string layer;
    bool modelSpace = false;  // in ENTITIES, not in a block
};

struct Scan {
    bool sections = false;  // a "0 SECTION" was seen
    bool binary = false;
    std::map<std::string, std::vector<Record>> records;  // POLYLINE and LWPOLYLINE both under "POLYLINE"
};

std::string recordKey(const std::string& type) { return type == "LWPOLYLINE" ? "POLYLINE" : type; }

Scan scanFile(std::istream& in) {
    Scan scan;
    std::string code;
    std::string value;
    std::size_t lineNumber = 0;
    std::string section;
    bool expectSectionName = false;
    std::vector<Record>* current = nullptr;
    if (in.peek() == 'A') {
        std::string first;
        std::getline(in, first);
        if (first.rfind("AutoCAD Binary DXF", 0) == 0) {
            scan.binary = true;
            return scan;
        }
        in.seekg(0);
    }
    while (std::getline(in, code) && std::getline(in, value)) {
        lineNumber += 2;
        const std::string c = trimmed(code);
        const std::string v = trimmed(value);
        if (c == "0") {
            current = nullptr;
            if (v == "SECTION") {
                scan.sections = true;
                expectSectionName = true;
                continue;
            }
            if (v == "ENDSEC") section.clear();
            if ((section == "ENTITIES" || section == "BLOCKS") && v != "VERTEX" && v != "SEQEND" && v != "ATTRIB" &&
                v != "BLOCK" && v != "ENDBLK") {
                std::vector<Record>& list = scan.records[recordKey(v)];
                list.push_back({v, lineNumber - 1, {}, {}, section == "ENTITIES"});
                current = &list;
            }
        } else if (c == "2" && expectSectionName) {
            section = v;
        } else if (c == "5" && current && current->back().handle.empty()) {
            current->back().handle = v;
        } else if (c == "8" && current && current->back().layer.empty()) {
            current->back().layer = v;
        }
        expectSectionName = false;
    }
    return scan;
}

// Points of the counter-clockwise arc from `a0` to `a1` (radians), both ends included.
void appendArc(Vec2 centre, double radius, double a0, double a1, std::vector<Vec2>& out) {
    const double sweep = a1 - a0;
    const int steps = std::max(1, static_cast<int>(std::ceil(std::abs(sweep) / (kMaxArcStepDeg * std::numbers::pi / 180.0) - 1e-9)));
    for (int i = 0; i <= steps; ++i) {
        const double a = a0 + sweep * i / steps;
        out.push_back({centre.x + radius * std::cos(a), centre.y + radius * std::sin(a)});
    }
}

// The segment from `p` to `q` with a DXF bulge (tan of a quarter of the included angle; positive:
// counter-clockwise), without `p`, with `q`.
void appendBulge(Vec2 p, Vec2 q, double bulge, std::vector<Vec2>& out) {
    if (std::abs(bulge) < 1e-9 || !std::isfinite(bulge)) {
        out.push_back(q);
        return;
    }
    const double theta = 4.0 * std::atan(bulge);  // signed included angle
    const double chord = distance(p, q);
    if (chord <= 0.0) return;
    const double radius = chord / (2.0 * std::sin(std::abs(theta) / 2.0));
    const Vec2 mid{(p.x + q.x) / 2.0, (p.y + q.y) / 2.0};
    const Vec2 dir{(q.x - p.x) / chord, (q.y - p.y) / chord};
    const Vec2 left{-dir.y, dir.x};
    // Counter-clockwise arcs under a half turn have their centre left of p→q; past a half turn
    // the cosine turns negative and puts it on the right. Clockwise arcs mirror that.
    const double h = radius * std::cos(std::abs(theta) / 2.0) * (bulge > 0 ? 1.0 : -1.0);
    const Vec2 centre{mid.x + left.x * h, mid.y + left.y * h};
    const double a0 = std::atan2(p.y - centre.y, p.x - centre.x);
    std::vector<Vec2> arc;
    appendArc(centre, radius, a0, a0 + theta, arc);
    arc.back() = q;
    out.insert(out.end(), arc.begin() + 1, arc.end());
}

class Reader : public DL_CreationAdapter {
public:
    Reader(Drawing& drawing, Scan& scan) : m_drawing(drawing), m_scan(scan) {}

    void setVariableInt(const std::string& key, int value, int) override {
        if (key == "$INSUNITS") m_drawing.insUnits = value;
    }
    void addLayer(const DL_LayerData& data) override { m_drawing.layerTable.push_back(data.name); }
    void addBlock(const DL_BlockData& data) override {
        flush();
        m_block = data.name;
        m_drawing.blocks[data.name].base = {data.bpx, data.bpy};
    }
    void endBlock() override {
        flush();
        m_block.reset();
    }
    void addLine(const DL_LineData& data) override {
        Entity e = start("LINE");
        e.points = {{data.x1, data.y1}, {data.x2, data.y2}};
        store(std::move(e));
    }
    void addArc(const DL_ArcData& data) override {
        Entity e = start("ARC");
        double a0 = data.angle1 * std::numbers::pi / 180.0;
        double a1 = data.angle2 * std::numbers::pi / 180.0;
        while (a1 <= a0) a1 += 2.0 * std::numbers::pi;
        appendArc({data.cx, data.cy}, data.radius, a0, a1, e.points);
        store(std::move(e));
    }
    void addCircle(const DL_CircleData& data) override {
        Entity e = start("CIRCLE");
        const int n = static_cast<int>(std::lround(360.0 / kMaxArcStepDeg));
        for (int i = 0; i < n; ++i) {
            const double a = 2.0 * std::numbers::pi * i / n;
            e.points.push_back({data.cx + data.radius * std::cos(a), data.cy + data.radius * std::sin(a)});
        }
        e.closed = true;
        store(std::move(e));
    }
    void addPolyline(const DL_PolylineData& data) override {
        Entity e = start("POLYLINE");
        e.closed = (data.flags & 1) != 0;
        m_polyline = std::move(e);
        m_vertices.clear();
    }
    void addVertex(const DL_VertexData& data) override {
        if (m_polyline) m_vertices.push_back({{data.x, data.y}, data.bulge});
    }
    void addInsert(const DL_InsertData& data) override {
        Entity e = start("INSERT");
        e.block = data.name;
        e.insertion = {data.ipx, data.ipy};
        e.scale = {data.sx, data.sy};
        e.rotationDeg = data.angle;
        store(std::move(e));
    }
    // An old-style POLYLINE ends at its SEQEND (endSequence), after its VERTEX entities; dxflib
    // also calls endEntity between them.
    void endEntity() override {
        if (m_polyline && m_polyline->type != "POLYLINE") flush();
    }
    void endSequence() override { flush(); }
    // (not endSection: dxflib calls it for more than the ends of sections)

    // The polyline being read, once its vertices are in.
    void flush() {
        if (!m_polyline) return;
        Entity e = std::move(*m_polyline);
        m_polyline.reset();
        if (!m_vertices.empty()) {
            e.points.push_back(m_vertices.front().first);
            const std::size_t n = m_vertices.size();
            for (std::size_t i = 0; i + 1 < n; ++i) appendBulge(m_vertices[i].first, m_vertices[i + 1].first, m_vertices[i].second, e.points);
            if (e.closed && n > 1) appendBulge(m_vertices[n - 1].first, m_vertices[0].first, m_vertices[n - 1].second, e.points);
        }
        // A closed polyline ends on its first vertex: the ring is kept without that repeat.
        if (e.points.size() > 2 && distance(e.points.front(), e.points.back()) < 1e-9) {
            e.points.pop_back();
            e.closed = true;
        }
        storeNow(std::move(e));
    }

private:
    Entity start(const std::string& type) {
        flush();
        Entity e;
        e.type = type;
        e.layer = attributes.getLayer();
        std::vector<Record>& list = m_scan.records[type];
        std::size_t& used = m_used[type];
        if (used < list.size()) {
            e.type = list[used].type;
            e.line = list[used].line;
            e.handle = list[used].handle;
        }
        ++used;
        return e;
    }
    void store(Entity e) { storeNow(std::move(e)); }
    void storeNow(Entity e) {
        if (m_block) m_drawing.blocks[*m_block].entities.push_back(std::move(e));
        else m_drawing.entities.push_back(std::move(e));
    }

    Drawing& m_drawing;
    Scan& m_scan;
    std::map<std::string, std::size_t> m_used;
    std::optional<std::string> m_block;
    std::optional<Entity> m_polyline;
    std::vector<std::pair<Vec2, double>> m_vertices;  // position, bulge
};

}  // namespace

std::string describe(const Entity& entity) {
    std::string text = entity.type;
    if (!entity.handle.empty()) text += " handle " + entity.handle;
    text += " on layer '" + entity.layer + "'";
    if (entity.line > 0) text += " (line " + std::to_string(entity.line) + ")";
    return text;
}

std::optional<Drawing> readDrawing(const std::string& path, geojson::ImportLog& log) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        log.file(Severity::Error, "io", path, {}, "cannot be opened for reading");
        return std::nullopt;
    }
    Scan scan = scanFile(in);
    if (scan.binary) {
        log.file(Severity::Error, "dxf-binary", path, {}, "is a binary DXF; this importer reads ASCII DXF only",
                 "save the drawing as ASCII DXF (R12 or R2000)");
        return std::nullopt;
    }
    if (!scan.sections) {
        log.file(Severity::Error, "dxf-syntax", path, {}, "holds no DXF section (\"0 SECTION\"), so it is no ASCII DXF file");
        return std::nullopt;
    }
    Drawing drawing;
    Reader reader(drawing, scan);
    DL_Dxf parser;
    if (!parser.in(path, &reader)) {
        log.file(Severity::Error, "io", path, {}, "dxflib could not read the file");
        return std::nullopt;
    }
    reader.flush();
    // Model-space entities of the types not read, for the report of what was left out.
    static const std::set<std::string> read{"LINE", "ARC", "CIRCLE", "POLYLINE", "INSERT"};
    for (const auto& [type, records] : scan.records) {
        if (read.contains(type)) continue;
        for (const Record& r : records) {
            if (!r.modelSpace) continue;
            Entity e;
            e.type = r.type;
            e.handle = r.handle;
            e.layer = r.layer.empty() ? "0" : r.layer;
            e.line = r.line;
            drawing.unread.push_back(std::move(e));
        }
    }
    std::sort(drawing.unread.begin(), drawing.unread.end(), [](const Entity& a, const Entity& b) { return a.line < b.line; });
    return drawing;
}

std::optional<double> metresPerUnit(int insUnits) {
    switch (insUnits) {
        case 1: return 0.0254;  // inches
        case 2: return 0.3048;  // feet
        case 4: return 0.001;   // millimetres
        case 5: return 0.01;    // centimetres
        case 6: return 1.0;     // metres
        case 14: return 0.1;    // decimetres
        default: return std::nullopt;
    }
}

std::string unitName(int insUnits) {
    switch (insUnits) {
        case 1: return "inch";
        case 2: return "foot";
        case 4: return "mm";
        case 5: return "cm";
        case 6: return "m";
        case 14: return "dm";
        default: return {};
    }
}

}  // namespace libfloor::dxf

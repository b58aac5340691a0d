// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/export/floor_svg.hpp>

#include "plan_symbols.hpp"

#include <libfloor/export/display_palette.hpp>
#include <libfloor/geometry/wall_footprints.hpp>
#include <libfloor/io/number_format.hpp>
#include <libfloor/io/svg_document.hpp>
#include <libfloor/model/enum_names.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <set>

namespace libfloor {
namespace {

// Plan coordinates to 0.01 px, without trailing zeros ("12.5", "3").
std::string number(double value) { return formatNumber(value, 2, TrailingZeros::Trim); }

constexpr std::string_view kIndoorFill = "#f3eee3";
constexpr std::string_view kIndoorStroke = "#a59d89";
constexpr std::string_view kOutdoorFill = "#e1edd5";
constexpr std::string_view kOutdoorStroke = "#9bb58a";
constexpr std::string_view kBackground = "#ffffff";
constexpr std::string_view kRoomFill = "#fbf8f1";
constexpr std::string_view kRoomStroke = "#b3a98f";
constexpr std::string_view kInk = "#333333";
constexpr std::string_view kDoorInk = "#8b5a2b";
constexpr std::string_view kWindowInk = "#2b6f8f";
constexpr std::string_view kStairFill = "#efe2c6";
constexpr std::string_view kStairInk = "#8a6d3b";
constexpr std::string_view kEscalatorFill = "#d7dde5";
constexpr std::string_view kEscalatorInk = "#4f5d6e";
constexpr std::string_view kRampFill = "#e8e0cf";
constexpr std::string_view kElevatorFill = "#dfe6ee";
constexpr std::string_view kElevatorInk = "#5b7fa6";
constexpr std::string_view kPoiFill = "#d9534f";
constexpr std::string_view kAccessPointFill = "#2c7fb8";
constexpr std::string_view kBeaconFill = "#7b4fa0";
constexpr std::string_view kReferenceFill = "#777777";

constexpr double kHeaderHeight = 48.0;   // px: title and north arrow
constexpr double kMinimumWidth = 420.0;  // px: room for the title, scale bar and legend
constexpr double kLegendRowHeight = 18.0;

// Building frame (metres, y up) to SVG pixels (y down).
struct PlanView {
    double minX = 0.0;
    double maxY = 0.0;
    double scale = 20.0;
    double left = 0.0;
    double top = 0.0;

    Vec2 toScreen(Vec2 p) const { return {left + (p.x - minX) * scale, top + (maxY - p.y) * scale}; }
};

struct Bounds {
    double minX = INFINITY, minY = INFINITY, maxX = -INFINITY, maxY = -INFINITY;

    void add(Vec2 p, double pad = 0.0) {
        if (!isFinite(p)) return;
        minX = std::min(minX, p.x - pad);
        minY = std::min(minY, p.y - pad);
        maxX = std::max(maxX, p.x + pad);
        maxY = std::max(maxY, p.y + pad);
    }
    bool empty() const { return !(minX <= maxX && minY <= maxY); }
};

bool allFinite(const std::vector<Vec2>& points) {
    return std::all_of(points.begin(), points.end(), [](Vec2 p) { return isFinite(p); });
}

std::string index(std::size_t i) { return std::to_string(i); }

// Characters, not bytes: continuation bytes of UTF-8 do not count.
std::size_t utf8Length(const std::string& text) {
    return static_cast<std::size_t>(std::count_if(text.begin(), text.end(), [](char c) {
        return (static_cast<unsigned char>(c) & 0xC0) != 0x80;
    }));
}

// "M x y L x y ... Z" for closed rings, without Z for open polylines.
std::string pathData(const PlanView& view, const std::vector<Vec2>& points, bool closed) {
    std::string d;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const Vec2 s = view.toScreen(points[i]);
        d += (i == 0 ? "M" : " L");
        d += number(s.x) + " " + number(s.y);
    }
    if (closed && !points.empty()) d += " Z";
    return d;
}

template <std::size_t N>
std::vector<Vec2> toVector(const std::array<Vec2, N>& points) {
    return {points.begin(), points.end()};
}

// Largest of 1/2/5/10/20/50 m that is at most a fifth of the plan's width.
double scaleBarMetres(double planWidthMetres) {
    double chosen = 1.0;
    for (const double candidate : {1.0, 2.0, 5.0, 10.0, 20.0, 50.0}) {
        if (candidate <= planWidthMetres / 5.0) chosen = candidate;
    }
    return chosen;
}

struct LegendEntry {
    std::string label;
    std::string kind;    // "swatch", "poi", "access-point", "beacon"
    std::string fill;
    std::string stroke;
};

class FloorPlanRenderer {
public:
    FloorPlanRenderer(const Building& building, std::size_t floorIndex, const SvgOptions& options,
                      std::vector<Diagnostic>* diagnostics)
        : m_building(building), m_floor(building.floors[floorIndex]), m_floorIndex(floorIndex),
          m_options(options), m_diagnostics(diagnostics) {}

    // `footprints`: the floor's joined walls, whose diagnostics go to the renderer's.
    std::string render(const FloorFootprints& footprints) {
        m_footprints = &footprints;
        if (m_diagnostics)
            m_diagnostics->insert(m_diagnostics->end(), footprints.diagnostics.begin(), footprints.diagnostics.end());

        const Bounds bounds = contentBounds();
        const double scale = std::isfinite(m_options.pixelsPerMetre) && m_options.pixelsPerMetre > 0.0
                                 ? m_options.pixelsPerMetre : 20.0;
        const double margin = std::isfinite(m_options.marginMetres) && m_options.marginMetres >= 0.0
                                  ? m_options.marginMetres : 2.0;
        m_planWidthMetres = bounds.maxX - bounds.minX;
        const double planWidth = (m_planWidthMetres + 2.0 * margin) * scale;
        const double planHeight = (bounds.maxY - bounds.minY + 2.0 * margin) * scale;
        m_width = std::max(planWidth, kMinimumWidth);
        m_view = {bounds.minX - margin, bounds.maxY + margin, scale, (m_width - planWidth) / 2.0, kHeaderHeight};
        m_planBottom = kHeaderHeight + planHeight;
        collectLegend();
        const std::size_t legendRows = m_options.legend ? layoutLegend() : 0;
        const double height = m_planBottom + 44.0 + static_cast<double>(legendRows) * kLegendRowHeight;

        const std::string w = number(m_width), h = number(height);
        SvgDocument svg({{"width", w}, {"height", h}, {"viewBox", "0 0 " + w + " " + h}, {"font-family", "sans-serif"}});
        m_svg = &svg;
        writeDefinitions();
        svg.element("rect", {{"width", number(m_width)}, {"height", number(height)},
                             {"fill", std::string(kBackground)}});
        drawFloorPolygons();
        drawRooms();
        drawStairs();
        drawElevators();
        drawWalls();
        drawOpenings();
        if (m_options.references) drawReferences();
        // Room names are drawn last (on top), but their places are taken first, so that the labels
        // of points of interest, access points and beacons move out of their way.
        if (m_options.roomNames)
            for (const Room& room : m_floor.rooms)
                if (auto name = roomNameLabel(room)) m_labelBoxes.push_back(labelBox(name->position, name->text, name->size, "middle"));
        if (m_options.pointsOfInterest) drawPointsOfInterest();
        if (m_options.radio) drawRadio();
        if (m_options.roomNames) drawRoomNames();
        drawTitle();
        drawNorthArrow();
        drawScaleBar();
        if (m_options.legend) drawLegend();
        m_svg = nullptr;
        m_footprints = nullptr;
        return svg.finish();
    }

private:
    std::string floorPointer() const { return "/floors/" + index(m_floorIndex); }

    void warnSkipped(const std::string& elementId, const std::string& pointer, const std::string& what) {
        if (!m_diagnostics) return;
        Diagnostic d;
        d.severity = Severity::Warning;
        d.code = "svg-element-skipped";
        d.elementId = elementId;
        d.pointer = pointer;
        d.message = what + " '" + elementId + "' is not drawn on the plan of floor '" + m_floor.id +
                    "': its coordinates are not finite numbers";
        m_diagnostics->push_back(std::move(d));
    }

    bool stairOnFloor(const Stair& stair) const {
        return stair.lowerFloor == m_floor.id || stair.upperFloor == m_floor.id;
    }
    bool elevatorOnFloor(const Elevator& elevator) const {
        return std::find(elevator.floors.begin(), elevator.floors.end(), m_floor.id) != elevator.floors.end();
    }

    Bounds contentBounds() const {
        Bounds bounds;
        for (const FloorPolygon& polygon : m_floor.polygons)
            for (const Vec2 p : polygon.points) bounds.add(p);
        for (const Wall& wall : m_floor.walls) {
            const double pad = std::isfinite(wall.thickness) ? std::abs(wall.thickness) / 2.0 : 0.0;
            bounds.add(wall.start, pad);
            bounds.add(wall.end, pad);
        }
        for (const Room& room : m_floor.rooms)
            for (const Vec2 p : room.points) bounds.add(p);
        for (const PointOfInterest& poi : m_floor.pois) bounds.add(poi.position);
        for (const Stair& stair : m_building.stairs) {
            if (!stairOnFloor(stair)) continue;
            for (const StairQuad& quad : stair.quads) {
                const double pad = std::isfinite(quad.width) ? std::abs(quad.width) / 2.0 : 0.0;
                bounds.add(xy(quad.start), pad);
                bounds.add(xy(quad.end), pad);
            }
        }
        for (const Elevator& elevator : m_building.elevators)
            if (elevatorOnFloor(elevator))
                for (const Vec2 p : elevator.shaft) bounds.add(p);
        if (m_options.radio) {
            for (const AccessPoint& ap : m_building.accessPoints)
                if (ap.floor == m_floor.id && ap.position) bounds.add(xy(*ap.position));
            for (const Beacon& beacon : m_building.beacons)
                if (beacon.floor == m_floor.id) bounds.add(xy(beacon.position));
        }
        if (m_options.references)
            for (const ReferenceMeasurement& reference : m_building.references)
                if (reference.floor == m_floor.id) bounds.add(xy(reference.position));
        if (bounds.empty()) return Bounds{0.0, 0.0, 10.0, 10.0};
        return bounds;
    }

    void writeDefinitions() {
        // Hatching for rooms that are not walkable (shops seen from the mall, technical rooms).
        m_svg->markup(
            "<defs><pattern id=\"not-walkable\" patternUnits=\"userSpaceOnUse\" width=\"6\" height=\"6\" "
            "patternTransform=\"rotate(45)\"><rect width=\"6\" height=\"6\" fill=\"#dcdcdc\"/>"
            "<line x1=\"0\" y1=\"0\" x2=\"0\" y2=\"6\" stroke=\"#a8a8a8\" stroke-width=\"1.5\"/></pattern></defs>");
    }

    void drawFloorPolygons() {
        std::vector<const FloorPolygon*> removes;
        for (std::size_t i = 0; i < m_floor.polygons.size(); ++i) {
            const FloorPolygon& polygon = m_floor.polygons[i];
            if (!allFinite(polygon.points)) {
                warnSkipped(polygon.id, floorPointer() + "/polygons/" + index(i), "polygon");
                continue;
            }
            if (polygon.role == PolygonRole::Remove && polygon.points.size() >= 3) removes.push_back(&polygon);
        }
        // A remove polygon lying inside an add polygon becomes a hole of it (even-odd fill);
        // one that is not inside any single add polygon is painted over with the background.
        std::set<const FloorPolygon*> holed;
        m_svg->beginGroup({{"class", "floor-polygons"}});
        for (const bool outdoor : {true, false}) {
            for (const FloorPolygon& polygon : m_floor.polygons) {
                if (polygon.role != PolygonRole::Add || polygon.outdoor != outdoor ||
                    polygon.points.size() < 3 || !allFinite(polygon.points))
                    continue;
                std::string d = pathData(m_view, polygon.points, true);
                for (const FloorPolygon* remove : removes) {
                    const bool inside = std::all_of(remove->points.begin(), remove->points.end(),
                                                    [&](Vec2 p) { return pointInPolygon(p, polygon.points); });
                    if (!inside) continue;
                    d += " " + pathData(m_view, remove->points, true);
                    holed.insert(remove);
                }
                m_svg->element("path", {{"class", outdoor ? "floor-outdoor" : "floor-indoor"},
                                        {"data-id", polygon.id},
                                        {"d", d},
                                        {"fill", std::string(outdoor ? kOutdoorFill : kIndoorFill)},
                                        {"fill-rule", "evenodd"},
                                        {"stroke", std::string(outdoor ? kOutdoorStroke : kIndoorStroke)},
                                        {"stroke-width", "1"}});
            }
        }
        for (const FloorPolygon* remove : removes) {
            m_svg->element("path", {{"class", "floor-remove"},
                                    {"data-id", remove->id},
                                    {"d", pathData(m_view, remove->points, true)},
                                    {"fill", holed.count(remove) ? "none" : std::string(kBackground)},
                                    {"stroke", std::string(kIndoorStroke)},
                                    {"stroke-width", "1"},
                                    {"stroke-dasharray", "4 3"}});
        }
        m_svg->endGroup();
    }

    void drawRooms() {
        m_svg->beginGroup({{"class", "rooms"}});
        for (std::size_t i = 0; i < m_floor.rooms.size(); ++i) {
            const Room& room = m_floor.rooms[i];
            if (!allFinite(room.points)) {
                warnSkipped(room.id, floorPointer() + "/rooms/" + index(i), "room");
                continue;
            }
            if (room.points.size() < 3) continue;
            SvgAttributes attributes{{"class", room.walkable ? "room" : "room not-walkable"},
                                     {"data-id", room.id},
                                     {"d", pathData(m_view, room.points, true)},
                                     {"fill", room.walkable ? std::string(kRoomFill) : "url(#not-walkable)"},
                                     {"stroke", std::string(kRoomStroke)},
                                     {"stroke-width", "0.8"}};
            if (room.access.restricted) attributes.push_back({"stroke-dasharray", "5 3"});
            m_svg->element("path", attributes);
        }
        m_svg->endGroup();
    }

    void arrowHead(Vec2 from, Vec2 to, std::string_view colour) {
        const Vec2 a = m_view.toScreen(from);
        const Vec2 b = m_view.toScreen(to);
        const double len = distance(a, b);
        if (!(len > 1e-9)) return;
        const Vec2 u = (b - a) * (1.0 / len);
        const Vec2 n = perpendicularLeft(u);
        const double size = 7.0;
        const Vec2 p1 = b - u * size + n * (size / 2.0);
        const Vec2 p2 = b - u * size - n * (size / 2.0);
        m_svg->element("path", {{"d", "M" + number(b.x) + " " + number(b.y) + " L" + number(p1.x) +
                                          " " + number(p1.y) + " L" + number(p2.x) + " " +
                                          number(p2.y) + " Z"},
                                {"fill", std::string(colour)}});
    }

    void drawStairs() {
        m_svg->beginGroup({{"class", "stairs"}});
        for (std::size_t i = 0; i < m_building.stairs.size(); ++i) {
            const Stair& stair = m_building.stairs[i];
            if (!stairOnFloor(stair)) continue;
            const auto symbol = stairSymbol(stair);
            if (!symbol) {
                if (!stair.quads.empty()) warnSkipped(stair.id, "/stairs/" + index(i), "stair");
                continue;
            }
            const bool escalator = stair.kind == StairKind::Escalator;
            const std::string_view fill = escalator ? kEscalatorFill : stair.kind == StairKind::Ramp ? kRampFill : kStairFill;
            const std::string_view ink = escalator ? kEscalatorInk : kStairInk;
            m_svg->beginGroup({{"class", std::string(toString(stair.kind))}, {"data-id", stair.id}});
            for (const Quad2& quad : symbol->outlines) {
                m_svg->element("path", {{"d", pathData(m_view, toVector(quad), true)}, {"fill", std::string(fill)},
                                        {"stroke", std::string(ink)}, {"stroke-width", "1"}});
            }
            for (const Segment2& tread : symbol->treads) {
                m_svg->element("path", {{"d", pathData(m_view, toVector(tread), false)}, {"stroke", std::string(ink)},
                                        {"stroke-width", "0.6"}});
            }
            std::vector<Vec2> path = symbol->path;
            const bool down = escalator && stair.direction == EscalatorDirection::Down;
            if (down) std::reverse(path.begin(), path.end());
            if (path.size() >= 2) {
                m_svg->element("path", {{"class", "direction"}, {"d", pathData(m_view, path, false)}, {"fill", "none"},
                                        {"stroke", std::string(ink)}, {"stroke-width", "1.2"}});
                arrowHead(path[path.size() - 2], path.back(), ink);
                if (escalator && stair.direction == EscalatorDirection::Reversible) arrowHead(path[1], path[0], ink);
            }
            m_svg->endGroup();
        }
        m_svg->endGroup();
    }

    void drawElevators() {
        m_svg->beginGroup({{"class", "elevators"}});
        for (std::size_t i = 0; i < m_building.elevators.size(); ++i) {
            const Elevator& elevator = m_building.elevators[i];
            if (!elevatorOnFloor(elevator) || elevator.shaft.size() < 3) continue;
            if (!allFinite(elevator.shaft)) {
                warnSkipped(elevator.id, "/elevators/" + index(i), "elevator");
                continue;
            }
            m_svg->beginGroup({{"class", "elevator"}, {"data-id", elevator.id}});
            m_svg->element("path", {{"d", pathData(m_view, elevator.shaft, true)}, {"fill", std::string(kElevatorFill)},
                                    {"stroke", std::string(kElevatorInk)}, {"stroke-width", "1.2"}});
            // The cross between opposite corners (of a quad: its diagonals).
            const std::size_t n = elevator.shaft.size();
            const std::size_t half = n / 2;
            for (std::size_t k = 0; k < std::min<std::size_t>(2, half); ++k) {
                const std::size_t from = k * ((n + 1) / 4 == 0 ? 1 : (n + 1) / 4);
                m_svg->element("path", {{"d", pathData(m_view, {elevator.shaft[from % n], elevator.shaft[(from + half) % n]}, false)},
                                        {"stroke", std::string(kElevatorInk)}, {"stroke-width", "0.8"}});
            }
            m_svg->endGroup();
        }
        m_svg->endGroup();
    }

    void drawWalls() {
        m_svg->beginGroup({{"class", "walls"}, {"stroke", std::string(kInk)}, {"stroke-width", "0.6"},
                           {"stroke-linejoin", "round"}});
        for (std::size_t i = 0; i < m_floor.walls.size(); ++i) {
            const Wall& wall = m_floor.walls[i];
            if (!isFinite(wall.start) || !isFinite(wall.end) || !std::isfinite(wall.thickness))
                warnSkipped(wall.id, floorPointer() + "/walls/" + index(i), "wall");
        }
        // Joined footprints (a wall cut by a crossing has several; one covered by others none).
        for (const WallFootprint& footprint : m_footprints->walls) {
            if (footprint.wallIndex >= m_floor.walls.size() || footprint.outline.size() < 3 ||
                !allFinite(footprint.outline))
                continue;
            const Wall& wall = m_floor.walls[footprint.wallIndex];
            const std::vector<Vec2>& outline = footprint.outline;
            const DisplayMaterial material = displayMaterial(wall.material);
            SvgAttributes attributes{{"class", "wall " + std::string(toString(wall.kind))},
                                     {"data-id", wall.id},
                                     {"data-material", std::string(material.name)},
                                     {"d", pathData(m_view, outline, true)},
                                     {"fill", toHex(material.colour)}};
            if (wall.kind == WallKind::Handrail) attributes.push_back({"fill-opacity", "0.6"});
            m_svg->element("path", attributes);
        }
        m_svg->endGroup();
    }

    void line(const Segment2& segment, std::string_view colour, std::string_view width) {
        m_svg->element("path", {{"d", pathData(m_view, toVector(segment), false)}, {"stroke", std::string(colour)},
                                {"stroke-width", std::string(width)}});
    }

    void drawOpenings() {
        m_svg->beginGroup({{"class", "openings"}, {"fill", "none"}});
        for (std::size_t i = 0; i < m_floor.walls.size(); ++i) {
            const Wall& wall = m_floor.walls[i];
            for (std::size_t k = 0; k < wall.windows.size(); ++k) {
                const Window& window = wall.windows[k];
                const auto frame = openingFrame(wall, window.offset, window.width);
                if (!frame) continue;
                m_svg->beginGroup({{"class", "window"}, {"data-id", window.id}});
                m_svg->element("path", {{"d", pathData(m_view, toVector(openingQuad(*frame, 0.0)), true)},
                                        {"fill", std::string(kBackground)}});
                for (const Segment2& segment : windowSymbol(*frame).lines) line(segment, kWindowInk, "0.8");
                m_svg->endGroup();
            }
            for (std::size_t k = 0; k < wall.doors.size(); ++k) {
                const Door& door = wall.doors[k];
                const auto frame = openingFrame(wall, door.offset, door.width);
                if (!frame) continue;
                drawDoor(*frame, door);
            }
        }
        m_svg->endGroup();
    }

    void drawDoor(const WallOpeningFrame& frame, const Door& door) {
        m_svg->beginGroup({{"class", "door " + std::string(toString(door.kind))}, {"data-id", door.id}});
        // The gap: the floor runs through the wall (a little wider, to hide the wall's outline).
        m_svg->element("path", {{"d", pathData(m_view, toVector(openingQuad(frame, 0.03)), true)},
                                {"fill", std::string(kIndoorFill)}});
        const DoorSymbol symbol = doorSymbol(frame, door);
        for (const Segment2& jamb : symbol.jambs) line(jamb, kInk, "0.8");
        for (const Segment2& leaf : symbol.leaves) line(leaf, kDoorInk, "1.4");
        for (const SwingArc& arc : symbol.arcs) {
            const Vec2 centre = m_view.toScreen(arc.hinge);
            const Vec2 from = m_view.toScreen(arc.closedTip);
            const Vec2 to = m_view.toScreen(arc.openTip);
            // SVG's positive sweep turns from +x towards +y (down): clockwise on screen.
            const int sweep = cross(from - centre, to - centre) > 0.0 ? 1 : 0;
            const std::string r = number(arc.radius * m_view.scale);
            m_svg->element("path", {{"class", "door-arc"},
                                    {"d", "M" + number(from.x) + " " + number(from.y) + " A" + r + " " + r +
                                              " 0 0 " + std::to_string(sweep) + " " + number(to.x) + " " +
                                              number(to.y)},
                                    {"stroke", std::string(kDoorInk)},
                                    {"stroke-width", "0.7"},
                                    {"stroke-dasharray", "3 2"}});
        }
        if (symbol.revolvingCentre) {
            const Vec2 c = m_view.toScreen(*symbol.revolvingCentre);
            m_svg->element("circle", {{"class", "door-revolving"}, {"cx", number(c.x)}, {"cy", number(c.y)},
                                      {"r", number(symbol.revolvingRadius * m_view.scale)},
                                      {"stroke", std::string(kDoorInk)}, {"stroke-width", "0.9"}});
        }
        m_svg->endGroup();
    }

    void label(Vec2 screen, const std::string& text, double size, std::string_view anchor, bool bold = false) {
        SvgAttributes attributes{{"x", number(screen.x)},
                                 {"y", number(screen.y)},
                                 {"font-size", number(size)},
                                 {"text-anchor", std::string(anchor)},
                                 {"fill", std::string(kInk)},
                                 {"stroke", std::string(kBackground)},
                                 {"stroke-width", "2.5"},
                                 {"stroke-linejoin", "round"},
                                 {"paint-order", "stroke"}};
        if (bold) attributes.push_back({"font-weight", "bold"});
        m_svg->textElement("text", attributes, text);
    }

    void drawReferences() {
        m_svg->beginGroup({{"class", "references"}, {"fill", std::string(kReferenceFill)}});
        for (const ReferenceMeasurement& reference : m_building.references) {
            if (reference.floor != m_floor.id || !isFinite(reference.position)) continue;
            const Vec2 s = m_view.toScreen(xy(reference.position));
            m_svg->element("circle", {{"data-id", reference.id}, {"cx", number(s.x)}, {"cy", number(s.y)},
                                      {"r", "1.6"}});
        }
        m_svg->endGroup();
    }

    void drawPointsOfInterest() {
        m_svg->beginGroup({{"class", "pois"}});
        for (std::size_t i = 0; i < m_floor.pois.size(); ++i) {
            const PointOfInterest& poi = m_floor.pois[i];
            if (!isFinite(poi.position)) {
                warnSkipped(poi.id, floorPointer() + "/pois/" + index(i), "point of interest");
                continue;
            }
            const Vec2 s = m_view.toScreen(poi.position);
            m_svg->element("circle", {{"class", "poi"}, {"data-id", poi.id}, {"cx", number(s.x)},
                                      {"cy", number(s.y)}, {"r", "4"}, {"fill", std::string(kPoiFill)},
                                      {"stroke", std::string(kBackground)}, {"stroke-width", "1"}});
            placeLabel(s, 6.0, poi.name.empty() ? poi.id : poi.name, 9.0);
        }
        m_svg->endGroup();
    }

    void drawRadio() {
        m_svg->beginGroup({{"class", "radio"}});
        for (const AccessPoint& ap : m_building.accessPoints) {
            if (ap.floor != m_floor.id || !ap.position) continue;
            if (!isFinite(*ap.position)) continue;
            const Vec2 s = m_view.toScreen(xy(*ap.position));
            m_svg->beginGroup({{"class", "access-point"}, {"data-id", ap.id}});
            m_svg->element("circle", {{"cx", number(s.x)}, {"cy", number(s.y)}, {"r", "3.5"},
                                      {"fill", std::string(kAccessPointFill)}});
            m_svg->element("circle", {{"cx", number(s.x)}, {"cy", number(s.y)}, {"r", "6.5"},
                                      {"fill", "none"}, {"stroke", std::string(kAccessPointFill)}, {"stroke-width", "1"}});
            placeLabel(s, 8.0, ap.name.empty() ? ap.id : ap.name, 8.0);
            m_svg->endGroup();
        }
        for (const Beacon& beacon : m_building.beacons) {
            if (beacon.floor != m_floor.id || !isFinite(beacon.position)) continue;
            const Vec2 s = m_view.toScreen(xy(beacon.position));
            m_svg->beginGroup({{"class", "beacon"}, {"data-id", beacon.id}});
            m_svg->element("path", {{"d", "M" + number(s.x) + " " + number(s.y - 5.0) + " L" +
                                              number(s.x + 4.5) + " " + number(s.y + 3.5) + " L" +
                                              number(s.x - 4.5) + " " + number(s.y + 3.5) + " Z"},
                                    {"fill", std::string(kBeaconFill)}, {"stroke", std::string(kBackground)},
                                    {"stroke-width", "0.8"}});
            placeLabel(s, 7.0, beacon.name.empty() ? beacon.id : beacon.name, 8.0);
            m_svg->endGroup();
        }
        m_svg->endGroup();
    }

    struct RoomNameLabel {
        Vec2 position;  // screen, baseline centre
        std::string text;
        double size = 11.0;
    };

    std::optional<RoomNameLabel> roomNameLabel(const Room& room) const {
        if (room.points.size() < 3 || !allFinite(room.points)) return std::nullopt;
        const std::string& name = room.name.empty() ? room.id : room.name;
        // Shrink long names to the room's width (about 0.55 em per character), down to 6 px.
        double minX = INFINITY, maxX = -INFINITY;
        for (const Vec2 p : room.points) {
            minX = std::min(minX, p.x);
            maxX = std::max(maxX, p.x);
        }
        const double available = 0.9 * (maxX - minX) * m_view.scale;
        const double estimated = kEmWidth * 11.0 * static_cast<double>(utf8Length(name));
        const double size = estimated > available ? std::max(6.0, 11.0 * available / estimated) : 11.0;
        return RoomNameLabel{m_view.toScreen(labelPoint(room.points)) + Vec2{0.0, size / 3.0}, name, size};
    }

    void drawRoomNames() {
        m_svg->beginGroup({{"class", "room-names"}});
        for (const Room& room : m_floor.rooms)
            if (auto name = roomNameLabel(room)) label(name->position, name->text, name->size, "middle");
        m_svg->endGroup();
    }

    // ------------------------------------------------------------ label placement

    struct LabelBox {
        double x0, y0, x1, y1;  // screen
    };

    static constexpr double kEmWidth = 0.55;  // average glyph width of the sans-serif font, in em

    static LabelBox labelBox(Vec2 baseline, const std::string& text, double size, std::string_view anchor) {
        const double width = kEmWidth * size * static_cast<double>(utf8Length(text));
        const double x0 = anchor == "start" ? baseline.x : anchor == "end" ? baseline.x - width : baseline.x - width / 2.0;
        return {x0, baseline.y - 0.8 * size, x0 + width, baseline.y + 0.25 * size};
    }

    static double overlapArea(const LabelBox& a, const LabelBox& b) {
        const double w = std::min(a.x1, b.x1) - std::max(a.x0, b.x0);
        const double h = std::min(a.y1, b.y1) - std::max(a.y0, b.y0);
        return w > 0.0 && h > 0.0 ? w * h : 0.0;
    }

    // Puts a symbol's label right, left, below or above it: the first place that overlaps no
    // label placed so far, else the one that overlaps least (greedy, in drawing order).
    void placeLabel(Vec2 symbol, double gap, const std::string& text, double size) {
        struct Candidate {
            Vec2 baseline;
            std::string_view anchor;
        };
        const Candidate candidates[] = {
            {{symbol.x + gap, symbol.y + size / 3.0}, "start"},
            {{symbol.x - gap, symbol.y + size / 3.0}, "end"},
            {{symbol.x, symbol.y + gap + 0.8 * size}, "middle"},
            {{symbol.x, symbol.y - gap}, "middle"},
        };
        const Candidate* best = &candidates[0];
        double bestOverlap = INFINITY;
        for (const Candidate& candidate : candidates) {
            const LabelBox box = labelBox(candidate.baseline, text, size, candidate.anchor);
            double total = 0.0;
            for (const LabelBox& placed : m_labelBoxes) total += overlapArea(box, placed);
            // A label cut off by the picture's edge is worse than one that overlaps another.
            const double outside = std::max(0.0, -box.x0) + std::max(0.0, box.x1 - m_width);
            total += outside * size * 10.0;
            if (total < bestOverlap) {
                bestOverlap = total;
                best = &candidate;
            }
            if (total == 0.0) break;
        }
        m_labelBoxes.push_back(labelBox(best->baseline, text, size, best->anchor));
        label(best->baseline, text, size, best->anchor);
    }

    void drawTitle() {
        std::string title = m_building.name.empty() ? m_building.id : m_building.name;
        title += " \xE2\x80\x94 ";  // em dash
        title += m_floor.name.empty() ? m_floor.id : m_floor.name;
        // Long titles shrink so that they stay clear of the north arrow (about 0.6 em per character).
        const double available = m_width - 12.0 - 56.0;
        const double estimated = 0.6 * 16.0 * static_cast<double>(utf8Length(title));
        const double size = estimated > available ? std::max(8.0, 16.0 * available / estimated) : 16.0;
        m_svg->textElement("text", {{"class", "title"}, {"x", "12"}, {"y", "30"}, {"font-size", number(size)},
                                    {"font-weight", "bold"}, {"fill", std::string(kInk)}},
                           title);
    }

    void drawNorthArrow() {
        const double angle = std::isfinite(m_building.northAngleDeg) ? m_building.northAngleDeg : 0.0;
        const double radians = angle * M_PI / 180.0;
        // North in the building frame is (cos, sin); the screen's y points down.
        const Vec2 north{std::cos(radians), -std::sin(radians)};
        const Vec2 centre{m_width - 28.0, kHeaderHeight / 2.0};
        const Vec2 tip = centre + north * 15.0;
        const Vec2 tail = centre - north * 11.0;
        const Vec2 side = perpendicularLeft(north) * 5.0;
        const Vec2 letter = centre - north * 1.0 + Vec2{-16.0, 4.0};
        m_svg->beginGroup({{"class", "north-arrow"}, {"data-angle", number(angle)}});
        m_svg->element("circle", {{"cx", number(centre.x)}, {"cy", number(centre.y)}, {"r", "17"},
                                  {"fill", "none"}, {"stroke", "#bbbbbb"}, {"stroke-width", "0.8"}});
        m_svg->element("path", {{"d", "M" + number(tip.x) + " " + number(tip.y) + " L" +
                                          number((tail + side).x) + " " + number((tail + side).y) + " L" +
                                          number(centre.x) + " " + number(centre.y) + " L" +
                                          number((tail - side).x) + " " + number((tail - side).y) + " Z"},
                                {"fill", std::string(kInk)}});
        m_svg->textElement("text", {{"x", number(letter.x)}, {"y", number(letter.y)}, {"font-size", "12"},
                                    {"font-weight", "bold"}, {"text-anchor", "middle"}, {"fill", std::string(kInk)}},
                           "N");
        m_svg->endGroup();
    }

    void drawScaleBar() {
        const double metres = scaleBarMetres(m_planWidthMetres);
        const double length = metres * m_view.scale;
        const double x = 12.0;
        const double y = m_planBottom + 14.0;
        m_svg->beginGroup({{"class", "scale-bar"}, {"data-metres", number(metres)}});
        m_svg->element("rect", {{"x", number(x)}, {"y", number(y)}, {"width", number(length / 2.0)},
                                {"height", "5"}, {"fill", std::string(kInk)}});
        m_svg->element("rect", {{"x", number(x + length / 2.0)}, {"y", number(y)},
                                {"width", number(length / 2.0)}, {"height", "5"}, {"fill", std::string(kBackground)},
                                {"stroke", std::string(kInk)}, {"stroke-width", "0.8"}});
        m_svg->element("rect", {{"x", number(x)}, {"y", number(y)}, {"width", number(length)},
                                {"height", "5"}, {"fill", "none"}, {"stroke", std::string(kInk)}, {"stroke-width", "0.8"}});
        m_svg->textElement("text", {{"x", number(x)}, {"y", number(y + 17.0)}, {"font-size", "10"},
                                    {"fill", std::string(kInk)}},
                           "0");
        m_svg->textElement("text", {{"x", number(x + length)}, {"y", number(y + 17.0)}, {"font-size", "10"},
                                    {"text-anchor", "middle"}, {"fill", std::string(kInk)}},
                           number(metres) + " m");
        m_svg->endGroup();
    }

    void collectLegend() {
        std::set<WallMaterial> materials;
        for (const Wall& wall : m_floor.walls) materials.insert(wall.material);
        for (const WallMaterial material : materials) {  // enum order
            const DisplayMaterial display = displayMaterial(material);
            m_legend.push_back({std::string(display.name), "swatch", toHex(display.colour), std::string(kInk)});
        }
        const bool outdoor = std::any_of(m_floor.polygons.begin(), m_floor.polygons.end(), [](const FloorPolygon& p) {
            return p.outdoor && p.role == PolygonRole::Add;
        });
        if (outdoor) m_legend.push_back({"outdoor", "swatch", std::string(kOutdoorFill), std::string(kOutdoorStroke)});
        if (std::any_of(m_floor.rooms.begin(), m_floor.rooms.end(), [](const Room& r) { return !r.walkable; }))
            m_legend.push_back({"not walkable", "swatch", "url(#not-walkable)", std::string(kRoomStroke)});
        std::set<StairKind> stairKinds;
        for (const Stair& stair : m_building.stairs)
            if (stairOnFloor(stair)) stairKinds.insert(stair.kind);
        for (const StairKind kind : stairKinds) {
            const std::string_view fill = kind == StairKind::Escalator ? kEscalatorFill
                                          : kind == StairKind::Ramp    ? kRampFill : kStairFill;
            m_legend.push_back({std::string(toString(kind)), "swatch", std::string(fill),
                                std::string(kind == StairKind::Escalator ? kEscalatorInk : kStairInk)});
        }
        if (std::any_of(m_building.elevators.begin(), m_building.elevators.end(),
                        [&](const Elevator& e) { return elevatorOnFloor(e); }))
            m_legend.push_back({"elevator", "swatch", std::string(kElevatorFill), std::string(kElevatorInk)});
        if (m_options.pointsOfInterest && !m_floor.pois.empty())
            m_legend.push_back({"point of interest", "poi", std::string(kPoiFill), ""});
        if (m_options.radio) {
            if (std::any_of(m_building.accessPoints.begin(), m_building.accessPoints.end(),
                            [&](const AccessPoint& ap) { return ap.floor == m_floor.id && ap.position; }))
                m_legend.push_back({"access point", "access-point", std::string(kAccessPointFill), ""});
            if (std::any_of(m_building.beacons.begin(), m_building.beacons.end(),
                            [&](const Beacon& b) { return b.floor == m_floor.id; }))
                m_legend.push_back({"beacon", "beacon", std::string(kBeaconFill), ""});
        }
    }

    // Places the entries left to right, wrapping at the drawing's width; returns the rows used.
    std::size_t layoutLegend() {
        m_legendPositions.clear();
        double x = 12.0;
        std::size_t row = 0;
        for (const LegendEntry& entry : m_legend) {
            // About 6 px per character at 10 px, plus the swatch.
            const double width = 20.0 + 6.0 * static_cast<double>(entry.label.size()) + 14.0;
            if (x + width > m_width - 12.0 && x > 12.0) {
                x = 12.0;
                ++row;
            }
            m_legendPositions.push_back({x, m_planBottom + 44.0 + static_cast<double>(row) * kLegendRowHeight});
            x += width;
        }
        return m_legend.empty() ? 0 : row + 1;
    }

    void drawLegend() {
        m_svg->beginGroup({{"class", "legend"}});
        for (std::size_t i = 0; i < m_legend.size(); ++i) {
            const LegendEntry& entry = m_legend[i];
            const Vec2 at = m_legendPositions[i];
            if (entry.kind == "swatch") {
                m_svg->element("rect", {{"x", number(at.x)}, {"y", number(at.y - 9.0)}, {"width", "14"},
                                        {"height", "10"}, {"fill", entry.fill}, {"stroke", entry.stroke},
                                        {"stroke-width", "0.6"}});
            } else if (entry.kind == "beacon") {
                m_svg->element("path", {{"d", "M" + number(at.x + 7.0) + " " + number(at.y - 9.0) + " L" +
                                                  number(at.x + 11.5) + " " + number(at.y) + " L" +
                                                  number(at.x + 2.5) + " " + number(at.y) + " Z"},
                                        {"fill", entry.fill}});
            } else {
                m_svg->element("circle", {{"cx", number(at.x + 7.0)}, {"cy", number(at.y - 4.0)},
                                          {"r", entry.kind == "poi" ? "4" : "3.5"}, {"fill", entry.fill}});
            }
            m_svg->textElement("text", {{"x", number(at.x + 20.0)}, {"y", number(at.y)}, {"font-size", "10"},
                                        {"fill", std::string(kInk)}},
                               entry.label);
        }
        m_svg->endGroup();
    }

    const Building& m_building;
    const Floor& m_floor;
    std::size_t m_floorIndex;
    const SvgOptions& m_options;
    std::vector<Diagnostic>* m_diagnostics;
    const FloorFootprints* m_footprints = nullptr;
    PlanView m_view;
    SvgDocument* m_svg = nullptr;
    double m_width = 0.0;
    double m_planBottom = 0.0;
    double m_planWidthMetres = 0.0;
    std::vector<LegendEntry> m_legend;
    std::vector<LabelBox> m_labelBoxes;  // labels placed so far, to keep later ones clear of them
    std::vector<Vec2> m_legendPositions;
};

}  // namespace

namespace {

// The index of `floorId` in the building, or none with "unknown-floor" in `diagnostics`.
std::optional<std::size_t> floorToDraw(const Building& building, const std::string& floorId,
                                       std::vector<Diagnostic>* diagnostics) {
    for (std::size_t i = 0; i < building.floors.size(); ++i)
        if (building.floors[i].id == floorId) return i;
    if (diagnostics) {
        Diagnostic d;
        d.code = "unknown-floor";
        d.elementId = floorId;
        d.pointer = "/floors";
        d.message = "building '" + building.id + "' has no floor '" + floorId + "' to draw";
        diagnostics->push_back(std::move(d));
    }
    return std::nullopt;
}

}  // namespace

std::string renderFloorSvg(const Building& building, const std::string& floorId, const SvgOptions& options,
                           std::vector<Diagnostic>* diagnostics) {
    const std::optional<std::size_t> index = floorToDraw(building, floorId, diagnostics);
    if (!index) return {};
    const FloorFootprints footprints = computeWallFootprints(building.floors[*index], "/floors/" + std::to_string(*index));
    return FloorPlanRenderer(building, *index, options, diagnostics).render(footprints);
}

std::string renderFloorSvg(const Building& building, const std::string& floorId, const FloorFootprints& footprints,
                           const SvgOptions& options, std::vector<Diagnostic>* diagnostics) {
    const std::optional<std::size_t> index = floorToDraw(building, floorId, diagnostics);
    if (!index) return {};
    return FloorPlanRenderer(building, *index, options, diagnostics).render(footprints);
}

}  // namespace libfloor

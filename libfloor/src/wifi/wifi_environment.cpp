// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/wifi/wifi_environment.hpp>

#include <libfloor/model/ids.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace libfloor {
namespace {

Vec3 lerp(Vec3 a, Vec3 b, double t) { return a + (b - a) * t; }

void grow(Box3& box, Vec3 p) {
    box.min = {std::min(box.min.x, p.x), std::min(box.min.y, p.y), std::min(box.min.z, p.z)};
    box.max = {std::max(box.max.x, p.x), std::max(box.max.y, p.y), std::max(box.max.z, p.z)};
}

Diagnostic wallWarning(const Building& building, const Wall& wall, std::string code, std::string message) {
    Diagnostic d;
    d.severity = Severity::Warning;
    d.code = std::move(code);
    d.elementId = wall.id;
    d.pointer = jsonPointerOf(building, wall.id);
    d.message = std::move(message);
    return d;
}

}  // namespace

WifiEnvironment::WifiEnvironment(const Building& building, const WifiEnvironmentOptions& options) {
    constexpr double kHuge = std::numeric_limits<double>::max();
    m_bounds = {{kHuge, kHuge, kHuge}, {-kHuge, -kHuge, -kHuge}};
    double zMin = kHuge;
    double zMax = -kHuge;
    std::size_t wallTotal = 0;
    for (const Floor& floor : building.floors) {
        FloorData data;
        data.id = floor.id;
        data.elevation = floor.elevation;
        data.height = floor.height > 0 ? floor.height : 3.0;
        data.area = FloorArea(floor.polygons);
        if (data.area.empty()) {
            Diagnostic d;
            d.severity = Severity::Warning;
            d.code = "wifi-floor-without-area";
            d.elementId = floor.id;
            d.pointer = jsonPointerOf(building, floor.id);
            d.message = "floor '" + floor.id + "' has no polygon with three or more points: its slab attenuates nothing";
            m_diagnostics.push_back(std::move(d));
        }
        for (const FloorPolygon& polygon : floor.polygons) {
            for (Vec2 p : polygon.points) {
                if (isFinite(p)) grow(m_bounds, {p.x, p.y, floor.elevation});
            }
        }
        zMin = std::min(zMin, floor.elevation);
        zMax = std::max(zMax, floor.elevation + data.height);

        data.wallBottom = kHuge;
        data.wallTop = -kHuge;
        std::vector<GridSegment> segments;
        for (const Wall& wall : floor.walls) {
            if (wall.kind == WallKind::Handrail) continue;  // barely blocks signals
            const Vec2 d = wall.end - wall.start;
            const double length = libfloor::length(d);
            if (!isFinite(wall.start) || !isFinite(wall.end) || !(length > 1e-9)) {
                m_diagnostics.push_back(wallWarning(building, wall, "wifi-wall-degenerate",
                    "wall '" + wall.id + "' has no finite length: it attenuates nothing"));
                continue;
            }
            const double height = wall.height.value_or(data.height);
            const double halfThickness = std::isfinite(wall.thickness) ? std::max(wall.thickness, 0.0) / 2 : 0.0;
            const Vec2 direction = d * (1.0 / length);
            WallObstacle obstacle;
            obstacle.a = wall.start - direction * halfThickness;
            obstacle.b = wall.end + direction * halfThickness;
            obstacle.length = length + 2 * halfThickness;
            obstacle.bottom = floor.elevation;
            obstacle.top = floor.elevation + (std::isfinite(height) && height > 0 ? height : data.height);
            obstacle.obstacleClass = static_cast<std::uint8_t>(obstacleClassOf(wall.material));
            obstacle.firstOpening = static_cast<std::uint32_t>(data.openings.size());
            for (const Door& door : wall.doors) {
                data.openings.push_back({halfThickness + door.offset, halfThickness + door.offset + door.width,
                                         floor.elevation, floor.elevation + door.height,
                                         static_cast<std::uint8_t>(kDoorObstacle)});
            }
            for (const Window& window : wall.windows) {
                data.openings.push_back({halfThickness + window.offset, halfThickness + window.offset + window.width,
                                         floor.elevation + window.sill, floor.elevation + window.sill + window.height,
                                         static_cast<std::uint8_t>(obstacleClassOf(window.material))});
            }
            obstacle.openingCount = static_cast<std::uint32_t>(data.openings.size()) - obstacle.firstOpening;
            data.wallBottom = std::min(data.wallBottom, obstacle.bottom);
            data.wallTop = std::max(data.wallTop, obstacle.top);
            grow(m_bounds, {obstacle.a.x, obstacle.a.y, obstacle.top});
            grow(m_bounds, {obstacle.b.x, obstacle.b.y, obstacle.top});
            segments.push_back({obstacle.a, obstacle.b});
            data.walls.push_back(obstacle);
        }
        data.grid = SegmentGrid(segments, options.gridCellSize);
        data.firstWall = static_cast<std::uint32_t>(wallTotal);
        wallTotal += data.walls.size();
        m_floors.push_back(std::move(data));
    }
    m_wallCount = wallTotal;
    if (m_bounds.min.x > m_bounds.max.x) m_bounds = {};
    if (zMin <= zMax) {
        m_bounds.min.z = zMin;
        m_bounds.max.z = std::max(zMax, m_bounds.max.z);
    }

    m_byElevation.resize(m_floors.size());
    std::iota(m_byElevation.begin(), m_byElevation.end(), std::size_t{0});
    std::stable_sort(m_byElevation.begin(), m_byElevation.end(), [&](std::size_t a, std::size_t b) {
        return m_floors[a].elevation < m_floors[b].elevation;
    });
    for (std::size_t f : m_byElevation) m_slabs.push_back({m_floors[f].elevation, f});
    if (!m_byElevation.empty()) {
        const std::size_t top = m_byElevation.back();
        m_slabs.push_back({m_floors[top].elevation + m_floors[top].height, top});  // the roof
    }
}

std::optional<std::size_t> WifiEnvironment::floorIndex(std::string_view floorId) const {
    for (std::size_t i = 0; i < m_floors.size(); ++i) {
        if (m_floors[i].id == floorId) return i;
    }
    return std::nullopt;
}

int WifiEnvironment::countSlabs(Vec3 from, Vec3 to) const {
    int count = 0;
    for (const Slab& slab : m_slabs) {
        if ((from.z < slab.z) == (to.z < slab.z)) continue;
        const double t = (slab.z - from.z) / (to.z - from.z);
        const Vec3 p = lerp(from, to, t);
        if (m_floors[slab.floor].area.contains({p.x, p.y})) ++count;
    }
    return count;
}

int WifiEnvironment::crossingClass(const FloorData& floor, const WallObstacle& wall, Vec3 from, Vec3 to) const {
    const Vec2 p = xy(from);
    const Vec2 r = xy(to) - p;
    const Vec2 s = wall.b - wall.a;
    const double denominator = cross(r, s);
    if (denominator == 0.0) return -1;  // parallel: grazing along a wall is not passing it
    const Vec2 q = wall.a - p;
    const double tScaled = cross(q, s);
    const double uScaled = cross(q, r);
    // Most walls a ray is tested against miss it: reject them before dividing. The bounds are
    // a little loose so that only the exact test below decides a crossing at an end point.
    const double high = denominator * (1.0 + 1e-9);
    const double low = -denominator * 1e-9;
    if (denominator > 0.0 ? (tScaled < low || tScaled > high || uScaled < low || uScaled > high)
                          : (tScaled > low || tScaled < high || uScaled > low || uScaled < high))
        return -1;
    const double t = tScaled / denominator;  // along the line
    const double u = uScaled / denominator;  // along the wall
    if (t < 0.0 || t > 1.0 || u < 0.0 || u > 1.0) return -1;
    const double z = from.z + (to.z - from.z) * t;
    if (z < wall.bottom || z > wall.top) return -1;
    const double along = u * wall.length;
    for (std::uint32_t i = 0; i < wall.openingCount; ++i) {
        const WallOpening& o = floor.openings[wall.firstOpening + i];
        if (along >= o.from && along <= o.to && z >= o.bottom && z <= o.top) return o.obstacleClass;
    }
    return wall.obstacleClass;
}

namespace {

// "Mailboxing": a wall listed by several cells along a ray is tested once. Each thread stamps
// the walls it has tested with the number of the ray; numbers only grow, so stamps left by an
// earlier ray (of any environment) never match the current one.
struct WallStamps {
    std::vector<std::uint32_t> stamp;
    std::uint32_t ray = 0;

    void startRay(std::size_t walls) {
        if (stamp.size() < walls) stamp.resize(walls, 0);
        if (++ray == 0) {  // wrapped around: forget every stamp
            std::fill(stamp.begin(), stamp.end(), 0);
            ray = 1;
        }
    }
    // True the first time a wall is seen on the current ray.
    bool firstVisit(std::uint32_t wall) {
        if (stamp[wall] == ray) return false;
        stamp[wall] = ray;
        return true;
    }
};

}  // namespace

ObstacleCounts WifiEnvironment::countObstacles(Vec3 from, Vec3 to, bool walls) const {
    ObstacleCounts counts;
    counts.slabs = countSlabs(from, to);
    if (!walls) return counts;
    thread_local WallStamps stamps;
    bool started = false;
    const double dz = to.z - from.z;
    for (const FloorData& floor : m_floors) {
        if (floor.walls.empty()) continue;
        // The part of the line inside this floor's wall height band, a little longer for safety.
        double t0 = 0.0;
        double t1 = 1.0;
        if (dz == 0.0) {
            if (from.z < floor.wallBottom || from.z > floor.wallTop) continue;
        } else {
            t0 = (floor.wallBottom - from.z) / dz;
            t1 = (floor.wallTop - from.z) / dz;
            if (t0 > t1) std::swap(t0, t1);
            constexpr double kSlack = 1e-9;
            t0 = std::max(t0 - kSlack, 0.0);
            t1 = std::min(t1 + kSlack, 1.0);
            if (t0 > t1) continue;
        }
        if (!started) {
            stamps.startRay(wallCount());
            started = true;
        }
        const Vec3 a = lerp(from, to, t0);
        const Vec3 b = lerp(from, to, t1);
        floor.grid.visitCells(xy(a), xy(b), [&](std::span<const std::uint32_t> ids) {
            for (std::uint32_t id : ids) {
                if (!stamps.firstVisit(floor.firstWall + id)) continue;
                const int cls = crossingClass(floor, floor.walls[id], from, to);
                if (cls >= 0) ++counts.walls[static_cast<std::size_t>(cls)];
            }
        });
    }
    return counts;
}

ObstacleCounts WifiEnvironment::countObstaclesNaive(Vec3 from, Vec3 to, bool walls) const {
    ObstacleCounts counts;
    counts.slabs = countSlabs(from, to);
    if (!walls) return counts;
    for (const FloorData& floor : m_floors) {
        for (const WallObstacle& wall : floor.walls) {
            const int cls = crossingClass(floor, wall, from, to);
            if (cls >= 0) ++counts.walls[static_cast<std::size_t>(cls)];
        }
    }
    return counts;
}

bool WifiEnvironment::isInside(Vec3 point) const { return distanceOutside(point) == 0.0; }

double WifiEnvironment::distanceOutside(Vec3 point) const {
    if (m_byElevation.empty()) return 0.0;
    const FloorData& lowest = m_floors[m_byElevation.front()];
    const FloorData& highest = m_floors[m_byElevation.back()];
    const FloorData* storey = nullptr;
    double vertical = 0.0;
    if (point.z < lowest.elevation) {
        storey = &lowest;
        vertical = lowest.elevation - point.z;
    } else if (point.z >= highest.elevation + highest.height) {
        storey = &highest;
        vertical = point.z - (highest.elevation + highest.height);
    } else {
        for (std::size_t f : m_byElevation) {
            if (m_floors[f].elevation <= point.z) storey = &m_floors[f];
        }
    }
    return vertical + storey->area.distanceOutside({point.x, point.y});
}

}  // namespace libfloor

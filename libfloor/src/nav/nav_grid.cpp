// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/nav/nav_grid.hpp>

#include <libfloor/io/number_format.hpp>

#include "nav_grid_raster.hpp"
#include "nav_grid_sight.hpp"
#include "nav_grid_stages.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>

namespace libfloor {
namespace {

using detail::GridCell;
using detail::gridCoordinate;

// Planar directions in slot order (thesis (3.17)); slots 8 and 9 are up and down in a shaft.
constexpr std::array<std::array<std::int32_t, 2>, 8> kDirections = {
    {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}}};
constexpr std::size_t kSlotUp = 8;
constexpr std::size_t kSlotDown = 9;
// The grid header stores its origin in 32-bit centimetres: ±21 474 km. Projected plans (UTM
// northings reach 10 000 km) lie well inside; past that a region cannot be placed.
constexpr double kMaxCoordinate = 2e7;

static_assert(static_cast<int>(SurfaceClass::Ramp) == static_cast<int>(rt::NavSurfaceClass::Ramp));
static_assert(static_cast<int>(SurfaceClass::Elevator) == static_cast<int>(rt::NavSurfaceClass::Elevator));
static_assert(static_cast<int>(SurfaceClass::Door) == static_cast<int>(rt::NavSurfaceClass::Door));

bool isStairLike(SurfaceClass c) {
    return c == SurfaceClass::Stair || c == SurfaceClass::Landing || c == SurfaceClass::Escalator ||
           c == SurfaceClass::Ramp;
}

// Which class a grid point keeps when two regions put a vertex at the same height (3.18).
int keepPriority(SurfaceClass c) {
    switch (c) {
        case SurfaceClass::Door: return 0;
        case SurfaceClass::Floor: return 1;
        case SurfaceClass::Outdoor: return 2;
        case SurfaceClass::Elevator: return 3;
        case SurfaceClass::Landing: return 4;
        case SurfaceClass::Stair: return 5;
        case SurfaceClass::Escalator: return 6;
        case SurfaceClass::Ramp: return 7;
    }
    return 8;
}

struct RegionInfo {
    bool usable = false;
    std::uint8_t floor = 0;
    double slope = 0.0;       // steepest rise per metre along the quad's edges
    std::uint32_t group = 0;  // level group for the line-of-sight test
};

struct BuildVertex {
    std::int32_t i = 0;
    std::int32_t j = 0;
    double z = 0.0;
    std::uint32_t region = 0;
    SurfaceClass surfaceClass = SurfaceClass::Floor;
    std::uint8_t floor = 0;
    bool shaft = false;
};

Diagnostic diagnostic(Severity severity, std::string code, std::string elementId, std::string message,
                      std::string hint = "") {
    return {severity, std::move(code), std::move(elementId), "", 0, 0, std::move(message), std::move(hint)};
}

std::string metres(double value) { return formatNumber(value, 2) + " m"; }

bool finitePolygon(const PolygonWithHoles& polygon) {
    auto ok = [](const std::vector<Vec2>& ring) {
        return std::all_of(ring.begin(), ring.end(), [](Vec2 p) {
            return isFinite(p) && std::abs(p.x) < kMaxCoordinate && std::abs(p.y) < kMaxCoordinate;
        });
    };
    return polygon.outer.size() >= 3 && ok(polygon.outer) && std::all_of(polygon.holes.begin(), polygon.holes.end(), ok);
}

double steepness(const std::array<Vec3, 4>& corners) {
    double slope = 0.0;
    for (std::size_t k = 0; k < 4; ++k) {
        const Vec3 a = corners[k], b = corners[(k + 1) % 4];
        const double run = distance(xy(a), xy(b));
        if (run > 1e-9) slope = std::max(slope, std::abs(b.z - a.z) / run);
    }
    return slope;
}

std::vector<Diagnostic> checkOptions(const NavGridOptions& o) {
    std::vector<Diagnostic> out;
    auto bad = [&](const std::string& message) {
        out.push_back(diagnostic(Severity::Error, "nav-grid-options", "", message));
    };
    const double cm = o.spacing * 100.0;
    if (!std::isfinite(o.spacing) || o.spacing < 0.01 || o.spacing > 5.0 || std::abs(cm - std::round(cm)) > 1e-6)
        bad("grid spacing gs must be a whole number of centimetres from 1 cm to 5 m, not " + std::to_string(o.spacing));
    if (!std::isfinite(o.verticalSpacing) || o.verticalSpacing <= 0.0 || !(o.verticalSpacing < o.spacing))
        bad("vertical spacing gsz must be positive and smaller than gs, not " + std::to_string(o.verticalSpacing));
    if (!std::isfinite(o.headroom) || o.headroom < 0.0) bad("headroom must be a non-negative length");
    if (!std::isfinite(o.doorRadius) || o.doorRadius < o.spacing || o.doorRadius > 10.0)
        bad("door estimation radius must lie between gs and 10 m");
    if (!std::isfinite(o.doorEigenRatio) || o.doorEigenRatio < 1.0) bad("door eigenvalue ratio must be at least 1");
    if (!std::isfinite(o.importanceSigma) || o.importanceSigma <= 0.0) bad("importance sigma must be positive");
    if (!std::isfinite(o.importanceFloor) || o.importanceFloor <= 0.0 || o.importanceFloor > 1.0)
        bad("importance floor must lie in (0, 1]");
    return out;
}

// The room of a floor that contains a point, for naming what became unreachable.
const Room* roomAt(const Floor& floor, Vec2 p) {
    for (const Room& room : floor.rooms) {
        bool inside = false;
        for (std::size_t k = 0, n = room.points.size(); k < n; ++k) {
            const Vec2 a = room.points[k], b = room.points[(k + 1) % n];
            if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) inside = !inside;
        }
        if (inside) return &room;
    }
    return nullptr;
}

class GridBuilder {
public:
    GridBuilder(const Building& building, const WalkableSurface& surface, const NavGridOptions& options, const WorkProgress& progress)
        : m_building(building), m_surface(surface), m_options(options), m_progress(progress), m_gs(options.spacing),
          m_flatTolerance(std::min(0.01, options.verticalSpacing / 4.0)) {}

    NavGrid build();

private:
    bool prepareRegions();
    bool placeVertices();
    void addElevatorLevels(const std::vector<std::vector<GridCell>>& cells);
    void removeDuplicatesAndLowHeadroom();
    void connect();
    void keepLargestComponent();
    void writeRecords();

    std::pair<std::size_t, std::size_t> columnRange(std::int32_t i, std::int32_t j) const;
    double zTolerance(const BuildVertex& a, const BuildVertex& b, double run) const;

    const Building& m_building;
    const WalkableSurface& m_surface;
    const NavGridOptions& m_options;
    const WorkProgress& m_progress;
    double m_gs;
    double m_flatTolerance;
    NavGrid m_grid;
    std::vector<RegionInfo> m_regions;
    std::vector<std::vector<std::uint32_t>> m_groups;
    std::vector<BuildVertex> m_vertices;
    std::int32_t m_jMin = 0;
    std::vector<std::size_t> m_rowStart;  // by j - m_jMin, into m_vertices
    std::vector<std::array<std::uint32_t, rt::kNavMaxNeighbours>> m_slots;
};

bool GridBuilder::prepareRegions() {
    std::map<std::string, std::size_t> floorIndex;
    for (std::size_t f = 0; f < m_building.floors.size(); ++f) {
        floorIndex.emplace(m_building.floors[f].id, f);
        m_grid.floorIds.push_back(m_building.floors[f].id);
    }
    if (m_building.floors.size() > 255) {
        m_grid.diagnostics.push_back(diagnostic(Severity::Error, "nav-grid-too-many-floors", m_building.id,
                                                "the navigation grid numbers floors in 8 bits; this building has " +
                                                    std::to_string(m_building.floors.size()) + " floors"));
        return false;
    }
    std::map<std::tuple<int, std::size_t, double, std::string>, std::uint32_t> groupOf;
    m_regions.resize(m_surface.regions.size());
    double cellBudget = 0.0;
    for (std::size_t r = 0; r < m_surface.regions.size(); ++r) {
        const SurfaceRegion& region = m_surface.regions[r];
        m_grid.sourceElements.push_back(region.elementId);
        const auto floor = floorIndex.find(region.floorId);
        if (floor == floorIndex.end()) {
            m_grid.diagnostics.push_back(diagnostic(Severity::Warning, "nav-grid-unknown-floor", region.elementId,
                                                    "walkable region of '" + region.elementId + "' names floor '" +
                                                        region.floorId + "', which the building does not have; it is left out"));
            continue;
        }
        const bool slopeOk = !region.slope || std::all_of(region.slope->begin(), region.slope->end(),
                                                           [](Vec3 p) { return isFinite(p); });
        if (!finitePolygon(region.area) || !std::isfinite(region.z) || !slopeOk) {
            m_grid.diagnostics.push_back(diagnostic(Severity::Warning, "nav-grid-bad-region", region.elementId,
                                                    "walkable region of '" + region.elementId +
                                                        "' has fewer than 3 corners or a non-finite or far-off coordinate; it is left out"));
            continue;
        }
        RegionInfo& info = m_regions[r];
        info.usable = true;
        info.floor = static_cast<std::uint8_t>(floor->second);
        if (region.slope) info.slope = steepness(*region.slope);
        const auto key = isStairLike(region.surfaceClass)
                             ? std::make_tuple(1, floor->second, 0.0, region.elementId)
                             : std::make_tuple(0, floor->second, region.z, std::string());
        const auto [it, added] = groupOf.emplace(key, static_cast<std::uint32_t>(m_groups.size()));
        if (added) m_groups.emplace_back();
        info.group = it->second;
        m_groups[info.group].push_back(static_cast<std::uint32_t>(r));
        const detail::Bounds2 b = detail::boundsOf(region.area);
        cellBudget += ((b.max.x - b.min.x) / m_gs + 2.0) * ((b.max.y - b.min.y) / m_gs + 2.0);
    }
    if (cellBudget > static_cast<double>(m_options.maxVertices)) {
        m_grid.diagnostics.push_back(diagnostic(Severity::Error, "nav-grid-too-large", m_building.id,
                                                "the walkable regions span about " + std::to_string(static_cast<long long>(cellBudget)) +
                                                    " grid points at gs = " + metres(m_gs) + ", more than the limit of " +
                                                    std::to_string(m_options.maxVertices),
                                                "use a coarser grid spacing"));
        return false;
    }
    return true;
}

bool GridBuilder::placeVertices() {
    std::vector<std::vector<GridCell>> elevatorCells(m_surface.regions.size());
    for (std::size_t r = 0; r < m_surface.regions.size(); ++r) {
        m_progress.checkpoint(0.2 * static_cast<double>(r) / static_cast<double>(m_surface.regions.size()));
        if (!m_regions[r].usable) continue;
        const SurfaceRegion& region = m_surface.regions[r];
        std::vector<GridCell> cells = detail::rasterize(region.area, m_gs);
        for (const GridCell& cell : cells) {
            const Vec2 p{gridCoordinate(cell.i, m_gs), gridCoordinate(cell.j, m_gs)};
            // Slopes: the exact height of the surface at the grid point, not rounded (L5495).
            const double z = region.slope ? surfaceHeightAt(region, p) : region.z;
            m_vertices.push_back({cell.i, cell.j, z, static_cast<std::uint32_t>(r), region.surfaceClass,
                                  m_regions[r].floor, false});
        }
        if (region.surfaceClass == SurfaceClass::Elevator) elevatorCells[r] = std::move(cells);
    }
    addElevatorLevels(elevatorCells);
    if (m_vertices.empty()) {
        m_grid.diagnostics.push_back(diagnostic(Severity::Error, "nav-grid-empty", m_building.id,
                                                "no grid point at gs = " + metres(m_gs) + " lies on walkable ground",
                                                "check the floor polygons, or use a finer grid spacing"));
        return false;
    }
    // The origin makes every stored coordinate non-negative (the [A] note on (3.16)).
    std::int32_t iMin = std::numeric_limits<std::int32_t>::max(), jMin = iMin;
    std::int32_t iMax = std::numeric_limits<std::int32_t>::min(), jMax = iMax;
    for (const BuildVertex& v : m_vertices) {
        iMin = std::min(iMin, v.i);
        iMax = std::max(iMax, v.i);
        jMin = std::min(jMin, v.j);
        jMax = std::max(jMax, v.j);
    }
    const auto spacingCm = static_cast<std::int64_t>(std::llround(m_gs * 100.0));
    const std::int64_t extentCm = std::max<std::int64_t>(std::int64_t{iMax} - iMin, std::int64_t{jMax} - jMin) * spacingCm;
    if (extentCm > std::numeric_limits<std::uint16_t>::max()) {
        std::string far;
        for (const BuildVertex& v : m_vertices)
            if (v.i == iMax || v.j == jMax) {
                far = m_surface.regions[v.region].elementId;
                break;
            }
        m_grid.diagnostics.push_back(diagnostic(Severity::Error, "nav-grid-too-large", far,
                                                "the walkable ground spans " + metres(static_cast<double>(extentCm) / 100.0) +
                                                    " (up to '" + far + "'); the grid stores positions in 16-bit centimetres (655 m)",
                                                "check for a region drawn far from the building"));
        return false;
    }
    m_grid.header.originXCm = static_cast<std::int32_t>(iMin * spacingCm);
    m_grid.header.originYCm = static_cast<std::int32_t>(jMin * spacingCm);
    m_grid.header.spacingCm = static_cast<std::uint16_t>(spacingCm);
    m_grid.header.columnCount = static_cast<std::uint32_t>(iMax - iMin + 1);
    m_grid.header.rowCount = static_cast<std::uint32_t>(jMax - jMin + 1);
    m_jMin = jMin;
    return true;
}

// Elevator vertices between two consecutive served floors, at the grid points of both cabins.
void GridBuilder::addElevatorLevels(const std::vector<std::vector<GridCell>>& cells) {
    std::vector<std::string> order;
    std::map<std::string, std::vector<std::uint32_t>> cabins;
    for (std::size_t r = 0; r < m_surface.regions.size(); ++r) {
        if (!m_regions[r].usable || m_surface.regions[r].surfaceClass != SurfaceClass::Elevator) continue;
        auto [it, added] = cabins.try_emplace(m_surface.regions[r].elementId);
        if (added) order.push_back(m_surface.regions[r].elementId);
        it->second.push_back(static_cast<std::uint32_t>(r));
    }
    for (const std::string& elevator : order) {
        std::vector<std::uint32_t>& regions = cabins[elevator];
        std::stable_sort(regions.begin(), regions.end(), [&](std::uint32_t a, std::uint32_t b) {
            return std::make_pair(m_surface.regions[a].z, m_regions[a].floor) <
                   std::make_pair(m_surface.regions[b].z, m_regions[b].floor);
        });
        // Cabin pieces per level: (cell, region) sorted by cell.
        struct Level {
            double z;
            std::uint8_t floor;
            std::vector<std::tuple<std::int32_t, std::int32_t, std::uint32_t>> cells;
        };
        std::vector<Level> levels;
        for (std::uint32_t r : regions) {
            if (levels.empty() || levels.back().floor != m_regions[r].floor)
                levels.push_back({m_surface.regions[r].z, m_regions[r].floor, {}});
            for (const GridCell& c : cells[r]) levels.back().cells.emplace_back(c.j, c.i, r);
        }
        for (Level& level : levels) std::sort(level.cells.begin(), level.cells.end());
        for (std::size_t k = 0; k + 1 < levels.size(); ++k) {
            const Level& lower = levels[k];
            const Level& upper = levels[k + 1];
            const double rise = upper.z - lower.z;
            if (rise <= m_flatTolerance) continue;
            const auto steps = std::max<long>(1, std::lround(rise / m_options.verticalSpacing));
            std::size_t shared = 0;
            auto u = upper.cells.begin();
            for (const auto& [j, i, r] : lower.cells) {
                while (u != upper.cells.end() && std::make_pair(std::get<0>(*u), std::get<1>(*u)) < std::make_pair(j, i)) ++u;
                if (u == upper.cells.end() || std::get<0>(*u) != j || std::get<1>(*u) != i) continue;
                ++shared;
                for (long s = 1; s < steps; ++s)
                    m_vertices.push_back({i, j, lower.z + rise * static_cast<double>(s) / static_cast<double>(steps), r,
                                          SurfaceClass::Elevator, lower.floor, true});
            }
            if (shared == 0)
                m_grid.diagnostics.push_back(diagnostic(
                    Severity::Warning, "nav-grid-elevator-unconnected", elevator,
                    "the cabins of elevator '" + elevator + "' on floors '" + m_grid.floorIds[lower.floor] + "' and '" +
                        m_grid.floorIds[upper.floor] + "' share no grid point at gs = " + metres(m_gs) +
                        "; the grid cannot ride it between them",
                    "draw the shaft the same on every floor, or use a finer grid spacing"));
        }
    }
}

void GridBuilder::removeDuplicatesAndLowHeadroom() {
    std::sort(m_vertices.begin(), m_vertices.end(), [](const BuildVertex& a, const BuildVertex& b) {
        return std::tie(a.j, a.i, a.z, a.region) < std::tie(b.j, b.i, b.z, b.region);
    });
    std::vector<BuildVertex> kept;
    kept.reserve(m_vertices.size());
    std::map<std::string, std::size_t> lowHeadroom;  // stair id -> vertices removed under or over it
    for (std::size_t begin = 0; begin < m_vertices.size();) {
        std::size_t end = begin;
        while (end < m_vertices.size() && m_vertices[end].i == m_vertices[begin].i && m_vertices[end].j == m_vertices[begin].j) ++end;
        // (3.18): one vertex per height; the clearest class wins.
        std::vector<BuildVertex> column;
        for (std::size_t k = begin; k < end;) {
            std::size_t next = k;
            std::size_t best = k;
            while (next < end && m_vertices[next].z - m_vertices[k].z <= m_flatTolerance) {
                const auto rank = [&](std::size_t x) {
                    return std::make_pair(keepPriority(m_vertices[x].surfaceClass), m_vertices[x].region);
                };
                if (rank(next) < rank(best)) best = next;
                ++next;
            }
            column.push_back(m_vertices[best]);
            k = next;
        }
        // Step 4: no walking where a stair passes less than the headroom above or below.
        for (const BuildVertex& v : column) {
            bool cramped = false;
            if (!isStairLike(v.surfaceClass))
                for (const BuildVertex& s : column)
                    if (isStairLike(s.surfaceClass) && std::abs(s.z - v.z) < m_options.headroom) {
                        cramped = true;
                        ++lowHeadroom[m_surface.regions[s.region].elementId];
                        break;
                    }
            if (!cramped) kept.push_back(v);
        }
        begin = end;
    }
    for (const auto& [stair, count] : lowHeadroom)
        m_grid.diagnostics.push_back(diagnostic(Severity::Info, "nav-grid-headroom", stair,
                                                std::to_string(count) + " grid points less than " + metres(m_options.headroom) +
                                                    " above or below stair '" + stair + "' are not walkable"));
    m_vertices = std::move(kept);
    m_rowStart.assign(m_grid.header.rowCount + 1, 0);
    for (const BuildVertex& v : m_vertices) ++m_rowStart[static_cast<std::size_t>(v.j - m_jMin) + 1];
    for (std::size_t r = 0; r + 1 < m_rowStart.size(); ++r) m_rowStart[r + 1] += m_rowStart[r];
}

std::pair<std::size_t, std::size_t> GridBuilder::columnRange(std::int32_t i, std::int32_t j) const {
    if (j < m_jMin || static_cast<std::size_t>(j - m_jMin) + 1 >= m_rowStart.size()) return {0, 0};
    const auto row = static_cast<std::size_t>(j - m_jMin);
    const auto first = m_vertices.begin() + static_cast<std::ptrdiff_t>(m_rowStart[row]);
    const auto last = m_vertices.begin() + static_cast<std::ptrdiff_t>(m_rowStart[row + 1]);
    const auto lo = std::lower_bound(first, last, i, [](const BuildVertex& v, std::int32_t x) { return v.i < x; });
    auto hi = lo;
    while (hi != last && hi->i == i) ++hi;
    return {static_cast<std::size_t>(lo - m_vertices.begin()), static_cast<std::size_t>(hi - m_vertices.begin())};
}

// The z band of (3.19): flat to flat nearly equal; onto or along a slope, what the slope rises.
double GridBuilder::zTolerance(const BuildVertex& a, const BuildVertex& b, double run) const {
    const double slope = std::max(m_regions[a.region].slope, m_regions[b.region].slope);
    return m_flatTolerance + 1.25 * slope * run;
}

void GridBuilder::connect() {
    const detail::LevelBoundaries sight(m_surface, m_groups, std::max(1.0, 4.0 * m_gs));
    m_slots.assign(m_vertices.size(), {});
    for (auto& slots : m_slots) slots.fill(rt::kNoVertex);
    for (std::size_t v = 0; v < m_vertices.size(); ++v) {
        const BuildVertex& a = m_vertices[v];
        const Vec2 p{gridCoordinate(a.i, m_gs), gridCoordinate(a.j, m_gs)};
        // Each pair once, from the vertex with the smaller (j, i): directions E, NE, N, NW.
        for (std::size_t d = 0; d < 4; ++d) {
            const auto [lo, hi] = columnRange(a.i + kDirections[d][0], a.j + kDirections[d][1]);
            const double run = (d % 2 == 0) ? m_gs : m_gs * std::sqrt(2.0);
            std::size_t best = rt::kNoVertex;
            double bestDz = 0.0;
            for (std::size_t u = lo; u < hi; ++u) {
                const double dz = std::abs(m_vertices[u].z - a.z);
                if (dz <= zTolerance(a, m_vertices[u], run) && (best == rt::kNoVertex || dz < bestDz)) {
                    best = u;
                    bestDz = dz;
                }
            }
            if (best == rt::kNoVertex) continue;
            const std::size_t back = d + 4;
            if (m_slots[v][d] != rt::kNoVertex || m_slots[best][back] != rt::kNoVertex) continue;
            const BuildVertex& b = m_vertices[best];
            const Vec2 q{gridCoordinate(b.i, m_gs), gridCoordinate(b.j, m_gs)};
            if (!sight.segmentClear(m_regions[a.region].group, m_regions[b.region].group, p, q)) continue;
            m_slots[v][d] = static_cast<std::uint32_t>(best);
            m_slots[best][back] = static_cast<std::uint32_t>(v);
        }
        // Riding an elevator: the next level of the same column.
        if (a.surfaceClass == SurfaceClass::Elevator && v + 1 < m_vertices.size()) {
            const BuildVertex& b = m_vertices[v + 1];
            if (b.i == a.i && b.j == a.j && b.surfaceClass == SurfaceClass::Elevator &&
                b.z - a.z <= 1.5 * m_options.verticalSpacing + 1e-9) {
                m_slots[v][kSlotUp] = static_cast<std::uint32_t>(v + 1);
                m_slots[v + 1][kSlotDown] = static_cast<std::uint32_t>(v);
            }
        }
    }
}

void GridBuilder::keepLargestComponent() {
    const std::size_t n = m_vertices.size();
    std::vector<std::uint32_t> component(n, rt::kNoVertex);
    std::vector<std::size_t> sizes;
    std::vector<std::uint32_t> queue;
    for (std::size_t start = 0; start < n; ++start) {
        if (component[start] != rt::kNoVertex) continue;
        const auto id = static_cast<std::uint32_t>(sizes.size());
        queue.assign(1, static_cast<std::uint32_t>(start));
        component[start] = id;
        for (std::size_t head = 0; head < queue.size(); ++head)
            for (std::uint32_t u : m_slots[queue[head]])
                if (u != rt::kNoVertex && component[u] == rt::kNoVertex) {
                    component[u] = id;
                    queue.push_back(u);
                }
        sizes.push_back(queue.size());
    }
    const auto largest = static_cast<std::uint32_t>(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
    // Report what is dropped: pieces of 1 m² or more by the room they lie in, the rest per floor.
    const double pieceReport = 1.0 / (m_gs * m_gs);
    std::vector<std::vector<std::uint32_t>> members(sizes.size());
    for (std::size_t v = 0; v < n; ++v)
        if (component[v] != largest) members[component[v]].push_back(static_cast<std::uint32_t>(v));
    std::vector<std::size_t> smallDropped(m_grid.floorIds.size(), 0), smallPieces(m_grid.floorIds.size(), 0);
    for (std::size_t c = 0; c < sizes.size(); ++c) {
        if (c == largest) continue;
        // Ground area: without the levels inside an elevator shaft.
        std::vector<std::uint32_t> ground;
        for (std::uint32_t v : members[c])
            if (!m_vertices[v].shaft) ground.push_back(v);
        if (ground.empty()) ground = members[c];
        // A vertex from the middle of the piece names it (the first one may sit on a room's edge):
        // a door, stair or elevator by its own id, floor ground by the room it lies in.
        const BuildVertex& first = m_vertices[ground[ground.size() / 2]];
        if (static_cast<double>(ground.size()) < pieceReport) {
            smallDropped[first.floor] += sizes[c];
            ++smallPieces[first.floor];
            continue;
        }
        const Floor& floor = m_building.floors[first.floor];
        const bool onGround = first.surfaceClass == SurfaceClass::Floor || first.surfaceClass == SurfaceClass::Outdoor;
        const Room* room = onGround ? roomAt(floor, {gridCoordinate(first.i, m_gs), gridCoordinate(first.j, m_gs)}) : nullptr;
        const std::string element = room ? room->id : m_surface.regions[first.region].elementId;
        m_grid.diagnostics.push_back(diagnostic(
            Severity::Warning, "nav-grid-unreachable", element,
            "about " + std::to_string(static_cast<long long>(std::llround(static_cast<double>(ground.size()) * m_gs * m_gs))) +
                " m² of walkable ground of '" + element + "' (floor '" + floor.id + "')" +
                " cannot be reached from the rest of the building; it is left out of the navigation grid",
            "check the doors into it (wide enough, inside their wall) and the stairs and elevators serving it"));
    }
    for (std::size_t f = 0; f < smallDropped.size(); ++f)
        if (smallDropped[f] > 0)
            m_grid.diagnostics.push_back(diagnostic(Severity::Info, "nav-grid-fragments", m_grid.floorIds[f],
                                                    std::to_string(smallDropped[f]) + " isolated grid points in " +
                                                        std::to_string(smallPieces[f]) + " small pieces on floor '" +
                                                        m_grid.floorIds[f] + "' are left out"));
    std::vector<std::uint32_t> newIndex(n, rt::kNoVertex);
    std::vector<BuildVertex> vertices;
    std::vector<std::array<std::uint32_t, rt::kNavMaxNeighbours>> slots;
    for (std::size_t v = 0; v < n; ++v)
        if (component[v] == largest) {
            newIndex[v] = static_cast<std::uint32_t>(vertices.size());
            vertices.push_back(m_vertices[v]);
            slots.push_back(m_slots[v]);
        }
    for (auto& s : slots)
        for (std::uint32_t& u : s)
            if (u != rt::kNoVertex) u = newIndex[u];
    m_vertices = std::move(vertices);
    m_slots = std::move(slots);
}

void GridBuilder::writeRecords() {
    rt::NavGridHeader& h = m_grid.header;
    h.floorCount = static_cast<std::uint16_t>(m_grid.floorIds.size());
    h.verticalSpacing = static_cast<float>(m_options.verticalSpacing);
    h.importanceSigma = static_cast<float>(m_options.importanceSigma);
    h.importanceFloor = static_cast<float>(m_options.importanceFloor);
    const std::int32_t iOrigin = h.originXCm / h.spacingCm;
    m_grid.vertices.reserve(m_vertices.size());
    m_grid.rowStart.assign(h.rowCount + 1, 0);
    for (std::size_t v = 0; v < m_vertices.size(); ++v) {
        const BuildVertex& b = m_vertices[v];
        rt::NavGridVertex record{};
        record.xCm = static_cast<std::uint16_t>((b.i - iOrigin) * h.spacingCm);
        record.yCm = static_cast<std::uint16_t>((b.j - m_jMin) * h.spacingCm);
        record.z = static_cast<float>(b.z);
        record.firstNeighbour = static_cast<std::uint32_t>(m_grid.neighbours.size());
        std::size_t planar = 0;
        for (std::size_t s = 0; s < rt::kNavMaxNeighbours; ++s)
            if (m_slots[v][s] != rt::kNoVertex) {
                m_grid.neighbours.push_back(m_slots[v][s]);
                if (s < kDirections.size()) ++planar;
            }
        record.neighbourCount = static_cast<std::uint8_t>(m_grid.neighbours.size() - record.firstNeighbour);
        record.surfaceClass = static_cast<std::uint8_t>(b.surfaceClass);
        record.floorIndex = b.floor;
        if (b.surfaceClass == SurfaceClass::Door) record.flags |= rt::kNavDoor;
        if (b.surfaceClass == SurfaceClass::Outdoor) record.flags |= rt::kNavOutdoor;
        if (planar < kDirections.size()) record.flags |= rt::kNavExterior;
        if (b.shaft) record.flags |= rt::kNavShaft;
        m_grid.vertices.push_back(record);
        m_grid.sourceRegion.push_back(b.region);
        ++m_grid.rowStart[static_cast<std::size_t>(b.j - m_jMin) + 1];
    }
    for (std::size_t r = 0; r + 1 < m_grid.rowStart.size(); ++r) m_grid.rowStart[r + 1] += m_grid.rowStart[r];
    h.vertexCount = static_cast<std::uint32_t>(m_grid.vertices.size());
    h.neighbourCount = static_cast<std::uint32_t>(m_grid.neighbours.size());
    // Payload offsets (see libfloor_rt/nav_grid.hpp), each array 8-byte aligned.
    auto align8 = [](std::uint64_t x) { return (x + 7) / 8 * 8; };
    const std::uint64_t vertexOffset = sizeof(rt::NavGridHeader);
    const std::uint64_t neighbourOffset = align8(vertexOffset + sizeof(rt::NavGridVertex) * m_grid.vertices.size());
    const std::uint64_t rowOffset = align8(neighbourOffset + sizeof(std::uint32_t) * m_grid.neighbours.size());
    h.vertexOffset = static_cast<std::uint32_t>(vertexOffset);
    h.neighbourOffset = static_cast<std::uint32_t>(neighbourOffset);
    h.rowOffset = static_cast<std::uint32_t>(rowOffset);
}

NavGrid GridBuilder::build() {
    m_grid.diagnostics = checkOptions(m_options);
    if (hasErrors(m_grid.diagnostics)) return std::move(m_grid);
    if (!prepareRegions() || !placeVertices()) return std::move(m_grid);
    // Shares as measured on a generated 5-floor building: the edges and the importance dominate.
    m_progress.checkpoint(0.2);
    removeDuplicatesAndLowHeadroom();
    m_progress.checkpoint(0.3);
    connect();
    m_progress.checkpoint(0.55);
    keepLargestComponent();
    m_progress.checkpoint(0.6);
    writeRecords();
    m_progress.checkpoint(0.7);
    std::vector<bool> estimate(m_grid.floorIds.size(), m_options.doorEstimation == DoorEstimation::Always);
    if (m_options.doorEstimation == DoorEstimation::FloorsWithoutDoors) {
        std::vector<bool> hasDoor(m_grid.floorIds.size(), false);
        for (std::size_t r = 0; r < m_surface.regions.size(); ++r)
            if (m_regions[r].usable && m_surface.regions[r].surfaceClass == SurfaceClass::Door) hasDoor[m_regions[r].floor] = true;
        for (std::size_t f = 0; f < estimate.size(); ++f) estimate[f] = !hasDoor[f];
    }
    detail::estimateDoors(m_grid, estimate, m_options);
    m_progress.checkpoint(0.75);
    detail::computeImportance(m_grid, m_options);
    m_progress.checkpoint(1.0);
    return std::move(m_grid);
}

}  // namespace

rt::NavGridView NavGrid::view() const {
    rt::NavGridView v;
    v.header = header;
    v.vertices = vertices;
    v.neighbours = neighbours;
    v.rowStart = rowStart;
    return v;
}

NavGrid buildNavGrid(const Building& building, const WalkableSurface& surface, const NavGridOptions& options,
                     const WorkProgress& progress) {
    return GridBuilder(building, surface, options, progress).build();
}

}  // namespace libfloor

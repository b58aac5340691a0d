// SPDX-License-Identifier: GPL-3.0-or-later
#include "geojson_crs.hpp"

#include <proj.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>

namespace libfloor::geojson {

namespace {

using nlohmann::json;

// One PROJ context and transformation for one import: PROJ objects are not shared between
// threads, and no network grids are fetched (PROJ's default), so the result depends on the
// installed proj.db only.
class ProjTransform {
public:
    explicit ProjTransform(int epsgCode) : m_context(proj_context_create()) {
        if (!m_context) return;
        proj_log_level(m_context, PJ_LOG_NONE);
        const std::string from = "EPSG:" + std::to_string(epsgCode);
        PJ* raw = proj_create_crs_to_crs(m_context, from.c_str(), "EPSG:4326", nullptr);
        if (!raw) {
            m_error = proj_context_errno_string(m_context, proj_context_errno(m_context));
            return;
        }
        // Longitude first, whatever axis order the CRS definitions give.
        m_transform = proj_normalize_for_visualization(m_context, raw);
        proj_destroy(raw);
        if (!m_transform) m_error = proj_context_errno_string(m_context, proj_context_errno(m_context));
    }
    ~ProjTransform() {
        if (m_transform) proj_destroy(m_transform);
        if (m_context) proj_context_destroy(m_context);
    }
    ProjTransform(const ProjTransform&) = delete;
    ProjTransform& operator=(const ProjTransform&) = delete;

    bool usable() const { return m_transform != nullptr; }
    const std::string& error() const { return m_error; }

    std::optional<Position> toLonLat(Position p) const {
        PJ_COORD c = proj_coord(p.x, p.y, 0.0, 0.0);
        c = proj_trans(m_transform, PJ_FWD, c);
        const double lon = c.lpzt.lam;
        const double lat = c.lpzt.phi;
        if (!std::isfinite(lon) || !std::isfinite(lat) || std::abs(lon) > 180.0 || std::abs(lat) > 90.0) return std::nullopt;
        return Position{lon, lat};
    }

private:
    PJ_CONTEXT* m_context = nullptr;
    PJ* m_transform = nullptr;
    std::string m_error = "PROJ could not be started";
};

bool isLonLatName(const std::string& name) {
    return name.ends_with("CRS84") || name.ends_with("crs84") || epsgCodeOf(name) == 4326;
}

}  // namespace

std::optional<int> epsgCodeOf(const std::string& name) {
    const std::size_t at = name.rfind("EPSG:");
    if (at == std::string::npos) return std::nullopt;
    // The code is the last ':'-separated field ("EPSG:32632", "urn:ogc:def:crs:EPSG::32632").
    const std::size_t colon = name.rfind(':');
    const std::string_view digits = std::string_view(name).substr(colon + 1);
    int code = 0;
    const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), code);
    if (error != std::errc{} || end != digits.data() + digits.size() || digits.empty() || code <= 0) return std::nullopt;
    return code;
}

std::optional<ResolvedCrs> resolveCrs(const GeoJsonImportOptions& options, const json& document, const std::string& fileName,
                                      ImportLog& log) {
    if (options.crs != GeoJsonCrs::FromFile) return ResolvedCrs{options.crs, options.epsgCode, "--crs"};
    const auto member = document.is_object() ? document.find("crs") : document.end();
    if (!document.is_object() || member == document.end() || member->is_null()) {
        return ResolvedCrs{GeoJsonCrs::Wgs84, 0, "RFC 7946 default"};
    }
    const json& crs = *member;
    std::string name;
    if (crs.is_object() && crs.contains("properties") && crs["properties"].is_object()) {
        const json& properties = crs["properties"];
        if (properties.contains("name") && properties["name"].is_string()) name = properties["name"].get<std::string>();
        else if (properties.contains("code") && properties["code"].is_number_integer()) name = "EPSG:" + properties["code"].dump();
    }
    if (!name.empty() && isLonLatName(name)) return ResolvedCrs{GeoJsonCrs::Wgs84, 0, "the file's crs member"};
    if (const std::optional<int> code = name.empty() ? std::nullopt : epsgCodeOf(name)) {
        if (const std::optional<std::string> problem = checkEpsgCode(*code)) {
            log.file(Severity::Error, "geojson-crs", fileName, "/crs", "crs '" + name + "': " + *problem,
                     "give the plan's CRS with --crs EPSG:<code>, or --crs local for metres taken as they are");
            return std::nullopt;
        }
        return ResolvedCrs{GeoJsonCrs::Epsg, *code, "the file's crs member"};
    }
    log.file(Severity::Error, "geojson-crs", fileName, "/crs",
             "the crs member " + crs.dump() + " names no EPSG code and is not CRS84",
             "give the plan's CRS with --crs EPSG:<code>, or --crs local for metres taken as they are");
    return std::nullopt;
}

std::optional<std::string> checkEpsgCode(int epsgCode) {
    const ProjTransform transform(epsgCode);
    if (transform.usable()) return std::nullopt;
    return "PROJ knows no transformation from EPSG:" + std::to_string(epsgCode) + " to WGS-84 (" + transform.error() + ")";
}

Frame projectedFrame(std::vector<SourceFeature>& features, int epsgCode,
                     const std::function<bool(const SourceFeature&)>& counts, ImportLog& log) {
    const ProjTransform transform(epsgCode);
    const std::string crs = "EPSG:" + std::to_string(epsgCode);
    constexpr double inf = std::numeric_limits<double>::infinity();
    Vec2 low{inf, inf};
    Vec2 high{-inf, -inf};
    for (SourceFeature& f : features) {
        if (!f.geometryValid) continue;
        std::string failed;  // the pointer of the first position that does not transform
        std::vector<Position> seen;
        const auto check = [&](const Position& p, const std::string& pointer) {
            if (failed.empty() && !transform.toLonLat(p)) failed = pointer;
            seen.push_back(p);
        };
        for (const Polygon& polygon : f.geometry.polygons) {
            for (const Ring& ring : polygon.rings) {
                for (const Position& p : ring.points) check(p, ring.pointer);
            }
        }
        for (const Line& line : f.geometry.lines) {
            for (const Position& p : line.points) check(p, line.pointer);
        }
        for (const PointGeometry& point : f.geometry.points) check(point.position, point.pointer);
        if (!failed.empty()) {
            f.geometryValid = false;
            log.feature(Severity::Error, "geojson-coordinate", f, failed,
                        "a position does not transform from " + crs + " to WGS-84 longitude/latitude",
                        "check that the file is in " + crs + ", or give its CRS with --crs");
            continue;
        }
        if (!counts(f)) continue;
        for (const Position& p : seen) {
            low = {std::min(low.x, p.x), std::min(low.y, p.y)};
            high = {std::max(high.x, p.x), std::max(high.y, p.y)};
        }
    }
    Frame frame;
    if (!std::isfinite(low.x)) return frame;
    const Position centre{(low.x + high.x) / 2.0, (low.y + high.y) / 2.0};
    const std::optional<Position> centreLonLat = transform.toLonLat(centre);
    constexpr double kProbe = 100.0;  // grid metres east of the centre: sets scale and convergence
    const std::optional<Position> eastLonLat = transform.toLonLat({centre.x + kProbe, centre.y});
    if (!centreLonLat || !eastLonLat) return frame;
    const TangentPlane plane(centreLonLat->x, centreLonLat->y);
    const Vec2 gridEast = plane.eastNorth(*eastLonLat);
    frame.scale = length(gridEast) / kProbe;
    frame.offset = low;
    const Vec2 centrePlan = frame.toPlan(centre);
    frame.origin = GeoOrigin{.latitude = centreLonLat->y,
                             .longitude = centreLonLat->x,
                             .altitude = 0.0,
                             .local = {centrePlan.x, centrePlan.y, 0.0},
                             .rotationDeg = std::atan2(gridEast.y, gridEast.x) * 180.0 / std::numbers::pi};
    return frame;
}

}  // namespace libfloor::geojson

// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/plan/accuracy_map.hpp>

#include <libfloor/wifi/segment_grid.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <queue>
#include <stdexcept>
#include <utility>

namespace libfloor {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kChordDirections = 8;
// A beacon counts for the vertices of its own storey: the bundle's beacon model has no slab loss.
constexpr double kSameStoreyM = 1.5;

bool positiveFinite(double v) { return std::isfinite(v) && v > 0.0; }

// The distance from `origin` along unit `direction` to the nearest boundary segment, at most `limit`.
double rayToBoundary(const SegmentGrid& grid, const std::vector<GridSegment>& segments, Vec2 origin, Vec2 direction,
                     double limit) {
    double best = limit;
    const Vec2 end{origin.x + direction.x * limit, origin.y + direction.y * limit};
    grid.visitCells(origin, end, [&](std::span<const std::uint32_t> ids) {
        for (std::uint32_t id : ids) {
            const GridSegment& s = segments[id];
            const double ex = s.b.x - s.a.x;
            const double ey = s.b.y - s.a.y;
            const double denominator = direction.x * ey - direction.y * ex;
            if (std::abs(denominator) < 1e-12) continue;
            const double wx = s.a.x - origin.x;
            const double wy = s.a.y - origin.y;
            const double t = (wx * ey - wy * ex) / denominator;           // along the ray
            const double u = (wx * direction.y - wy * direction.x) / denominator;  // along the segment
            if (t > 1e-9 && u >= -1e-9 && u <= 1.0 + 1e-9 && t < best) best = t;
        }
    });
    return best;
}

std::vector<Information2> geometryInformation(const AccuracyModel& model, const rt::NavMeshView& mesh, double maxChord) {
    const std::size_t triangles = model.centroid.size();
    std::vector<Information2> out(triangles, Information2{0.0, 0.0, 0.0});
    for (std::uint16_t f = 0; f < mesh.floorCount; ++f) {
        std::vector<GridSegment> boundary;
        for (const rt::NavTriangle& t : mesh.triangles) {
            if (t.floor != f) continue;
            for (int e = 0; e < 3; ++e) {
                if (t.neighbour[e] != rt::kNavNoNeighbour) continue;
                boundary.push_back({model.vertex[t.v[e]], model.vertex[t.v[(e + 1) % 3]]});
            }
        }
        const SegmentGrid grid(boundary, 0.0);
        for (std::size_t i = 0; i < triangles; ++i) {
            if (model.floor[i] != f) continue;
            Information2 j{0.0, 0.0, 0.0};
            for (int k = 0; k < kChordDirections; ++k) {
                const double angle = std::numbers::pi * k / kChordDirections;
                const Vec2 u{std::cos(angle), std::sin(angle)};
                const double chord = rayToBoundary(grid, boundary, model.centroid[i], u, maxChord) +
                                     rayToBoundary(grid, boundary, model.centroid[i], {-u.x, -u.y}, maxChord);
                const double information = 12.0 / (std::max(chord, 1e-3) * std::max(chord, 1e-3));
                j[0] += information * u.x * u.x;
                j[1] += information * u.x * u.y;
                j[2] += information * u.y * u.y;
            }
            for (double& v : j) v *= 2.0 / kChordDirections;
            out[i] = j;
        }
    }
    return out;
}

// Triangles within `radius` of each triangle (centroid to centroid across shared edges), itself first.
void computeReach(AccuracyModel& model, const rt::NavMeshView& mesh, double radius) {
    const std::size_t triangles = model.centroid.size();
    model.reachStart.assign(1, 0);
    model.reach.clear();
    std::vector<double> distance(triangles, std::numeric_limits<double>::infinity());
    std::vector<std::uint32_t> touched;
    using Entry = std::pair<double, std::uint32_t>;
    for (std::uint32_t start = 0; start < triangles; ++start) {
        std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
        distance[start] = 0.0;
        touched.push_back(start);
        queue.push({0.0, start});
        std::vector<std::uint32_t> found;
        while (!queue.empty()) {
            const auto [d, t] = queue.top();
            queue.pop();
            if (d > distance[t]) continue;
            found.push_back(t);
            for (std::int32_t n : mesh.triangles[t].neighbour) {
                if (n == rt::kNavNoNeighbour) continue;
                const auto next = static_cast<std::uint32_t>(n);
                const Vec2 a = model.centroid[t];
                const Vec2 b = model.centroid[next];
                const double nd = d + std::hypot(b.x - a.x, b.y - a.y);
                if (nd > radius || nd >= distance[next]) continue;
                if (std::isinf(distance[next])) touched.push_back(next);
                distance[next] = nd;
                queue.push({nd, next});
            }
        }
        std::sort(found.begin() + 1, found.end());
        model.reach.insert(model.reach.end(), found.begin(), found.end());
        model.reachStart.push_back(static_cast<std::uint32_t>(model.reach.size()));
        for (std::uint32_t t : touched) distance[t] = std::numeric_limits<double>::infinity();
        touched.clear();
    }
}

// One sample per occupied square cell of each floor: the triangle whose centroid is nearest the
// cell's centre. Cells grow by a quarter until the floor has at most `maxSamples`.
void chooseSamples(AccuracyModel& model, double cellSize, std::size_t maxSamples) {
    const std::size_t triangles = model.centroid.size();
    model.sampleOf.assign(triangles, 0);
    model.floorSampleStart.assign(1, 0);
    for (std::uint16_t f = 0; f < model.floorIds.size(); ++f) {
        std::vector<std::uint32_t> onFloor;
        double minX = std::numeric_limits<double>::infinity(), minY = minX;
        for (std::uint32_t t = 0; t < triangles; ++t) {
            if (model.floor[t] != f) continue;
            onFloor.push_back(t);
            minX = std::min(minX, model.centroid[t].x);
            minY = std::min(minY, model.centroid[t].y);
        }
        double cell = cellSize;
        std::map<std::pair<long, long>, std::vector<std::uint32_t>> cells;
        for (;;) {
            cells.clear();
            for (std::uint32_t t : onFloor)
                cells[{static_cast<long>(std::floor((model.centroid[t].y - minY) / cell)),
                       static_cast<long>(std::floor((model.centroid[t].x - minX) / cell))}]
                    .push_back(t);
            if (cells.size() <= std::max<std::size_t>(maxSamples, 1)) break;
            cell *= 1.25;
        }
        for (const auto& [key, members] : cells) {
            const Vec2 centre{minX + (static_cast<double>(key.second) + 0.5) * cell,
                              minY + (static_cast<double>(key.first) + 0.5) * cell};
            std::uint32_t best = members.front();
            double bestDistance = std::numeric_limits<double>::infinity();
            double area = 0.0;
            for (std::uint32_t t : members) {
                const double d = std::hypot(model.centroid[t].x - centre.x, model.centroid[t].y - centre.y);
                if (d < bestDistance) {
                    bestDistance = d;
                    best = t;
                }
                area += model.area[t];
                model.sampleOf[t] = static_cast<std::uint32_t>(model.sampleTriangle.size());
            }
            model.sampleTriangle.push_back(best);
            model.sampleArea.push_back(area);
        }
        model.floorSampleStart.push_back(static_cast<std::uint32_t>(model.sampleTriangle.size()));
    }
    model.distance2.clear();
    for (std::uint16_t f = 0; f < model.floorIds.size(); ++f) {
        const std::size_t n = model.floorSampleStart[f + 1] - model.floorSampleStart[f];
        model.distance2.emplace_back(n * n, 0.0f);
    }
}

// D² of one transmitter between samples i and j.
double pairDistance2(const TransmitterContribution& c, std::uint32_t i, std::uint32_t j) {
    const double difference = c.sampleLevel[i] - c.sampleLevel[j];
    if (difference == 0.0) return 0.0;
    const double variance = 0.5 * (c.sampleVariance[i] + c.sampleVariance[j]);
    return variance > 0.0 ? difference * difference / variance : 0.0;
}

void addDistances(AccuracyModel& model, const TransmitterContribution& c) {
    for (std::uint16_t f = 0; f < model.floorIds.size(); ++f) {
        const std::uint32_t first = model.floorSampleStart[f];
        const std::uint32_t n = model.floorSampleStart[f + 1] - first;
        std::vector<float>& d2 = model.distance2[f];
        for (std::uint32_t i = 0; i < n; ++i)
            for (std::uint32_t j = i + 1; j < n; ++j) {
                const auto d = static_cast<float>(pairDistance2(c, first + i, first + j));
                d2[i * n + j] += d;
                d2[j * n + i] += d;
            }
    }
}

void add(std::vector<Information2>& into, const std::vector<Information2>& from) {
    for (std::size_t i = 0; i < into.size(); ++i)
        for (int k = 0; k < 3; ++k) into[i][k] += from[i][k];
}

}  // namespace

std::string checkAccuracyMapOptions(const AccuracyMapOptions& o) {
    if (!std::isfinite(o.detectionDbm) || o.detectionDbm < -128.0 || o.detectionDbm > 0.0)
        return "the Wi-Fi detection level must be between -128 and 0 dBm";
    if (!std::isfinite(o.bleDetectionDbm) || o.bleDetectionDbm < -128.0 || o.bleDetectionDbm > 0.0)
        return "the beacon detection level must be between -128 and 0 dBm";
    if (!positiveFinite(o.scanSigmaDb) || o.scanSigmaDb > 50.0) return "the scan sigma must be above 0 and at most 50 dB";
    if (!std::isfinite(o.modelSigmaDb) || o.modelSigmaDb < 0.0 || o.modelSigmaDb > 50.0)
        return "the model sigma must be between 0 and 50 dB";
    if (!std::isfinite(o.walkRadiusM) || o.walkRadiusM < 0.0 || o.walkRadiusM > 50.0)
        return "the walk radius must be between 0 and 50 m";
    if (!std::isfinite(o.scansCombined) || o.scansCombined < 1.0 || o.scansCombined > 100.0)
        return "the scans combined must be between 1 and 100";
    if (!std::isfinite(o.maxChordM) || o.maxChordM < 1.0 || o.maxChordM > 1000.0)
        return "the longest chord must be between 1 and 1000 m";
    if (!positiveFinite(o.targetM) || o.targetM > 1000.0) return "the target must be above 0 and at most 1000 m";
    if (!std::isfinite(o.ambiguityCellM) || o.ambiguityCellM < 0.5 || o.ambiguityCellM > 100.0)
        return "the ambiguity cell must be between 0.5 and 100 m";
    if (o.maxSamplesPerFloor < 1 || o.maxSamplesPerFloor > 10000)
        return "the ambiguity samples per floor must be between 1 and 10000";
    return {};
}

namespace {

std::vector<Information2> transmitterInformation(const AccuracyModel& model, const TransmitterField& field) {
    const std::size_t vertices = model.vertex.size();
    const auto heard = [&](std::uint32_t v) { return std::isfinite(field.rssi[v]) && field.rssi[v] >= field.detectionDbm; };
    // Least-squares gradient at each heard vertex over its neighbours with a value.
    std::vector<Vec2> gradient(vertices, Vec2{kNaN, kNaN});
    for (std::uint32_t v = 0; v < vertices; ++v) {
        if (!heard(v)) continue;
        double sxx = 0.0, sxy = 0.0, syy = 0.0, bx = 0.0, by = 0.0;
        for (std::uint32_t k = model.ringStart[v]; k < model.ringStart[v + 1]; ++k) {
            const std::uint32_t n = model.ring[k];
            if (!std::isfinite(field.rssi[n])) continue;
            const double dx = model.vertex[n].x - model.vertex[v].x;
            const double dy = model.vertex[n].y - model.vertex[v].y;
            const double dv = field.rssi[n] - field.rssi[v];
            sxx += dx * dx;
            sxy += dx * dy;
            syy += dy * dy;
            bx += dx * dv;
            by += dy * dv;
        }
        const double det = sxx * syy - sxy * sxy;
        if (!(det > 1e-9 * std::max(1.0, (sxx + syy) * (sxx + syy)))) continue;
        gradient[v] = {(syy * bx - sxy * by) / det, (sxx * by - sxy * bx) / det};
    }
    std::vector<Information2> out(model.corners.size(), Information2{0.0, 0.0, 0.0});
    for (std::size_t t = 0; t < model.corners.size(); ++t) {
        double gx = 0.0, gy = 0.0, variance = 0.0;
        bool usable = true;
        for (std::uint32_t v : model.corners[t]) {
            if (!heard(v) || !std::isfinite(gradient[v].x) || !(field.variance[v] > 0.0)) {
                usable = false;
                break;
            }
            gx += gradient[v].x / 3.0;
            gy += gradient[v].y / 3.0;
            variance += field.variance[v] / 3.0;
        }
        if (!usable) continue;
        out[t] = {gx * gx / variance, gx * gy / variance, gy * gy / variance};
    }
    return out;
}

}  // namespace

TransmitterField beaconField(const AccuracyModel& model, std::uint16_t floor, Vec3 position, double txPower,
                             double exponent) {
    const AccuracyMapOptions& o = model.options;
    const double elevation = floor < model.floorElevation.size() ? model.floorElevation[floor] : 0.0;
    TransmitterField field;
    field.detectionDbm = o.bleDetectionDbm;
    field.rssi.assign(model.vertex.size(), kNaN);
    field.variance.assign(model.vertex.size(), o.scanSigmaDb * o.scanSigmaDb + o.modelSigmaDb * o.modelSigmaDb);
    for (std::size_t p = 0; p < model.vertex.size(); ++p) {
        if (std::abs(model.vertexZ[p] - elevation) > kSameStoreyM) continue;
        const double dx = model.vertex[p].x - position.x, dy = model.vertex[p].y - position.y;
        const double dz = model.vertexZ[p] + model.phoneHeight - position.z;
        field.rssi[p] = txPower - 10.0 * exponent * std::log10(std::max(std::sqrt(dx * dx + dy * dy + dz * dz), 1.0));
    }
    return field;
}

bool TransmitterContribution::heard() const {
    return std::any_of(information.begin(), information.end(), [](const Information2& i) { return i[0] + i[2] > 0.0; });
}

TransmitterContribution transmitterContribution(const AccuracyModel& model, const TransmitterField& field) {
    if (field.rssi.size() != model.vertex.size() || field.variance.size() != model.vertex.size())
        throw std::invalid_argument("transmitterContribution: the field's size is not the mesh's vertex count");
    TransmitterContribution out;
    out.information = transmitterInformation(model, field);
    out.sampleLevel.reserve(model.sampleTriangle.size());
    out.sampleVariance.reserve(model.sampleTriangle.size());
    for (std::uint32_t t : model.sampleTriangle) {
        double level = 0.0, variance = 0.0;
        int variances = 0;
        for (std::uint32_t v : model.corners[t]) {
            const double r = field.rssi[v];
            level += (std::isfinite(r) ? std::max(r, field.detectionDbm) : field.detectionDbm) / 3.0;
            if (field.variance[v] > 0.0) {
                variance += field.variance[v];
                ++variances;
            }
        }
        out.sampleLevel.push_back(level);
        out.sampleVariance.push_back(variances > 0 ? variance / variances : kNaN);
    }
    return out;
}

AccuracyModel prepareAccuracyModel(const rt::MapBundle& bundle, const AccuracyMapOptions& options,
                                   std::stop_token stop) {
    AccuracyModel model;
    model.options = options;
    const rt::NavMeshView& mesh = bundle.navMesh();
    for (const rt::BundleFloor& f : bundle.metadata().floors) model.floorIds.push_back(f.id);
    for (const rt::BundleFloor& f : bundle.metadata().floors) model.floorElevation.push_back(f.elevation);
    for (const rt::NavVertex& v : mesh.vertices) {
        model.vertex.push_back({double{v.x}, double{v.y}});
        model.vertexZ.push_back(double{v.z});
    }
    const std::size_t vertices = model.vertex.size();
    std::vector<std::vector<std::uint32_t>> rings(vertices);
    for (const rt::NavTriangle& t : mesh.triangles) {
        const Vec2 a = model.vertex[t.v[0]], b = model.vertex[t.v[1]], c = model.vertex[t.v[2]];
        model.corners.push_back({t.v[0], t.v[1], t.v[2]});
        model.centroid.push_back({(a.x + b.x + c.x) / 3.0, (a.y + b.y + c.y) / 3.0});
        model.floor.push_back(t.floor);
        model.area.push_back(0.5 * std::abs((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x)));
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
                if (i != j) rings[t.v[i]].push_back(t.v[j]);
    }
    model.ringStart.assign(1, 0);
    for (std::vector<std::uint32_t>& r : rings) {
        std::sort(r.begin(), r.end());
        r.erase(std::unique(r.begin(), r.end()), r.end());
        model.ring.insert(model.ring.end(), r.begin(), r.end());
        model.ringStart.push_back(static_cast<std::uint32_t>(model.ring.size()));
    }
    model.geometry = geometryInformation(model, mesh, options.maxChordM);
    if (stop.stop_requested()) return model;
    computeReach(model, mesh, options.walkRadiusM);
    if (stop.stop_requested()) return model;
    chooseSamples(model, options.ambiguityCellM, options.maxSamplesPerFloor);
    model.radio.assign(model.centroid.size(), Information2{0.0, 0.0, 0.0});
    const auto include = [&](const TransmitterContribution& c, std::size_t& heardCount) {
        if (!c.heard()) return;
        ++heardCount;
        add(model.radio, c.information);
        addDistances(model, c);
    };
    const rt::WifiPredictionView& predictions = bundle.meshPredictions();
    const double scanVariance = options.scanSigmaDb * options.scanSigmaDb;
    if (predictions.pointCount == vertices) {
        for (std::uint32_t ap = 0; ap < predictions.accessPointCount; ++ap) {
            if (stop.stop_requested()) return model;
            TransmitterField field;
            field.detectionDbm = options.detectionDbm;
            field.rssi.assign(vertices, kNaN);
            field.variance.assign(vertices, kNaN);
            for (std::uint32_t p = 0; p < vertices; ++p) {
                const double sigma = predictions.sigma.empty() ? options.modelSigmaDb : predictions.sigmaAt(p);
                field.variance[p] = scanVariance + sigma * sigma;
                const double value = predictions.at(p, ap);
                if (value > predictions.absentAt(p)) field.rssi[p] = value;  // else not stored: below the bundle's threshold
            }
            include(transmitterContribution(model, field), model.accessPointsHeard);
        }
    }
    // The height the bundle predicted at; a bundle without predictions: a phone in the hand.
    model.phoneHeight = predictions.pointCount == vertices ? double{predictions.height} : 1.2;
    for (const rt::BundleBeacon& beacon : bundle.beacons()) {
        if (stop.stop_requested()) return model;
        include(transmitterContribution(model, beaconField(model, beacon.floor, {beacon.x, beacon.y, beacon.z}, beacon.txPower,
                                                           beacon.exponent)),
                model.beaconsHeard);
    }
    return model;
}

double areaQuantile(const AccuracyModel& model, const std::vector<double>& values, std::uint16_t floor, double q) {
    std::vector<std::pair<double, double>> entries;  // value, area
    double total = 0.0;
    for (std::size_t t = 0; t < values.size() && t < model.floor.size(); ++t) {
        if (model.floor[t] != floor || !std::isfinite(values[t])) continue;
        entries.push_back({values[t], model.area[t]});
        total += model.area[t];
    }
    if (entries.empty()) return kNaN;
    std::sort(entries.begin(), entries.end());
    double cumulative = 0.0;
    for (const auto& [value, area] : entries) {
        cumulative += area;
        if (cumulative >= q * total) return value;
    }
    return entries.back().first;
}

namespace {

AccuracyMap evaluate(const AccuracyModel& model, std::optional<std::uint16_t> only,
                     const std::vector<TransmitterContribution>& extra, std::stop_token stop = {}) {
    const std::size_t triangles = model.centroid.size();
    for (const TransmitterContribution& c : extra)
        if (c.information.size() != triangles || c.sampleLevel.size() != model.sampleTriangle.size() ||
            c.sampleVariance.size() != model.sampleTriangle.size())
            throw std::invalid_argument("evaluateAccuracy: a contribution's size does not match the model");
    const double n = model.options.scansCombined;
    AccuracyMap map;
    map.targetM = model.options.targetM;
    map.boundM.assign(triangles, kNaN);
    map.localM.assign(triangles, kNaN);
    map.ambiguityM.assign(triangles, kNaN);
    for (std::size_t t = 0; t < triangles; ++t) {
        if (only && model.floor[t] != *only) continue;
        Information2 mean{0.0, 0.0, 0.0};
        double area = 0.0;
        for (std::uint32_t k = model.reachStart[t]; k < model.reachStart[t + 1]; ++k) {
            const std::uint32_t r = model.reach[k];
            Information2 radio = model.radio[r];
            for (const TransmitterContribution& c : extra)
                for (int i = 0; i < 3; ++i) radio[i] += c.information[r][i];
            for (int i = 0; i < 3; ++i) mean[i] += model.area[r] * radio[i];
            area += model.area[r];
        }
        Information2 j = model.geometry[t];
        if (area > 0.0)
            for (int i = 0; i < 3; ++i) j[i] += n * mean[i] / area;
        const double det = j[0] * j[2] - j[1] * j[1];
        map.localM[t] = det > 0.0 ? std::sqrt((j[0] + j[2]) / det) : model.options.maxChordM;
    }
    std::vector<double> ambiguity(model.sampleTriangle.size(), 0.0);
    for (std::uint16_t f = 0; f < model.floorIds.size(); ++f) {
        if (only && f != *only) continue;
        if (stop.stop_requested()) return map;
        const std::uint32_t first = model.floorSampleStart[f];
        const std::uint32_t count = model.floorSampleStart[f + 1] - first;
        const std::vector<float>& d2 = model.distance2[f];
        for (std::uint32_t i = 0; i < count; ++i) {
            const Vec2 p = model.centroid[model.sampleTriangle[first + i]];
            double weight = 0.0, spread = 0.0;
            for (std::uint32_t k = 0; k < count; ++k) {
                double d = double{d2[i * count + k]};
                for (const TransmitterContribution& c : extra) d += pairDistance2(c, first + i, first + k);
                const double w = model.sampleArea[first + k] * std::exp(-0.5 * n * d);
                const Vec2 q = model.centroid[model.sampleTriangle[first + k]];
                weight += w;
                spread += w * ((q.x - p.x) * (q.x - p.x) + (q.y - p.y) * (q.y - p.y));
            }
            ambiguity[first + i] = weight > 0.0 ? std::sqrt(spread / weight) : 0.0;
        }
    }
    for (std::size_t t = 0; t < triangles; ++t) {
        if (only && model.floor[t] != *only) continue;
        map.ambiguityM[t] = ambiguity[model.sampleOf[t]];
        map.boundM[t] = std::max(map.localM[t], map.ambiguityM[t]);
    }
    for (std::uint16_t f = 0; f < model.floorIds.size(); ++f) {
        FloorAccuracy figures;
        figures.floorId = model.floorIds[f];
        if (!only || f == *only) {
            double under = 0.0;
            for (std::size_t t = 0; t < triangles; ++t) {
                if (model.floor[t] != f) continue;
                figures.areaM2 += model.area[t];
                if (map.boundM[t] <= model.options.targetM) under += model.area[t];
            }
            if (figures.areaM2 > 0.0) {
                figures.medianM = areaQuantile(model, map.boundM, f, 0.5);
                figures.p90M = areaQuantile(model, map.boundM, f, 0.9);
                figures.shareUnderTarget = under / figures.areaM2;
            }
        }
        map.floors.push_back(figures);
    }
    return map;
}

}  // namespace

AccuracyMap evaluateAccuracy(const AccuracyModel& model, const std::vector<TransmitterContribution>& extra,
                             std::stop_token stop) {
    return evaluate(model, std::nullopt, extra, stop);
}

AccuracyMap evaluateFloorAccuracy(const AccuracyModel& model, std::uint16_t floor,
                                  const std::vector<TransmitterContribution>& extra) {
    return evaluate(model, floor, extra);
}

}  // namespace libfloor

// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/nav_grid.hpp>

#include <libfloor_rt/portable_math.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

namespace libfloor::rt {
namespace {

// Grid index of a coordinate: round to the nearest multiple of the spacing.
bool gridIndex(double metres, std::int32_t originCm, std::uint16_t spacingCm, std::int64_t& index) noexcept {
    if (!std::isfinite(metres) || spacingCm == 0) return false;
    const double cells = (metres * 100.0 - originCm) / spacingCm;
    if (!(std::abs(cells) < 1e9)) return false;
    index = static_cast<std::int64_t>(std::llround(cells));
    return true;
}

template <typename T>
bool arrayAt(std::span<const std::byte> payload, std::uint64_t offset, std::uint64_t count,
             std::span<const T>& out) noexcept {
    if (offset % 8 != 0 || offset > payload.size()) return false;
    if (count > (payload.size() - offset) / sizeof(T)) return false;
    // The records are plain little-endian data laid out exactly as in the payload.
    out = {reinterpret_cast<const T*>(payload.data() + offset), static_cast<std::size_t>(count)};
    return true;
}

}  // namespace

std::span<const NavGridVertex> NavGridView::column(std::int64_t i, std::int64_t j) const noexcept {
    if (j < 0 || i < 0 || static_cast<std::uint64_t>(j) >= header.rowCount ||
        static_cast<std::uint64_t>(j) + 1 >= rowStart.size())
        return {};
    const std::uint32_t begin = rowStart[static_cast<std::size_t>(j)];
    const std::uint32_t end = rowStart[static_cast<std::size_t>(j) + 1];
    if (begin > end || end > vertices.size()) return {};
    const auto row = vertices.subspan(begin, end - begin);
    const std::uint64_t xCm = static_cast<std::uint64_t>(i) * header.spacingCm;
    if (xCm > std::numeric_limits<std::uint16_t>::max()) return {};
    const auto lower = std::lower_bound(row.begin(), row.end(), xCm,
                                        [](const NavGridVertex& v, std::uint64_t x) { return v.xCm < x; });
    auto upper = lower;
    while (upper != row.end() && upper->xCm == xCm) ++upper;
    return row.subspan(static_cast<std::size_t>(lower - row.begin()), static_cast<std::size_t>(upper - lower));
}

std::uint32_t NavGridView::findVertex(double x, double y, double z, double maxDz) const noexcept {
    std::int64_t i = 0, j = 0;
    if (!gridIndex(x, header.originXCm, header.spacingCm, i) || !gridIndex(y, header.originYCm, header.spacingCm, j) ||
        !std::isfinite(z))
        return kNoVertex;
    const auto candidates = column(i, j);
    std::uint32_t best = kNoVertex;
    double bestDz = maxDz;
    for (const NavGridVertex& vertex : candidates) {
        const double dz = std::abs(static_cast<double>(vertex.z) - z);
        if (dz <= bestDz) {
            bestDz = dz;
            best = vertexId(vertex);
        }
    }
    return best;
}

NavPoint NavGridView::position(std::uint32_t v) const noexcept {
    const NavGridVertex& vertex = vertices[v];
    return {(header.originXCm + vertex.xCm) / 100.0, (header.originYCm + vertex.yCm) / 100.0,
            static_cast<double>(vertex.z)};
}

double NavGridView::edgeLength(std::uint32_t a, std::uint32_t b) const noexcept {
    const NavPoint p = position(a), q = position(b);
    return std::sqrt((q.x - p.x) * (q.x - p.x) + (q.y - p.y) * (q.y - p.y) + (q.z - p.z) * (q.z - p.z));
}

double NavGridView::edgeHeading(std::uint32_t a, std::uint32_t b) const noexcept {
    const NavPoint p = position(a), q = position(b);
    return portable::atan2(q.y - p.y, q.x - p.x);
}

bool NavGridView::isStairEdge(std::uint32_t a, std::uint32_t b) const noexcept {
    const bool stair = surfaceClass(a) == NavSurfaceClass::Stair || surfaceClass(b) == NavSurfaceClass::Stair;
    return stair && vertices[a].z != vertices[b].z;
}

Status NavGridView::check() const noexcept {
    if (header.spacingCm == 0 || vertices.size() != header.vertexCount || neighbours.size() != header.neighbourCount ||
        rowStart.size() != static_cast<std::size_t>(header.rowCount) + 1)
        return Status::InconsistentIndices;
    if (rowStart.front() != 0 || rowStart.back() != vertices.size()) return Status::InconsistentIndices;
    for (std::size_t j = 0; j < header.rowCount; ++j) {
        const std::uint32_t begin = rowStart[j], end = rowStart[j + 1];
        if (begin > end) return Status::InconsistentIndices;
        for (std::uint32_t v = begin; v < end; ++v) {
            const NavGridVertex& vertex = vertices[v];
            if (vertex.yCm != j * header.spacingCm || vertex.xCm % header.spacingCm != 0 ||
                vertex.xCm / header.spacingCm >= header.columnCount || vertex.floorIndex >= header.floorCount ||
                vertex.surfaceClass > static_cast<std::uint8_t>(NavSurfaceClass::Ramp) || !std::isfinite(vertex.z))
                return Status::InconsistentIndices;
            if (v > begin) {
                const NavGridVertex& previous = vertices[v - 1];
                if (previous.xCm > vertex.xCm || (previous.xCm == vertex.xCm && !(previous.z < vertex.z)))
                    return Status::InconsistentIndices;
            }
            if (vertex.neighbourCount > kNavMaxNeighbours ||
                static_cast<std::uint64_t>(vertex.firstNeighbour) + vertex.neighbourCount > neighbours.size())
                return Status::InconsistentIndices;
        }
    }
    for (std::uint32_t v = 0; v < vertices.size(); ++v)
        for (std::uint32_t u : neighboursOf(v)) {
            if (u >= vertices.size() || u == v) return Status::InconsistentIndices;
            const auto back = neighboursOf(u);
            if (std::find(back.begin(), back.end(), v) == back.end()) return Status::InconsistentIndices;
        }
    return Status::Ok;
}

Status parseNavGrid(std::span<const std::byte> payload, NavGridView& view) noexcept {
    view = NavGridView{};
    if constexpr (std::endian::native != std::endian::little) return Status::InvalidArgument;
    if (reinterpret_cast<std::uintptr_t>(payload.data()) % 8 != 0) return Status::Misaligned;
    if (payload.size() < sizeof(NavGridHeader)) return Status::Truncated;
    NavGridView result;
    std::memcpy(&result.header, payload.data(), sizeof(NavGridHeader));
    const NavGridHeader& h = result.header;
    if (!arrayAt(payload, h.vertexOffset, h.vertexCount, result.vertices) ||
        !arrayAt(payload, h.neighbourOffset, h.neighbourCount, result.neighbours) ||
        !arrayAt(payload, h.rowOffset, static_cast<std::uint64_t>(h.rowCount) + 1, result.rowStart))
        return Status::Truncated;
    if (const Status status = result.check(); status != Status::Ok) return status;
    view = result;
    return Status::Ok;
}

}  // namespace libfloor::rt

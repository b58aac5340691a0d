// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/bundle/nav_grid_chunk.hpp>

#include <libfloor/bundle/byte_writer.hpp>

namespace libfloor {

std::vector<std::byte> navGridChunk(const NavGrid& grid) {
    const rt::NavGridHeader& h = grid.header;
    ByteWriter out;
    out.put(h.originXCm);
    out.put(h.originYCm);
    out.put(h.spacingCm);
    out.put(h.floorCount);
    out.put(h.verticalSpacing);
    out.put(h.vertexCount);
    out.put(h.neighbourCount);
    out.put(h.rowCount);
    out.put(h.columnCount);
    out.put(h.importanceSigma);
    out.put(h.importanceFloor);
    out.put(h.vertexOffset);
    out.put(h.neighbourOffset);
    out.put(h.rowOffset);
    for (std::uint32_t reserved : h.reserved) out.put(reserved);
    for (const rt::NavGridVertex& v : grid.vertices) {
        out.put(v.xCm);
        out.put(v.yCm);
        out.put(v.z);
        out.put(v.firstNeighbour);
        out.put(v.importance);
        out.put(v.flags);
        out.put(v.neighbourCount);
        out.put(v.surfaceClass);
        out.put(v.floorIndex);
        out.put(v.reserved);
    }
    out.alignTo(8);
    for (std::uint32_t u : grid.neighbours) out.put(u);
    out.alignTo(8);
    for (std::uint32_t r : grid.rowStart) out.put(r);
    return out.take();
}

}  // namespace libfloor

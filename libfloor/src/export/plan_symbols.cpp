// SPDX-License-Identifier: GPL-3.0-or-later
#include "plan_symbols.hpp"

#include <algorithm>
#include <cmath>

namespace libfloor {
namespace {

// Escalator steps drawn this far apart (real steps are 0.4 m deep).
constexpr double kEscalatorStepDepth = 0.4;

Quad2 centreLineQuad(Vec2 from, Vec2 to, double width) {
    const Vec2 direction = to - from;
    const double length = ::libfloor::length(direction);
    const Vec2 side = length > 0.0 ? perpendicularLeft(direction * (1.0 / length)) * (width / 2.0) : Vec2{};
    return {from + side, to + side, to - side, from - side};
}

}  // namespace

std::optional<WallOpeningFrame> openingFrame(const Wall& wall, double offset, double width) {
    const Vec2 axis = wall.end - wall.start;
    const double wallLength = length(axis);
    if (!isFinite(wall.start) || !isFinite(wall.end) || !(wallLength > 1e-9) ||
        !std::isfinite(offset) || !std::isfinite(width) || !std::isfinite(wall.thickness))
        return std::nullopt;
    WallOpeningFrame frame;
    frame.along = axis * (1.0 / wallLength);
    frame.left = perpendicularLeft(frame.along);
    frame.nearCentre = wall.start + frame.along * offset;
    frame.farCentre = wall.start + frame.along * (offset + width);
    frame.halfThickness = std::max(0.0, wall.thickness) / 2.0;
    return frame;
}

Quad2 openingQuad(const WallOpeningFrame& frame, double extra) {
    const Vec2 side = frame.left * (frame.halfThickness + extra);
    return {frame.nearCentre + side, frame.farCentre + side, frame.farCentre - side, frame.nearCentre - side};
}

DoorSymbol doorSymbol(const WallOpeningFrame& frame, const Door& door) {
    DoorSymbol symbol;
    const Vec2 face = frame.left * frame.halfThickness;
    symbol.jambs = {Segment2{frame.nearCentre + face, frame.nearCentre - face},
                    Segment2{frame.farCentre + face, frame.farCentre - face}};
    const double width = distance(frame.nearCentre, frame.farCentre);
    const Vec2 side = door.opensLeft ? frame.left : frame.left * -1.0;
    // Leaves hang on the face of the side they open to.
    const Vec2 faceOffset = side * frame.halfThickness;
    const auto swing = [&](Vec2 hingeCentre, Vec2 otherCentre, double leafWidth) {
        const Vec2 hinge = hingeCentre + faceOffset;
        const Vec2 toOther = otherCentre - hingeCentre;
        const double span = length(toOther);
        const Vec2 closedTip = span > 0.0 ? hinge + toOther * (leafWidth / span) : hinge;
        const Vec2 openTip = hinge + side * leafWidth;
        symbol.leaves.push_back({hinge, openTip});
        symbol.arcs.push_back({hinge, closedTip, openTip, leafWidth});
    };
    switch (door.kind) {
        case DoorKind::Swing:
            if (door.hingeAtEnd) swing(frame.farCentre, frame.nearCentre, width);
            else swing(frame.nearCentre, frame.farCentre, width);
            break;
        case DoorKind::DoubleSwing:
            swing(frame.nearCentre, frame.farCentre, width / 2.0);
            swing(frame.farCentre, frame.nearCentre, width / 2.0);
            break;
        case DoorKind::Sliding: {
            // The leaf lies just beside the wall face and overlaps the wall a little when open.
            const Vec2 leafOffset = side * (frame.halfThickness + 0.05);
            const Vec2 overlap = frame.along * (0.05 * width);
            symbol.leaves.push_back({frame.nearCentre + leafOffset - overlap, frame.farCentre + leafOffset + overlap});
            break;
        }
        case DoorKind::Revolving:
            symbol.revolvingCentre = (frame.nearCentre + frame.farCentre) * 0.5;
            symbol.revolvingRadius = width / 2.0;
            // Two wings crossing at the centre, at 45 degrees to the wall.
            for (const double sign : {1.0, -1.0}) {
                const Vec2 wing = (frame.along + frame.left * sign) * (width / 2.0 / std::sqrt(2.0));
                symbol.leaves.push_back({*symbol.revolvingCentre - wing, *symbol.revolvingCentre + wing});
            }
            break;
        case DoorKind::Opening: break;
    }
    return symbol;
}

WindowSymbol windowSymbol(const WallOpeningFrame& frame) {
    WindowSymbol symbol;
    const Vec2 face = frame.left * frame.halfThickness;
    const Vec2 pane = frame.left * (frame.halfThickness / 3.0);
    symbol.lines = {Segment2{frame.nearCentre + pane, frame.farCentre + pane},
                    Segment2{frame.nearCentre - pane, frame.farCentre - pane},
                    Segment2{frame.nearCentre + face, frame.farCentre + face},
                    Segment2{frame.nearCentre - face, frame.farCentre - face},
                    Segment2{frame.nearCentre + face, frame.nearCentre - face},
                    Segment2{frame.farCentre + face, frame.farCentre - face}};
    return symbol;
}

std::optional<StairSymbol> stairSymbol(const Stair& stair) {
    if (stair.quads.empty()) return std::nullopt;
    for (const StairQuad& quad : stair.quads) {
        if (!isFinite(quad.start) || !isFinite(quad.end) || !std::isfinite(quad.width)) return std::nullopt;
    }
    StairSymbol symbol;
    for (const StairQuad& quad : stair.quads) {
        const Vec2 from = xy(quad.start);
        const Vec2 to = xy(quad.end);
        symbol.outlines.push_back(centreLineQuad(from, to, quad.width));
        const double run = distance(from, to);
        const bool sloped = std::abs(quad.end.z - quad.start.z) > 1e-6;
        if (!sloped || !(run > 1e-9) || stair.kind == StairKind::Ramp) continue;  // landings, ramps
        const double depth = stair.kind == StairKind::Escalator ? kEscalatorStepDepth
                                                                : std::max(0.05, stair.treadDepth);
        const int steps = std::max(1, static_cast<int>(std::lround(run / depth)));
        const Vec2 along = (to - from) * (1.0 / run);
        const Vec2 side = perpendicularLeft(along) * (quad.width / 2.0);
        for (int i = 1; i < steps; ++i) {
            const Vec2 at = from + (to - from) * (static_cast<double>(i) / steps);
            symbol.treads.push_back({at + side, at - side});
        }
    }
    symbol.path.push_back(xy(stair.quads.front().start));
    for (const StairQuad& quad : stair.quads) symbol.path.push_back(xy(quad.end));
    if (stair.quads.back().end.z < stair.quads.front().start.z) std::reverse(symbol.path.begin(), symbol.path.end());
    return symbol;
}

bool pointInPolygon(Vec2 point, const std::vector<Vec2>& polygon) {
    bool inside = false;
    for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
        const Vec2 a = polygon[i];
        const Vec2 b = polygon[j];
        if ((a.y > point.y) != (b.y > point.y) &&
            point.x < (b.x - a.x) * (point.y - a.y) / (b.y - a.y) + a.x)
            inside = !inside;
    }
    return inside;
}

Vec2 labelPoint(const std::vector<Vec2>& polygon) {
    if (polygon.empty()) return {};
    double area2 = 0.0;
    Vec2 weighted;
    Vec2 mean;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
        const Vec2 a = polygon[i];
        const Vec2 b = polygon[(i + 1) % polygon.size()];
        const double c = cross(a, b);
        area2 += c;
        weighted = weighted + (a + b) * c;
        mean = mean + a * (1.0 / static_cast<double>(polygon.size()));
    }
    const Vec2 centroid = std::abs(area2) > 1e-12 ? weighted * (1.0 / (3.0 * area2)) : mean;
    if (pointInPolygon(centroid, polygon)) return centroid;
    // Concave: take the widest inside stretch of the horizontal line through the centroid.
    std::vector<double> crossings;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
        const Vec2 a = polygon[i];
        const Vec2 b = polygon[(i + 1) % polygon.size()];
        if ((a.y > centroid.y) != (b.y > centroid.y))
            crossings.push_back(a.x + (centroid.y - a.y) * (b.x - a.x) / (b.y - a.y));
    }
    std::sort(crossings.begin(), crossings.end());
    double bestWidth = -1.0;
    Vec2 best = centroid;
    for (std::size_t i = 0; i + 1 < crossings.size(); i += 2) {
        if (crossings[i + 1] - crossings[i] > bestWidth) {
            bestWidth = crossings[i + 1] - crossings[i];
            best = {(crossings[i] + crossings[i + 1]) / 2.0, centroid.y};
        }
    }
    return best;
}

}  // namespace libfloor

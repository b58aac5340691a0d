// SPDX-License-Identifier: Apache-2.0
#pragma once

// One decoder per chunk (docs/bundle-format.md). Each checks every count, index and string
// reference against its arrays before using it, and names the record at fault in the detail.

#include "map_bundle/sectioned_payload.hpp"

#include <libfloor_rt/map_bundle.hpp>

#include <cmath>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace libfloor::rt::detail {

DecodeResult decodeMetadata(std::span<const std::byte> payload, BundleMetadata& out);
DecodeResult decodeDisplay(std::span<const std::byte> payload, std::size_t floorCount, BundleDisplay& out);
DecodeResult decodeNavMesh(std::span<const std::byte> payload, std::size_t floorCount, NavMeshView& mesh,
                           std::vector<NavElement>& elements);
DecodeResult decodeAccessPoints(std::span<const std::byte> payload, std::size_t floorCount, std::vector<BundleAccessPoint>& out);
// `pointCount`: the mesh's or grid's vertex count the predictions must match. Layout version 1
// is viewed in place; version 2 (compact rows) is decoded into arrays the view owns.
DecodeResult decodePredictions(std::span<const std::byte> payload, std::uint32_t layoutVersion, std::uint32_t pointCount,
                               std::uint32_t accessPointCount, WifiPredictionView& out);
// Adds the σ codes of a WSMV/WSGV payload to already decoded predictions.
DecodeResult decodePredictionSigma(std::span<const std::byte> payload, WifiPredictionView& predictions);
DecodeResult decodeBeacons(std::span<const std::byte> payload, std::size_t floorCount, std::vector<BundleBeacon>& out);
DecodeResult decodePlaces(std::span<const std::byte> payload, std::size_t floorCount, std::vector<BundlePlace>& out);

// A record's floor index outside the metadata's floor table.
inline DecodeResult badFloor(const std::string& what, std::uint32_t floor, std::size_t floorCount) {
    return decodeFailure(Status::InconsistentIndices, what + ": floor index " + std::to_string(floor) + " >= floor count " +
                                                          std::to_string(floorCount));
}

inline bool allFinite(std::initializer_list<double> values) {
    for (double v : values)
        if (!std::isfinite(v)) return false;
    return true;
}

// Points of consecutive runs (polygons, outlines): `first` must continue where the previous
// run ended, so the copies stay linear in the payload.
DecodeResult pointRun(std::span<const PointRecord> points, std::uint32_t& cursor, std::uint32_t first, std::uint32_t count,
                      const std::string& what, std::vector<std::pair<float, float>>& out);

}  // namespace libfloor::rt::detail

// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// One function per chunk payload (layouts: libfloor_rt/bundle_records.hpp and
// docs/bundle-format.md). Floor indices are the building's floor order everywhere.

#include <libfloor/bundle/nav_elements.hpp>
#include <libfloor/model/building.hpp>
#include <libfloor/nav/nav_mesh.hpp>
#include <libfloor/wifi/precomputed_predictions.hpp>
#include <libfloor/wifi/residual_kriging.hpp>

#include <libfloor_rt/map_bundle.hpp>

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace libfloor {

using BuildParameters = std::vector<std::pair<std::string, std::string>>;

std::vector<std::byte> metadataChunk(const Building& building, const BuildParameters& parameters);
std::vector<std::byte> displayChunk(const Building& building);

std::vector<std::byte> navMeshChunk(const NavMesh& mesh, const std::vector<rt::NavElement>& elements);

std::vector<std::byte> accessPointsChunk(const std::vector<rt::BundleAccessPoint>& accessPoints);
// WSMV/WSGV: the survey correction's σ per point, quantized.
std::vector<std::byte> predictionSigmaChunk(const std::vector<double>& sigmaDb, const KrigingHyperparameters& parameters);
std::vector<std::byte> beaconsChunk(const Building& building);
std::vector<std::byte> placesChunk(const Building& building);

// Index of a floor id in the building's floor order; 0 when unknown (validation reports those).
std::uint16_t floorIndexOf(const Building& building, const std::string& floorId);

}  // namespace libfloor

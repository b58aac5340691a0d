// SPDX-License-Identifier: GPL-3.0-or-later
#include "checks.hpp"

#include "hardware_address.hpp"

#include <libfloor/model/enum_names.hpp>

#include <cstddef>
#include <map>
#include <tuple>

namespace libfloor::validation {
namespace {

// A well-formed BSSID in its lower-case form, or nullopt after reporting what is wrong with it.
std::optional<std::string> checkBssid(ValidationContext& context, const std::string& bssid, const std::string& ownerId,
                                      const std::string& owner, const std::string& pointer) {
    if (!isWellFormedMac(bssid)) {
        const auto normalized = normalizedMac(bssid);
        context.sink().report("malformed-bssid", ownerId, pointer,
                              "The BSSID '" + bssid + "' of " + owner + " is not six hex pairs separated by ':'.",
                              normalized ? "Write it as '" + *normalized + "'."
                                         : std::string("Copy the BSSID again from the scan: it looks like "
                                                       "'aa:bb:cc:dd:ee:ff'."));
        return std::nullopt;
    }
    const std::string normalized = *normalizedMac(bssid);
    if (normalized != bssid) {
        context.sink().report("bssid-not-normalized", ownerId, pointer,
                              "The BSSID '" + bssid + "' of " + owner + " is not in lower case.",
                              "Write it as '" + normalized + "'.");
    }
    return normalized;
}

void checkModels(ValidationContext& context, const AccessPoint& ap, const std::string& owner,
                 const std::string& pointer) {
    for (std::size_t m = 0; m < ap.models.size(); ++m) {
        const WifiModelParams& model = ap.models[m];
        const std::string modelPointer = pointer + "/models/" + std::to_string(m);
        const std::string modelOwner = "the '" + model.model + "' model of " + owner;
        if (model.position) {
            checkPoint(context, *model.position, ap.id, modelPointer + "/position", "The position in " + modelOwner);
            checkFloorReference(context, model.floor, true, ap.id, modelOwner, modelPointer + "/floor");
        } else {
            checkFloorReference(context, model.floor, false, ap.id, modelOwner, modelPointer + "/floor");
        }
        checkFinite(context, model.txPower, ap.id, modelPointer + "/txPower", "The transmit power of " + modelOwner);
        checkFinite(context, model.exponent, ap.id, modelPointer + "/exponent", "The path-loss exponent of " + modelOwner);
        checkFinite(context, model.floorAttenuation, ap.id, modelPointer + "/floorAttenuation",
                    "The floor attenuation of " + modelOwner);
        for (const auto& [material, attenuation] : model.wallAttenuation) {
            const std::string entryPointer = modelPointer + "/wallAttenuation/" + pointerToken(material);
            checkFinite(context, attenuation, ap.id, entryPointer, "The '" + material + "' wall attenuation of " + modelOwner);
            // "door" is the obstacle class of closed doors in the Wi-Fi models (docs/wifi-models.md).
            if (material != "door" && !enumFromString<WallMaterial>(material)) {
                std::string names;
                for (std::string_view name : enumNames<WallMaterial>()) names += (names.empty() ? "" : ", ") + std::string(name);
                names += ", door";
                context.sink().report("unknown-wall-material", ap.id, entryPointer,
                                      modelOwner + " has a wall attenuation for '" + material +
                                          "', which is not a wall material; it is ignored.",
                                      "Use one of: " + names + ".");
            }
        }
        for (const auto& [floorId, offset] : model.perFloorOffset) {
            const std::string entryPointer = modelPointer + "/perFloorOffset/" + pointerToken(floorId);
            checkFinite(context, offset, ap.id, entryPointer, "The floor offset for '" + floorId + "' of " + modelOwner);
            checkFloorReference(context, floorId, true, ap.id, modelOwner, entryPointer, "per-floor offset floor");
        }
    }
}

void checkAccessPoints(ValidationContext& context) {
    const auto& accessPoints = context.building().accessPoints;
    // lower-case BSSID → where it was first listed, and by which access point
    std::map<std::string, std::pair<std::string, std::string>, std::less<>> firstUseOfBssid;
    for (std::size_t a = 0; a < accessPoints.size(); ++a) {
        const AccessPoint& ap = accessPoints[a];
        const std::string pointer = "/accessPoints/" + std::to_string(a);
        const std::string owner = describe("access point", ap.id);
        if (ap.bssids.empty() && !ap.proposed) {
            context.sink().report("missing-bssid", ap.id, pointer + "/bssids",
                                  owner + " has no BSSID, so no scan can ever be matched to it.",
                                  "Add the BSSIDs its radio transmits, or delete the access point.");
        }
        for (std::size_t b = 0; b < ap.bssids.size(); ++b) {
            const std::string bssidPointer = pointer + "/bssids/" + std::to_string(b);
            const auto normalized = checkBssid(context, ap.bssids[b], ap.id, owner, bssidPointer);
            if (!normalized) continue;
            const auto [it, inserted] = firstUseOfBssid.emplace(*normalized, std::pair{bssidPointer, owner});
            if (!inserted) {
                context.sink().report("duplicate-bssid", ap.id, bssidPointer,
                                      "The BSSID '" + *normalized + "' of " + owner + " is already listed by " +
                                          it->second.second + " at " + it->second.first + ".",
                                      "A BSSID belongs to one radio: delete one of the two entries.");
            }
        }
        checkFloorReference(context, ap.floor, ap.position.has_value(), ap.id, owner, pointer + "/floor");
        if (ap.position) checkPoint(context, *ap.position, ap.id, pointer + "/position", "The position of " + owner);
        checkModels(context, ap, owner, pointer);
    }
}

void checkBeacons(ValidationContext& context) {
    const auto& beacons = context.building().beacons;
    std::map<std::tuple<std::string, int, int>, std::string> firstUseOfIBeacon;
    std::map<std::string, std::string, std::less<>> firstUseOfMac;
    for (std::size_t b = 0; b < beacons.size(); ++b) {
        const Beacon& beacon = beacons[b];
        const std::string pointer = "/beacons/" + std::to_string(b);
        const std::string owner = describe("beacon", beacon.id);
        bool uuidUsable = false;
        if (!beacon.uuid.empty()) {
            uuidUsable = isWellFormedUuid(beacon.uuid);
            if (!uuidUsable) {
                context.sink().report("malformed-uuid", beacon.id, pointer + "/uuid",
                                      "The uuid '" + beacon.uuid + "' of " + owner +
                                          " is not 32 hex digits grouped 8-4-4-4-12.",
                                      "Copy the proximity UUID again from the beacon's configuration, e.g. "
                                      "'f7826da6-4fa2-4e98-8024-bc5b71e0893e'.");
            }
        }
        bool majorMinorUsable = beacon.major.has_value() && beacon.minor.has_value();
        for (const auto& [field, value] : {std::pair{"major", beacon.major}, std::pair{"minor", beacon.minor}}) {
            if (value && (*value < 0 || *value > 65535)) {
                context.sink().report("beacon-id-out-of-range", beacon.id, pointer + "/" + field,
                                      "The " + std::string(field) + " " + std::to_string(*value) + " of " + owner +
                                          " is outside 0..65535.",
                                      "Enter the value the beacon is configured with.");
                majorMinorUsable = false;
            }
        }
        bool macUsable = false;
        std::string mac;
        if (!beacon.mac.empty()) {
            macUsable = isWellFormedMac(beacon.mac);
            if (!macUsable) {
                const auto normalized = normalizedMac(beacon.mac);
                context.sink().report("malformed-mac", beacon.id, pointer + "/mac",
                                      "The mac '" + beacon.mac + "' of " + owner +
                                          " is not six hex pairs separated by ':'.",
                                      normalized ? "Write it as '" + *normalized + "'."
                                                 : std::string("Enter it as 'aa:bb:cc:dd:ee:ff'."));
            } else {
                mac = *normalizedMac(beacon.mac);
            }
        }
        const bool hasIBeaconIdentity = !beacon.uuid.empty() && beacon.major && beacon.minor;
        if (!hasIBeaconIdentity && beacon.mac.empty() && !beacon.proposed) {
            context.sink().report("beacon-without-identity", beacon.id, pointer,
                                  owner + " has neither uuid, major and minor nor a mac, so it cannot be recognised.",
                                  "Enter the iBeacon uuid, major and minor, or the beacon's mac.");
        }
        if (uuidUsable && majorMinorUsable) {
            std::string lowerUuid = beacon.uuid;
            for (char& c : lowerUuid) c = (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
            const auto [it, inserted] = firstUseOfIBeacon.emplace(std::tuple{lowerUuid, *beacon.major, *beacon.minor}, pointer);
            if (!inserted) {
                context.sink().report("duplicate-beacon-identity", beacon.id, pointer,
                                      owner + " has the same uuid, major and minor as the beacon at " + it->second + ".",
                                      "Each beacon needs its own major/minor; correct one of the two.");
            }
        }
        if (macUsable) {
            const auto [it, inserted] = firstUseOfMac.emplace(mac, pointer);
            if (!inserted) {
                context.sink().report("duplicate-beacon-identity", beacon.id, pointer + "/mac",
                                      owner + " has the same mac '" + mac + "' as the beacon at " + it->second + ".",
                                      "Correct the mac of one of the two beacons.");
            }
        }
        checkFloorReference(context, beacon.floor, true, beacon.id, owner, pointer + "/floor");
        checkPoint(context, beacon.position, beacon.id, pointer + "/position", "The position of " + owner);
        if (checkFinite(context, beacon.txPower, beacon.id, pointer + "/txPower", "The transmit power of " + owner) &&
            (beacon.txPower < -120.0 || beacon.txPower > 0.0)) {
            context.sink().report("rssi-out-of-range", beacon.id, pointer + "/txPower",
                                  "The transmit power (RSSI at 1 m) of " + owner + " is " + formatNumber(beacon.txPower) +
                                      " dBm, outside [-120, 0] dBm.",
                                  "Enter the calibrated RSSI at 1 m, typically around -59 dBm.");
        }
    }
}

}  // namespace

void checkRadio(ValidationContext& context) {
    checkAccessPoints(context);
    checkBeacons(context);
}

}  // namespace libfloor::validation

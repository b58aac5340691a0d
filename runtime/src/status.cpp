// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/status.hpp>

namespace libfloor::rt {

std::string_view toString(Status status) noexcept {
    switch (status) {
    case Status::Ok: return "ok";
    case Status::IoError: return "io-error";
    case Status::BadMagic: return "bad-magic";
    case Status::VersionTooNew: return "version-too-new";
    case Status::Truncated: return "truncated";
    case Status::ChecksumMismatch: return "checksum-mismatch";
    case Status::Misaligned: return "misaligned";
    case Status::InconsistentIndices: return "inconsistent-indices";
    case Status::MissingChunk: return "missing-chunk";
    case Status::InvalidArgument: return "invalid-argument";
    }
    return "unknown";
}

}  // namespace libfloor::rt

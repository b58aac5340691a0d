// SPDX-License-Identifier: Apache-2.0
#pragma once

// Results of runtime operations. The runtime API throws no exceptions: every operation that can
// fail on untrusted input returns a Status.

#include <string_view>

namespace libfloor::rt {

enum class Status {
    Ok = 0,
    IoError,              // the file could not be opened, mapped or read
    BadMagic,             // not a bundle
    VersionTooNew,        // written by a newer major format version than this reader knows
    Truncated,            // the file is shorter than its header or a chunk says
    ChecksumMismatch,     // a header, chunk table or chunk checksum does not match its bytes
    Misaligned,           // a chunk does not start on the format's alignment
    InconsistentIndices,  // counts, offsets or indices inside a chunk point outside their arrays
    MissingChunk,         // a chunk the caller needs is not in the bundle
    InvalidArgument,      // the caller passed something unusable
};

std::string_view toString(Status status) noexcept;

}  // namespace libfloor::rt

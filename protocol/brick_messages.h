#pragma once
// BRICK_REQUEST and BRICK: a renderer asks for bricks of the server's source (protocol/README.md,
// "Bricks"), the server answers each with its stored voxels and their XXH64.
#include <cstdint>
#include <span>
#include <vector>

#include "protocol/frame.h"

namespace volpaint::protocol {

// Bricks one request may name (10 bytes each: well inside kMaxClientPayloadBytes). More is
// refused as bad_request: a renderer asks for what it shows next, not the whole pyramid.
inline constexpr std::size_t kMaxBricksPerRequest = 4096;

// A brick as the wire names it: level and its linear index on that level's BrickGrid.
struct WireBrick {
    int level = 0;
    std::uint64_t index = 0;
    bool operator==(const WireBrick&) const = default;
};
// One number per brick for sets and maps: level in the top byte (kMaxSourceLevels < 256).
inline std::uint64_t pack(const WireBrick& b) {
    return std::uint64_t(b.level) << 56 | b.index;
}
inline WireBrick unpack(std::uint64_t packed) {
    return {int(packed >> 56), packed & ((std::uint64_t(1) << 56) - 1)};
}

struct BrickWant {
    WireBrick brick;
    // Send it even if already sent on this connection (its hash failed, or it was dropped).
    bool again = false;
};
// Replaces what the server still has queued for this connection: these, most urgent first.
struct BrickRequest {
    std::uint64_t source = 0;  // SOURCE's id
    std::vector<BrickWant> bricks;
};

enum class BrickEncoding : std::uint8_t {
    Raw = 0,         // the stored voxels as they are
    Deflate = 1,     // raw DEFLATE (libdeflate) of them
    Unreadable = 2,  // the source could not read it: the data is the reason, as text
};
struct BrickMessage {
    std::uint64_t source = 0;
    WireBrick brick;
    BrickEncoding encoding = BrickEncoding::Raw;
    std::uint32_t raw_bytes = 0;         // the stored voxels' size before encoding
    std::uint64_t hash = 0;              // XXH64 (seed 0) of the stored voxels
    std::span<const std::uint8_t> data;  // views the frame's payload when decoded
};
inline constexpr std::size_t kBrickFieldsBytes = 30;

std::vector<std::uint8_t> encode(const BrickRequest& m);
std::vector<std::uint8_t> encode(const BrickMessage& m);
// Where a BRICK frame's data starts: a sender fills the data in place, then seals the frame.
inline constexpr std::size_t kBrickDataOffset = kHeaderBytes + kBrickFieldsBytes;
// Writes the header and the fields of `m` (its data ignored) in front of the data already at
// kBrickDataOffset, so a raw brick is read from its source straight into the frame it goes in.
void seal_brick_frame(const BrickMessage& m, std::vector<std::uint8_t>& frame);
// Throw ProtocolError: bad_payload when the bytes do not add up, bad_request for more than
// kMaxBricksPerRequest bricks (counted before anything is allocated) or a level past
// kMaxSourceLevels.
BrickRequest decode_brick_request(const Frame& f);
BrickMessage decode_brick(const Frame& f);  // data views f.payload

}  // namespace volpaint::protocol

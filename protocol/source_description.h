#pragma once
// What a SOURCE frame tells a renderer about the voxels it may ask for brick by brick: their stored
// type, channels, stored -> value map, the levels of the pyramid and the brick edge of their grid
// (common/volume/brick_grid.h), and an id that names the content. Before asking for any brick a
// renderer knows how large each one is, so a brick that does not fit is refused, not allocated.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/volume/brick_grid.h"
#include "common/volume/voxel_source.h"
#include "protocol/frame.h"

namespace volpaint::protocol {

// A pyramid deeper than this would have levels under one voxel for any volume the wire carries.
inline constexpr std::size_t kMaxSourceLevels = 16;
// The largest brick a layout may imply (edge^3 x voxel bytes): the cap of one payload's voxels.
inline constexpr std::size_t kMaxBrickBytes = 4u << 20;

struct SourceDescription {
    std::uint64_t id = 0;  // the same id is the same voxels; chosen by whoever serves them
    SourceLayout layout;   // no levels: the server serves no source
    int brick_edge = kBrickEdge;

    bool empty() const { return layout.levels.empty(); }
    BrickGrid grid(int level) const { return BrickGrid(layout.levels.at(level).dims, brick_edge); }
    // Bytes of the brick's stored voxels: its box (cut at the level's edge) x voxel bytes.
    std::size_t brick_bytes(int level, std::uint64_t index) const;
    std::uint64_t brick_count(int level) const { return grid(level).brick_count(); }
};

// Throws ProtocolError (bad_payload) for a layout no renderer could take (see decode_source).
std::vector<std::uint8_t> encode(const SourceDescription& m);
// Refuses, naming the field: unknown or unsupported stored type, channels other than 1 or 3 (3
// for rgb24), no level 0 or more than kMaxSourceLevels, dims outside 1..65536, a factor
// outside 1..65536 (level 0's must be 1), a brick edge outside 1..256 or bricks over
// kMaxBrickBytes, a non-finite map.
SourceDescription decode_source(const Frame& f);

}  // namespace volpaint::protocol

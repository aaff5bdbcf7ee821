#pragma once
// What the server thread's sessions share with the publishing thread: immutable snapshots in
// slots that swap a pointer, counters, options. Internal to the protocol library.
#include <atomic>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "common/volume/volume.h"
#include "common/volume/voxel_source.h"
#include "protocol/brick_codec.h"
#include "protocol/peer_table.h"
#include "protocol/server_options.h"
#include "protocol/snapshot_slot.h"
#include "protocol/source_description.h"

namespace volpaint::protocol {

using SharedBytes = std::shared_ptr<const std::vector<std::uint8_t>>;

struct WeightsSnapshot {
    std::uint64_t generation = 0;
    SharedBytes frame;  // encoded once, written to every client from the same buffer
};
struct SceneSnapshot {
    std::uint64_t sequence = 0;  // the server's count of set_scene calls
    SharedBytes frame;
};
// The wire carries a volume as float32 values (host byte order), whatever its stored type: a
// float32 volume's own memory goes out as it is, others are widened a chunk at a time.
struct VolumeSnapshot {
    std::shared_ptr<const Volume> volume;
    std::uint64_t hash = 0;
    std::uint64_t bytes() const { return volume->value_count() * sizeof(float); }
    // Bytes [offset, offset + n) of the float32 image: the volume's memory, or `scratch`.
    std::span<const std::uint8_t> float_bytes(std::uint64_t offset, std::uint64_t n,
                                              std::vector<std::uint8_t>& scratch) const;
};

// What BRICK_REQUESTs are served from, with its SOURCE frame encoded once.
struct SourceSnapshot {
    std::uint64_t sequence = 0;  // the server's count of set_source calls
    SourceDescription description;
    std::shared_ptr<const VoxelSource> source;  // null: none (description.empty())
    SharedBytes frame;
};

struct ServerCounters {
    std::atomic<std::uint64_t> accepted{0}, handshakes{0}, clients{0}, refused{0},
        write_timeouts{0}, weights_sent{0}, volume_bytes_sent{0}, handshaking{0},
        handshakes_evicted{0}, token_failures{0}, log_lines_suppressed{0}, tls_failures{0},
        bricks_sent{0}, brick_bytes_sent{0};
};

struct ServerState {
    ServerOptions options;
    SnapshotSlot<WeightsSnapshot> weights;
    SnapshotSlot<SceneSnapshot> scene;
    SnapshotSlot<VolumeSnapshot> volume;
    SnapshotSlot<SourceSnapshot> source;
    ServerCounters counters;
    // Server thread only.
    BrickEncoder brick_encoder{0};  // set from options.brick_compression
    int bricks_to_corrupt = 0;      // from options.hooks, counted down
    int bricks_until_drop = 0;
    PeerTable peers;  // server thread only
    void log(const std::string& line) const;
    // A line about a peer: subject to its address's rate limit (peer text already log_safe).
    void peer_log(const std::string& address, const std::string& line);
};

}  // namespace volpaint::protocol

#pragma once
// What the server thread's sessions share with the publishing thread: immutable snapshots in
// slots that swap a pointer, counters, options. Internal to the protocol library.
#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

#include "common/volume/volume.h"
#include "protocol/server.h"
#include "protocol/snapshot_slot.h"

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
struct VolumeSnapshot {
    std::shared_ptr<const Volume> volume;
    std::uint64_t hash = 0;
    std::uint64_t bytes() const { return volume->data().size() * sizeof(float); }
    const std::uint8_t* data() const {
        return reinterpret_cast<const std::uint8_t*>(volume->data().data());
    }
};

struct ServerCounters {
    std::atomic<std::uint64_t> accepted{0}, handshakes{0}, clients{0}, refused{0},
        write_timeouts{0}, weights_sent{0}, volume_bytes_sent{0};
};

struct ServerState {
    ServerOptions options;
    SnapshotSlot<WeightsSnapshot> weights;
    SnapshotSlot<SceneSnapshot> scene;
    SnapshotSlot<VolumeSnapshot> volume;
    ServerCounters counters;
    void log(const std::string& line) const;
};

}  // namespace volpaint::protocol

#pragma once
// A trainer's voxels as the renderer streams them (protocol/remote_source.h): the coarse levels
// fetched whole before the first scene, the finer ones brick by brick as the bricked path asks.
//
//   RemoteVolume remote(options);                 // connects; never waits
//   every frame: if (remote.ready()) scene.volume = remote.coarse_volume(),
//                                    scene.source = remote.source(), scene.volume_level = ...;
//
// The coarse level is the finest whose bytes, with every coarser level's, stay within
// kFirstFrameBytes: what the renderer receives before it can draw (a 2048^3 uint16 volume: its
// 256^3 level, 32 MiB, and the 128^3 and 64^3 ones).
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "protocol/client_options.h"
#include "protocol/remote_source.h"
#include "renderer/streamed_source.h"

namespace volpaint {

inline constexpr std::size_t kFirstFrameBytes = std::size_t(48) << 20;

// The finest level of `layout` whose stored bytes, with the coarser levels', fit `bytes`; none
// where even the coarsest does not, or where that is level 0 (then the whole fetch does as well).
std::optional<int> coarse_level(const SourceLayout& layout, std::size_t bytes);

// StreamedSource over a RemoteSource: levels from the coarse one up are held once fetched.
class RemoteBricks final : public StreamedSource {
  public:
    RemoteBricks(std::shared_ptr<protocol::RemoteSource> remote, int held_level);
    const SourceLayout& layout() const override { return remote_->layout(); }
    // Reads only what holds() says is there without waiting (else RemoteSource::read waits).
    void read(int level, const VoxelBox& box, std::span<std::byte> out) const override;
    std::string name() const override { return remote_->name(); }
    int held_level() const override { return held_; }
    bool holds(int level, const VoxelBox& box) const override;
    void want(std::vector<BrickKey> bricks) const override;
    std::uint64_t arrivals() const override { return remote_->stats().bricks_received; }
    const protocol::RemoteSource& remote() const { return *remote_; }

  private:
    std::shared_ptr<protocol::RemoteSource> remote_;
    int held_;
};

class RemoteVolume {
  public:
    // Connects its own brick connection (RemoteSource::connect); never waits. The coarse level
    // is the finest within `first_frame_bytes` (coarse_level).
    // Held bricks beyond `brick_bytes` are dropped, least recently asked for first (0: none;
    // RemoteSource::set_budget), the coarse levels never.
    explicit RemoteVolume(protocol::ClientOptions options,
                          std::size_t first_frame_bytes = kFirstFrameBytes,
                          std::size_t brick_bytes = 0);
    // Polled once per frame: true once the source is described and its coarse levels are held;
    // until then it asks for them. Never waits.
    bool ready();
    // Why this source cannot be streamed ("" while it may): no level fits kFirstFrameBytes.
    const std::string& failure() const { return failure_; }
    std::uint64_t id() const;  // the SOURCE's id, 0 before it came
    int level() const { return *level_; }
    std::shared_ptr<const Volume> coarse_volume() const { return volume_; }
    std::shared_ptr<const StreamedSource> source() const { return bricks_; }
    // Bytes received on the brick connection so far (BRICK payloads as they came).
    std::uint64_t bytes_received() const;
    // The bricks' stored voxels held now, and how many were dropped to stay within the bound.
    std::uint64_t bricks_held_bytes() const { return remote_->stats().held_bytes; }
    std::uint64_t bricks_evicted() const { return remote_->stats().evicted; }
    // "coarse level 43%": the coarse levels' bricks held so far; then the bricks received.
    std::string progress() const;
    // Once ready: "streamed: level 3 (256 x 256 x 256) of 6 held whole after 1.92 s and
    // 36.6 MiB of bricks" (the time from connecting).
    std::string summary() const;

  private:
    std::shared_ptr<protocol::RemoteSource> remote_;
    std::size_t first_frame_bytes_;
    std::size_t brick_bytes_;
    std::optional<int> level_;
    std::vector<BrickKey> coarse_;  // every brick of the coarse levels, coarsest first
    std::shared_ptr<const Volume> volume_;
    std::shared_ptr<const StreamedSource> bricks_;
    std::string failure_;
    std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
    double ready_s_ = 0;
    std::uint64_t ready_bytes_ = 0;
};

}  // namespace volpaint

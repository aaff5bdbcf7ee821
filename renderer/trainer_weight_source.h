#pragma once
// The trainer as a WeightSource: the protocol client polled once per frame (never blocking).
// Scenes become RenderScenes: the volume is the local one (--volume) when its hash matches the
// scene's, else it comes from the trainer, whole or in bricks (streams()); the last non-frozen
// material is live, every other one is baked from its newest weights (and baked again when those
// change). While the trainer is away the last scene and weights stay, and state() says so.
//
// In bricks (renderer/remote_volume.h): where the trainer serves a SOURCE whose id is the scene's
// volume hash, and the whole volume would not fit this renderer (streams()), the first scene is
// built on the source's coarse level as soon as that has come (kFirstFrameBytes at most), with the
// source behind it: the bricked path then refines brick by brick as they arrive.
#include <cstdint>
#include <map>
#include <memory>
#include <string>

#include "protocol/client.h"
#include "renderer/bricked_volume.h"
#include "renderer/failure_report.h"
#include "renderer/remote_volume.h"
#include "renderer/weight_source.h"

namespace volpaint {

class TrainerWeightSource final : public WeightSource {
  public:
    // Unset limits become this renderer's: kMaxBaked baked materials, half the RAM per volume.
    TrainerWeightSource(protocol::ClientOptions options, std::shared_ptr<const Volume> local);
    std::vector<WeightSet> poll() override;
    std::shared_ptr<const RenderScene> poll_scene() override;
    std::string state() const override;
    // Each new connection error once; the same one again is summarised (renderer/failure_report.h).
    std::string take_event() override;
    // Why no scene can come from this trainer as things stand ("" while one still may): the
    // volume fetch failed (hash mismatch, over the memory limit) and no local copy fits.
    std::string failure() const;
    const protocol::Client& client() const { return client_; }
    // The renderer's GL_MAX_FRAGMENT_UNIFORM_VECTORS: a live network too big for it is baked.
    // 0 (the default): no limit.
    void set_uniform_vectors(int vectors) { uniform_vectors_ = vectors; }
    // What decides streams(): --bricks, the texture budget in bytes, the widest 3-D texture;
    // and the most bytes a first frame waits for (RemoteVolume).
    void set_brick_rule(BrickMode mode, std::size_t texture_budget, int max_texture_size,
                        std::size_t first_frame_bytes = kFirstFrameBytes);
    // Whether the scene's volume comes in bricks: --bricks off never; the server's SOURCE must be
    // this volume (id == hash), scalar, with a coarse level within kFirstFrameBytes; then
    // --bricks on always, auto where the whole volume would not fit: its float32 copy over the
    // memory limit (--memory-budget), one 16-bit RGBA texture of it over the texture budget, or
    // wider than a 3-D texture. A local volume with the scene's hash is always used whole.
    bool streams(const protocol::Scene& scene) const;
    // The brick connection, once a scene streams (null before).
    const RemoteVolume* remote() const { return remote_.get(); }

  private:
    std::shared_ptr<const Volume> volume_for(const protocol::Scene& scene);
    std::string preparing() const;
    bool frozen_weights_changed() const;
    int live_hidden_limit() const;
    void note_degraded_live(const protocol::Scene& scene);
    RenderScene build_scene(const protocol::Scene& scene, std::shared_ptr<const Volume> volume);
    std::shared_ptr<const RenderScene> streamed_scene(const protocol::Scene& scene);

    protocol::ClientOptions options_;  // with the renderer's limits
    protocol::Client client_;
    std::string server_;
    std::shared_ptr<const Volume> local_;
    std::uint64_t local_hash_ = 0;
    std::shared_ptr<const Volume> checked_fetch_;  // the fetched volume whose hash was checked
    bool scene_pending_ = false;
    std::uint64_t errors_seen_ = 0;  // disconnects + ERROR frames already reported
    std::uint64_t good_seen_ = 0;    // good connections already taken into failures_
    FailureReport failures_;
    int uniform_vectors_ = 0;
    std::string note_;  // for take_event: a degradation the log should mention once
    std::map<std::uint32_t, std::uint64_t> baked_versions_;  // material id -> version baked
    BrickMode brick_mode_ = BrickMode::Auto;
    std::size_t texture_budget_ = 0;  // 0: not known, not a reason to stream
    int max_texture_size_ = 0;
    std::size_t first_frame_bytes_ = kFirstFrameBytes;
    std::unique_ptr<RemoteVolume> remote_;
};

}  // namespace volpaint

#pragma once
// The trainer as a WeightSource: the protocol client polled once per frame (never blocking).
// Scenes become RenderScenes: the volume is the local one (--volume) when its hash matches the
// scene's, else it is fetched from the trainer; the last non-frozen material is live, every
// other one is baked from its newest weights (and baked again when those change). While the
// trainer is away the last scene and weights stay, and state() says so.
#include <cstdint>
#include <map>
#include <memory>
#include <string>

#include "protocol/client.h"
#include "renderer/failure_report.h"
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

  private:
    std::shared_ptr<const Volume> volume_for(const protocol::Scene& scene);
    std::string preparing() const;
    bool frozen_weights_changed() const;
    int live_hidden_limit() const;
    void note_degraded_live(const protocol::Scene& scene);
    RenderScene build_scene(const protocol::Scene& scene, std::shared_ptr<const Volume> volume);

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
};

}  // namespace volpaint

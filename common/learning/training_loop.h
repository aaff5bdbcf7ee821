#pragma once
// Trains one material's network on its own thread and publishes immutable WeightSet snapshots.
// Readers (the server, a renderer, the UI) call latest() at any rate: it never waits for a
// training step. New paint is handed over with set_samples() and picked up between steps, so
// training resumes from the current weights within a step (tens of microseconds).
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "common/learning/network_trainer.h"
#include "common/learning/sample_set.h"
#include "common/learning/weight_set.h"

namespace volpaint {

struct TrainingStatus {
    std::int64_t steps = 0;
    std::uint64_t version = 0;  // of the newest published snapshot
    double batch_loss = 0;      // of the latest step
    int divergences = 0;
    float learning_rate = 0;
    std::size_t samples = 0;
    bool running = false;
    std::string cannot_train_reason;  // non-empty while training is impossible
};

class TrainingLoop {
  public:
    using Clock = std::chrono::steady_clock;

    TrainingLoop(const FeatureSpec& spec, Normalisation normalisation, TrainingOptions options,
                 std::uint32_t material_id = 0,
                 Clock::duration publish_interval = std::chrono::milliseconds(50),
                 const WeightSet* start_from = nullptr);  // resume from saved weights
    ~TrainingLoop();                                      // stops and joins the worker
    TrainingLoop(const TrainingLoop&) = delete;
    TrainingLoop& operator=(const TrainingLoop&) = delete;

    // Thread-safe. Replaces the samples before the worker's next step; the weights stay.
    void set_samples(SampleSet samples);
    void resume();
    // Returns once the worker has taken any pending samples, finished its step and published.
    void pause();

    // The newest snapshot (null before the first publish). Never blocks on training.
    std::shared_ptr<const WeightSet> latest() const { return latest_.load(); }
    TrainingStatus status() const;
    // Blocks until a snapshot with version >= v is published, or the timeout passes.
    bool wait_for_version(std::uint64_t v, Clock::duration timeout) const;

  private:
    void run(std::stop_token stop);
    void publish(NetworkTrainer& trainer);
    void update_status(const NetworkTrainer& trainer, double loss);

    // After new samples: a few hundred steps with them, then a snapshot.
    static constexpr Clock::duration kFreshSamplesPublish = std::chrono::milliseconds(5);
    const std::uint32_t material_id_;
    const Clock::duration publish_interval_;

    mutable std::mutex mutex_;  // guards everything below up to the atomics
    mutable std::condition_variable_any changed_;
    std::optional<SampleSet> pending_;
    bool want_running_ = false;
    bool worker_idle_ = true;
    bool digesting_ = false;  // the worker is taking in samples, outside the lock
    TrainingStatus status_;

    std::atomic<std::shared_ptr<const WeightSet>> latest_;
    std::uint64_t next_version_ = 1;  // worker thread only
    NetworkTrainer trainer_;          // worker thread only once started
    std::jthread worker_;             // last: starts after everything it uses exists
};

}  // namespace volpaint

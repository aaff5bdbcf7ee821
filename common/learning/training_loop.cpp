#include "common/learning/training_loop.h"

#include <algorithm>

namespace volpaint {

namespace {
NetworkTrainer starting_trainer(const FeatureSpec& spec, Normalisation normalisation,
                                TrainingOptions options, const WeightSet* start_from) {
    NetworkTrainer trainer(spec, normalisation, options);
    if (start_from) trainer.start_from(*start_from);
    return trainer;
}
}  // namespace

TrainingLoop::TrainingLoop(const FeatureSpec& spec, Normalisation normalisation,
                           TrainingOptions options, std::uint32_t material_id,
                           Clock::duration publish_interval, const WeightSet* start_from)
    : material_id_(material_id),
      publish_interval_(publish_interval),
      trainer_(starting_trainer(spec, std::move(normalisation), options, start_from)),
      worker_([this](std::stop_token stop) { run(stop); }) {}

TrainingLoop::~TrainingLoop() {
    worker_.request_stop();
    changed_.notify_all();
}

void TrainingLoop::set_samples(SampleSet samples) {
    {
        std::lock_guard lock(mutex_);
        pending_ = std::move(samples);
    }
    changed_.notify_all();
}

void TrainingLoop::resume() {
    {
        std::lock_guard lock(mutex_);
        want_running_ = true;
    }
    changed_.notify_all();
}

void TrainingLoop::pause() {
    std::unique_lock lock(mutex_);
    want_running_ = false;
    changed_.notify_all();
    changed_.wait(lock, [&] { return worker_idle_ && !pending_ && !digesting_; });
}

TrainingStatus TrainingLoop::status() const {
    std::lock_guard lock(mutex_);
    return status_;
}

bool TrainingLoop::wait_for_version(std::uint64_t v, Clock::duration timeout) const {
    std::unique_lock lock(mutex_);
    return changed_.wait_for(lock, timeout, [&] { return status_.version >= v; });
}

void TrainingLoop::publish(NetworkTrainer& trainer) {
    auto snapshot =
        std::make_shared<const WeightSet>(trainer.export_weights(material_id_, next_version_));
    latest_.store(std::move(snapshot));
    std::lock_guard lock(mutex_);
    status_.version = next_version_++;
}

void TrainingLoop::update_status(const NetworkTrainer& trainer, double loss) {
    status_.steps = trainer.steps();
    status_.batch_loss = loss;
    status_.divergences = trainer.divergences();
    status_.learning_rate = trainer.learning_rate();
    status_.samples = trainer.sample_count();
    status_.cannot_train_reason = trainer.cannot_train_reason();
}

void TrainingLoop::run(std::stop_token stop) {
    NetworkTrainer& trainer = trainer_;
    auto publish_due = Clock::now() + publish_interval_;
    bool unpublished = false;
    double loss = 0;
    while (!stop.stop_requested()) {
        {
            std::unique_lock lock(mutex_);
            if (pending_) {
                // Taken in without the lock (normalising 100 000 rows takes milliseconds): the
                // UI thread's next hand-over or status never waits on it. pause() waits for it.
                SampleSet samples = std::move(*pending_);
                pending_.reset();
                digesting_ = true;
                lock.unlock();
                trainer.set_samples(std::move(samples));  // no second copy of the rows
                lock.lock();
                digesting_ = false;
                update_status(trainer, loss);
                // A new stroke should reach the screen soon: publish after a few ms of steps
                // with it instead of waiting out the interval (stroke_to_screen_ms, bench render).
                publish_due = std::min(publish_due, Clock::now() + kFreshSamplesPublish);
            }
            const bool can_run = want_running_ && trainer.ready();
            status_.running = can_run;
            if (!can_run) {
                lock.unlock();
                if (unpublished) publish(trainer), unpublished = false;
                lock.lock();
                if (pending_ || (want_running_ && trainer.ready())) continue;  // changed meanwhile
                update_status(trainer, loss);
                worker_idle_ = true;
                changed_.notify_all();
                changed_.wait(lock, stop, [&] {
                    return pending_.has_value() || (want_running_ && trainer.ready());
                });
                worker_idle_ = false;
                continue;
            }
            worker_idle_ = false;
        }
        loss = trainer.step();
        unpublished = true;
        if (Clock::now() >= publish_due) {
            publish(trainer);
            unpublished = false;
            publish_due = Clock::now() + publish_interval_;
            std::lock_guard lock(mutex_);
            update_status(trainer, loss);
            changed_.notify_all();
        }
    }
}

}  // namespace volpaint

#include "trainer/window/plane_classifier.h"

#include "trainer/window/slicer_requests.h"

#include <exception>
#include <utility>

namespace volpaint {

PlaneClassifier::PlaneClassifier() : worker_([this](std::stop_token stop) { serve(stop); }) {}

PlaneClassifier::~PlaneClassifier() {
    worker_.request_stop();
    changed_.notify_all();
}

void PlaneClassifier::request(int slicer, SlicePlane plane, FeatureSpec spec,
                              std::shared_ptr<const WeightSet> weights) {
    {
        const std::scoped_lock lock(mutex_);
        slots_.at(std::size_t(slicer)).queued =
            Request{std::move(plane), std::move(spec), std::move(weights)};
    }
    changed_.notify_all();
}

std::optional<PlaneClassifier::Result> PlaneClassifier::take(int slicer) {
    const std::scoped_lock lock(mutex_);
    return std::exchange(slots_.at(std::size_t(slicer)).done, std::nullopt);
}

void PlaneClassifier::wait_idle() {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return idle(slots_, busy_); });
}

void PlaneClassifier::serve(std::stop_token stop) {
    std::unique_lock lock(mutex_);
    while (changed_.wait(lock, stop, [&] { return first_queued(slots_) != nullptr; })) {
        Slot* slot = first_queued(slots_);
        Request r = std::move(*slot->queued);
        slot->queued.reset();
        ++busy_;
        lock.unlock();
        std::optional<Result> result;
        try {
            const auto [w, h] = picture_size(r.plane);
            result = Result{r.plane, r.weights, std::vector<float>(std::size_t(w * h))};
            classify_picture(r.plane, r.spec, *r.weights, result->probability);
        } catch (const std::exception&) {  // out of memory: the slicer keeps its last picture
            result.reset();
        }
        lock.lock();
        --busy_;
        if (result) slot->done = std::move(result);
        changed_.notify_all();
    }
}

}  // namespace volpaint

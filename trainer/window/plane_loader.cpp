#include "trainer/window/plane_loader.h"

#include "trainer/window/slicer_requests.h"

#include <exception>
#include <utility>

namespace volpaint {

PlaneLoader::PlaneLoader(EngineVolume volume) : volume_(std::move(volume)) {
    if (!volume_.held()) worker_ = std::jthread([this](std::stop_token stop) { serve(stop); });
}

PlaneLoader::~PlaneLoader() {
    if (worker_.joinable()) {
        worker_.request_stop();
        changed_.notify_all();
    }
}

SlicePlane PlaneLoader::plane(int slicer, int axis, std::int64_t index, std::int64_t reach) {
    if (volume_.held()) return full_plane(volume_, axis, index, reach);
    const Request want{axis, index, reach};
    std::scoped_lock lock(mutex_);
    Slot& s = slots_.at(std::size_t(slicer));
    if (s.done_for == want) return s.done;
    if (s.queued != want && s.failed_for != want) {
        s.queued = want;
        changed_.notify_all();
    }
    return overview_plane(volume_, axis, index);
}

bool PlaneLoader::take_arrival() {
    std::scoped_lock lock(mutex_);
    return std::exchange(arrived_, false);
}

void PlaneLoader::wait_idle() {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return idle(slots_, busy_); });
}

std::string PlaneLoader::take_error() {
    std::scoped_lock lock(mutex_);
    return std::exchange(error_, {});
}

void PlaneLoader::serve(std::stop_token stop) {
    std::unique_lock lock(mutex_);
    while (!stop.stop_requested()) {
        Slot* next = first_queued(slots_);
        if (!next) {
            changed_.wait(lock, stop, [&] { return first_queued(slots_) != nullptr; });
            continue;
        }
        const Request r = *next->queued;
        next->queued.reset();
        ++busy_;
        lock.unlock();
        std::optional<SlicePlane> read;
        std::string why;
        try {
            read = full_plane(volume_, r.axis, r.index, r.reach);
        } catch (const std::exception& e) {  // the slicer keeps the overview's plane
            why = e.what();
        }
        lock.lock();
        --busy_;
        if (read) {
            next->done = std::move(*read);
            next->done_for = r;
            arrived_ = true;
        } else {
            next->failed_for = r;
            error_ = why;
        }
        changed_.notify_all();
    }
}

}  // namespace volpaint

#pragma once
// The planes the slicers show of a volume read in pieces: each slicer gets the overview's plane at
// once and level 0's when a thread of its own has read it (slice_plane.h), so a wheel step never
// waits on the disk. A slicer's new request replaces the one it made before (it has moved on).
// Where the volume is held whole every plane is full at once and no thread runs.
#include <array>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <stop_token>
#include <string>
#include <thread>

#include "trainer/engine/slice_plane.h"

namespace volpaint {

class PlaneLoader {
  public:
    static constexpr int kSlicers = 3;

    explicit PlaneLoader(EngineVolume volume);
    ~PlaneLoader();
    PlaneLoader(const PlaneLoader&) = delete;
    PlaneLoader& operator=(const PlaneLoader&) = delete;

    // What slicer `slicer` shows of plane (axis, index): level 0's where it is in, else the
    // overview's, with level 0's queued. `reach`: the features' (voxel_reach), which level 0's
    // plane is read with.
    SlicePlane plane(int slicer, int axis, std::int64_t index, std::int64_t reach);
    // Whether a plane arrived since the last call: its slicer should ask again.
    bool take_arrival();
    // Returns once no read is queued or running (tests, benchmarks).
    void wait_idle();
    // Why the last read failed ("" when none did): the file and the reason.
    std::string take_error();

  private:
    struct Request {
        int axis = 0;
        std::int64_t index = 0, reach = 0;
        bool operator==(const Request&) const = default;
    };
    struct Slot {
        std::optional<Request> queued;
        std::optional<Request> done_for;
        std::optional<Request> failed_for;  // not asked again: its error is shown once
        SlicePlane done;
    };

    void serve(std::stop_token stop);

    EngineVolume volume_;
    std::mutex mutex_;
    std::condition_variable_any changed_;
    std::array<Slot, kSlicers> slots_;
    int busy_ = 0;
    bool arrived_ = false;
    std::string error_;
    std::jthread worker_;  // last: stopped and joined before the members it uses go
};

}  // namespace volpaint

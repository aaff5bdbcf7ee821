#pragma once
// The classified pictures of level-0 planes of a volume read in pieces, made on a thread of their
// own: a 2048^2 plane takes about a third of a second to classify, three of them froze the window
// for a second at each new weight set when done between frames. A slicer asks with the weights of
// the moment and keeps showing its last picture until the new one is in; a newer request replaces
// an older one of the same slicer that has not started. Each request carries copies of what it
// reads (the plane's voxels, the spec, the weights), so the engine may change meanwhile.
#include <array>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <stop_token>
#include <thread>
#include <vector>

#include "common/features/feature_spec.h"
#include "common/learning/weight_set.h"
#include "trainer/engine/slice_plane.h"

namespace volpaint {

class PlaneClassifier {
  public:
    static constexpr int kSlicers = 3;
    struct Result {
        SlicePlane plane;
        std::shared_ptr<const WeightSet> weights;
        std::vector<float> probability;  // picture_size(plane), classify_slice layout
    };

    PlaneClassifier();
    ~PlaneClassifier();
    PlaneClassifier(const PlaneClassifier&) = delete;
    PlaneClassifier& operator=(const PlaneClassifier&) = delete;

    void request(int slicer, SlicePlane plane, FeatureSpec spec,
                 std::shared_ptr<const WeightSet> weights);
    // The slicer's newest picture since the last take, if one is in.
    std::optional<Result> take(int slicer);
    // Returns once nothing is queued or running (tests, benchmarks).
    void wait_idle();

  private:
    struct Request {
        SlicePlane plane;
        FeatureSpec spec;
        std::shared_ptr<const WeightSet> weights;
    };
    struct Slot {
        std::optional<Request> queued;
        std::optional<Result> done;
    };
    void serve(std::stop_token stop);

    std::mutex mutex_;
    std::condition_variable_any changed_;
    std::array<Slot, kSlicers> slots_;
    int busy_ = 0;
    std::jthread worker_;  // last: stopped and joined before the members it uses go
};

}  // namespace volpaint

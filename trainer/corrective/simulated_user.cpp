#include "trainer/corrective/simulated_user.h"

#include <algorithm>
#include <stdexcept>

#include "trainer/corrective/slice_choice.h"
#include "trainer/corrective/slice_regions.h"
#include "trainer/engine/engine.h"
#include "trainer/engine/slice_image.h"

namespace volpaint {

SimulatedUserKind simulated_user_from_string(const std::string& name) {
    if (name == "errors") return SimulatedUserKind::Errors;
    if (name == "suggestions") return SimulatedUserKind::Suggestions;
    throw std::invalid_argument("simulated user '" + name + "': want errors or suggestions");
}

namespace {

bool is_true(const LabelVolume& truth, std::int64_t i) {
    return truth.data()[std::size_t(i)] != 0;
}

bool predicted(std::span<const float> p, std::int64_t i) {
    return p[std::size_t(i)] >= 0.5f;
}

}  // namespace

std::vector<Stroke> clip_to_truth(const Stroke& disk, const LabelVolume& truth) {
    const bool material = disk.paint == Paint::Material;
    const Dims d = truth.dims();
    std::vector<Stroke> kept;
    for (const std::int64_t i : stroke_voxels(disk, d)) {  // exactly the voxels apply() paints
        if (is_true(truth, i) != material) continue;
        const std::array<std::int64_t, 3> at{i % d.x, (i / d.x) % d.y, i / (d.x * d.y)};
        kept.push_back({.axis = disk.axis, .center = at, .radius = 0, .paint = disk.paint});
    }
    return kept;
}

namespace {

struct LabelledRegion {
    SliceRegion region;
    Paint paint;
};

// The false-positive and false-negative regions of one slice, largest first.
std::vector<LabelledRegion> wrong_regions(std::span<const float> p, const LabelVolume& truth,
                                          int axis, std::int64_t index) {
    std::vector<LabelledRegion> out;
    for (const Paint paint : {Paint::Background, Paint::Material}) {
        const bool truly = paint == Paint::Material;  // a false negative is truly material
        const SliceMask mask = mask_of_slice(truth.dims(), axis, index, [&](std::int64_t i) {
            return is_true(truth, i) == truly && predicted(p, i) != truly;
        });
        for (const SliceRegion& r : connected_regions(mask)) out.push_back({r, paint});
    }
    std::stable_sort(out.begin(), out.end(), [](const LabelledRegion& a, const LabelledRegion& b) {
        return a.region.pixels > b.region.pixels;
    });
    return out;
}

}  // namespace

std::vector<Stroke> disks_at_errors(std::span<const float> p, const LabelVolume& truth,
                                    const SimulatedUserOptions& options) {
    const Dims dims = truth.dims();
    if (std::int64_t(p.size()) != dims.count())
        throw std::invalid_argument("simulated user: probabilities do not fit the ground truth");
    std::vector<float> wrong(p.size());
    for (std::int64_t i = 0; i < dims.count(); ++i)
        wrong[std::size_t(i)] = predicted(p, i) != is_true(truth, i);
    const auto box = bounding_box(dims, [&](std::int64_t i) { return is_true(truth, i); });
    const auto slices = heaviest_slices(dims, wrong, box);
    std::vector<Stroke> disks;
    for (int axis = 0; axis < 3; ++axis) {
        const auto regions = wrong_regions(p, truth, axis, slices[axis]);
        for (std::size_t r = 0; r < regions.size() && int(r) < options.disks_per_slice; ++r)
            disks.push_back({.axis = axis,
                             .center = slice_voxel(axis, slices[axis], regions[r].region.u,
                                                   regions[r].region.v),
                             .radius = options.disk_radius,
                             .paint = regions[r].paint});
    }
    return disks;
}

std::vector<Stroke> disks_at_suggestions(std::span<const Suggestion> suggestions,
                                         const LabelVolume& truth,
                                         const SimulatedUserOptions& options) {
    std::vector<Stroke> disks;
    for (const Suggestion& s : suggestions) {
        const bool material = truth.at(s.voxel[0], s.voxel[1], s.voxel[2]) != 0;
        disks.push_back({.axis = s.axis,
                         .center = s.voxel,
                         .radius = options.disk_radius,
                         .paint = material ? Paint::Material : Paint::Background});
    }
    return disks;
}

namespace {
SuggestionOptions spots_like(const SimulatedUserOptions& options) {
    SuggestionOptions s;
    s.spots_per_slice = options.disks_per_slice;
    return s;
}
}  // namespace

SimulatedUser::SimulatedUser(const Engine& engine, const LabelVolume& truth,
                             SimulatedUserOptions options)
    : truth_(truth), options_(options) {
    if (truth.dims() != engine.volume().dims())
        throw std::invalid_argument(
            "simulated user: the ground truth's grid differs from the volume's");
    if (options.kind == SimulatedUserKind::Suggestions)
        suggester_.emplace(engine, spots_like(options));
}

RoundPainted SimulatedUser::paint_round(Engine& engine) {
    const std::vector<float> p = engine.classify_volume(engine.materials().size() - 1);
    const std::vector<Stroke> disks =
        suggester_ ? disks_at_suggestions(suggester_->suggest(engine, p), truth_, options_)
                   : disks_at_errors(p, truth_, options_);
    RoundPainted painted;
    for (const Stroke& disk : disks) {
        const std::vector<Stroke> voxels = clip_to_truth(disk, truth_);
        if (voxels.empty()) continue;
        engine.paint(voxels, /*continue_action=*/false);
        ++painted.disks;
        painted.voxels += std::int64_t(voxels.size());
        painted.slices[disk.axis] = disk.center[disk.axis];
    }
    return painted;
}

}  // namespace volpaint
